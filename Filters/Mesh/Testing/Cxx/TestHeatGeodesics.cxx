// SPDX-License-Identifier: GPL-3.0-or-later
// Heat-method geodesics against great-circle and Euclidean distances.
#include "selfsimHeatGeodesics.h"
#include "selfsimTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace selfsim;

namespace
{
int NearestVertex(const VertexMatrix& V, const Eigen::RowVector3d& p)
{
  Eigen::Index best;
  (V.rowwise() - p).rowwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}
} // namespace

TEST(HeatGeodesics, SphereWithinTwoPercentOfGreatCircle)
{
  const TriangleMesh sphere = test::Icosphere(5);
  HeatGeodesicSolver solver;
  ASSERT_TRUE(solver.Precompute(sphere.Vertices, sphere.Faces));
  const int source = 0;
  const Eigen::VectorXd d = solver.Compute({ source });
  const Eigen::RowVector3d s = sphere.Vertices.row(source);
  double worst = 0.0;
  int checked = 0;
  for (int v = 0; v < sphere.NumberOfVertices(); ++v)
  {
    const double exact = std::acos(std::max(-1.0, std::min(1.0, sphere.Vertices.row(v).dot(s))));
    // Away from the source: beyond 0.4 rad (about ten mean edge lengths). Closer in, the heat
    // method's smoothing of the source dominates (19% at one edge, 1.6% at ten; see
    // Documentation/Architecture.md).
    if (exact > 0.4)
    {
      worst = std::max(worst, std::abs(d[v] - exact) / exact);
      ++checked;
    }
  }
  EXPECT_GT(checked, 9000);
  std::printf("sphere: worst relative error beyond 0.4 rad %.4f\n", worst);
  EXPECT_LT(worst, 0.02);
  RecordProperty("WorstRelativeError", std::to_string(worst));
  EXPECT_NEAR(d[source], 0.0, 1e-12);
}

TEST(HeatGeodesics, PlaneWithinOnePercentOfEuclidean)
{
  // 2×2 plane, spacing 0.01 (46k vertices), boundary: Neumann and Dirichlet heat averaged.
  const TriangleMesh plane = test::TriangularGrid(2.0, 0.01);
  HeatGeodesicSolver solver;
  ASSERT_TRUE(solver.Precompute(plane.Vertices, plane.Faces));
  const int source = NearestVertex(plane.Vertices, Eigen::RowVector3d(0.0, 0.0, 0.0));
  const Eigen::VectorXd d = solver.Compute({ source });
  const Eigen::RowVector3d s = plane.Vertices.row(source);
  double worst = 0.0;
  for (int v = 0; v < plane.NumberOfVertices(); ++v)
  {
    const double exact = (plane.Vertices.row(v) - s).norm();
    if (exact > 0.3)
    {
      worst = std::max(worst, std::abs(d[v] - exact) / exact);
    }
  }
  std::printf("plane: worst relative error beyond 0.3 %.4f\n", worst);
  EXPECT_LT(worst, 0.01);
}

TEST(HeatGeodesics, SeveralSourcesGiveTheNearest)
{
  const TriangleMesh plane = test::TriangularGrid(2.0, 0.025);
  HeatGeodesicSolver solver;
  ASSERT_TRUE(solver.Precompute(plane.Vertices, plane.Faces));
  const int a = NearestVertex(plane.Vertices, Eigen::RowVector3d(-0.5, 0.0, 0.0));
  const int b = NearestVertex(plane.Vertices, Eigen::RowVector3d(0.5, 0.2, 0.0));
  const Eigen::VectorXd d = solver.Compute({ a, b });
  double worstAwayFromBisector = 0.0;
  // One solve for both: the smaller source value is shifted to 0, the other is close to it.
  EXPECT_EQ(std::min(d[a], d[b]), 0.0);
  EXPECT_LT(std::max(d[a], d[b]), 0.005);
  double worst = 0.0;
  for (int v = 0; v < plane.NumberOfVertices(); ++v)
  {
    const double da = (plane.Vertices.row(v) - plane.Vertices.row(a)).norm();
    const double db = (plane.Vertices.row(v) - plane.Vertices.row(b)).norm();
    const double exact = std::min(da, db);
    if (exact > 0.3)
    {
      worst = std::max(worst, std::abs(d[v] - exact) / exact);
      // Away from the bisector the rounded kink matters less, but the Poisson solve is global:
      // measured 2.5% here (one source alone: 1.6% on this mesh).
      if (std::abs(da - db) > 0.4)
      {
        worstAwayFromBisector = std::max(worstAwayFromBisector, std::abs(d[v] - exact) / exact);
      }
    }
  }
  // Measured: 3.4% next to the bisector, where the heat method rounds off the kink.
  EXPECT_LT(worst, 0.04);
  EXPECT_LT(worstAwayFromBisector, 0.03);
}

TEST(HeatGeodesics, FactorisationIsReusedAcrossQueries)
{
  const TriangleMesh sphere = test::Icosphere(3);
  HeatGeodesicSolver solver;
  ASSERT_TRUE(solver.Precompute(sphere.Vertices, sphere.Faces));
  const Eigen::VectorXd d1 = solver.Compute({ 5 });
  const Eigen::VectorXd d2 = solver.Compute({ 17 });
  const Eigen::VectorXd d1again = solver.Compute({ 5 });
  EXPECT_EQ(d1, d1again);
  EXPECT_NEAR(d2[17], 0.0, 1e-12);
  EXPECT_GT((d1 - d2).norm(), 1.0);
}

TEST(HeatGeodesics, ComponentsWithoutSourceAreInfinite)
{
  TriangleMesh a = test::Icosphere(2);
  const TriangleMesh b = test::Icosphere(2, 0.5);
  const int n = a.NumberOfVertices();
  TriangleMesh both;
  both.Vertices.resize(2 * n + 1, 3);
  both.Vertices << a.Vertices, (b.Vertices.rowwise() + Eigen::RowVector3d(5, 0, 0)),
    Eigen::RowVector3d(9, 9, 9); // plus an unreferenced point
  both.Faces.resize(2 * a.NumberOfFaces(), 3);
  both.Faces << a.Faces, (b.Faces.array() + n).matrix();
  HeatGeodesicSolver solver;
  ASSERT_TRUE(solver.Precompute(both.Vertices, both.Faces));
  const Eigen::VectorXd d = solver.Compute({ 0 });
  EXPECT_TRUE(d.head(n).allFinite());
  for (int v = n; v < 2 * n + 1; ++v)
  {
    EXPECT_TRUE(std::isinf(d[v]));
  }
  // A source in each component: both finite, each zero at its source.
  const Eigen::VectorXd d2 = solver.Compute({ 0, n + 3 });
  EXPECT_TRUE(d2.head(2 * n).allFinite());
  EXPECT_NEAR(d2[n + 3], 0.0, 1e-12);
}

TEST(HeatGeodesics, ScalesWithTheMesh)
{
  const TriangleMesh sphere = test::Icosphere(3);
  HeatGeodesicSolver unit, scaled;
  ASSERT_TRUE(unit.Precompute(sphere.Vertices, sphere.Faces));
  ASSERT_TRUE(scaled.Precompute(test::RigidMotion(sphere.Vertices, 4.0), sphere.Faces));
  const Eigen::VectorXd d1 = unit.Compute({ 3 });
  const Eigen::VectorXd d4 = scaled.Compute({ 3 });
  EXPECT_LT((d4 - 4.0 * d1).cwiseAbs().maxCoeff(), 1e-8 * d4.maxCoeff());
}
