// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimApp.h"

#include <vtkAlgorithm.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <iostream>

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

bool Run(vtkAlgorithm* algorithm)
{
  const int ok = algorithm->GetExecutive()->Update();
  return ok != 0 && algorithm->GetErrorCode() == vtkErrorCode::NoError;
}
} // namespace app
} // namespace selfsim
