// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkFanSpokes.h"

#include "selfsimFanArrays.h"
#include "selfsimFanSurface.h"
#include "selfsimGeodesicFans.h"
#include "selfsimPolyDataConversion.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkFanSpokes);

struct vtkFanSpokes::Internals
{
  selfsim::FanSurfaceCache Surface;
};

vtkFanSpokes::vtkFanSpokes()
  : Cache(new Internals)
{
}

vtkFanSpokes::~vtkFanSpokes() = default;

int vtkFanSpokes::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message)
  {
    vtkErrorMacro(<< message);
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  };
  selfsim::FanOptions options;
  if (!input || !selfsim::ReadFanOptions(input->GetFieldData(), options))
  {
    return fail("No spokes: the input has no fan parameters (the field arrays FanSpokes, "
                "FanSamplesPerSpoke and FanExtent); give it a vtkGeodesicFans output.");
  }
  if (this->Vertex >= input->GetNumberOfPoints())
  {
    return fail("No spokes: Vertex " + std::to_string(this->Vertex) +
      " is not a point of the "
      "input (it has " +
      std::to_string(input->GetNumberOfPoints()) + ").");
  }
  selfsim::TriangleMesh mesh;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }
  const auto found = std::find(mesh.InputPointIds.begin(), mesh.InputPointIds.end(), this->Vertex);
  std::vector<selfsim::SurfacePoint> samples;
  std::vector<unsigned char> reached;
  std::vector<std::vector<selfsim::SurfacePoint>> paths;
  std::shared_ptr<const selfsim::FanSurface> surface;
  try // not only selfsim::Error: nothing may escape into VTK
  {
    surface = this->Cache->Surface.Get(selfsim::GeometryKeyOf(input), mesh.Vertices, mesh.Faces);
    if (found != mesh.InputPointIds.end())
    {
      const int v = static_cast<int>(found - mesh.InputPointIds.begin());
      selfsim::FanPoints(*surface->Geodesics, v, options, samples, reached, &paths);
    }
  }
  catch (const std::exception& error)
  {
    return fail(std::string("No spokes: ") + error.what() + ".");
  }

  const selfsim::VertexMatrix& V = surface->Geodesics->GetVertices();
  const selfsim::FaceMatrix& F = surface->Geodesics->GetFaces();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines, verts;
  vtkNew<vtkDoubleArray> arcLength;
  arcLength->SetName("ArcLength");
  vtkNew<vtkUnsignedCharArray> isSample;
  isSample->SetName("FanSample");
  vtkNew<vtkIntArray> lineSpoke, vertSpoke;
  const int S = options.Spokes, R = options.Samples;
  for (int s = 0; s < static_cast<int>(paths.size()); ++s)
  {
    const std::vector<selfsim::SurfacePoint>& path = paths[static_cast<size_t>(s)];
    if (path.size() < 2)
    {
      continue;
    }
    lines->InsertNextCell(static_cast<vtkIdType>(path.size()));
    double travelled = 0.0;
    Eigen::Vector3d previous = selfsim::SurfacePosition(V, F, path.front());
    for (const selfsim::SurfacePoint& point : path)
    {
      const Eigen::Vector3d x = selfsim::SurfacePosition(V, F, point);
      travelled += (x - previous).norm(); // straight within a face: exact arc length
      previous = x;
      lines->InsertCellPoint(points->InsertNextPoint(x.data()));
      arcLength->InsertNextValue(travelled);
      isSample->InsertNextValue(0);
    }
    lineSpoke->InsertNextValue(s);
  }
  for (int s = 0; s < S && !reached.empty(); ++s)
  {
    for (int j = 0; j < R; ++j)
    {
      const size_t i = static_cast<size_t>(s * R + j);
      if (!reached[i])
      {
        continue;
      }
      const Eigen::Vector3d x = selfsim::SurfacePosition(V, F, samples[i]);
      verts->InsertNextCell(1);
      verts->InsertCellPoint(points->InsertNextPoint(x.data()));
      arcLength->InsertNextValue(options.Extent * (j + 1) / R);
      isSample->InsertNextValue(1);
      vertSpoke->InsertNextValue(s);
    }
  }
  if (lines->GetNumberOfCells() == 0)
  {
    vtkWarningMacro(<< "Vertex " << this->Vertex << " has no spokes: its faces do not form one "
                    << "fan, or it is in no triangle.");
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  output->SetLines(lines);
  output->GetPointData()->AddArray(arcLength);
  output->GetPointData()->AddArray(isSample);
  // Cell order in a polydata: vertex cells first, then lines.
  vtkNew<vtkIntArray> spoke;
  spoke->SetName("SpokeId");
  for (vtkIntArray* part : { vertSpoke.Get(), lineSpoke.Get() })
  {
    for (vtkIdType i = 0; i < part->GetNumberOfTuples(); ++i)
    {
      spoke->InsertNextValue(part->GetValue(i));
    }
  }
  output->GetCellData()->AddArray(spoke);
  vtkNew<vtkIdTypeArray> centre;
  centre->SetName("FanSpokeVertex");
  centre->InsertNextValue(this->Vertex);
  output->GetFieldData()->AddArray(centre);
  return 1;
}

void vtkFanSpokes::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Vertex: " << this->Vertex << "\n";
}
