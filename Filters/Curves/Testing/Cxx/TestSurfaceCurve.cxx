// SPDX-License-Identifier: GPL-3.0-or-later
// The surface curve model (SelfSim::Curves kernel): unrolling, rigid motions on the surface, the
// curve energy and its gradient.
#include "selfsimPolyDataConversion.h"
#include "selfsimError.h"
#include "selfsimSurfaceCurve.h"
#include "selfsimTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace
{
/// A prism over a regular n-gon of circumradius R, m rings up to height H (not staggered: a
/// strip of its faces develops onto the plane as (perimeter length, height)).
selfsim::TriangleMesh Prism(int n, int m, double R, double H)
{
  return selfsim::test::Cylinder(n, m, R, H, false);
}

/// The prism's development: (length along the polygon from vertex 0, height).
Eigen::Vector2d Develop(const Eigen::Vector3d& x, int n, double R)
{
  double angle = std::atan2(x.y(), x.x());
  if (angle < 0)
  {
    angle += 2 * M_PI;
  }
  const int sector = std::min(n - 1, static_cast<int>(angle / (2 * M_PI / n)));
  const Eigen::Vector2d a(R * std::cos(2 * M_PI * sector / n), R * std::sin(2 * M_PI * sector / n));
  const double side = 2 * R * std::sin(M_PI / n);
  return { sector * side + (x.head<2>() - a).norm(), x.z() };
}

selfsim::SurfaceCurve ProjectPolyline(
  const selfsim::CurveSurface& surface, const std::vector<Eigen::Vector3d>& points)
{
  selfsim::SurfaceCurve curve;
  for (const Eigen::Vector3d& p : points)
  {
    curve.Points.push_back(surface.Project(p));
  }
  return curve;
}

/// A figure of eight in the plane z = 0 around the origin (self-intersecting), n points.
std::vector<Eigen::Vector3d> FigureEight(int n, double size)
{
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i)
  {
    const double t = 2 * M_PI * i / n;
    points.emplace_back(size * std::sin(t), size * std::sin(t) * std::cos(t), 0.0);
  }
  return points;
}
} // namespace

// On a plane the unrolling is a rigid copy: every pairwise distance of the unrolled points
// equals the 3-D one; projection puts the points back where they were.
TEST(SurfaceCurve, PlaneUnrollingIsIsometric)
{
  const selfsim::TriangleMesh plane = selfsim::test::TriangularGrid(2.0, 0.05);
  const selfsim::CurveSurface surface(plane.Vertices, plane.Faces);
  const std::vector<Eigen::Vector3d> polyline = FigureEight(41, 0.6);
  const selfsim::SurfaceCurve curve = ProjectPolyline(surface, polyline);
  ASSERT_EQ(surface.Check(curve), "");
  for (size_t i = 0; i < polyline.size(); ++i)
  {
    EXPECT_NEAR((surface.Position(curve.Points[i]) - polyline[i]).norm(), 0.0, 1e-12);
  }
  const selfsim::CurveCover cover = surface.Unroll(curve);
  ASSERT_EQ(cover.Point2D.size(), polyline.size());
  EXPECT_GT(cover.Faces.size(), polyline.size()); // sparse points: gaps bridged by face paths
  for (size_t i = 0; i < polyline.size(); ++i)
  {
    for (size_t j = i + 1; j < polyline.size(); ++j)
    {
      EXPECT_NEAR(
        (cover.Point2D[i] - cover.Point2D[j]).norm(), (polyline[i] - polyline[j]).norm(), 1e-9);
    }
  }
}

// On a prism the cover of a curve less than once around develops exactly: unrolled distances
// equal the distances in the development (perimeter length, height).
TEST(SurfaceCurve, PrismUnrollingMatchesTheDevelopment)
{
  const int n = 24;
  const double R = 1.0;
  const selfsim::TriangleMesh prism = Prism(n, 20, R, 4.0);
  const selfsim::CurveSurface surface(prism.Vertices, prism.Faces);
  std::vector<Eigen::Vector3d> helix;
  for (int i = 0; i < 30; ++i)
  {
    const double angle = 0.1 + 0.15 * i, z = 0.5 + 0.08 * i;
    helix.emplace_back(R * std::cos(angle), R * std::sin(angle), z);
  }
  const selfsim::SurfaceCurve curve = ProjectPolyline(surface, helix);
  const selfsim::CurveCover cover = surface.Unroll(curve);
  EXPECT_GT(cover.Faces.size(), 30u); // the helix crosses many faces between its points
  std::vector<Eigen::Vector2d> developed;
  for (const selfsim::SurfacePoint& p : curve.Points)
  {
    developed.push_back(Develop(surface.Position(p), n, R));
  }
  for (size_t i = 0; i < developed.size(); ++i)
  {
    for (size_t j = i + 1; j < developed.size(); ++j)
    {
      EXPECT_NEAR(
        (cover.Point2D[i] - cover.Point2D[j]).norm(), (developed[i] - developed[j]).norm(), 1e-9)
        << i << " " << j;
    }
  }
}

// A rigid motion on a flat mesh moves every point exactly by that motion (mapped through the
// unrolled first face back to 3-D); no motion gives the same curve back, self-intersections
// included; a motion past the border is refused.
TEST(SurfaceCurve, RigidMotionsOnAPlane)
{
  const selfsim::TriangleMesh plane = selfsim::test::TriangularGrid(2.0, 0.05);
  const selfsim::CurveSurface surface(plane.Vertices, plane.Faces);
  const selfsim::SurfaceCurve curve = ProjectPolyline(surface, FigureEight(41, 0.4));
  const selfsim::CurveCover cover = surface.Unroll(curve);
  // The plane map of the first unrolled face: 2-D → 3-D.
  const selfsim::UnrolledFace& first = cover.Faces.front();
  Eigen::Matrix2d D;
  D.col(0) = first.Corner[1] - first.Corner[0];
  D.col(1) = first.Corner[2] - first.Corner[0];
  Eigen::Matrix<double, 3, 2> E;
  const Eigen::Vector3d a = plane.Vertices.row(plane.Faces(first.Face, 0)).transpose();
  E.col(0) = plane.Vertices.row(plane.Faces(first.Face, 1)).transpose() - a;
  E.col(1) = plane.Vertices.row(plane.Faces(first.Face, 2)).transpose() - a;
  const Eigen::Matrix<double, 3, 2> map = E * D.inverse();
  auto to3D = [&](const Eigen::Vector2d& p) -> Eigen::Vector3d
  { return a + map * (p - first.Corner[0]); };

  selfsim::PlaneMotion motion;
  motion.Translation = Eigen::Vector2d(0.13, -0.21);
  motion.Angle = 0.7;
  selfsim::SurfaceCurve moved;
  selfsim::CurveCover movedCover;
  std::string why;
  ASSERT_TRUE(surface.Move(curve, cover, motion, moved, movedCover, &why)) << why;
  const std::vector<Eigen::Vector2d> targets = selfsim::MovedPoints(cover.Point2D, motion);
  ASSERT_EQ(moved.Points.size(), curve.Points.size());
  for (size_t i = 0; i < targets.size(); ++i)
  {
    EXPECT_NEAR((surface.Position(moved.Points[i]) - to3D(targets[i])).norm(), 0.0, 1e-9) << i;
  }
  ASSERT_TRUE(surface.Move(curve, cover, selfsim::PlaneMotion(), moved, movedCover, &why)) << why;
  for (size_t i = 0; i < curve.Points.size(); ++i)
  {
    EXPECT_NEAR(
      (surface.Position(moved.Points[i]) - surface.Position(curve.Points[i])).norm(), 0.0, 1e-12);
  }
  motion.Translation = Eigen::Vector2d(5.0, 0.0);
  EXPECT_FALSE(surface.Move(curve, cover, motion, moved, movedCover, &why));
  EXPECT_NE(why.find("boundary"), std::string::npos) << why;
}

// On the prism a motion along the axis keeps every point on the surface, lifted by the same
// height at the same place around.
TEST(SurfaceCurve, MotionAlongAPrism)
{
  const int n = 24;
  const selfsim::TriangleMesh prism = Prism(n, 20, 1.0, 4.0);
  const selfsim::CurveSurface surface(prism.Vertices, prism.Faces);
  std::vector<Eigen::Vector3d> ring;
  for (int i = 0; i < 12; ++i)
  {
    const double angle = 0.2 + 0.2 * i;
    ring.emplace_back(
      0.97 * std::cos(angle), 0.97 * std::sin(angle), 1.0 + 0.05 * std::sin(3.0 * i));
  }
  const selfsim::SurfaceCurve curve = ProjectPolyline(surface, ring);
  const selfsim::CurveCover cover = surface.Unroll(curve);
  // The axis in the unrolled plane: the image of a vertical edge of the first face's strip.
  const selfsim::UnrolledFace& first = cover.Faces.front();
  int bottom = -1, top = -1;
  for (int c = 0; c < 3 && (bottom < 0 || top < 0); ++c)
  {
    for (int d = 0; d < 3; ++d)
    {
      const int u = prism.Faces(first.Face, c), v = prism.Faces(first.Face, d);
      if (v == u + n)
      {
        bottom = c;
        top = d;
      }
    }
  }
  ASSERT_GE(bottom, 0);
  const Eigen::Vector2d axis = (first.Corner[top] - first.Corner[bottom]).normalized();
  selfsim::PlaneMotion motion;
  motion.Translation = 0.8 * axis;
  selfsim::SurfaceCurve moved;
  selfsim::CurveCover movedCover;
  std::string why;
  ASSERT_TRUE(surface.Move(curve, cover, motion, moved, movedCover, &why)) << why;
  EXPECT_GT(movedCover.Faces.size(), curve.Points.size()); // the walks crossed faces
  for (size_t i = 0; i < curve.Points.size(); ++i)
  {
    EXPECT_NE(moved.Points[i].Face, curve.Points[i].Face);
    const Eigen::Vector3d before = surface.Position(curve.Points[i]);
    const Eigen::Vector3d after = surface.Position(moved.Points[i]);
    EXPECT_NEAR(after.z() - before.z(), 0.8, 1e-9) << i;
    EXPECT_NEAR((after.head<2>() - before.head<2>()).norm(), 0.0, 1e-9) << i;
  }
}

// The analytic gradient of the curve energy in (x, y, θ) against central differences, for
// motions whose points stay inside their faces.
TEST(SurfaceCurve, EnergyGradientMatchesFiniteDifferences)
{
  selfsim::TriangleMesh plane = selfsim::test::TriangularGrid(2.0, 0.05);
  Eigen::VectorXd phi(plane.Vertices.rows());
  for (Eigen::Index v = 0; v < phi.size(); ++v)
  {
    const double x = plane.Vertices(v, 0), y = plane.Vertices(v, 1);
    phi[v] = std::sin(3 * x) + x * y + 2 * y * y;
  }
  const selfsim::CurveSurface surface(plane.Vertices, plane.Faces);
  const selfsim::SurfaceCurve curve = ProjectPolyline(surface, FigureEight(25, 0.4));
  const selfsim::CurveCover cover = surface.Unroll(curve);
  const std::vector<double> source = selfsim::CurveValues(plane.Faces, phi, curve);
  selfsim::PlaneMotion motion;
  motion.Translation = Eigen::Vector2d(0.1034, 0.0517);
  motion.Angle = 0.3;
  auto energy = [&](const selfsim::PlaneMotion& m, Eigen::Vector3d* gradient)
  {
    selfsim::SurfaceCurve moved;
    selfsim::CurveCover movedCover;
    EXPECT_TRUE(surface.Move(curve, cover, m, moved, movedCover));
    return selfsim::CurveEnergy(
      plane.Faces, phi, source, moved, movedCover, cover.Point2D, m, gradient);
  };
  Eigen::Vector3d gradient;
  const double e0 = energy(motion, &gradient);
  EXPECT_GT(e0, 0.0);
  const double h = 1e-7;
  for (int k = 0; k < 3; ++k)
  {
    selfsim::PlaneMotion plus = motion, minus = motion;
    if (k < 2)
    {
      plus.Translation[k] += h;
      minus.Translation[k] -= h;
    }
    else
    {
      plus.Angle += h;
      minus.Angle -= h;
    }
    const double numeric = (energy(plus, nullptr) - energy(minus, nullptr)) / (2 * h);
    EXPECT_NEAR(gradient[k], numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << k;
  }
  // No motion: the source itself, energy 0.
  EXPECT_NEAR(energy(selfsim::PlaneMotion(), nullptr), 0.0, 1e-24);
}

TEST(SurfaceCurve, BadCurves)
{
  const selfsim::TriangleMesh plane = selfsim::test::TriangularGrid(1.0, 0.1);
  const selfsim::CurveSurface surface(plane.Vertices, plane.Faces);
  selfsim::SurfaceCurve curve;
  EXPECT_NE(surface.Check(curve), "");
  curve.Points.push_back({ 100000, Eigen::Vector3d(1, 0, 0) });
  EXPECT_NE(surface.Check(curve).find("not a face"), std::string::npos);
  curve.Points[0] = { 0, Eigen::Vector3d(0.7, 0.7, -0.4) };
  EXPECT_NE(surface.Check(curve).find("barycentric"), std::string::npos);
  // A single point unrolls and moves.
  curve.Points[0] = { 3, Eigen::Vector3d(0.2, 0.3, 0.5) };
  ASSERT_EQ(surface.Check(curve), "");
  const selfsim::CurveCover cover = surface.Unroll(curve);
  EXPECT_EQ(cover.Point2D.size(), 1u);
  // Two components: the second cannot be reached.
  selfsim::TriangleMesh two = plane;
  two.Vertices.conservativeResize(2 * plane.Vertices.rows(), 3);
  two.Faces.conservativeResize(2 * plane.Faces.rows(), 3);
  two.Vertices.bottomRows(plane.Vertices.rows()) =
    plane.Vertices.rowwise() + Eigen::RowVector3d(5, 0, 0);
  two.Faces.bottomRows(plane.Faces.rows()) =
    plane.Faces.array() + static_cast<int>(plane.Vertices.rows());
  const selfsim::CurveSurface apart(two.Vertices, two.Faces);
  selfsim::SurfaceCurve across;
  across.Points.push_back({ 0, Eigen::Vector3d::Constant(1.0 / 3) });
  across.Points.push_back(
    { static_cast<int>(plane.Faces.rows()), Eigen::Vector3d::Constant(1.0 / 3) });
  EXPECT_THROW(apart.Unroll(across), selfsim::Error);
  // Three faces on one edge (a fin): no face is laid across it, so a curve cannot pass.
  selfsim::VertexMatrix finVertices(5, 3);
  finVertices << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1;
  selfsim::FaceMatrix finFaces(3, 3);
  finFaces << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  const selfsim::CurveSurface fin(finVertices, finFaces);
  selfsim::SurfaceCurve overFin;
  overFin.Points.push_back({ 0, Eigen::Vector3d::Constant(1.0 / 3) });
  overFin.Points.push_back({ 1, Eigen::Vector3d::Constant(1.0 / 3) });
  EXPECT_THROW(fin.Unroll(overFin), selfsim::Error);
}

#include "selfsimCurvePropagation.h"

#include <vtkIdList.h>
#include <vtkPolyData.h>

#include <map>
#include <set>

// Propagation on the six-protrusion jack with φ = distance from the centre (the same on every
// protrusion at a given height): a closed ring around the +x protrusion gives k = 5
// suggestions, one on each other protrusion (≥ 80% of the points on it), none on the source.
TEST(CurvePropagation, RingOnTheJack)
{
  const selfsim::test::Creature jack = selfsim::test::MakeJack();
  selfsim::TriangleMesh mesh;
  ASSERT_TRUE(selfsim::PolyDataToTriangleMesh(jack.Mesh, false, mesh).Status ==
    selfsim::ConversionStatus::Ok);
  const selfsim::CurveSurface surface(mesh.Vertices, mesh.Faces);
  Eigen::VectorXd phi = mesh.Vertices.rowwise().norm();
  std::vector<Eigen::Vector3d> ring;
  for (int i = 0; i < 24; ++i)
  {
    const double t = 2 * M_PI * i / 24;
    ring.emplace_back(1.0, 0.14 * std::cos(t), 0.14 * std::sin(t));
  }
  selfsim::SurfaceCurve source = ProjectPolyline(surface, ring);
  source.Closed = true;
  selfsim::PropagationOptions options;
  options.Suggestions = 5;
  selfsim::PropagationStatistics statistics;
  const std::vector<selfsim::CurveSuggestion> suggestions =
    selfsim::PropagateCurve(surface, phi, source, options, &statistics);
  std::printf(
    "  valid seeds %d, optimised %d, line-search failures %d, seeding %.3f s, optimising %.3f s\n",
    statistics.ValidSeeds, statistics.Optimised, statistics.LineSearchFailures,
    statistics.SeedSeconds, statistics.OptimiseSeconds);
  ASSERT_EQ(suggestions.size(), 5u);
  std::set<int> parts;
  for (const selfsim::CurveSuggestion& s : suggestions)
  {
    std::map<int, int> count;
    for (const selfsim::SurfacePoint& p : s.Curve.Points)
    {
      Eigen::Index corner = 0;
      p.Barycentric.maxCoeff(&corner);
      ++count[jack.Part[static_cast<size_t>(mesh.InputPointIds[mesh.Faces(p.Face, corner)])]];
    }
    const auto best = std::max_element(
      count.begin(), count.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    std::printf("  energy %.3g: part %d (%d of %zu points)\n", s.Energy, best->first, best->second,
      s.Curve.Points.size());
    EXPECT_GE(best->second, 0.8 * s.Curve.Points.size());
    EXPECT_NE(best->first, 0); // not the body
    EXPECT_NE(best->first, 1); // not the source's protrusion (+x)
    parts.insert(best->first);
  }
  EXPECT_EQ(parts.size(), 5u);
}

#include "vtkCurvePropagation.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

// The filter on the jack (φ = |x| as a point array): 5 closed polylines on the surface, one per
// other protrusion, best first, with unit tangents along the curve and unit normals, and the
// source on output 1; the same from the source's own FaceId/Barycentric arrays; errors.
TEST(CurvePropagation, Filter)
{
  vtkSmartPointer<vtkPolyData> mesh = selfsim::test::JackWithRadius();
  vtkNew<vtkCurvePropagation> propagation;
  propagation->SetInputData(mesh);
  propagation->SetCurveData(selfsim::test::JackRingPolyline(true));
  propagation->SetSignatureArrayName("Radius");
  propagation->Update();
  ASSERT_EQ(propagation->GetErrorCode(), 0u);
  vtkPolyData* out = propagation->GetOutput(0);
  ASSERT_EQ(out->GetNumberOfLines(), 5);
  vtkDataArray* energy = out->GetCellData()->GetArray("Energy");
  ASSERT_NE(energy, nullptr);
  for (vtkIdType c = 1; c < 5; ++c)
  {
    EXPECT_LE(energy->GetComponent(c - 1, 0), energy->GetComponent(c, 0));
  }
  EXPECT_EQ(out->GetFieldData()->GetArray("Energies")->GetNumberOfTuples(), 5);
  vtkDataArray* tangent = out->GetPointData()->GetArray("Tangent");
  vtkDataArray* normal = out->GetPointData()->GetArray("Normal");
  ASSERT_TRUE(tangent && normal && out->GetPointData()->GetArray("FaceId") &&
    out->GetPointData()->GetArray("Barycentric"));
  std::set<int> axes;
  vtkNew<vtkIdList> ids;
  out->GetLines()->InitTraversal();
  while (out->GetLines()->GetNextCell(ids))
  {
    EXPECT_EQ(ids->GetNumberOfIds(), 25); // closed: the first id again
    EXPECT_EQ(ids->GetId(0), ids->GetId(24));
    double x[3];
    out->GetPoint(ids->GetId(0), x);
    int axis = 0;
    for (int a = 1; a < 3; ++a)
    {
      axis = std::abs(x[a]) > std::abs(x[axis]) ? a : axis;
    }
    axes.insert(2 * axis + (x[axis] < 0 ? 1 : 0));
    for (vtkIdType i = 0; i < 24; ++i)
    {
      out->GetPoint(ids->GetId(i), x);
      EXPECT_NEAR(
        std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), 1.0 * std::sqrt(1 + 0.14 * 0.14), 0.03);
      double t[3], n[3];
      tangent->GetTuple(ids->GetId(i), t);
      normal->GetTuple(ids->GetId(i), n);
      EXPECT_NEAR(std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]), 1.0, 1e-9);
      EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-9);
      EXPECT_NEAR(t[0] * n[0] + t[1] * n[1] + t[2] * n[2], 0.0, 0.2); // along the surface
    }
  }
  EXPECT_EQ(axes.size(), 5u);
  EXPECT_EQ(axes.count(0), 0u); // not on +x, the source's protrusion
  vtkPolyData* source = propagation->GetOutput(1);
  ASSERT_EQ(source->GetNumberOfPoints(), 24);

  // The source's own surface points give the same suggestions.
  vtkNew<vtkCurvePropagation> again;
  again->SetInputData(mesh);
  again->SetCurveData(source);
  again->SetSignatureArrayName("Radius");
  again->Update();
  ASSERT_EQ(again->GetErrorCode(), 0u);
  ASSERT_EQ(again->GetOutput()->GetNumberOfPoints(), out->GetNumberOfPoints());
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    out->GetPoint(p, a);
    again->GetOutput()->GetPoint(p, b);
    EXPECT_NEAR(std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]), 0.0, 1e-9);
  }

  auto fails = [&](vtkPolyData* curve, const char* array)
  {
    vtkNew<vtkCurvePropagation> bad;
    bad->SetInputData(mesh);
    bad->SetCurveData(curve);
    bad->SetSignatureArrayName(array);
    bad->Update();
    return bad->GetErrorCode() != 0 && bad->GetOutput()->GetNumberOfPoints() == 0;
  };
  EXPECT_TRUE(fails(selfsim::test::JackRingPolyline(false), "NoSuchArray"));
  vtkNew<vtkPolyData> empty;
  EXPECT_TRUE(fails(empty, "Radius"));
  vtkNew<vtkPolyData> offFaces;
  offFaces->DeepCopy(source);
  offFaces->GetPointData()->GetArray("FaceId")->SetComponent(0, 0, 1e9);
  EXPECT_TRUE(fails(offFaces, "Radius"));
  std::ostringstream printed;
  propagation->Print(printed);
  for (const char* name : { "SignatureArrayName", "Scale", "NumberOfSuggestions", "NumberOfSeeds",
         "RandomSeed", "Closed" })
  {
    EXPECT_NE(printed.str().find(name), std::string::npos) << name;
  }
}
