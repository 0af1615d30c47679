// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimSurfacePicker.h"

#include "selfsimPolyDataConversion.h"
#include "selfsimRayCaster.h"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkStaticCellLocator.h>
#include <vtkStaticPointLocator.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace selfsim
{
namespace
{
double Distance(const double a[3], const double b[3])
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
} // namespace

SurfacePicker::SurfacePicker() = default;
SurfacePicker::~SurfacePicker() = default;

void SurfacePicker::SetMesh(vtkPolyData* mesh)
{
  this->Mesh = mesh;
}

void SurfacePicker::Update()
{
  vtkPolyData* mesh = this->Mesh;
  if (!mesh || !mesh->GetPoints())
  {
    return;
  }
  const GeometryKey key = GeometryKeyOf(mesh);
  if (key == this->CachedGeometry && (this->Rays || this->Locator))
  {
    return;
  }
  this->CachedGeometry = key;
  this->NeighbourhoodsBuilt = false;
  // The locator sees the mesh's points and cells only: painting a label array changes the
  // mesh's MTime, which would make a locator of the mesh itself rebuild at every dab.
  this->Geometry = vtkSmartPointer<vtkPolyData>::New();
  this->Geometry->SetPoints(mesh->GetPoints());
  this->Geometry->SetVerts(mesh->GetVerts());
  this->Geometry->SetLines(mesh->GetLines());
  this->Geometry->SetPolys(mesh->GetPolys());
  this->Geometry->SetStrips(mesh->GetStrips());
  this->Rays.reset();
  this->Locator = nullptr;
  // A triangle-only mesh is picked by one Embree ray: 3.5 us against 28 us for the line
  // intersection of a cell locator at 1.3M faces (Performance.md "Widgets"). Cell ids are the
  // triangles' indices, as there are no verts or lines before the polys.
  vtkCellArray* polys = mesh->GetPolys();
  if (mesh->GetNumberOfVerts() == 0 && mesh->GetNumberOfLines() == 0 &&
    mesh->GetNumberOfStrips() == 0 && polys && polys->GetNumberOfCells() > 0 &&
    polys->IsHomogeneous() == 3)
  {
    TriangleMesh triangles;
    auto rays = std::make_unique<RayCaster>();
    if (PolyDataToTriangleMesh(this->Geometry, false, triangles).Ok() &&
      rays->Build(triangles.Vertices, triangles.Faces))
    {
      this->Rays = std::move(rays);
      return;
    }
  }
  this->Locator = vtkSmartPointer<vtkStaticCellLocator>::New();
  this->Locator->SetDataSet(this->Geometry);
  this->Locator->BuildLocator();
}

void SurfacePicker::UpdateNeighbourhoods()
{
  this->Update();
  vtkPolyData* mesh = this->Geometry;
  if (!mesh || this->NeighbourhoodsBuilt)
  {
    return;
  }
  this->NeighbourhoodsBuilt = true;
  const vtkIdType n = mesh->GetNumberOfCells();
  this->Centroids.assign(static_cast<size_t>(3 * n), 0.0);
  // Point → cells links (counting sort), then each cell's edge neighbours: the other cells
  // holding both ends of one of its edges (non-manifold edges give several).
  const vtkIdType numberOfPoints = mesh->GetNumberOfPoints();
  std::vector<vtkIdType> linkStart(static_cast<size_t>(numberOfPoints + 1), 0), links;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (vtkIdType c = 0; c < n; ++c)
  {
    mesh->GetCellPoints(c, count, ids);
    double* centroid = &this->Centroids[static_cast<size_t>(3 * c)];
    for (vtkIdType i = 0; i < count; ++i)
    {
      double x[3];
      mesh->GetPoint(ids[i], x);
      for (int d = 0; d < 3; ++d)
      {
        centroid[d] += x[d] / static_cast<double>(count);
      }
      ++linkStart[static_cast<size_t>(ids[i] + 1)];
    }
  }
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    linkStart[static_cast<size_t>(p + 1)] += linkStart[static_cast<size_t>(p)];
  }
  links.resize(static_cast<size_t>(linkStart.back()));
  std::vector<vtkIdType> fill(linkStart.begin(), linkStart.end() - 1);
  for (vtkIdType c = 0; c < n; ++c)
  {
    mesh->GetCellPoints(c, count, ids);
    for (vtkIdType i = 0; i < count; ++i)
    {
      links[static_cast<size_t>(fill[static_cast<size_t>(ids[i])]++)] = c;
    }
  }
  DualGraph& graph = this->CellGraph;
  graph = DualGraph();
  graph.NumberOfNodes = static_cast<int>(n);
  graph.Offsets.assign(static_cast<size_t>(n + 1), 0);
  graph.Neighbours.reserve(static_cast<size_t>(3 * n));
  for (vtkIdType c = 0; c < n; ++c)
  {
    mesh->GetCellPoints(c, count, ids);
    graph.Offsets[static_cast<size_t>(c)] = static_cast<int>(graph.Neighbours.size());
    if (count < 3)
    {
      continue;
    }
    for (vtkIdType i = 0; i < count; ++i)
    {
      const vtkIdType a = ids[i], b = ids[(i + 1) % count];
      for (vtkIdType k = linkStart[static_cast<size_t>(a)];
           k < linkStart[static_cast<size_t>(a + 1)]; ++k)
      {
        const vtkIdType other = links[static_cast<size_t>(k)];
        if (other == c)
        {
          continue;
        }
        for (vtkIdType j = linkStart[static_cast<size_t>(b)];
             j < linkStart[static_cast<size_t>(b + 1)]; ++j)
        {
          if (links[static_cast<size_t>(j)] == other)
          {
            graph.Neighbours.push_back(static_cast<int>(other));
            break;
          }
        }
      }
    }
  }
  graph.Offsets[static_cast<size_t>(n)] = static_cast<int>(graph.Neighbours.size());
  using RowMajorPoints = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  this->CellLengths =
    CentroidLengths(graph, Eigen::Map<const RowMajorPoints>(this->Centroids.data(), n, 3));

  this->CentroidCloud = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType c = 0; c < n; ++c)
  {
    points->SetPoint(c, &this->Centroids[static_cast<size_t>(3 * c)]);
  }
  this->CentroidCloud->SetPoints(points);
  this->CentroidLocator = vtkSmartPointer<vtkStaticPointLocator>::New();
  this->CentroidLocator->SetDataSet(this->CentroidCloud);
  this->CentroidLocator->BuildLocator();
}

double SurfacePicker::Diagonal()
{
  this->Update();
  // From the geometry copy: its bounds stay cached while labels change.
  return this->Geometry ? this->Geometry->GetLength() : 0.0;
}

void SurfacePicker::CellNormal(vtkIdType cell, double normal[3])
{
  vtkNew<vtkIdList> ids;
  this->Mesh->GetCellPoints(cell, ids);
  normal[0] = normal[1] = 0.0;
  normal[2] = 1.0;
  if (ids->GetNumberOfIds() < 3)
  {
    return;
  }
  double a[3], b[3], c[3];
  this->Mesh->GetPoint(ids->GetId(0), a);
  this->Mesh->GetPoint(ids->GetId(1), b);
  this->Mesh->GetPoint(ids->GetId(2), c);
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (length > 0.0)
  {
    for (int d = 0; d < 3; ++d)
    {
      normal[d] = n[d] / length;
    }
  }
}

bool SurfacePicker::Pick(vtkRenderer* renderer, double x, double y, SurfacePick& pick)
{
  this->Update();
  if (!renderer || (!this->Rays && !this->Locator) || this->Mesh->GetNumberOfCells() == 0)
  {
    return false;
  }
  double ends[2][3];
  for (int e = 0; e < 2; ++e)
  {
    double world[4];
    renderer->SetDisplayPoint(x, y, e == 0 ? 0.0 : 1.0);
    renderer->DisplayToWorld();
    renderer->GetWorldPoint(world);
    if (world[3] == 0.0)
    {
      return false;
    }
    for (int d = 0; d < 3; ++d)
    {
      ends[e][d] = world[d] / world[3];
    }
  }
  vtkIdType cell = -1;
  if (this->Rays)
  {
    const Eigen::Vector3d near(ends[0]), far(ends[1]);
    const RayHit hit = this->Rays->Cast(near, far - near, 1.0);
    if (!hit.IsHit())
    {
      return false;
    }
    cell = hit.Face;
    const Eigen::Vector3d at = near + hit.Distance * (far - near);
    for (int d = 0; d < 3; ++d)
    {
      pick.Position[d] = at[d];
    }
  }
  else
  {
    double t = 0.0, pcoords[3];
    int subId = 0;
    if (!this->Locator->IntersectWithLine(
          ends[0], ends[1], 0.0, t, pick.Position, pcoords, subId, cell) ||
      cell < 0)
    {
      return false;
    }
  }
  pick.Face = static_cast<int>(cell);
  pick.Barycentric = Eigen::Vector3d(1.0, 0.0, 0.0);
  this->CellNormal(cell, pick.Normal);
  // Towards the viewer, whatever the winding, so that what is drawn "above" the surface shows.
  double toEye = 0.0;
  for (int d = 0; d < 3; ++d)
  {
    toEye += pick.Normal[d] * (ends[0][d] - pick.Position[d]);
  }
  if (toEye < 0.0)
  {
    for (double& n : pick.Normal)
    {
      n = -n;
    }
  }
  // Barycentric weights of the hit in the cell's first three points (exact for triangles).
  vtkNew<vtkIdList> ids;
  this->Mesh->GetCellPoints(cell, ids);
  if (ids->GetNumberOfIds() >= 3)
  {
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      this->Mesh->GetPoint(ids->GetId(k), p[k]);
    }
    const Eigen::Vector3d a(p[0]), b(p[1]), q(p[2]), x(pick.Position);
    pick.Barycentric = ClosestBarycentric(x, a, b, q);
    const Eigen::Vector3d on =
      pick.Barycentric[0] * a + pick.Barycentric[1] * b + pick.Barycentric[2] * q;
    for (int d = 0; d < 3; ++d)
    {
      pick.Position[d] = on[d];
    }
  }
  return true;
}

std::vector<vtkIdType> SurfacePicker::CellsWithin(
  const double centre[3], vtkIdType start, double radius, bool geodesic)
{
  this->UpdateNeighbourhoods();
  std::vector<vtkIdType> cells;
  if ((!this->Rays && !this->Locator) || start < 0)
  {
    return cells;
  }
  if (!geodesic)
  {
    vtkNew<vtkIdList> found;
    this->CentroidLocator->FindPointsWithinRadius(radius, centre, found);
    cells.assign(found->begin(), found->end());
    cells.push_back(start);
  }
  else
  {
    // Dijkstra over edge-adjacent cells' centroids, cut at radius.
    const double first = Distance(centre, &this->Centroids[static_cast<size_t>(3 * start)]);
    this->Search.Run(
      this->CellGraph, this->CellLengths, { { static_cast<int>(start), first } }, radius);
    cells.assign(this->Search.Settled().begin(), this->Search.Settled().end());
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}
} // namespace selfsim
