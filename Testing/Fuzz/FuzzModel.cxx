// SPDX-License-Identifier: GPL-3.0-or-later
// vtkSimilarityModel::Load on any bytes, for a small mesh with an HKS: a model whose regions name
// the mesh's faces, or 0 and the regions and committed sets as they were (none).
#include "selfsimFuzz.h"

#include "vtkHeatKernelSignature.h"
#include "vtkSimilarityModel.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  selfsim::fuzz::Quiet();
  static vtkSmartPointer<vtkPolyData> mesh = []
  {
    vtkNew<vtkHeatKernelSignature> hks;
    hks->SetInputData(selfsim::fuzz::SmallMesh());
    hks->SetNumberOfScales(8);
    hks->Update();
    return vtkSmartPointer<vtkPolyData>(hks->GetOutput());
  }();
  selfsim::fuzz::InputFile file(data, size, ".json");
  vtkNew<vtkSimilarityModel> model;
  if (!model->Load(file.Path(), mesh) &&
    (model->GetNumberOfRegions() != 0 || model->GetNumberOfCommittedSets() != 0))
  {
    std::abort(); // a file refused must change nothing
  }
  return 0;
}
