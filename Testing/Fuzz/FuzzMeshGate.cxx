// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh conversion every filter goes through (selfsim::ConvertFilterInput, via the validator
// and a geodesic filter) on polydata built from the bytes: point ids out of range or negative,
// NaN and infinite coordinates, verts, lines, polygons and strips mixed, huge cell sizes. It
// must refuse or repair, never crash, and never leave an output that names missing points.
#include "selfsimFuzz.h"

#include "vtkHeatGeodesicDistance.h"
#include "vtkMeshValidator.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  selfsim::fuzz::Quiet();
  selfsim::fuzz::Bytes bytes(data, size);
  const int pointCount = bytes.Byte() % 65;
  const bool rawDoubles = (bytes.Byte() & 1) != 0;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int p = 0; p < pointCount; ++p)
  {
    double x[3];
    for (double& coordinate : x)
    {
      // Either any bit pattern (NaN, Inf, denormals) or small integers (real meshes).
      coordinate = rawDoubles ? bytes.Double() : static_cast<double>(bytes.Byte() % 9) - 4.0;
    }
    points->InsertNextPoint(x);
  }
  vtkNew<vtkCellArray> kinds[4];
  while (!bytes.Empty())
  {
    const std::uint8_t header = bytes.Byte();
    // Mostly triangles; sometimes a huge declared size that the bytes cannot fill.
    const int count = (header & 0x80) ? static_cast<int>(bytes.Word() % 100000) : 3 + (header & 3);
    std::vector<vtkIdType> ids;
    for (int k = 0; k < count && !bytes.Empty(); ++k)
    {
      const std::uint8_t id = bytes.Byte();
      ids.push_back(id == 255 ? -1 : static_cast<vtkIdType>(id) - 8); // some negative, some beyond
    }
    kinds[(header >> 2) & 3]->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetVerts(kinds[0]);
  mesh->SetLines(kinds[1]);
  mesh->SetPolys(kinds[2]);
  mesh->SetStrips(kinds[3]);

  vtkNew<vtkMeshValidator> validator;
  validator->SetInputData(mesh);
  validator->SetRepair(true);
  validator->Update();
  selfsim::fuzz::CheckReaderOutput(validator->GetOutput(), validator->GetErrorCode());
  vtkNew<vtkHeatGeodesicDistance> distance;
  distance->SetInputData(mesh);
  distance->AddSourcePointId(0);
  distance->Update();
  selfsim::fuzz::CheckReaderOutput(distance->GetOutput(), distance->GetErrorCode());
  return 0;
}
