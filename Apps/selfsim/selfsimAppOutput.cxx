// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimApp.h"
#include "selfsimCommandLine.h"

#include <vtkAlgorithm.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkIdList.h>
#include <vtkNew.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkMeshReader.h>
#include <vtkMeshWriter.h>

#include "selfsimFiles.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

namespace selfsim
{
namespace app
{
std::string DiagnosticText(const char* text)
{
  return cli::DiagnosticText(text);
}

void InstallOutputWindow(bool quiet)
{
  cli::InstallOutputWindow("selfsim", quiet);
}

void PrintError(const std::string& message)
{
  cli::PrintError("selfsim", message);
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

int WriteTextFile(const std::string& path, const std::string& text)
{
  try
  {
    WriteTextAtomically(path, text);
  }
  catch (const std::exception& error)
  {
    PrintError(error.what());
    return 1;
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
  return folder.back() == '/' ? folder + path : folder + "/" + path;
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
