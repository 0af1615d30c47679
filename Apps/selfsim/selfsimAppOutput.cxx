// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimApp.h"

#include <vtkAlgorithm.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkLogger.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkMeshReader.h>
#include <vtkMeshWriter.h>

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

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
    std::cerr << "selfsim: error: " << message << "\n";
  }
  void DisplayWarningText(const char* text) override
  {
    if (!this->Quiet)
    {
      std::cerr << "selfsim: warning: " << MessageOnly(text) << "\n";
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
} // namespace

namespace selfsim
{
namespace app
{
std::string DiagnosticText(const char* text)
{
  return MessageOnly(text);
}

void InstallOutputWindow(bool quiet)
{
  // VTK also logs every error to stderr with colours and source lines; the window says it once.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<selfsimOutputWindow> window;
  window->Quiet = quiet;
  vtkOutputWindow::SetInstance(window);
}

void PrintError(const std::string& message)
{
  std::cerr << "selfsim: error: " << message << "\n";
}

namespace
{
struct ProgressState
{
  std::string Label;
  int Shown = -1;
};

void OnProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* state = static_cast<ProgressState*>(clientData);
  const double fraction = *static_cast<double*>(callData);
  const int percent = static_cast<int>(fraction * 100.0 + 0.5);
  if (percent == state->Shown)
  {
    return;
  }
  state->Shown = percent;
  const int width = 30, filled = percent * width / 100;
  std::fprintf(stderr, "\r%-6s [%.*s%*s] %3d%%", state->Label.c_str(), filled,
    "##############################", width - filled, "", percent);
  if (percent >= 100)
  {
    std::fprintf(stderr, "\n");
  }
  std::fflush(stderr);
}
} // namespace

void ShowProgress(vtkAlgorithm* algorithm, const std::string& label, bool quiet)
{
  if (quiet || !isatty(fileno(stderr)))
  {
    return;
  }
  // One state per process and label is enough for a command line; it lives until exit.
  auto* state = new ProgressState{ label, -1 };
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(OnProgress);
  callback->SetClientData(state);
  algorithm->AddObserver(vtkCommand::ProgressEvent, callback);
}

bool CheckOutputExtension(const std::string& out)
{
  if (vtkMeshWriter::CanWriteFileExtension(out.c_str()))
  {
    return true;
  }
  PrintError("cannot write '" + out +
    "': unknown extension (supported: " + vtkMeshWriter::GetSupportedExtensions() + ")");
  return false;
}

int ReadRunWrite(const std::string& mesh, vtkAlgorithm* filter, const std::string& out,
  const std::string& label, bool quiet)
{
  if (!CheckOutputExtension(out))
  {
    return 2;
  }
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(mesh.c_str());
  filter->SetInputConnection(reader->GetOutputPort());
  ShowProgress(filter, label, quiet);
  if (!Run(filter))
  {
    return 1;
  }
  return WriteMesh(filter, out, quiet);
}

int WriteMesh(vtkAlgorithm* source, const std::string& out, bool quiet, bool binary)
{
  vtkNew<vtkMeshWriter> writer;
  writer->SetFileName(out.c_str());
  writer->SetBinary(binary);
  writer->SetInputConnection(source->GetOutputPort());
  if (writer->Write() == 0 || writer->GetErrorCode() != 0)
  {
    return 1;
  }
  if (!quiet)
  {
    std::cerr << "selfsim: wrote " << out << "\n";
  }
  return 0;
}

bool Run(vtkAlgorithm* algorithm)
{
  const int ok = algorithm->GetExecutive()->Update();
  return ok != 0 && algorithm->GetErrorCode() == vtkErrorCode::NoError;
}
vtkSmartPointer<vtkIdList> ToIdList(const std::vector<int>& values)
{
  vtkNew<vtkIdList> list;
  for (int value : values)
  {
    list->InsertNextId(value);
  }
  return list;
}

vtkSmartPointer<vtkIdList> ToIdList(const std::vector<vtkIdType>& values)
{
  vtkNew<vtkIdList> list;
  for (vtkIdType value : values)
  {
    list->InsertNextId(value);
  }
  return list;
}

std::string ResolveInFolder(const std::string& folder, const std::string& path)
{
  if (path.empty() || path[0] == '/' || folder.empty())
  {
    return path;
  }
  return folder + "/" + path;
}

std::string DefaultText(double value)
{
  std::ostringstream text;
  text << "(default " << value << ")";
  return text.str();
}

std::string DefaultText(const char* value)
{
  return std::string("(default ") + (value ? value : "none") + ")";
}
} // namespace app
} // namespace selfsim
