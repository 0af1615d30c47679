// SPDX-License-Identifier: GPL-3.0-or-later
// vtkSemanticLabelReader on any bytes as a labels file (the PSB text format) for a mesh of 80
// faces: the labels, or an error and no output.
#include "selfsimFuzz.h"

#include "vtkSemanticLabelReader.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  selfsim::fuzz::Quiet();
  selfsim::fuzz::InputFile file(data, size, ".txt");
  vtkNew<vtkSemanticLabelReader> reader;
  reader->SetInputData(selfsim::fuzz::SmallMesh());
  reader->SetFileName(file.Path());
  reader->Update();
  selfsim::fuzz::CheckReaderOutput(reader->GetOutput(), reader->GetErrorCode());
  return 0;
}
