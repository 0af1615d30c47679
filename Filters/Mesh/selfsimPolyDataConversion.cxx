// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimPolyDataConversion.h"

#include <vtkDataArray.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkObject.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <sstream>

namespace selfsim
{

ConversionResult PolyDataToTriangleMesh(
  vtkPolyData* input, bool allowRepeatedIds, TriangleMesh& mesh)
{
  ConversionResult result;
  const vtkIdType numberOfPoints = input ? input->GetNumberOfPoints() : 0;
  if (!input || numberOfPoints == 0 || input->GetNumberOfCells() == 0)
  {
    result.Status = ConversionStatus::EmptyInput;
    result.Message = "The input mesh is empty (no points or no cells). Check that the file was "
                     "read correctly.";
    return result;
  }

  const vtkIdType numberOfCells = input->GetNumberOfPolys() + input->GetNumberOfStrips();
  if (numberOfPoints > MaximumVertices || numberOfCells > MaximumTriangles)
  {
    std::ostringstream message;
    message << "The mesh is too large: " << numberOfPoints << " points and " << numberOfCells
            << " polygons or strips, where SelfSim handles at most " << MaximumVertices
            << " points and " << MaximumTriangles << " triangles. Decimate it first.";
    result.Status = ConversionStatus::TooLarge;
    result.Message = message.str();
    return result;
  }
  mesh.Vertices.resize(numberOfPoints, 3);
  vtkPoints* points = input->GetPoints();
  vtkIdType nonFinite = 0, firstNonFinite = -1;
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    double x[3];
    points->GetPoint(p, x);
    for (int d = 0; d < 3; ++d)
    {
      mesh.Vertices(p, d) = x[d];
    }
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      firstNonFinite = nonFinite++ == 0 ? p : firstNonFinite;
    }
  }
  if (nonFinite > 0)
  {
    std::ostringstream message;
    message << nonFinite << " point(s) have non-finite coordinates (NaN or infinity), the first "
            << "is point " << firstNonFinite << ". Remove or fix them before processing.";
    result.Status = ConversionStatus::NonFiniteCoordinates;
    result.Message = message.str();
    return result;
  }
  mesh.InputPointIds =
    Eigen::VectorXi::LinSpaced(numberOfPoints, 0, static_cast<int>(numberOfPoints - 1));

  const vtkIdType polyOffset = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const vtkIdType stripOffset = polyOffset + input->GetNumberOfPolys();
  result.NumberOfIgnoredVertsAndLines = polyOffset;

  std::vector<std::array<int, 3>> faces;
  std::vector<int> faceCells;
  faces.reserve(static_cast<size_t>(input->GetNumberOfPolys()) + 16);
  auto validIds = [numberOfPoints](vtkIdType n, const vtkIdType* ids)
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (ids[i] < 0 || ids[i] >= numberOfPoints)
      {
        return false;
      }
    }
    return true;
  };

  // Vertices and lines are not converted, but they are passed to the output: their ids are
  // checked too, or a corrupt cell would reach everything downstream (found by FuzzMeshGate).
  {
    vtkIdType ignoredId = 0;
    for (vtkCellArray* ignored : { input->GetVerts(), input->GetLines() })
    {
      vtkIdType count;
      const vtkIdType* cellIds;
      for (ignored->InitTraversal(); ignored->GetNextCell(count, cellIds); ++ignoredId)
      {
        if (!validIds(count, cellIds))
        {
          std::ostringstream message;
          message << "Cell " << ignoredId << " (a vertex or line cell) refers to a point id "
                  << "outside [0, " << numberOfPoints << "). The file is corrupt.";
          result.Status = ConversionStatus::InvalidPointIds;
          result.Message = message.str();
          return result;
        }
      }
    }
  }

  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> triangleIds;
  vtkIdType cellId = polyOffset;
  vtkCellArray* polys = input->GetPolys();
  vtkIdType n;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids); ++cellId)
  {
    if (!validIds(n, ids))
    {
      std::ostringstream message;
      message << "Cell " << cellId << " refers to a point id outside [0, " << numberOfPoints
              << "). The file is corrupt.";
      result.Status = ConversionStatus::InvalidPointIds;
      result.Message = message.str();
      return result;
    }
    bool repeated = n < 3;
    for (vtkIdType i = 0; i < n && !repeated; ++i)
    {
      for (vtkIdType j = i + 1; j < n; ++j)
      {
        repeated = repeated || ids[i] == ids[j];
      }
    }
    if (repeated)
    {
      result.CellsWithRepeatedIds.push_back(cellId);
      continue;
    }
    if (n == 3)
    {
      faces.push_back(
        { static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
      faceCells.push_back(static_cast<int>(cellId));
      continue;
    }
    // Ear cutting handles non-convex planar polygons; a fan is the fallback for the rest.
    polygon->Initialize(static_cast<int>(n), const_cast<vtkIdType*>(ids), points);
    triangleIds->Reset();
    const bool cut =
      polygon->Triangulate(triangleIds) != 0 && triangleIds->GetNumberOfIds() == 3 * (n - 2);
    for (vtkIdType t = 0; t < n - 2; ++t)
    {
      std::array<int, 3> face;
      for (int c = 0; c < 3; ++c)
      {
        // vtkPolygon::Triangulate returns local indices into the polygon.
        const vtkIdType local = cut ? triangleIds->GetId(3 * t + c) : (c == 0 ? 0 : t + c);
        face[c] = static_cast<int>(ids[local]);
      }
      faces.push_back(face);
      faceCells.push_back(static_cast<int>(cellId));
    }
  }

  cellId = stripOffset;
  vtkCellArray* strips = input->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(n, ids); ++cellId)
  {
    if (!validIds(n, ids))
    {
      std::ostringstream message;
      message << "Strip cell " << cellId << " refers to a point id outside [0, " << numberOfPoints
              << "). The file is corrupt.";
      result.Status = ConversionStatus::InvalidPointIds;
      result.Message = message.str();
      return result;
    }
    for (vtkIdType t = 0; t + 2 < n; ++t)
    {
      // Every other strip triangle is reversed so that all share one orientation.
      std::array<int, 3> face = (t % 2 == 0)
        ? std::array<int, 3>{ static_cast<int>(ids[t]), static_cast<int>(ids[t + 1]),
            static_cast<int>(ids[t + 2]) }
        : std::array<int, 3>{ static_cast<int>(ids[t + 1]), static_cast<int>(ids[t]),
            static_cast<int>(ids[t + 2]) };
      if (face[0] == face[1] || face[1] == face[2] || face[0] == face[2])
      {
        continue;
      }
      faces.push_back(face);
      faceCells.push_back(static_cast<int>(cellId));
    }
  }

  if (static_cast<long long>(faces.size()) > MaximumTriangles)
  {
    std::ostringstream message;
    message << "The mesh is too large: its polygons and strips make " << faces.size()
            << " triangles, where SelfSim handles at most " << MaximumTriangles
            << ". Decimate it first.";
    result.Status = ConversionStatus::TooLarge;
    result.Message = message.str();
    return result;
  }
  if (faces.empty() && result.CellsWithRepeatedIds.empty())
  {
    result.Status = ConversionStatus::NoPolygons;
    result.Message = "The input has no polygons or triangle strips (only vertices or lines); "
                     "SelfSim needs a triangulated surface.";
    return result;
  }
  if (!result.CellsWithRepeatedIds.empty() && !allowRepeatedIds)
  {
    std::ostringstream message;
    message << result.CellsWithRepeatedIds.size() << " polygon cell(s) repeat a point id or have "
            << "fewer than 3 points (the first is cell " << result.CellsWithRepeatedIds.front()
            << "). Remove them, e.g. with vtkMeshValidator's RemoveDegenerateFaces option.";
    result.Status = ConversionStatus::RepeatedPointIds;
    result.Message = message.str();
    return result;
  }
  if (result.NumberOfIgnoredVertsAndLines > 0)
  {
    std::ostringstream message;
    message << "Ignored " << result.NumberOfIgnoredVertsAndLines
            << " vertex and line cell(s): only polygons and strips are used.";
    result.Warnings.push_back(message.str());
  }

  mesh.Faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  mesh.InputCellIds.resize(static_cast<Eigen::Index>(faces.size()));
  for (size_t f = 0; f < faces.size(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      mesh.Faces(static_cast<Eigen::Index>(f), c) = faces[f][c];
    }
    mesh.InputCellIds[static_cast<Eigen::Index>(f)] = faceCells[f];
  }
  return result;
}

unsigned long ConvertFilterInput(
  vtkObject* reporter, vtkPolyData* input, bool allowRepeatedIds, TriangleMesh& mesh)
{
  const ConversionResult conversion = PolyDataToTriangleMesh(input, allowRepeatedIds, mesh);
  if (!conversion.Ok())
  {
    vtkErrorWithObjectMacro(reporter, << conversion.Message);
    return ErrorCodeFor(conversion.Status);
  }
  for (const std::string& warning : conversion.Warnings)
  {
    vtkWarningWithObjectMacro(reporter, << warning);
  }
  return 0;
}

Eigen::MatrixXd DataArrayToMatrix(vtkDataArray* array)
{
  Eigen::MatrixXd X(array->GetNumberOfTuples(), array->GetNumberOfComponents());
  for (vtkIdType v = 0; v < X.rows(); ++v)
  {
    for (int c = 0; c < X.cols(); ++c)
    {
      X(v, c) = array->GetComponent(v, c);
    }
  }
  return X;
}

void PassInputToOutput(vtkPolyData* input, vtkPolyData* output)
{
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData());
}

vtkSmartPointer<vtkPolyData> TriangleMeshToPolyData(const VertexMatrix& V, const FaceMatrix& F)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(V.rows());
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    points->SetPoint(v, V(v, 0), V(v, 1), V(v, 2));
  }
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(F.rows(), 3 * F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    const vtkIdType ids[3] = { F(f, 0), F(f, 1), F(f, 2) };
    triangles->InsertNextCell(3, ids);
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  output->SetPolys(triangles);
  return output;
}

void CopyAttributes(vtkPolyData* input, vtkPolyData* output,
  const std::vector<vtkIdType>& pointSource, const std::vector<vtkIdType>& cellSource)
{
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(inPD, static_cast<vtkIdType>(pointSource.size()));
  for (size_t i = 0; i < pointSource.size(); ++i)
  {
    outPD->CopyData(inPD, pointSource[i], static_cast<vtkIdType>(i));
  }
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(inCD, static_cast<vtkIdType>(cellSource.size()));
  for (size_t i = 0; i < cellSource.size(); ++i)
  {
    outCD->CopyData(inCD, cellSource[i], static_cast<vtkIdType>(i));
  }
  output->GetFieldData()->PassData(input->GetFieldData());
}

GeometryKey GeometryKeyOf(vtkPolyData* mesh)
{
  GeometryKey key;
  if (!mesh)
  {
    return key;
  }
  vtkPoints* points = mesh->GetPoints();
  key.Points = reinterpret_cast<std::uintptr_t>(points);
  vtkMTimeType time = points ? points->GetMTime() : 0;
  for (vtkCellArray* cells :
    { mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(), mesh->GetStrips() })
  {
    // All four containers: swapping in an older strip array must change the key too.
    key.Cells = key.Cells * 1000003u ^ reinterpret_cast<std::uintptr_t>(cells);
    if (cells)
    {
      time = std::max(time, cells->GetMTime());
    }
  }
  key.Time = time;
  key.NumberOfPoints = mesh->GetNumberOfPoints();
  key.NumberOfCells = mesh->GetNumberOfCells();
  return key;
}
} // namespace selfsim
