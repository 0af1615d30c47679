// SPDX-License-Identifier: GPL-3.0-or-later
// vtkGIfTIReader on any bytes (as .gii, or .gii.gz when the first byte is odd): a surface of
// valid point ids, or an error and no output.
#include "selfsimFuzz.h"

#include "vtkGIfTIReader.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  selfsim::fuzz::Quiet();
  const bool plain = size == 0 || (data[0] & 1) == 0;
  selfsim::fuzz::InputFile file(
    data + (size ? 1 : 0), size ? size - 1 : 0, plain ? ".gii" : ".gii.gz");
  vtkNew<vtkGIfTIReader> reader;
  reader->SetFileName(file.Path());
  reader->Update();
  selfsim::fuzz::CheckReaderOutput(reader->GetOutput(), reader->GetErrorCode());
  return 0;
}
