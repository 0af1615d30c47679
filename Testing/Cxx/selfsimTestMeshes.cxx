// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimTestMeshes.h"

#include "selfsimMeshValidation.h"
#include "selfsimPolyDataConversion.h"
#include "vtkHeatKernelSignature.h"
#include "vtkMeshReader.h"
#include "vtkShapeDiameterFunction.h"
#include "vtkSmoothShapeDiameterSignature.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtksys/SystemTools.hxx>

#include <cstdio>
#include <fstream>
#include <sstream>

#include <algorithm>
#include <functional>
#include <cmath>
#include <map>
#include <vector>

namespace selfsim
{
namespace test
{
namespace
{
FaceMatrix ToFaceMatrix(const std::vector<Eigen::Vector3i>& faces)
{
  FaceMatrix matrix(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i)
  {
    matrix.row(static_cast<Eigen::Index>(i)) = faces[i].transpose();
  }
  return matrix;
}
struct Capsule
{
  Eigen::Vector3d A, B;
  double Radius;
  double Distance(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d d = this->B - this->A;
    const double t = std::clamp((p - this->A).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (p - (this->A + t * d)).norm() - this->Radius;
  }
};
} // namespace

TriangleMesh Icosphere(int levels, double radius, bool projectToSphere)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> vertices = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 },
    { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 },
    { -t, 0, -1 }, { -t, 0, 1 } };
  std::vector<Eigen::Vector3i> faces = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 },
    { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 },
    { 8, 6, 7 }, { 9, 8, 1 } };
  for (auto& v : vertices)
  {
    v.normalize();
  }
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b)
    {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = midpoints.find(key);
      if (it != midpoints.end())
      {
        return it->second;
      }
      const Eigen::Vector3d middle = 0.5 * (vertices[a] + vertices[b]);
      vertices.push_back(projectToSphere ? middle.normalized() : middle);
      const int id = static_cast<int>(vertices.size()) - 1;
      midpoints[key] = id;
      return id;
    };
    std::vector<Eigen::Vector3i> refined;
    for (const auto& f : faces)
    {
      const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      refined.push_back({ f[0], a, c });
      refined.push_back({ f[1], b, a });
      refined.push_back({ f[2], c, b });
      refined.push_back({ a, b, c });
    }
    faces = refined;
  }
  TriangleMesh mesh;
  mesh.Vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (size_t i = 0; i < vertices.size(); ++i)
  {
    mesh.Vertices.row(static_cast<Eigen::Index>(i)) = radius * vertices[i].transpose();
  }
  mesh.Faces = ToFaceMatrix(faces);
  return mesh;
}

TriangleMesh Torus(int n, int m, double R, double r)
{
  TriangleMesh mesh;
  mesh.Vertices.resize(n * m, 3);
  mesh.Faces.resize(2 * n * m, 3);
  for (int i = 0; i < n; ++i)
  {
    const double u = 2.0 * M_PI * i / n;
    for (int j = 0; j < m; ++j)
    {
      const double v = 2.0 * M_PI * j / m;
      mesh.Vertices.row(i * m + j) << (R + r * std::cos(v)) * std::cos(u),
        (R + r * std::cos(v)) * std::sin(u), r * std::sin(v);
    }
  }
  int f = 0;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const int a = i * m + j, b = ((i + 1) % n) * m + j, c = ((i + 1) % n) * m + (j + 1) % m,
                d = i * m + (j + 1) % m;
      mesh.Faces.row(f++) << a, b, c;
      mesh.Faces.row(f++) << a, c, d;
    }
  }
  return mesh;
}

TriangleMesh Grid(int n, double size)
{
  TriangleMesh mesh;
  mesh.Vertices.resize((n + 1) * (n + 1), 3);
  mesh.Faces.resize(2 * n * n, 3);
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      mesh.Vertices.row(i * (n + 1) + j) << size * j / n, size * i / n, 0.0;
    }
  }
  int f = 0;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 2, d = a + n + 1;
      mesh.Faces.row(f++) << a, b, c;
      mesh.Faces.row(f++) << a, c, d;
    }
  }
  return mesh;
}

TriangleMesh TriangularGrid(double size, double h)
{
  const double rowHeight = h * std::sqrt(3.0) / 2.0;
  const int columns = static_cast<int>(std::ceil(size / h)) + 1;
  const int rows = static_cast<int>(std::ceil(size / rowHeight)) + 1;
  TriangleMesh mesh;
  mesh.Vertices.resize(rows * columns, 3);
  for (int i = 0; i < rows; ++i)
  {
    for (int j = 0; j < columns; ++j)
    {
      const double x = j * h + ((i % 2) ? 0.5 * h : 0.0) - 0.5 * (columns - 1) * h;
      const double y = i * rowHeight - 0.5 * (rows - 1) * rowHeight;
      mesh.Vertices.row(i * columns + j) << x, y, 0.0;
    }
  }
  std::vector<Eigen::Vector3i> faces;
  for (int i = 0; i + 1 < rows; ++i)
  {
    for (int j = 0; j + 1 < columns; ++j)
    {
      const int a = i * columns + j, b = a + 1, c = a + columns, d = c + 1;
      if (i % 2 == 0)
      {
        faces.push_back({ a, b, c });
        faces.push_back({ b, d, c });
      }
      else
      {
        faces.push_back({ a, d, c });
        faces.push_back({ a, b, d });
      }
    }
  }
  mesh.Faces = ToFaceMatrix(faces);
  return mesh;
}

TriangleMesh Cylinder(int n, int m, double R, double H, bool staggered)
{
  TriangleMesh mesh;
  mesh.Vertices.resize(n * (m + 1), 3);
  mesh.Faces.resize(2 * n * m, 3);
  for (int j = 0; j <= m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double u = 2.0 * M_PI * (i + (staggered ? 0.5 * (j % 2) : 0.0)) / n;
      mesh.Vertices.row(j * n + i) << R * std::cos(u), R * std::sin(u), H * j / m;
    }
  }
  int f = 0;
  for (int j = 0; j < m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const int a = j * n + i, b = j * n + (i + 1) % n, c = (j + 1) * n + (i + 1) % n,
                d = (j + 1) * n + i;
      mesh.Faces.row(f++) << a, b, c;
      mesh.Faces.row(f++) << a, c, d;
    }
  }
  return mesh;
}

TriangleMesh UVSphere(int n, int m, double radius)
{
  // Vertex 0 is the north pole, 1 the south pole, then m − 1 rings of n from north to south.
  TriangleMesh mesh;
  mesh.Vertices.resize(2 + n * (m - 1), 3);
  mesh.Vertices.row(0) << 0, 0, radius;
  mesh.Vertices.row(1) << 0, 0, -radius;
  for (int ring = 1; ring < m; ++ring)
  {
    const double theta = M_PI * ring / m;
    for (int i = 0; i < n; ++i)
    {
      const double phi = 2.0 * M_PI * i / n;
      mesh.Vertices.row(2 + (ring - 1) * n + i) << radius * std::sin(theta) * std::cos(phi),
        radius * std::sin(theta) * std::sin(phi), radius * std::cos(theta);
    }
  }
  std::vector<Eigen::Vector3i> faces;
  auto at = [n](int ring, int i) { return 2 + (ring - 1) * n + i % n; };
  for (int i = 0; i < n; ++i)
  {
    faces.push_back({ 0, at(1, i), at(1, i + 1) });
    faces.push_back({ 1, at(m - 1, i + 1), at(m - 1, i) });
    for (int ring = 1; ring + 1 < m; ++ring)
    {
      // Counter-clockwise seen from outside: south, then east.
      faces.push_back({ at(ring, i), at(ring + 1, i), at(ring + 1, i + 1) });
      faces.push_back({ at(ring, i), at(ring + 1, i + 1), at(ring, i + 1) });
    }
  }
  mesh.Faces = ToFaceMatrix(faces);
  return mesh;
}

VertexMatrix RigidMotion(const VertexMatrix& V, double scale)
{
  const Eigen::Matrix3d R =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  const Eigen::RowVector3d translation(0.3, -1.2, 2.5);
  VertexMatrix moved = scale * (V * R.transpose());
  moved.rowwise() += translation;
  return moved;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const TriangleMesh& mesh)
{
  return TriangleMeshToPolyData(mesh.Vertices, mesh.Faces);
}

bool LoadCleanMesh(const std::string& path, TriangleMesh& mesh)
{
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    std::printf("skipping %s (not found; ../shared/data is optional)\n", path.c_str());
    return false;
  }
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  TriangleMesh raw;
  if (!PolyDataToTriangleMesh(reader->GetOutput(), false, raw).Ok())
  {
    return false;
  }
  RepairOptions options;
  options.RemoveUnreferencedVertices = true;
  RepairMesh(raw.Vertices, raw.Faces, options, mesh.Vertices, mesh.Faces);
  return true;
}

std::string DataFile(const std::string& name)
{
  return std::string(SELFSIM_DATA_DIR) + "/" + name;
}

std::string ScratchFile(const std::string& name)
{
  return std::string(SELFSIM_SCRATCH_DIR) + "/" + name;
}

namespace
{
/// The distance to the union of a body (its distance given) and the capsules, and the nearest
/// part: 0 the body, i + 1 capsule i.
double NearestPart(
  const std::vector<Capsule>& parts, double body, const Eigen::Vector3d& p, int& nearest)
{
  double best = body;
  nearest = 0;
  for (size_t i = 0; i < parts.size(); ++i)
  {
    const double d = parts[i].Distance(p);
    if (d < best)
    {
      best = d;
      nearest = static_cast<int>(i) + 1;
    }
  }
  return best;
}

/// The zero level set of distance (which also names the nearest part) on a grid, as a mesh
/// with every vertex's part.
Creature MarchParts(const std::function<double(const Eigen::Vector3d&, int&)>& distances,
  const Eigen::Vector3d& origin, double h, int nx, int ny, int nz)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(nx, ny, nz);
  image->SetOrigin(origin.x(), origin.y(), origin.z());
  image->SetSpacing(h, h, h);
  vtkNew<vtkDoubleArray> field;
  field->SetName("Distance");
  field->SetNumberOfValues(static_cast<vtkIdType>(nx) * ny * nz);
  int ignored = 0;
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        const Eigen::Vector3d p = origin + h * Eigen::Vector3d(i, j, k);
        field->SetValue((static_cast<vtkIdType>(k) * ny + j) * nx + i, distances(p, ignored));
      }
    }
  }
  image->GetPointData()->SetScalars(field);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  Creature creature;
  creature.Mesh = vtkSmartPointer<vtkPolyData>::New();
  creature.Mesh->SetPoints(contour->GetOutput()->GetPoints());
  creature.Mesh->SetPolys(contour->GetOutput()->GetPolys());
  for (vtkIdType v = 0; v < creature.Mesh->GetNumberOfPoints(); ++v)
  {
    double x[3];
    creature.Mesh->GetPoint(v, x);
    int part = 0;
    distances(Eigen::Vector3d(x[0], x[1], x[2]), part);
    creature.Part.push_back(part);
  }
  return creature;
}
} // namespace

Creature MakeCreature()
{
  // The body is a solid of revolution about x and the fingers (toes) sit at quarter turns
  // about x, on a grid symmetric under those turns, so the four fingers are congruent.
  std::vector<Capsule> parts;
  for (int i = 0; i < 4; ++i)
  {
    const double angle = 0.5 * M_PI * i + 0.25 * M_PI;
    const Eigen::Vector3d radial(0.0, std::cos(angle), std::sin(angle));
    parts.push_back({ Eigen::Vector3d(0.75, 0, 0) + 0.2 * radial,
      Eigen::Vector3d(1.6, 0, 0) + 0.3 * radial, 0.065 });
  }
  for (int i = 0; i < 4; ++i)
  {
    const double angle = 0.5 * M_PI * i + 0.25 * M_PI;
    const Eigen::Vector3d radial(0.0, std::cos(angle), std::sin(angle));
    parts.push_back({ Eigen::Vector3d(-0.75, 0, 0) + 0.22 * radial,
      Eigen::Vector3d(-1.25, 0, 0) + 0.32 * radial, 0.095 });
  }
  auto body = [](const Eigen::Vector3d& p)
  {
    const Eigen::Vector3d radii(1.0, 0.55, 0.55);
    return (p.cwiseQuotient(radii).norm() - 1.0) * 0.55;
  };
  auto distances = [&](const Eigen::Vector3d& p, int& nearest)
  { return NearestPart(parts, body(p), p, nearest); };
  return MarchParts(distances, Eigen::Vector3d(-1.45, -0.7, -0.7), 0.025, 134, 57, 57);
}

Creature MakeJack()
{
  // Six equal protrusions along ±x, ±y, ±z from a sphere; the grid is symmetric under the
  // permutations and reflections of the axes, so the protrusions are congruent.
  std::vector<Capsule> parts;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (double sign : { 1.0, -1.0 })
    {
      Eigen::Vector3d tip = Eigen::Vector3d::Zero();
      tip[axis] = 1.3 * sign;
      parts.push_back({ Eigen::Vector3d::Zero(), tip, 0.13 });
    }
  }
  auto distances = [&](const Eigen::Vector3d& p, int& nearest)
  { return NearestPart(parts, p.norm() - 0.6, p, nearest); };
  const double h = 0.03;
  const int n = 2 * 48 + 1; // odd, centred on the origin
  return MarchParts(distances, Eigen::Vector3d::Constant(-48 * h), h, n, n, n);
}

std::vector<vtkIdType> CellsOf(vtkPolyData* mesh, const std::vector<int>& part, int which)
{
  std::vector<vtkIdType> cells;
  vtkNew<vtkIdList> points;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, points);
    bool inside = true;
    for (vtkIdType i = 0; i < points->GetNumberOfIds(); ++i)
    {
      inside = inside && part[static_cast<size_t>(points->GetId(i))] == which;
    }
    if (inside)
    {
      cells.push_back(c);
    }
  }
  return cells;
}

vtkSmartPointer<vtkPolyData> JackWithRadius()
{
  vtkNew<vtkPolyData> mesh;
  mesh->ShallowCopy(MakeJack().Mesh);
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("Radius");
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    double x[3];
    mesh->GetPoint(v, x);
    radius->InsertNextValue(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]));
  }
  mesh->GetPointData()->AddArray(radius);
  return mesh;
}

vtkSmartPointer<vtkPolyData> JackRingPolyline(bool repeatFirst)
{
  vtkNew<vtkPolyData> curve;
  vtkNew<vtkPoints> points;
  vtkNew<vtkIdList> line;
  for (int i = 0; i < 24; ++i)
  {
    const double t = 2 * M_PI * i / 24;
    line->InsertNextId(points->InsertNextPoint(1.0, 0.14 * std::cos(t), 0.14 * std::sin(t)));
  }
  if (repeatFirst)
  {
    line->InsertNextId(0);
  }
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(line);
  curve->SetPoints(points);
  curve->SetLines(lines);
  return curve;
}

vtkSmartPointer<vtkIdList> IdList(const std::vector<vtkIdType>& ids)
{
  vtkNew<vtkIdList> list;
  for (vtkIdType id : ids)
  {
    list->InsertNextId(id);
  }
  return list;
}
bool LoadPSB(const std::string& id, const std::string& category, vtkSmartPointer<vtkPolyData>& mesh,
  std::map<std::string, std::vector<vtkIdType>>& labels)
{
  const std::string root = std::string(SELFSIM_SHARED_DATA_DIR) + "/psb/";
  const std::string off = root + "off/" + id + ".off";
  const std::string file = root + "labels_kalogerakis2010/" + category + "/" + id + "_labels.txt";
  if (!vtksys::SystemTools::FileExists(off) || !vtksys::SystemTools::FileExists(file))
  {
    return false;
  }
  TriangleMesh triangles;
  if (!LoadCleanMesh(off, triangles))
  {
    return false;
  }
  mesh = ToPolyData(triangles);
  std::ifstream in(file);
  std::string name, line;
  while (std::getline(in, name) && std::getline(in, line))
  {
    std::istringstream ids(line);
    vtkIdType f;
    while (ids >> f)
    {
      labels[name].push_back(f - 1);
    }
  }
  return true;
}

std::vector<std::vector<vtkIdType>> ConnectedPieces(
  vtkPolyData* mesh, const std::vector<vtkIdType>& cells)
{
  std::vector<char> in(static_cast<size_t>(mesh->GetNumberOfCells()), 0);
  for (vtkIdType c : cells)
  {
    in[static_cast<size_t>(c)] = 1;
  }
  mesh->BuildLinks();
  std::vector<std::vector<vtkIdType>> pieces;
  vtkNew<vtkIdList> points, neighbours;
  for (vtkIdType seed : cells)
  {
    if (in[static_cast<size_t>(seed)] != 1)
    {
      continue;
    }
    std::vector<vtkIdType> piece, stack = { seed };
    in[static_cast<size_t>(seed)] = 2;
    while (!stack.empty())
    {
      const vtkIdType c = stack.back();
      stack.pop_back();
      piece.push_back(c);
      mesh->GetCellPoints(c, points);
      for (vtkIdType i = 0; i < points->GetNumberOfIds(); ++i)
      {
        mesh->GetPointCells(points->GetId(i), neighbours);
        for (vtkIdType k = 0; k < neighbours->GetNumberOfIds(); ++k)
        {
          const vtkIdType d = neighbours->GetId(k);
          if (in[static_cast<size_t>(d)] == 1)
          {
            in[static_cast<size_t>(d)] = 2;
            stack.push_back(d);
          }
        }
      }
    }
    std::sort(piece.begin(), piece.end());
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

std::vector<vtkIdType> OnePiece(vtkPolyData* mesh, const std::vector<vtkIdType>& cells)
{
  return ConnectedPieces(mesh, cells).front();
}

/// Intersection over union of the similar points with the points whose part is in `truth`.
double IoU(vtkPolyData* output, const std::vector<int>& part, const std::vector<int>& truth)
{
  vtkDataArray* similar = output->GetPointData()->GetArray("Similar");
  if (!similar)
  {
    return -1.0;
  }
  int both = 0, either = 0;
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    const bool s = similar->GetComponent(v, 0) > 0.5;
    const bool t =
      std::find(truth.begin(), truth.end(), part[static_cast<size_t>(v)]) != truth.end();
    both += s && t;
    either += s || t;
  }
  return either ? static_cast<double>(both) / either : 0.0;
}

double FractionSimilar(vtkPolyData* output, const std::vector<int>& part, int which)
{
  vtkDataArray* similar = output->GetPointData()->GetArray("Similar");
  int count = 0, yes = 0;
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    if (part[static_cast<size_t>(v)] == which)
    {
      ++count;
      yes += similar->GetComponent(v, 0) > 0.5;
    }
  }
  return count ? static_cast<double>(yes) / count : 0.0;
}

/// The largest share of similar vertices among the given parts.
double LargestShare(
  vtkPolyData* output, const std::vector<int>& part, const std::vector<int>& parts)
{
  double largest = 0.0;
  for (int which : parts)
  {
    largest = std::max(largest, FractionSimilar(output, part, which));
  }
  return largest;
}

vtkSmartPointer<vtkPolyData> WithSSDS(vtkPolyData* mesh)
{
  vtkNew<vtkSmoothShapeDiameterSignature> ssds;
  ssds->SetInputData(mesh);
  ssds->GetShapeDiameterFunction()->SetNumberOfRays(64); // less sampling noise between copies
  ssds->SetNumberOfScales(30);                           // keeps the suite fast under ASan
  ssds->Update();
  vtkSmartPointer<vtkPolyData> out = ssds->GetOutput();
  return out;
}

vtkSmartPointer<vtkPolyData> WithHKS(vtkPolyData* mesh)
{
  vtkNew<vtkHeatKernelSignature> hks;
  hks->SetInputData(mesh);
  hks->Update();
  vtkSmartPointer<vtkPolyData> out = hks->GetOutput();
  return out;
}

} // namespace test
} // namespace selfsim
