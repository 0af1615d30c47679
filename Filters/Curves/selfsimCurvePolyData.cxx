// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimCurvePolyData.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <set>

namespace selfsim
{
std::vector<CurveLine> CurveLines(vtkPolyData* curves)
{
  std::vector<CurveLine> lines;
  if (curves->GetNumberOfLines() > 0)
  {
    vtkNew<vtkIdList> ids;
    vtkCellArray* cells = curves->GetLines();
    for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c)
    {
      cells->GetCellAtId(c, ids);
      CurveLine line;
      for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
      {
        line.Points.push_back(ids->GetId(i));
      }
      if (line.Points.size() > 2 && line.Points.front() == line.Points.back())
      {
        line.Points.pop_back();
        line.Closed = true;
      }
      lines.push_back(std::move(line));
    }
    return lines;
  }
  CurveLine all;
  for (vtkIdType i = 0; i < curves->GetNumberOfPoints(); ++i)
  {
    all.Points.push_back(i);
  }
  if (!all.Points.empty())
  {
    lines.push_back(std::move(all));
  }
  return lines;
}

vtkSmartPointer<vtkPolyData> NewCurvePolyData()
{
  vtkNew<vtkPolyData> out;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  out->SetPoints(points);
  vtkNew<vtkCellArray> lines;
  out->SetLines(lines);
  vtkNew<vtkIdTypeArray> faceIds;
  faceIds->SetName("FaceId");
  out->GetPointData()->AddArray(faceIds);
  for (const char* name : { "Barycentric", "Tangent", "Normal" })
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->SetNumberOfComponents(3);
    out->GetPointData()->AddArray(array);
  }
  return out;
}

void AppendSurfaceCurve(const CurveSurface& surface, const TriangleMesh& mesh,
  const Eigen::MatrixXd& vertexNormals, const SurfaceCurve& curve, vtkPolyData* out)
{
  vtkPoints* points = out->GetPoints();
  auto* faceIds = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("FaceId"));
  auto* barycentric = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("Barycentric"));
  auto* tangents = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("Tangent"));
  auto* normals = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("Normal"));
  const size_t n = curve.Points.size();
  std::vector<Eigen::Vector3d> x;
  for (const SurfacePoint& p : curve.Points)
  {
    x.push_back(surface.Position(p));
  }
  vtkNew<vtkIdList> line;
  for (size_t i = 0; i < n; ++i)
  {
    line->InsertNextId(points->InsertNextPoint(x[i].data()));
    const SurfacePoint& p = curve.Points[i];
    faceIds->InsertNextValue(mesh.InputCellIds[p.Face]);
    barycentric->InsertNextTuple(p.Barycentric.data());
    const size_t before = i > 0 ? i - 1 : (curve.Closed ? n - 1 : 0);
    const size_t after = i + 1 < n ? i + 1 : (curve.Closed ? 0 : n - 1);
    Eigen::Vector3d t = x[after] - x[before];
    t = t.norm() > 0.0 ? Eigen::Vector3d(t.normalized()) : Eigen::Vector3d::Zero();
    tangents->InsertNextTuple(t.data());
    Eigen::Vector3d normal = InterpolateAt(mesh.Faces, vertexNormals, p).transpose();
    normal = normal.norm() > 0.0 ? Eigen::Vector3d(normal.normalized()) : Eigen::Vector3d::Zero();
    normals->InsertNextTuple(normal.data());
  }
  if (curve.Closed && n > 2)
  {
    line->InsertNextId(line->GetId(0));
  }
  out->GetLines()->InsertNextCell(line);
}

std::vector<int> TriangleOfCell(const TriangleMesh& mesh, vtkIdType numberOfCells)
{
  std::vector<int> triangle(static_cast<size_t>(numberOfCells), -1);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    int& slot = triangle[static_cast<size_t>(mesh.InputCellIds[f])];
    slot = slot == -1 ? f : -2;
  }
  return triangle;
}

std::string ToSurfaceCurve(vtkPolyData* curves, const CurveLine& line, const CurveSurface& surface,
  const std::vector<int>& triangleOfCell, double tolerance, SurfaceCurve& out)
{
  out = SurfaceCurve();
  out.Closed = line.Closed;
  vtkDataArray* faces = curves->GetPointData()->GetArray("FaceId");
  vtkDataArray* weights = curves->GetPointData()->GetArray("Barycentric");
  const bool given = faces && weights && faces->GetNumberOfComponents() == 1 &&
    weights->GetNumberOfComponents() == 3;
  for (vtkIdType id : line.Points)
  {
    SurfacePoint point;
    if (given)
    {
      const double cell = faces->GetComponent(id, 0);
      if (!(cell >= 0.0 && cell < static_cast<double>(triangleOfCell.size())) ||
        triangleOfCell[static_cast<size_t>(cell)] < 0)
      {
        return "point " + std::to_string(id) + " names face " +
          std::to_string(static_cast<long long>(cell)) + ", which is not a triangle of the mesh";
      }
      point.Face = triangleOfCell[static_cast<size_t>(cell)];
      for (int c = 0; c < 3; ++c)
      {
        point.Barycentric[c] = weights->GetComponent(id, c);
      }
    }
    else
    {
      double x[3];
      curves->GetPoint(id, x);
      const Eigen::Vector3d position(x[0], x[1], x[2]);
      point = surface.Project(position);
      const double distance = (surface.Position(point) - position).norm();
      if (!(distance <= tolerance))
      {
        return "point " + std::to_string(id) + " is " + std::to_string(distance) +
          " from the surface (the tolerance is " + std::to_string(tolerance) +
          "): is the curve drawn on this mesh?";
      }
    }
    out.Points.push_back(point);
  }
  return surface.Check(out);
}

vtkSmartPointer<vtkPolyData> ExtractCurves(
  vtkPolyData* curves, const std::vector<int>& which, std::string* why)
{
  const std::vector<CurveLine> lines = CurveLines(curves);
  vtkNew<vtkPolyData> out;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  out->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  out->SetLines(cells);
  out->GetPointData()->CopyAllocate(curves->GetPointData());
  const bool cellsAreLines =
    curves->GetNumberOfLines() > 0 && curves->GetNumberOfCells() == curves->GetNumberOfLines();
  if (cellsAreLines)
  {
    out->GetCellData()->CopyAllocate(curves->GetCellData());
  }
  for (int index : which)
  {
    if (index < 0 || index >= static_cast<int>(lines.size()))
    {
      if (why)
      {
        *why = "there is no curve " + std::to_string(index) + " (there are " +
          std::to_string(lines.size()) + ")";
      }
      return nullptr;
    }
    vtkNew<vtkIdList> line;
    for (vtkIdType id : lines[static_cast<size_t>(index)].Points)
    {
      const vtkIdType copy = points->InsertNextPoint(curves->GetPoint(id));
      out->GetPointData()->CopyData(curves->GetPointData(), id, copy);
      line->InsertNextId(copy);
    }
    if (lines[static_cast<size_t>(index)].Closed)
    {
      line->InsertNextId(line->GetId(0));
    }
    const vtkIdType cell = cells->InsertNextCell(line);
    if (cellsAreLines)
    {
      out->GetCellData()->CopyData(curves->GetCellData(), index, cell);
    }
  }
  return out;
}

std::vector<vtkIdType> CoverCells(const TriangleMesh& mesh, const CurveCover& cover)
{
  std::vector<vtkIdType> cells;
  std::set<vtkIdType> seen;
  for (const UnrolledFace& f : cover.Faces)
  {
    const vtkIdType cell = mesh.InputCellIds[f.Face];
    if (seen.insert(cell).second)
    {
      cells.push_back(cell);
    }
  }
  return cells;
}
} // namespace selfsim
