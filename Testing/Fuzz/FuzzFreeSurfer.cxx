// SPDX-License-Identifier: GPL-3.0-or-later
// The FreeSurfer readers on any bytes (the first byte chooses): a surface (lh.white), a
// morphometry file or an annotation for a surface of 42 points.
#include "selfsimFuzz.h"

#include "vtkFreeSurferAnnotationReader.h"
#include "vtkFreeSurferMorphometryReader.h"
#include "vtkFreeSurferSurfaceReader.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  selfsim::fuzz::Quiet();
  const int kind = size == 0 ? 0 : data[0] % 3;
  const char* suffix[] = { ".white", ".thickness", ".annot" };
  selfsim::fuzz::InputFile file(data + (size ? 1 : 0), size ? size - 1 : 0, suffix[kind]);
  if (kind == 0)
  {
    vtkNew<vtkFreeSurferSurfaceReader> reader;
    reader->SetFileName(file.Path());
    reader->Update();
    selfsim::fuzz::CheckReaderOutput(reader->GetOutput(), reader->GetErrorCode());
  }
  else if (kind == 1)
  {
    vtkNew<vtkFreeSurferMorphometryReader> reader;
    reader->SetInputData(selfsim::fuzz::SmallMesh());
    reader->SetFileName(file.Path());
    reader->Update();
    selfsim::fuzz::CheckReaderOutput(reader->GetOutput(), reader->GetErrorCode());
  }
  else
  {
    vtkNew<vtkFreeSurferAnnotationReader> reader;
    reader->SetInputData(selfsim::fuzz::SmallMesh());
    reader->SetFileName(file.Path());
    reader->Update();
    selfsim::fuzz::CheckReaderOutput(reader->GetOutput(), reader->GetErrorCode());
  }
  return 0;
}
