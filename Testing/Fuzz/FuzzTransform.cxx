// SPDX-License-Identifier: GPL-3.0-or-later
// vtkDescriptorReduction in Apply mode with any bytes as its transform file, on a small mesh
// with a 6-component descriptor: the reduced descriptor, or an error and no output.
#include "selfsimFuzz.h"

#include "vtkDescriptorReduction.h"

#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  selfsim::fuzz::Quiet();
  static vtkSmartPointer<vtkPolyData> mesh = []
  {
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->ShallowCopy(selfsim::fuzz::SmallMesh());
    vtkNew<vtkDoubleArray> descriptor;
    descriptor->SetName("Descriptor");
    descriptor->SetNumberOfComponents(6);
    descriptor->SetNumberOfTuples(copy->GetNumberOfPoints());
    for (vtkIdType p = 0; p < copy->GetNumberOfPoints(); ++p)
    {
      for (int c = 0; c < 6; ++c)
      {
        descriptor->SetComponent(p, c, (p * 7 + c * 3) % 11 - 5.0);
      }
    }
    copy->GetPointData()->AddArray(descriptor);
    return copy;
  }();
  selfsim::fuzz::InputFile file(data, size, ".json");
  vtkNew<vtkDescriptorReduction> reduction;
  reduction->SetInputData(mesh);
  reduction->SetDescriptorArrayName("Descriptor");
  reduction->SetModeToApply();
  reduction->SetTransformFileName(file.Path());
  reduction->Update();
  selfsim::fuzz::CheckReaderOutput(reduction->GetOutput(), reduction->GetErrorCode());
  return 0;
}
