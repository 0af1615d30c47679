// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimCommandLine.h"

#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

namespace
{
/// Keeps only the message of a VTK diagnostic ("ERROR: In file, line N\nclass (0x...): text").
std::string MessageOnly(const char* text)
{
  std::string message = text ? text : "";
  const auto marker = message.find("): ");
  if (message.rfind("ERROR", 0) == 0 || message.rfind("Warning", 0) == 0)
  {
    if (marker != std::string::npos)
    {
      message = message.substr(marker + 3);
    }
  }
  else if (message.rfind("Generic Warning: In ", 0) == 0)
  {
    // "Generic Warning: In FILE, line N\nTEXT": no object, so no "): " marker.
    const auto newline = message.find('\n');
    if (newline != std::string::npos)
    {
      message = message.substr(newline + 1);
    }
  }
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
  {
    message.pop_back();
  }
  return message;
}

class selfsimOutputWindow : public vtkOutputWindow
{
public:
  static selfsimOutputWindow* New();
  vtkTypeMacro(selfsimOutputWindow, vtkOutputWindow);

  const char* Program = "selfsim";
  bool Quiet = false;

  void DisplayErrorText(const char* text) override
  {
    const std::string message = MessageOnly(text);
    // The executive repeats every algorithm failure; the algorithm already said why.
    if (message.find("Algorithm ") != std::string::npos &&
      message.find("returned failure") != std::string::npos)
    {
      return;
    }
    std::cerr << this->Program << ": error: " << message << "\n";
  }
  void DisplayWarningText(const char* text) override
  {
    if (!this->Quiet)
    {
      std::cerr << this->Program << ": warning: " << MessageOnly(text) << "\n";
    }
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayText(const char* text) override
  {
    if (!this->Quiet)
    {
      std::cerr << MessageOnly(text) << "\n";
    }
  }
};
vtkStandardNewMacro(selfsimOutputWindow);

struct NamedPath
{
  std::string Option;
  std::string Path;
  std::string Command; // the (sub)command the option belongs to
};

/// The values of the options of app and of its parsed subcommands whose name is in names.
void Collect(
  const CLI::App& app, const std::vector<std::string>& names, std::vector<NamedPath>& found)
{
  for (const CLI::Option* option : app.get_options())
  {
    if (option->count() == 0)
    {
      continue;
    }
    for (const std::string& name : names)
    {
      if (!option->check_name(name))
      {
        continue;
      }
      for (std::string value : option->results())
      {
        if (value.rfind("labels:", 0) == 0)
        {
          value = value.substr(7);
        }
        if (!value.empty())
        {
          found.push_back({ name, value, app.get_name() });
        }
      }
    }
  }
  for (const CLI::App* sub : app.get_subcommands())
  {
    Collect(*sub, names, found);
  }
}

/// Whether a file can be made in folder, found by making one (and removing it): access(2) says
/// yes to root everywhere, also where nothing can be made (a read-only mount, /sys).
bool CanCreateFileIn(const std::filesystem::path& folder)
{
  const std::string probe =
    (folder / (".selfsim-write-test." + std::to_string(static_cast<long>(getpid())))).string();
  const int descriptor = open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (descriptor < 0)
  {
    return errno == EEXIST; // a probe of this process already there: the folder takes files
  }
  close(descriptor);
  unlink(probe.c_str());
  return true;
}

bool SameFile(const std::string& a, const std::string& b)
{
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::exists(a, error) && fs::exists(b, error))
  {
    return fs::equivalent(a, b, error);
  }
  const fs::path left = fs::weakly_canonical(a, error);
  if (error)
  {
    return false;
  }
  const fs::path right = fs::weakly_canonical(b, error);
  return !error && left == right;
}
} // namespace

namespace selfsim
{
namespace cli
{
std::string DiagnosticText(const char* text)
{
  return MessageOnly(text);
}

void InstallOutputWindow(const char* program, bool quiet)
{
  // VTK also logs every error to stderr with colours and source lines; the window says it once.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<selfsimOutputWindow> window;
  window->Program = program;
  window->Quiet = quiet;
  vtkOutputWindow::SetInstance(window);
}

void PrintError(const char* program, const std::string& message)
{
  std::cerr << program << ": error: " << message << "\n";
}

void UseHugePages(char** argv)
{
  namespace fs = std::filesystem;
  const char* choice = std::getenv("SELFSIM_HUGE_PAGES");
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if ((choice && std::string(choice) == "0") || std::getenv("SELFSIM_RESTARTED") ||
    (tunables && std::string(tunables).find("glibc.malloc.hugetlb") != std::string::npos))
  {
    return;
  }
  // Not when the restart would run something else or help nothing: a debugger or tracer
  // attached, valgrind (its preload; it would not trace the new program), /proc/self/exe not
  // this program (started through ld.so), transparent huge pages off.
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
  {
    if (line.rfind("TracerPid:", 0) == 0 && std::atoi(line.c_str() + 10) != 0)
    {
      return;
    }
  }
  const char* preload = std::getenv("LD_PRELOAD");
  if (preload && std::string(preload).find("vgpreload") != std::string::npos)
  {
    return;
  }
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error || !argv || !argv[0] || self.filename() != fs::path(argv[0]).filename())
  {
    return;
  }
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(mode, modes);
  if (modes.find("[never]") != std::string::npos)
  {
    return;
  }
  const std::string value = (tunables && *tunables ? std::string(tunables) + ":" : std::string()) +
    "glibc.malloc.hugetlb=1";
  // The marker stops a second restart even where the loader drops GLIBC_TUNABLES (setuid).
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0 || setenv("SELFSIM_RESTARTED", "1", 1) != 0)
  {
    return;
  }
  execv("/proc/self/exe", argv);
  // Still here: the restart failed; nothing changes but the variables, which glibc reads only
  // at start.
}

int RunGuarded(const char* program, const std::function<int()>& command)
{
  try
  {
    return command();
  }
  catch (const std::bad_alloc&)
  {
    PrintError(program,
      "out of memory: this step needs more memory than the machine has (Performance.md "
      "\"Large meshes\" gives each step's bytes per vertex); try a smaller mesh (selfsim "
      "convert can keep its largest component) or fewer scales, rays or eigenpairs");
  }
  catch (const std::length_error& error)
  {
    PrintError(program,
      std::string("an array would exceed its largest possible size (") + error.what() +
        "): the mesh is too large for this step, or this is a bug to report");
  }
  catch (const std::exception& error)
  {
    // A bug, not a bad input: the bad-input catalogue fails on this line.
    PrintError(program, std::string("unexpected failure (a bug to report): ") + error.what());
  }
  return 1;
}

int CheckOutputs(const CLI::App& app, const char* program)
{
  std::vector<NamedPath> inputs, outputs;
  Collect(app,
    { "MESH", "MESHES", "IN", "MANIFEST", "--manifest", "--labels", "--curve", "--apply",
      "--classifier", "--template", "--points", "--pipeline", "--segments", "--semantic-labels",
      "--play", "--model" },
    inputs);
  Collect(app,
    { "--output", "OUT", "--fit", "--csv", "--chart", "--source", "--save", "--screenshot",
      "--transfer", "--output-dir" },
    outputs);
  namespace fs = std::filesystem;
  for (const NamedPath& output : outputs)
  {
    std::error_code error;
    // batch's --output and the studio's --output-dir are folders; every other output is a file.
    const bool folderOutput =
      output.Option == "--output-dir" || (output.Command == "batch" && output.Option == "--output");
    const fs::file_status status = fs::status(output.Path, error);
    if (!folderOutput && fs::exists(status))
    {
      if (fs::is_directory(status))
      {
        PrintError(
          program, output.Option + " '" + output.Path + "' is a folder: name a file in it");
        return 2;
      }
      if (!fs::is_regular_file(status))
      {
        // A finished output is renamed over its target: a device or pipe would be replaced.
        PrintError(program,
          output.Option + " '" + output.Path +
            "' is not a regular file (a device or a pipe): name a file");
        return 2;
      }
    }
    if (folderOutput && fs::exists(status) && !fs::is_directory(status))
    {
      PrintError(program, output.Option + " '" + output.Path + "' exists and is not a folder");
      return 2;
    }
    fs::path folder = folderOutput ? fs::path(output.Path) : fs::path(output.Path).parent_path();
    if (folder.empty())
    {
      folder = ".";
    }
    // batch makes its output folder, parents included: the nearest existing one must do.
    while (output.Command == "batch" && folderOutput && !fs::exists(folder, error))
    {
      const fs::path parent = folder.parent_path();
      folder = parent.empty() ? fs::path(".") : parent;
    }
    if (!fs::is_directory(folder, error))
    {
      PrintError(program,
        output.Option + " '" + output.Path + "': the folder '" + folder.string() +
          "' does not exist (create it first)");
      return 2;
    }
    if (!CanCreateFileIn(folder))
    {
      PrintError(program,
        output.Option + " '" + output.Path + "': the folder '" + folder.string() +
          "' is not writable");
      return 2;
    }
    for (const NamedPath& input : inputs)
    {
      if (SameFile(output.Path, input.Path))
      {
        PrintError(program,
          output.Option + " '" + output.Path + "' is the input " + input.Option + " '" +
            input.Path +
            "': write the result to another file (SelfSim never writes over what it "
            "reads)");
        return 2;
      }
    }
  }
  return 0;
}
} // namespace cli
} // namespace selfsim
