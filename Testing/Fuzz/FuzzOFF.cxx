// SPDX-License-Identifier: GPL-3.0-or-later
// vtkOFFReader on any bytes: an error and no output, or a mesh of valid point ids.
#include "selfsimFuzz.h"

#include "vtkOFFReader.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  selfsim::fuzz::Quiet();
  selfsim::fuzz::InputFile file(data, size, ".off");
  vtkNew<vtkOFFReader> reader;
  reader->SetFileName(file.Path());
  reader->Update();
  selfsim::fuzz::CheckReaderOutput(reader->GetOutput(), reader->GetErrorCode());
  return 0;
}
