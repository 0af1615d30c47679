// SPDX-License-Identifier: GPL-3.0-or-later
// vtkSurfaceCurveReader on any bytes, as a curve JSON file or an OBJ polyline (the first byte
// chooses).
#include "selfsimFuzz.h"

#include "vtkSurfaceCurveReader.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  selfsim::fuzz::Quiet();
  const bool json = size == 0 || (data[0] & 1) == 0;
  selfsim::fuzz::InputFile file(
    data + (size ? 1 : 0), size ? size - 1 : 0, json ? ".json" : ".obj");
  vtkNew<vtkSurfaceCurveReader> reader;
  reader->SetFileName(file.Path());
  reader->Update();
  selfsim::fuzz::CheckReaderOutput(reader->GetOutput(), reader->GetErrorCode());
  return 0;
}
