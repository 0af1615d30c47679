// SPDX-License-Identifier: GPL-3.0-or-later
// Straightest geodesics and geodesic fans (SelfSim::Fans): exact polar grids on a plane, great
// circles on a sphere, even spokes at a cone's apex, the vertex rule at a saddle, rigid copies,
// boundaries, and the filter's arrays and errors.
#include "selfsimError.h"
#include "selfsimGeodesicFans.h"
#include "selfsimMeshOperators.h"
#include "selfsimStraightestGeodesics.h"
#include "selfsimTestMeshes.h"
#include "vtkFanSpokes.h"
#include "vtkGeodesicFans.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

using namespace selfsim;

namespace
{
constexpr double Pi = 3.14159265358979323846;

/// The vertex of V nearest to x.
int Nearest(const VertexMatrix& V, const Eigen::Vector3d& x)
{
  Eigen::Index best = 0;
  (V.rowwise() - x.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

std::vector<Eigen::Vector3d> Positions(const StraightestGeodesics& geodesics, int v,
  const FanOptions& options, std::vector<unsigned char>& mask)
{
  std::vector<SurfacePoint> points;
  FanPoints(geodesics, v, options, points, mask);
  std::vector<Eigen::Vector3d> positions;
  for (size_t i = 0; i < points.size(); ++i)
  {
    positions.push_back(mask[i]
        ? SurfacePosition(geodesics.GetVertices(), geodesics.GetFaces(), points[i])
        : Eigen::Vector3d::Constant(std::nan("")));
  }
  return positions;
}

/// Two copies of a mesh in one, the second moved rigidly; with renumber, its faces listed in
/// reverse order with their corners turned (so every vertex's first face, and polar base, differ).
TriangleMesh TwoCopies(const TriangleMesh& mesh, bool renumber)
{
  const Eigen::Index n = mesh.Vertices.rows(), f = mesh.Faces.rows();
  TriangleMesh both;
  both.Vertices.resize(2 * n, 3);
  both.Vertices << mesh.Vertices, test::RigidMotion(mesh.Vertices);
  both.Faces.resize(2 * f, 3);
  both.Faces.topRows(f) = mesh.Faces;
  for (Eigen::Index i = 0; i < f; ++i)
  {
    const Eigen::RowVector3i face = mesh.Faces.row(renumber ? f - 1 - i : i);
    both.Faces.row(f + i) =
      (renumber ? Eigen::RowVector3i(face[1], face[2], face[0]) : face).array() +
      static_cast<int>(n);
  }
  return both;
}

/// The conformal angle at v of the direction towards neighbour u (a sweep refined by bisection
/// of the angle between Direction(v, φ) and the edge).
double ConformalAngleOf(const StraightestGeodesics& geodesics, int v, int u)
{
  const Eigen::Vector3d edge =
    (geodesics.GetVertices().row(u) - geodesics.GetVertices().row(v)).transpose().normalized();
  double best = 0.0, bestDot = -2.0;
  for (int i = 0; i < 7200; ++i)
  {
    const double phi = 2 * Pi * i / 7200;
    Eigen::Vector3d d;
    if (geodesics.Direction(v, phi, d) && d.dot(edge) > bestDot)
    {
      bestDot = d.dot(edge);
      best = phi;
    }
  }
  return best;
}
} // namespace

TEST(StraightestGeodesics, PlaneGivesExactPolarGrids)
{
  const TriangleMesh plane = test::TriangularGrid(2.0, 0.05);
  const StraightestGeodesics geodesics(plane.Vertices, plane.Faces);
  FanOptions options;
  options.Spokes = 12;
  options.Samples = 8;
  options.Extent = 0.3;
  const Eigen::Vector3d normal = FaceNormals(plane.Vertices, plane.Faces).row(0).transpose();
  for (const Eigen::Vector3d& at : { Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.21, -0.13, 0) })
  {
    const int v = Nearest(plane.Vertices, at);
    ASSERT_TRUE(geodesics.IsManifold(v));
    ASSERT_FALSE(geodesics.IsBoundary(v));
    EXPECT_NEAR(geodesics.AngleSum(v), 2 * Pi, 1e-12);
    Eigen::Vector3d base;
    ASSERT_TRUE(geodesics.Direction(v, 0.0, base));
    const Eigen::Vector3d side = normal.cross(base);
    std::vector<unsigned char> mask;
    const std::vector<Eigen::Vector3d> x = Positions(geodesics, v, options, mask);
    const Eigen::Vector3d p = plane.Vertices.row(v).transpose();
    for (int s = 0; s < options.Spokes; ++s)
    {
      const double theta = 2 * Pi * s / options.Spokes;
      for (int j = 0; j < options.Samples; ++j)
      {
        const double r = options.Extent * (j + 1) / options.Samples;
        const Eigen::Vector3d expected = p + r * (std::cos(theta) * base + std::sin(theta) * side);
        ASSERT_TRUE(mask[static_cast<size_t>(s * options.Samples + j)]) << s << " " << j;
        EXPECT_LT((x[static_cast<size_t>(s * options.Samples + j)] - expected).norm(), 1e-9)
          << "spoke " << s << " sample " << j;
      }
    }
  }
}

TEST(StraightestGeodesics, SphereSpokesAreGreatCircles)
{
  // Error against the great circle through the start direction, for finer and finer meshes.
  std::vector<double> errors;
  for (int level : { 3, 4, 5, 6 })
  {
    const TriangleMesh sphere = test::Icosphere(level);
    const StraightestGeodesics geodesics(sphere.Vertices, sphere.Faces);
    FanOptions options;
    options.Spokes = 12;
    options.Samples = 8;
    options.Extent = 0.5; // radians on the unit sphere
    double worst = 0.0;
    for (int v : { 0, 7, static_cast<int>(sphere.Vertices.rows()) - 1 })
    {
      const Eigen::Vector3d p = sphere.Vertices.row(v).transpose();
      std::vector<unsigned char> mask;
      const std::vector<Eigen::Vector3d> x = Positions(geodesics, v, options, mask);
      for (int s = 0; s < options.Spokes; ++s)
      {
        Eigen::Vector3d t;
        ASSERT_TRUE(geodesics.Direction(v, 2 * Pi * s / options.Spokes, t));
        t = (t - t.dot(p) * p).normalized();
        for (int j = 0; j < options.Samples; ++j)
        {
          const double r = options.Extent * (j + 1) / options.Samples;
          ASSERT_TRUE(mask[static_cast<size_t>(s * options.Samples + j)]);
          const Eigen::Vector3d expected = std::cos(r) * p + std::sin(r) * t;
          worst =
            std::max(worst, (x[static_cast<size_t>(s * options.Samples + j)] - expected).norm());
        }
      }
    }
    errors.push_back(worst);
  }
  // Each refinement halves the edges and about halves the error (first order: measured 6.0e-3,
  // 2.3e-3, 1.1e-3, 5.7e-4 at r = 0.5; the polyhedral path turns at every vertex it passes by
  // its angle defect, O(h) per unit length).
  for (size_t i = 1; i < errors.size(); ++i)
  {
    EXPECT_LT(errors[i], 0.6 * errors[i - 1]) << "level " << i + 3;
  }
  EXPECT_LT(errors.back(), 1e-3);
  std::printf("sphere great-circle error by level 3..6: %.3g %.3g %.3g %.3g\n", errors[0],
    errors[1], errors[2], errors[3]);
}

TEST(StraightestGeodesics, ConeApexSpokesAreEven)
{
  // A pyramid over a regular 9-gon (apex angle sum < 2π) with two rings: spokes at equal
  // conformal angles are at equal surface angles Θ/S, and at distance r from the apex.
  const int n = 9;
  TriangleMesh cone;
  cone.Vertices.resize(1 + 2 * n, 3);
  cone.Vertices.row(0) = Eigen::RowVector3d(0, 0, 1);
  for (int ring = 0; ring < 2; ++ring)
  {
    for (int i = 0; i < n; ++i)
    {
      const double a = 2 * Pi * i / n, rho = 0.5 * (ring + 1);
      cone.Vertices.row(1 + ring * n + i) =
        Eigen::RowVector3d(rho * std::cos(a), rho * std::sin(a), 1.0 - 0.8 * (ring + 1));
    }
  }
  std::vector<Eigen::RowVector3i> faces;
  for (int i = 0; i < n; ++i)
  {
    const int a = 1 + i, b = 1 + (i + 1) % n;
    faces.emplace_back(0, a, b);
    faces.emplace_back(a, a + n, b + n);
    faces.emplace_back(a, b + n, b);
  }
  cone.Faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
  {
    cone.Faces.row(static_cast<Eigen::Index>(f)) = faces[f];
  }
  const StraightestGeodesics geodesics(cone.Vertices, cone.Faces);
  ASSERT_TRUE(geodesics.IsManifold(0));
  const double corner = CornerAngles(cone.Vertices, cone.Faces)(0, 0);
  EXPECT_NEAR(geodesics.AngleSum(0), n * corner, 1e-12);
  EXPECT_LT(geodesics.AngleSum(0), 2 * Pi - 0.5);
  const int spokes = 12;
  const Eigen::Vector3d apex = cone.Vertices.row(0).transpose();
  std::vector<double> surfaceAngle;
  for (int s = 0; s < spokes; ++s)
  {
    Eigen::Vector3d d;
    ASSERT_TRUE(geodesics.Direction(0, 2 * Pi * s / spokes, d));
    // The surface angle of d around the apex: whole faces before its face, then inside it.
    double before = 0.0;
    bool found = false;
    for (int i = 0; i < n && !found; ++i)
    {
      const Eigen::Vector3d a = (cone.Vertices.row(1 + i).transpose() - apex).normalized();
      const Eigen::Vector3d b =
        (cone.Vertices.row(1 + (i + 1) % n).transpose() - apex).normalized();
      const double toA = std::atan2(d.cross(a).norm(), d.dot(a));
      const double toB = std::atan2(d.cross(b).norm(), d.dot(b));
      if (std::abs(toA + toB - corner) < 1e-9 && std::abs(a.cross(b).normalized().dot(d)) < 1e-9)
      {
        surfaceAngle.push_back(before + toA);
        found = true;
      }
      before += corner;
    }
    ASSERT_TRUE(found) << s;
    double lengths[2] = { 0.2, 0.4 };
    SurfacePoint points[2];
    ASSERT_EQ(geodesics.Trace(0, 2 * Pi * s / spokes, lengths, 2, points), 2);
    for (int j = 0; j < 2; ++j)
    {
      EXPECT_NEAR(
        (SurfacePosition(cone.Vertices, cone.Faces, points[j]) - apex).norm(), lengths[j], 1e-12);
    }
  }
  for (int s = 0; s < spokes; ++s)
  {
    EXPECT_NEAR(surfaceAngle[static_cast<size_t>(s)], geodesics.AngleSum(0) * s / spokes, 1e-9);
  }
}

TEST(StraightestGeodesics, SaddleVertexRuleHalvesTheAngle)
{
  // A saddle: the centre w and six neighbours alternately up and down (angle sum > 2π). A path
  // along the edge from neighbour 0 through w leaves with Θ_w/2 on each side.
  TriangleMesh saddle;
  saddle.Vertices.resize(7, 3);
  saddle.Vertices.row(0) = Eigen::RowVector3d(0, 0, 0);
  for (int i = 0; i < 6; ++i)
  {
    const double a = 2 * Pi * i / 6;
    saddle.Vertices.row(1 + i) =
      Eigen::RowVector3d(std::cos(a), std::sin(a), i % 2 == 0 ? 0.6 : -0.6);
  }
  saddle.Faces.resize(6, 3);
  for (int i = 0; i < 6; ++i)
  {
    saddle.Faces.row(i) = Eigen::RowVector3i(0, 1 + i, 1 + (i + 1) % 6);
  }
  const StraightestGeodesics geodesics(saddle.Vertices, saddle.Faces);
  const Eigen::MatrixXd angles = CornerAngles(saddle.Vertices, saddle.Faces);
  const double total = geodesics.AngleSum(0);
  EXPECT_GT(total, 2 * Pi + 0.3);
  // From neighbour 1 (vertex 1, on the boundary) along its edge to w.
  const int u = 1;
  ASSERT_TRUE(geodesics.IsBoundary(u));
  const double phi = ConformalAngleOf(geodesics, u, 0);
  Eigen::Vector3d along;
  ASSERT_TRUE(geodesics.Direction(u, phi, along));
  ASSERT_GT(along.dot(-saddle.Vertices.row(u).transpose().normalized()), 1.0 - 1e-6);
  // Aim exactly at w: the sweep found the entry and angle to within its step; refine by the
  // known geometry (the edge to w is the shared edge of u's two faces).
  double phiExact = phi;
  {
    const double before = angles(5, 2); // face 5 = (w, 6, 1): corner 2 is u's
    phiExact = before * geodesics.ConformalRange(u) / geodesics.AngleSum(u);
  }
  const double edge = saddle.Vertices.row(u).norm();
  double lengths[1] = { edge + 0.3 };
  SurfacePoint point;
  ASSERT_EQ(geodesics.Trace(u, phiExact, lengths, 1, &point), 1);
  const Eigen::Vector3d x = SurfacePosition(saddle.Vertices, saddle.Faces, point);
  EXPECT_NEAR(x.norm(), 0.3, 1e-9); // straight from w inside one face
  // The angle from the edge (w, u) counter-clockwise to x: faces 0.. before x's face, then in it.
  const int g = point.Face;
  double side = 0.0;
  for (int i = 0; i < g; ++i)
  {
    side += angles(i, 0);
  }
  const Eigen::Vector3d first = saddle.Vertices.row(1 + g).transpose().normalized();
  side += std::acos(std::clamp(first.dot(x.normalized()), -1.0, 1.0));
  EXPECT_NEAR(side, 0.5 * total, 1e-9);
}

TEST(GeodesicFans, RigidCopyMatchesWithItsRotation)
{
  const TriangleMesh torus = test::Torus(48, 24, 1.0, 0.35);
  const int n = static_cast<int>(torus.Vertices.rows());
  FanOptions options;
  options.Extent = 0.25;
  FanSignal geometry;
  geometry.Geometry = true;
  std::vector<double> work;
  // The same connectivity: the same polar bases, D ≈ 0 at shift 0.
  {
    const TriangleMesh both = TwoCopies(torus, false);
    const StraightestGeodesics geodesics(both.Vertices, both.Faces);
    FanSet fans;
    ASSERT_TRUE(
      ComputeFans(geodesics, VertexNormals(both.Vertices, both.Faces, VertexNormalWeighting::Area),
        { geometry }, options, fans));
    const FanView view = ViewOf(fans);
    for (int v = 0; v < n; v += 37)
    {
      const FanMatch self = CompareFans(view, v, v, work);
      EXPECT_EQ(self.Distance, 0.0);
      EXPECT_EQ(self.Shift, 0);
      const FanMatch copy = CompareFans(view, v, v + n, work);
      EXPECT_LT(copy.Distance, 1e-8) << v;
      EXPECT_EQ(copy.Shift, 0) << v;
      EXPECT_LT(std::min(copy.Rotation, 2 * Pi - copy.Rotation), 1e-3) << v;
      // An unrelated place differs by far more.
      EXPECT_GT(CompareFans(view, v, (v + n / 2 + 5) % n, work).Distance, 1e3 * copy.Distance);
    }
  }
  // Renumbered: every polar base turned by some angle β, in general between spokes. The best
  // shift is the nearest spoke and the continuous rotation refines it; its error is measured.
  // Geometry alone cannot tell a half turn on a torus (a quadric patch looks the same turned by
  // π), so a smooth pattern without that symmetry is sampled too (the same on both copies).
  const TriangleMesh both = TwoCopies(torus, true);
  const StraightestGeodesics geodesics(both.Vertices, both.Faces);
  FanSignal pattern;
  pattern.Values.resize(2 * n, 1);
  for (int v = 0; v < n; ++v)
  {
    const Eigen::RowVector3d x = torus.Vertices.row(v);
    pattern.Values(v, 0) = pattern.Values(v + n, 0) =
      std::sin(3 * x.x()) + std::cos(2 * x.y() + x.z()) + 0.5 * x.x() * x.y();
  }
  FanSet fans;
  ASSERT_TRUE(
    ComputeFans(geodesics, VertexNormals(both.Vertices, both.Faces, VertexNormalWeighting::Area),
      { geometry, pattern }, options, fans));
  const FanView view = ViewOf(fans);
  double worstRotation = 0.0, meanRotation = 0.0, meanStepError = 0.0;
  int exactShifts = 0, clearShifts = 0, count = 0;
  for (int v = 0; v < n; v += 37)
  {
    const FanMatch copy = CompareFans(view, v, v + n, work);
    // The copy's polar base seen in the original: the conformal angle β of the same edge.
    Eigen::Vector3d base;
    ASSERT_TRUE(geodesics.Direction(v + n, 0.0, base));
    int firstNeighbour = -1;
    double bestDot = -2.0;
    for (int f = 0; f < both.Faces.rows(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (both.Faces(f, c) != v + n)
        {
          continue;
        }
        for (int e = 1; e < 3; ++e)
        {
          const int w = both.Faces(f, (c + e) % 3);
          const double dot =
            (both.Vertices.row(w) - both.Vertices.row(v + n)).normalized().dot(base.transpose());
          if (dot > bestDot)
          {
            bestDot = dot;
            firstNeighbour = w - n;
          }
        }
      }
    }
    const double beta = ConformalAngleOf(geodesics, v, firstNeighbour);
    const double expected = std::fmod(2 * Pi - beta, 2 * Pi);
    const double steps = expected * options.Spokes / (2 * Pi);
    const int expectedShift = static_cast<int>(std::lround(steps)) % options.Spokes;
    if (std::abs(steps - std::floor(steps) - 0.5) > 0.15)
    {
      ++clearShifts;
      exactShifts += copy.Shift == expectedShift;
    }
    double error = std::abs(copy.Rotation - expected);
    error = std::min(error, 2 * Pi - error);
    double stepError = std::abs(2 * Pi * copy.Shift / options.Spokes - expected);
    stepError = std::min(stepError, 2 * Pi - stepError);
    worstRotation = std::max(worstRotation, error);
    meanRotation += error;
    meanStepError += stepError;
    ++count;
  }
  meanRotation /= count;
  meanStepError /= count;
  std::printf("rigid copy, renumbered: %d/%d clear shifts exact; rotation error mean %.4f max "
              "%.4f rad, by the shift alone %.4f (spoke step %.4f)\n",
    exactShifts, clearShifts, meanRotation, worstRotation, meanStepError, 2 * Pi / options.Spokes);
  EXPECT_EQ(exactShifts, clearShifts);
  EXPECT_GT(clearShifts, count / 2);
  // The continuous alignment beats the shift alone by far (measured: mean 0.0053 rad, max
  // 0.011, against 0.11 by the shift alone, the spoke step being 0.52).
  EXPECT_LT(meanRotation, 0.15 * meanStepError);
  EXPECT_LT(worstRotation, 0.05);
}

TEST(GeodesicFans, BoundarySpokesAreMasked)
{
  const TriangleMesh plane = test::TriangularGrid(2.0, 0.05);
  const StraightestGeodesics geodesics(plane.Vertices, plane.Faces);
  FanOptions options;
  options.Extent = 0.4;
  const double low = plane.Vertices.col(1).minCoeff();
  // A vertex 0.2 above the lower boundary: spokes going down leave the surface halfway.
  const int v = Nearest(plane.Vertices, Eigen::Vector3d(0.0, low + 0.2, 0.0));
  std::vector<unsigned char> mask;
  const std::vector<Eigen::Vector3d> x = Positions(geodesics, v, options, mask);
  int masked = 0;
  Eigen::Vector3d base, d;
  ASSERT_TRUE(geodesics.Direction(v, 0.0, base));
  const Eigen::Vector3d p = plane.Vertices.row(v).transpose();
  for (int s = 0; s < options.Spokes; ++s)
  {
    ASSERT_TRUE(geodesics.Direction(v, 2 * Pi * s / options.Spokes, d));
    for (int j = 0; j < options.Samples; ++j)
    {
      const double r = options.Extent * (j + 1) / options.Samples;
      const double y = (p + r * d).y();
      const bool inside = y > low + 1e-6;
      const bool available = mask[static_cast<size_t>(s * options.Samples + j)] != 0;
      if (std::abs(y - low) > 1e-3)
      {
        EXPECT_EQ(available, inside) << s << " " << j;
      }
      masked += !available;
    }
  }
  EXPECT_GT(masked, 0);
  // A corner of the grid (a boundary vertex of angle sum below π): conformal φ ∈ [0, π] maps to
  // the surface angle φ·Θ/π from its first boundary edge, so φ = π runs along the other.
  {
    const double high = plane.Vertices.col(0).maxCoeff();
    const int cornerVertex = Nearest(plane.Vertices, Eigen::Vector3d(high, low, 0.0));
    ASSERT_TRUE(geodesics.IsBoundary(cornerVertex));
    const double total = geodesics.AngleSum(cornerVertex);
    EXPECT_LT(total, Pi - 0.1);
    Eigen::Vector3d first, last, middle;
    ASSERT_TRUE(geodesics.Direction(cornerVertex, 0.0, first));
    ASSERT_TRUE(geodesics.Direction(cornerVertex, Pi, last));
    ASSERT_TRUE(geodesics.Direction(cornerVertex, 0.5 * Pi, middle));
    EXPECT_NEAR(std::atan2(first.cross(last).norm(), first.dot(last)), total, 1e-9);
    EXPECT_NEAR(std::atan2(first.cross(middle).norm(), first.dot(middle)), 0.5 * total, 1e-9);
  }
  // A boundary vertex: directions span π; the rest of the circle has no spokes.
  const int corner = Nearest(plane.Vertices, Eigen::Vector3d(0.0, low, 0.0));
  ASSERT_TRUE(geodesics.IsBoundary(corner));
  EXPECT_NEAR(geodesics.ConformalRange(corner), Pi, 0.0);
  Eigen::Vector3d none;
  EXPECT_FALSE(geodesics.Direction(corner, 1.5 * Pi, none));
  std::vector<SurfacePoint> points;
  FanPoints(geodesics, corner, options, points, mask);
  for (int s = options.Spokes / 2 + 1; s < options.Spokes; ++s)
  {
    EXPECT_EQ(mask[static_cast<size_t>(s * options.Samples)], 0) << s;
  }
}

TEST(GeodesicFans, NonManifoldVertexHasNoFan)
{
  // Two triangles sharing only a vertex (a bowtie).
  TriangleMesh bowtie;
  bowtie.Vertices.resize(5, 3);
  bowtie.Vertices << 0, 0, 0, 1, 0.5, 0, 1, -0.5, 0, -1, 0.5, 0, -1, -0.5, 0;
  bowtie.Faces.resize(2, 3);
  bowtie.Faces << 0, 2, 1, 0, 3, 4;
  const StraightestGeodesics geodesics(bowtie.Vertices, bowtie.Faces);
  EXPECT_FALSE(geodesics.IsManifold(0));
  EXPECT_TRUE(geodesics.IsManifold(1));
  double lengths[1] = { 0.1 };
  SurfacePoint point;
  EXPECT_EQ(geodesics.Trace(0, 0.0, lengths, 1, &point), 0);
}

TEST(GeodesicFans, BadOptionsAndSignals)
{
  const TriangleMesh plane = test::TriangularGrid(1.0, 0.1);
  const StraightestGeodesics geodesics(plane.Vertices, plane.Faces);
  const Eigen::MatrixXd normals = VertexNormals(plane.Vertices, plane.Faces);
  FanSignal geometry;
  geometry.Geometry = true;
  FanOptions options;
  FanSet fans;
  EXPECT_THROW(ComputeFans(geodesics, normals, { geometry }, options, fans), Error); // extent 0
  options.Extent = 0.1;
  EXPECT_THROW(ComputeFans(geodesics, normals, {}, options, fans), Error);
  FanSignal wrong;
  wrong.Values = Eigen::MatrixXd::Zero(3, 1);
  EXPECT_THROW(ComputeFans(geodesics, normals, { wrong }, options, fans), Error);
  geometry.Weight = 0.0;
  EXPECT_THROW(ComputeFans(geodesics, normals, { geometry }, options, fans), Error);
}

TEST(GeodesicFans, FilterArraysAndRigidInvariance)
{
  // Stretched, so that its principal axes (which the extent's box is measured in) are unique:
  // a torus of revolution has two equal ones, and its box then turns with the pose.
  TriangleMesh torus = test::Torus(40, 20, 1.0, 0.4);
  torus.Vertices.col(0) *= 1.3;
  vtkSmartPointer<vtkPolyData> mesh = test::ToPolyData(torus);
  // A signal: the height, to check arrays are read and normalised.
  vtkNew<vtkDoubleArray> height;
  height->SetName("Height");
  height->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    height->SetValue(v, mesh->GetPoint(v)[2]);
  }
  mesh->GetPointData()->AddArray(height);
  vtkNew<vtkGeodesicFans> fans;
  fans->SetInputData(mesh);
  fans->SetSignals("geometry, Height:0.5");
  fans->SetNumberOfSpokes(10);
  fans->SetSamplesPerSpoke(5);
  fans->Update();
  ASSERT_EQ(fans->GetErrorCode(), 0u);
  vtkPolyData* out = fans->GetOutput();
  auto* values = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("FanValues"));
  ASSERT_NE(values, nullptr);
  EXPECT_EQ(values->GetNumberOfComponents(), 10 * 5 * 4);
  auto* mask = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("FanMask"));
  ASSERT_NE(mask, nullptr);
  EXPECT_EQ(mask->GetNumberOfComponents(), 50);
  for (int c = 0; c < mask->GetNumberOfComponents(); ++c)
  {
    EXPECT_EQ(mask->GetRange(c)[0], 1.0) << c; // a closed surface: every sample is on it
  }
  EXPECT_NE(out->GetPointData()->GetArray("FanPolarBase"), nullptr);
  EXPECT_EQ(out->GetFieldData()->GetArray("FanDimension")->GetComponent(0, 0), 4.0);
  EXPECT_EQ(out->GetFieldData()->GetArray("NonManifoldFanVertices")->GetComponent(0, 0), 0.0);
  EXPECT_NEAR(out->GetFieldData()->GetArray("FanExtent")->GetComponent(0, 0),
    0.02 * PrincipalBoxDiagonal(torus.Vertices), 1e-12);
  // Values within their normalised ranges: geometry [0, 1/√3], the height [0, 0.5].
  for (int c = 0; c < values->GetNumberOfComponents(); ++c)
  {
    double range[2];
    values->GetRange(range, c);
    EXPECT_GE(range[0], -1e-6);
    EXPECT_LE(range[1], (c % 4 == 3 ? 0.5 : 1.0 / std::sqrt(3.0)) + 1e-6);
  }
  // Moved rigidly (the height moves with it: the same values), the fans stay the same.
  vtkSmartPointer<vtkPolyData> moved =
    test::ToPolyData({ test::RigidMotion(torus.Vertices), torus.Faces, {}, {} });
  moved->GetPointData()->AddArray(height);
  vtkNew<vtkGeodesicFans> again;
  again->SetInputData(moved);
  again->SetSignals("geometry, Height:0.5");
  again->SetNumberOfSpokes(10);
  again->SetSamplesPerSpoke(5);
  again->Update();
  vtkDataArray* movedValues = again->GetOutput()->GetPointData()->GetArray("FanValues");
  double worst = 0.0;
  for (vtkIdType v = 0; v < values->GetNumberOfTuples(); ++v)
  {
    for (int c = 0; c < values->GetNumberOfComponents(); ++c)
    {
      worst =
        std::max(worst, std::abs(values->GetComponent(v, c) - movedValues->GetComponent(v, c)));
    }
  }
  EXPECT_LT(worst, 1e-5);

  // Errors: an unknown signal, a bad weight; nothing half-filled.
  fans->SetSignals("geometry,NoSuchArray");
  fans->Update();
  EXPECT_NE(fans->GetErrorCode(), 0u);
  EXPECT_EQ(fans->GetOutput()->GetNumberOfPoints(), 0);
  fans->SetSignals("Height:-1");
  fans->Update();
  EXPECT_NE(fans->GetErrorCode(), 0u);
  fans->SetSignals("");
  fans->Update();
  EXPECT_NE(fans->GetErrorCode(), 0u);
}

TEST(GeodesicFans, OneScaleOfAMultiScaleSignature)
{
  // A three-scale signature Wave (z, x, z at scales 0, 1, 2): Wave@0.5 is read between the
  // first two scales, (z + x)/2, so its fans equal those of a point array holding exactly that.
  vtkSmartPointer<vtkPolyData> mesh = test::ToPolyData(test::Torus(30, 15, 1.0, 0.4));
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> wave, mix, scales;
  wave->SetName("Wave");
  wave->SetNumberOfComponents(3);
  wave->SetNumberOfTuples(n);
  mix->SetName("Mix");
  mix->SetNumberOfTuples(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    const double* x = mesh->GetPoint(v);
    wave->SetTuple3(v, x[2], x[0], x[2]);
    mix->SetValue(v, 0.5 * (x[2] + x[0]));
  }
  scales->SetName("WaveScales");
  for (double scale : { 0.0, 1.0, 2.0 })
  {
    scales->InsertNextValue(scale);
  }
  mesh->GetPointData()->AddArray(wave);
  mesh->GetPointData()->AddArray(mix);
  mesh->GetFieldData()->AddArray(scales);
  auto fansOf = [&mesh](const char* signals)
  {
    vtkNew<vtkGeodesicFans> fans;
    fans->SetInputData(mesh);
    fans->SetSignals(signals);
    fans->SetNumberOfSpokes(6);
    fans->SetSamplesPerSpoke(3);
    fans->Update();
    vtkSmartPointer<vtkPolyData> out = fans->GetErrorCode() == 0 ? fans->GetOutput() : nullptr;
    return out;
  };
  vtkSmartPointer<vtkPolyData> scaled = fansOf("geometry,Wave@0.5:2");
  vtkSmartPointer<vtkPolyData> direct = fansOf("geometry,Mix:2");
  ASSERT_TRUE(scaled && direct);
  vtkDataArray* a = scaled->GetPointData()->GetArray("FanValues");
  vtkDataArray* b = direct->GetPointData()->GetArray("FanValues");
  ASSERT_EQ(a->GetNumberOfComponents(), 6 * 3 * 4);
  double worst = 0.0;
  for (vtkIdType v = 0; v < n; ++v)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      worst = std::max(worst, std::abs(a->GetComponent(v, c) - b->GetComponent(v, c)));
    }
  }
  EXPECT_LT(worst, 1e-6);
  auto* names =
    vtkStringArray::SafeDownCast(scaled->GetFieldData()->GetAbstractArray("FanSignals"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(1), "Wave@0.5:2");
  // At a scale beyond the last, the last column (z): the same fans as at scale 0.
  vtkSmartPointer<vtkPolyData> last = fansOf("Wave@7");
  vtkSmartPointer<vtkPolyData> first = fansOf("Wave@0");
  ASSERT_TRUE(last && first);
  vtkDataArray* lastValues = last->GetPointData()->GetArray("FanValues");
  vtkDataArray* firstValues = first->GetPointData()->GetArray("FanValues");
  double apart = 0.0;
  for (vtkIdType v = 0; v < n; ++v)
  {
    for (int c = 0; c < lastValues->GetNumberOfComponents(); ++c)
    {
      apart =
        std::max(apart, std::abs(lastValues->GetComponent(v, c) - firstValues->GetComponent(v, c)));
    }
  }
  EXPECT_EQ(apart, 0.0);
  // A point array whose own name holds an '@' is read as it stands.
  vtkNew<vtkDoubleArray> literal;
  literal->DeepCopy(mix);
  literal->SetName("Mix@2");
  mesh->GetPointData()->AddArray(literal);
  vtkSmartPointer<vtkPolyData> named = fansOf("geometry,Mix@2:2");
  ASSERT_TRUE(named);
  vtkDataArray* c = named->GetPointData()->GetArray("FanValues");
  double worstNamed = 0.0;
  for (vtkIdType v = 0; v < n; ++v)
  {
    for (int k = 0; k < c->GetNumberOfComponents(); ++k)
    {
      worstNamed = std::max(worstNamed, std::abs(c->GetComponent(v, k) - b->GetComponent(v, k)));
    }
  }
  EXPECT_EQ(worstNamed, 0.0);
  // Errors: a scale that is no number, a plain array without scales, an unknown signature.
  EXPECT_FALSE(fansOf("Wave@"));
  EXPECT_FALSE(fansOf("Wave@large"));
  EXPECT_FALSE(fansOf("Mix@0.5"));
  EXPECT_FALSE(fansOf("Nothing@0.5"));
  EXPECT_FALSE(fansOf("@0.5"));
  EXPECT_FALSE(fansOf("geometry@0.5")); // geometry has no scales
}

TEST(FanSpokes, StraightPolylinesOnAPlaneAndCutAtTheBoundary)
{
  // A plane 2 × 2 (centre at the origin): the spokes of the centre are straight segments of the
  // extent's length; those of a vertex 0.1 from the edge stop at the boundary.
  const TriangleMesh plane = test::TriangularGrid(2.0, 0.05);
  vtkSmartPointer<vtkPolyData> mesh = test::ToPolyData(plane);
  vtkNew<vtkGeodesicFans> fans;
  fans->SetInputData(mesh);
  fans->SetNumberOfSpokes(8);
  fans->SetSamplesPerSpoke(4);
  fans->SetExtent(0.1);
  fans->Update();
  ASSERT_EQ(fans->GetErrorCode(), 0u);
  const double extent = fans->GetOutput()->GetFieldData()->GetArray("FanExtent")->GetTuple1(0);
  vtkNew<vtkFanSpokes> spokes;
  spokes->SetInputConnection(fans->GetOutputPort());
  const int centre = Nearest(plane.Vertices, Eigen::Vector3d::Zero());
  spokes->SetVertex(centre);
  spokes->Update();
  ASSERT_EQ(spokes->GetErrorCode(), 0u);
  vtkPolyData* out = spokes->GetOutput();
  EXPECT_EQ(out->GetNumberOfLines(), 8);
  EXPECT_EQ(out->GetNumberOfVerts(), 8 * 4);
  vtkDataArray* arc = out->GetPointData()->GetArray("ArcLength");
  vtkDataArray* spoke = out->GetCellData()->GetArray("SpokeId");
  ASSERT_TRUE(arc && spoke && out->GetPointData()->GetArray("FanSample"));
  EXPECT_EQ(spoke->GetRange()[0], 0.0);
  EXPECT_EQ(spoke->GetRange()[1], 7.0);
  const Eigen::Vector3d p = plane.Vertices.row(centre).transpose();
  vtkCellArray* lines = out->GetLines();
  lines->InitTraversal();
  vtkNew<vtkIdList> ids;
  while (lines->GetNextCell(ids))
  {
    ASSERT_GE(ids->GetNumberOfIds(), 2);
    Eigen::Vector3d first, last;
    out->GetPoint(ids->GetId(0), first.data());
    out->GetPoint(ids->GetId(ids->GetNumberOfIds() - 1), last.data());
    EXPECT_LT((first - p).norm(), 1e-12);
    EXPECT_NEAR((last - p).norm(), extent, 1e-9); // straight: the chord is the arc
    EXPECT_NEAR(arc->GetTuple1(ids->GetId(ids->GetNumberOfIds() - 1)), extent, 1e-9);
    for (vtkIdType i = 1; i < ids->GetNumberOfIds(); ++i) // every point on the segment
    {
      Eigen::Vector3d x;
      out->GetPoint(ids->GetId(i), x.data());
      EXPECT_LT(((x - p).cross(last - p)).norm(), 1e-9 * extent);
      EXPECT_NEAR((x - p).norm(), arc->GetTuple1(ids->GetId(i)), 1e-9);
    }
  }
  // Every sample lies on the polyline of its own spoke (the SpokeId of vertex cells and lines).
  std::vector<std::vector<Eigen::Vector3d>> polylines(8);
  const vtkIdType vertexCells = out->GetNumberOfVerts();
  lines->InitTraversal();
  for (vtkIdType line = 0; lines->GetNextCell(ids); ++line)
  {
    const int s = static_cast<int>(spoke->GetComponent(vertexCells + line, 0));
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      Eigen::Vector3d x;
      out->GetPoint(ids->GetId(i), x.data());
      polylines[static_cast<size_t>(s)].push_back(x);
    }
  }
  vtkCellArray* verts = out->GetVerts();
  verts->InitTraversal();
  for (vtkIdType cell = 0; verts->GetNextCell(ids); ++cell)
  {
    Eigen::Vector3d x;
    out->GetPoint(ids->GetId(0), x.data());
    const std::vector<Eigen::Vector3d>& own =
      polylines[static_cast<size_t>(spoke->GetComponent(cell, 0))];
    double nearest = 1e300;
    for (size_t i = 1; i < own.size(); ++i)
    {
      const Eigen::Vector3d a = own[i - 1], e = own[i] - own[i - 1];
      const double t = std::clamp((x - a).dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
      nearest = std::min(nearest, (a + t * e - x).norm());
    }
    EXPECT_LT(nearest, 1e-9) << "sample cell " << cell;
  }

  // Near the edge x = 1: the spokes towards it end on the boundary, and their samples beyond it
  // are missing (as FanMask says).
  const int edge = Nearest(plane.Vertices, Eigen::Vector3d(0.95, 0.0, 0.0));
  spokes->SetVertex(edge);
  spokes->Update();
  out = spokes->GetOutput();
  EXPECT_EQ(out->GetNumberOfLines(), 8);
  auto* mask =
    vtkUnsignedCharArray::SafeDownCast(fans->GetOutput()->GetPointData()->GetArray("FanMask"));
  int available = 0;
  for (int c = 0; c < 32; ++c)
  {
    available += mask->GetTypedComponent(edge, c);
  }
  EXPECT_LT(available, 32);
  EXPECT_EQ(out->GetNumberOfVerts(), available);
  // Every spoke shorter than the extent ends on a boundary edge (an edge of one face).
  std::map<std::pair<int, int>, int> edgeFaces;
  for (Eigen::Index f = 0; f < plane.Faces.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = plane.Faces(f, c), b = plane.Faces(f, (c + 1) % 3);
      edgeFaces[{ std::min(a, b), std::max(a, b) }] += 1;
    }
  }
  auto onBoundary = [&](const Eigen::Vector3d& x)
  {
    for (const auto& [edge, count] : edgeFaces)
    {
      const Eigen::Vector3d a = plane.Vertices.row(edge.first).transpose();
      const Eigen::Vector3d b = plane.Vertices.row(edge.second).transpose();
      const double t = std::clamp((x - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      if (count == 1 && (a + t * (b - a) - x).norm() < 1e-9)
      {
        return true;
      }
    }
    return false;
  };
  int cut = 0;
  arc = out->GetPointData()->GetArray("ArcLength");
  lines = out->GetLines();
  lines->InitTraversal();
  while (lines->GetNextCell(ids))
  {
    const vtkIdType last = ids->GetId(ids->GetNumberOfIds() - 1);
    if (arc->GetTuple1(last) < extent - 1e-9)
    {
      Eigen::Vector3d x;
      out->GetPoint(last, x.data());
      EXPECT_TRUE(onBoundary(x)) << x.transpose();
      cut += 1;
    }
  }
  EXPECT_GT(cut, 0); // some spokes reach the boundary and stop there

  // Errors: a vertex beyond the mesh; an input that is no fans output.
  spokes->SetVertex(mesh->GetNumberOfPoints());
  spokes->Update();
  EXPECT_NE(spokes->GetErrorCode(), 0u);
  vtkNew<vtkFanSpokes> bare;
  bare->SetInputData(mesh);
  bare->Update();
  EXPECT_NE(bare->GetErrorCode(), 0u);
  EXPECT_EQ(bare->GetOutput()->GetNumberOfPoints(), 0);
}

#include "selfsimFanQuantization.h"
#include "selfsimPolyDataConversion.h"

namespace
{
/// The fans (12 × 8, geometry, extent 2%) of the bundled scan of a man (6,890 vertices), once.
const FanSet& ManFans()
{
  static const FanSet fans = []
  {
    TriangleMesh man;
    FanSet result;
    if (!test::LoadCleanMesh(test::DataFile("human_man.obj"), man))
    {
      return result;
    }
    FaceMatrix oriented;
    OrientFaces(man.Vertices, man.Faces, ComputeEdgeTopology(man.Faces), oriented, false);
    const StraightestGeodesics geodesics(man.Vertices, oriented);
    FanOptions options;
    options.Extent = 0.02 * PrincipalBoxDiagonal(man.Vertices);
    FanSignal geometry;
    geometry.Geometry = true;
    ComputeFans(geodesics, VertexNormals(man.Vertices, oriented, VertexNormalWeighting::Area),
      { geometry }, options, result);
    return result;
  }();
  return fans;
}
} // namespace

TEST(SpokeQuantizer, TableLookupsFollowTheExactComparison)
{
  // A real mesh (the bundled scan of a man, 6,890 vertices): the quantised distances against
  // the exact ones over many pairs, and the same best match for most of the nearest ones.
  const FanSet& fans = ManFans();
  ASSERT_GT(fans.NumberOfFans(), 0);
  const FanView view = ViewOf(fans);
  SpokeQuantizer quantizer;
  quantizer.Train(view, 1024);
  EXPECT_EQ(quantizer.NumberOfCodewords(), 1024);
  std::vector<std::uint16_t> codes;
  std::vector<float> errors;
  quantizer.EncodeAll(view, codes, &errors);
  double relative[2] = { 0, 0 }, worst[2] = { 0, 0 }, absolute[2] = { 0, 0 }, total = 0.0;
  int pairs = 0, sameShift[2] = { 0, 0 };
  for (int p : { 17, 1500, 3333, 6000 })
  {
    Eigen::VectorXd exact, quantised, rotation;
    Eigen::VectorXi exactShift, quantisedShift;
    CompareToAll(view, p, exact, exactShift, rotation);
    for (int symmetric = 0; symmetric < 2; ++symmetric)
    {
      quantizer.CompareToAll(
        view, codes, errors, p, quantised, quantisedShift, rotation, symmetric != 0);
      for (int q = 0; q < view.Count; ++q)
      {
        if (q == p || !std::isfinite(exact[q]) || exact[q] <= 0.0)
        {
          continue;
        }
        const double error = std::abs(quantised[q] - exact[q]) / exact[q];
        relative[symmetric] += error;
        absolute[symmetric] += std::abs(quantised[q] - exact[q]);
        total += symmetric == 0 ? exact[q] : 0.0;
        worst[symmetric] = std::max(worst[symmetric], error);
        sameShift[symmetric] += quantisedShift[q] == exactShift[q];
        pairs += symmetric == 0;
      }
    }
  }
  for (int symmetric = 0; symmetric < 2; ++symmetric)
  {
    relative[symmetric] /= pairs;
    std::printf("TSVQ, 1024 codewords, %s: relative error mean %.3f%%, max %.1f%%; mean error "
                "over mean distance %.3f%%; same shift %.1f%% of %d pairs\n",
      symmetric ? "symmetric table (paper)" : "asymmetric", 100 * relative[symmetric],
      100 * worst[symmetric], 100 * absolute[symmetric] / total,
      100.0 * sameShift[symmetric] / pairs, pairs);
  }
  // Measured on this mesh: 3.85% (asymmetric) and 5.18% (the paper's symmetric table), far
  // from the paper's 0.027% (its error measure is not stated); 2.4% and 1.35% with 4096 and
  // 16384 codewords. The exact comparison is fast enough that the quantiser is optional.
  EXPECT_LT(relative[0], relative[1]);
  EXPECT_LT(relative[0], 0.05);
  double previous = relative[0];
  for (int size : { 4096, 16384 })
  {
    SpokeQuantizer larger;
    larger.Train(view, size);
    std::vector<std::uint16_t> largerCodes;
    std::vector<float> largerErrors;
    larger.EncodeAll(view, largerCodes, &largerErrors);
    double mean = 0.0;
    int count = 0;
    for (int p : { 17, 1500, 3333, 6000 })
    {
      Eigen::VectorXd exact, quantised, rotation;
      Eigen::VectorXi exactShift, quantisedShift;
      CompareToAll(view, p, exact, exactShift, rotation);
      larger.CompareToAll(view, largerCodes, largerErrors, p, quantised, quantisedShift, rotation);
      for (int q = 0; q < view.Count; ++q)
      {
        if (q != p && std::isfinite(exact[q]) && exact[q] > 0.0)
        {
          mean += std::abs(quantised[q] - exact[q]) / exact[q];
          ++count;
        }
      }
    }
    std::printf(
      "TSVQ, %d codewords, asymmetric: relative error mean %.3f%%\n", size, 100 * mean / count);
    EXPECT_LT(mean / count, 0.8 * previous) << size;
    previous = mean / count;
  }
  // Deterministic: training again gives the same codes.
  SpokeQuantizer again;
  again.Train(view, 1024);
  std::vector<std::uint16_t> codesAgain;
  again.EncodeAll(view, codesAgain, nullptr);
  EXPECT_EQ(codes, codesAgain);
  EXPECT_THROW(quantizer.Train(view, 1), Error);
}

#include "selfsimFanNeighbours.h"

TEST(FanNeighbours, TreeFindsTheExactNearestFans)
{
  const FanSet& fans = ManFans();
  ASSERT_GT(fans.NumberOfFans(), 0);
  const FanView view = ViewOf(fans);
  FanSignal geometry; // for the plane below
  geometry.Geometry = true;
  FanNeighbours tree;
  tree.Build(view, 16);
  EXPECT_GT(tree.NumberOfPoints(), 12 * view.Count * 9 / 10); // most fans are complete
  const int count = 20;
  int hits = 0, asked = 0;
  for (int p : { 17, 1500, 3333, 6000, 6500 })
  {
    Eigen::VectorXd exact, rotation;
    Eigen::VectorXi shift;
    CompareToAll(view, p, exact, shift, rotation);
    std::vector<int> order(static_cast<size_t>(view.Count));
    for (int q = 0; q < view.Count; ++q)
    {
      order[static_cast<size_t>(q)] = q;
    }
    std::partial_sort(order.begin(), order.begin() + count, order.end(),
      [&](int a, int b) { return exact[a] < exact[b] || (exact[a] == exact[b] && a < b); });
    const std::vector<FanNeighbours::Neighbour> found = tree.Query(view, p, count);
    ASSERT_EQ(found.size(), static_cast<size_t>(count));
    EXPECT_EQ(found.front().Vertex, p);
    for (const FanNeighbours::Neighbour& neighbour : found)
    {
      EXPECT_NEAR(neighbour.Match.Distance, exact[neighbour.Vertex], 1e-9);
      hits +=
        std::find(order.begin(), order.begin() + count, neighbour.Vertex) != order.begin() + count;
    }
    asked += count;
  }
  std::printf(
    "kd-tree (16 components, 4x candidates): %d of the %d exact nearest fans found\n", hits, asked);
  EXPECT_EQ(hits, asked); // exact by construction
  // A plane: every inner fan alike up to rotation, so the first candidates are few distinct fans;
  // the query still returns count fans, the exact nearest.
  {
    const TriangleMesh plane = test::TriangularGrid(1.0, 0.05);
    const StraightestGeodesics flat(plane.Vertices, plane.Faces);
    FanOptions small;
    small.Extent = 0.1;
    FanSet planeFans;
    ASSERT_TRUE(ComputeFans(
      flat, VertexNormals(plane.Vertices, plane.Faces), { geometry }, small, planeFans));
    const FanView planeView = ViewOf(planeFans);
    FanNeighbours planeTree;
    planeTree.Build(planeView, 8);
    const int centre = Nearest(plane.Vertices, Eigen::Vector3d::Zero());
    const std::vector<FanNeighbours::Neighbour> near = planeTree.Query(planeView, centre, 30);
    ASSERT_EQ(near.size(), 30u);
    Eigen::VectorXd exact, rotation;
    Eigen::VectorXi shift;
    CompareToAll(planeView, centre, exact, shift, rotation);
    std::vector<double> sorted(exact.data(), exact.data() + exact.size());
    std::sort(sorted.begin(), sorted.end());
    EXPECT_NEAR(near.back().Match.Distance, sorted[29], 1e-12);
  }
  EXPECT_THROW(tree.Build(view, 0), Error);
}

TEST(GeodesicFans, ExtentBeyondTheMeshIsMaskedNotInvented)
{
  // Spokes half the diagonal long on a small open sheet: most samples fall off it and are
  // masked; what remains compares, and the filter at its largest extent still succeeds.
  const TriangleMesh plane = test::TriangularGrid(0.5, 0.05);
  const StraightestGeodesics geodesics(plane.Vertices, plane.Faces);
  FanOptions options;
  options.Extent = 0.5 * PrincipalBoxDiagonal(plane.Vertices);
  FanSignal geometry;
  geometry.Geometry = true;
  FanSet fans;
  ASSERT_TRUE(ComputeFans(
    geodesics, VertexNormals(plane.Vertices, plane.Faces), { geometry }, options, fans));
  const double available = fans.Mask.cast<double>().mean();
  EXPECT_GT(available, 0.05);
  EXPECT_LT(available, 0.75); // measured 0.51: about half of every fan is off the sheet
  // Masked samples carry no value.
  for (Eigen::Index v = 0; v < fans.Mask.rows(); ++v)
  {
    for (Eigen::Index j = 0; j < fans.Mask.cols(); ++j)
    {
      if (!fans.Mask(v, j))
      {
        for (int c = 0; c < fans.Dimension; ++c)
        {
          ASSERT_EQ(fans.Values(v, j * fans.Dimension + c), 0.0f);
        }
      }
    }
  }
  std::vector<double> work;
  const FanMatch self = CompareFans(ViewOf(fans), 0, 0, work);
  EXPECT_EQ(self.Distance, 0.0);
  vtkNew<vtkGeodesicFans> filter;
  filter->SetInputData(test::ToPolyData(plane));
  filter->SetExtent(0.5);
  filter->Update();
  EXPECT_EQ(filter->GetErrorCode(), 0u);
}

TEST(GeodesicFans, CachedSurfaceFollowsTheGeometry)
{
  // The traced surface is cached on the points and cells: moving the points in place (and
  // saying so) must give new fans, changing only an attribute must not change them.
  TriangleMesh torus = test::Torus(24, 12, 1.0, 0.4);
  torus.Vertices.col(0) *= 1.3;
  vtkSmartPointer<vtkPolyData> mesh = test::ToPolyData(torus);
  vtkNew<vtkGeodesicFans> fans;
  fans->SetInputData(mesh);
  fans->SetNumberOfSpokes(6);
  fans->SetSamplesPerSpoke(3);
  fans->Update();
  vtkNew<vtkFloatArray> before;
  before->DeepCopy(fans->GetOutput()->GetPointData()->GetArray("FanValues"));
  vtkNew<vtkDoubleArray> colour;
  colour->SetName("Unused");
  colour->SetNumberOfTuples(mesh->GetNumberOfPoints());
  colour->Fill(1.0);
  mesh->GetPointData()->AddArray(colour);
  mesh->Modified();
  fans->Update();
  vtkDataArray* same = fans->GetOutput()->GetPointData()->GetArray("FanValues");
  double unchanged = 0.0;
  for (vtkIdType i = 0; i < before->GetNumberOfValues(); ++i)
  {
    unchanged = std::max(unchanged,
      std::abs(before->GetValue(i) -
        same->GetComponent(
          i / same->GetNumberOfComponents(), static_cast<int>(i % same->GetNumberOfComponents()))));
  }
  EXPECT_EQ(unchanged, 0.0);
  // Squash the torus in z in place: the geometry signal's normal components change.
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    double x[3];
    mesh->GetPoint(v, x);
    x[2] *= 0.5;
    mesh->GetPoints()->SetPoint(v, x);
  }
  mesh->GetPoints()->Modified();
  fans->Update();
  vtkDataArray* after = fans->GetOutput()->GetPointData()->GetArray("FanValues");
  double changed = 0.0;
  for (vtkIdType i = 0; i < before->GetNumberOfValues(); ++i)
  {
    changed = std::max(changed,
      std::abs(before->GetValue(i) -
        after->GetComponent(i / after->GetNumberOfComponents(),
          static_cast<int>(i % after->GetNumberOfComponents()))));
  }
  EXPECT_GT(changed, 1e-3);
}
