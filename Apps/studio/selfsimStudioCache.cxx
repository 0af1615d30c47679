// SPDX-License-Identifier: GPL-3.0-or-later
// The studio's signature: read from the mesh, from its cache next to the mesh, or computed with
// a progress bar on the window (Escape cancels) and cached.
#include "selfsimStudio.h"
#include "selfsimCommandLine.h"
#include "vtkMeshValidator.h"

#include "vtkHeatKernelSignature.h"
#include "vtkMeshReader.h"
#include "vtkMeshWriter.h"
#include "vtkSmoothShapeDiameterSignature.h"
#include "vtkSpectralSignature.h"
#include "vtkWaveKernelSignature.h"

#include "selfsimMultiScaleSignature.h"

#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtksys/SystemTools.hxx>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace selfsim
{
namespace studio
{
namespace
{
/// The checks every filter makes on its input (finite coordinates, valid cell ids, polygons),
/// made here too: a mesh that carries its signature goes to the widgets without a filter.
bool Usable(vtkPolyData* mesh)
{
  vtkNew<vtkMeshValidator> validator;
  validator->SetInputData(mesh);
  validator->Update();
  return validator->GetErrorCode() == 0;
}
} // namespace

bool Studio::LoadMesh()
{
  const std::string name = this->ArrayName();
  const std::string cache = this->Base() + "." + this->Opts.Signature + ".vtp";
  // The cache is used when it is newer than the mesh and says it was made from a file of the
  // mesh's size.
  const std::string size = std::to_string(vtksys::SystemTools::FileLength(this->Opts.Mesh));
  int newer = 0;
  if (!this->Opts.NoCache && vtksys::SystemTools::FileExists(cache, true) &&
    vtksys::SystemTools::FileTimeCompare(cache, this->Opts.Mesh, &newer) && newer > 0)
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(cache.c_str());
    reader->Update();
    vtkPolyData* cached = reader->GetOutput();
    auto* source =
      vtkStringArray::SafeDownCast(cached->GetFieldData()->GetAbstractArray("StudioSourceSize"));
    if (cached->GetPointData()->GetArray(name.c_str()) && source &&
      source->GetNumberOfValues() == 1 && source->GetValue(0) == size && Usable(cached))
    {
      this->Mesh->ShallowCopy(cached);
      std::cerr << "selfsim-studio: " << name << " from " << cache << "\n";
      return true;
    }
  }
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(this->Opts.Mesh.c_str());
  reader->Update();
  if (reader->GetErrorCode() != 0)
  {
    selfsim::cli::PrintError(
      "selfsim-studio", "could not open " + this->Opts.Mesh + " (see above)");
    return false;
  }
  vtkPolyData* read = reader->GetOutput();
  if (read->GetPointData()->GetArray(name.c_str()) &&
    read->GetFieldData()->GetArray(selfsim::ScalesArrayName(name).c_str()))
  {
    // No filter runs on it, so its checks are made here (a signature filter makes them itself).
    if (!Usable(read))
    {
      selfsim::cli::PrintError(
        "selfsim-studio", "cannot work on " + this->Opts.Mesh + " (see above)");
      return false;
    }
    this->Mesh->ShallowCopy(read); // the mesh carries the signature already
    std::cerr << "selfsim-studio: " << name << " from " << this->Opts.Mesh << "\n";
    return true;
  }
  vtkSmartPointer<vtkPolyDataAlgorithm> signature;
  if (this->Opts.Signature == "hks")
  {
    signature = vtkSmartPointer<vtkHeatKernelSignature>::New();
  }
  else if (this->Opts.Signature == "wks")
  {
    signature = vtkSmartPointer<vtkWaveKernelSignature>::New();
  }
  else
  {
    auto ssds = vtkSmartPointer<vtkSmoothShapeDiameterSignature>::New();
    if (this->Opts.Scales > 0)
    {
      ssds->SetNumberOfScales(this->Opts.Scales);
    }
    signature = ssds;
  }
  if (auto* spectral = vtkSpectralSignature::SafeDownCast(signature))
  {
    if (this->Opts.Scales > 0)
    {
      spectral->SetNumberOfScales(this->Opts.Scales);
    }
  }
  signature->SetInputConnection(reader->GetOutputPort());
  // Progress on the window (or stderr headless); Escape cancels.
  this->Progress->SetClientData(this);
  this->Progress->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void* data)
    {
      auto* self = static_cast<Studio*>(client);
      auto* algorithm = static_cast<vtkAlgorithm*>(caller);
      const double fraction = *static_cast<double*>(data);
      const int done = static_cast<int>(std::lround(30.0 * std::min(std::max(fraction, 0.0), 1.0)));
      const std::string bar = std::string(static_cast<size_t>(done), '#') +
        std::string(static_cast<size_t>(30 - done), '.');
      char text[200];
      std::snprintf(text, sizeof(text), "computing %s [%s] %3.0f%%   (Escape cancels)",
        self->ArrayName().c_str(), bar.c_str(), 100.0 * fraction);
      if (self->Opts.Play.empty())
      {
        self->Status->SetInput(text);
        self->Window->Render();
        self->Interactor->ProcessEvents();
      }
      if (self->Cancelled)
      {
        algorithm->SetAbortExecute(1);
      }
    });
  signature->AddObserver(vtkCommand::ProgressEvent, this->Progress);
  signature->Update();
  if (this->Cancelled || signature->GetErrorCode() != 0 ||
    !signature->GetOutput()->GetPointData()->GetArray(name.c_str()))
  {
    selfsim::cli::PrintError("selfsim-studio",
      this->Cancelled ? "cancelled"
                      : "no " + name + " signature for " + this->Opts.Mesh + " (see above)");
    return false;
  }
  this->Mesh->ShallowCopy(signature->GetOutput());
  vtkNew<vtkStringArray> source;
  source->SetName("StudioSourceSize");
  source->InsertNextValue(size);
  this->Mesh->GetFieldData()->AddArray(source);
  // Through vtkMeshWriter: written atomically (a studio killed meanwhile leaves no half cache).
  // A folder that takes no files only means no cache: a warning, not the writer's errors.
  const std::string folder = vtksys::SystemTools::GetFilenamePath(cache);
  if (!this->Opts.NoCache && access(folder.empty() ? "." : folder.c_str(), W_OK) != 0)
  {
    std::cerr << "selfsim-studio: warning: not caching " << name << ": cannot write in '"
              << (folder.empty() ? "." : folder) << "'\n";
    return true;
  }
  vtkNew<vtkMeshWriter> writer;
  writer->SetFileName(cache.c_str());
  writer->SetInputData(this->Mesh);
  if (!this->Opts.NoCache && writer->Write() && writer->GetErrorCode() == 0)
  {
    std::cerr << "selfsim-studio: cached " << name << " in " << cache << "\n";
  }
  return true;
}

} // namespace studio
} // namespace selfsim
