// SPDX-License-Identifier: GPL-3.0-or-later
// The intrinsic Delaunay triangulation: nothing to flip on a Delaunay mesh (the operators are
// the extrinsic ones), and on a sheared grid of obtuse triangles every cotangent weight ≥ 0, the
// area kept, a flat gradient exact, and heat-method distances nearer the Euclidean ones.
#include "selfsimHeatGeodesics.h"
#include "selfsimIntrinsicDelaunay.h"
#include "selfsimMeshOperators.h"
#include "selfsimTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace selfsim;

namespace
{
/// A sheared grid in the plane z = 0: rows of points j·(shear, dy) + i·(dx, 0), every cell cut
/// along its long diagonal, so both triangles are obtuse and the diagonal is not Delaunay.
TriangleMesh ShearedGrid(int columns, int rows, double dx, double dy, double shear)
{
  TriangleMesh mesh;
  mesh.Vertices.resize((columns + 1) * (rows + 1), 3);
  for (int j = 0; j <= rows; ++j)
  {
    for (int i = 0; i <= columns; ++i)
    {
      mesh.Vertices.row(j * (columns + 1) + i) << i * dx + j * shear, j * dy, 0.0;
    }
  }
  mesh.Faces.resize(2 * columns * rows, 3);
  int f = 0;
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      const int a = j * (columns + 1) + i, b = a + 1, c = a + columns + 1, d = c + 1;
      // a = (0,0), b = (dx,0), c = (s,dy), d = (dx+s,dy): the long diagonal is a–d.
      mesh.Faces.row(f++) << a, b, d;
      mesh.Faces.row(f++) << a, d, c;
    }
  }
  return mesh;
}

double SmallestOffDiagonal(const SparseMatrix& L)
{
  double smallest = 0.0;
  for (int k = 0; k < L.outerSize(); ++k)
  {
    for (SparseMatrix::InnerIterator it(L, k); it; ++it)
    {
      if (it.row() != it.col())
      {
        smallest = std::min(smallest, it.value());
      }
    }
  }
  return smallest;
}
} // namespace

TEST(IntrinsicDelaunay, DelaunayMeshIsKept)
{
  const TriangleMesh sphere = test::Icosphere(3);
  const IntrinsicTriangulation triangulation = IntrinsicDelaunay(sphere.Vertices, sphere.Faces);
  EXPECT_EQ(triangulation.Flips, 0);
  const SparseMatrix difference =
    IntrinsicCotangentLaplacian(triangulation, sphere.NumberOfVertices()) -
    CotangentLaplacian(sphere.Vertices, sphere.Faces);
  EXPECT_LT(Eigen::MatrixXd(difference).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((IntrinsicFaceAreas(triangulation) - FaceAreas(sphere.Vertices, sphere.Faces))
              .cwiseAbs()
              .maxCoeff(),
    1e-14);
}

TEST(IntrinsicDelaunay, ObtuseGridBecomesDelaunay)
{
  const TriangleMesh grid = ShearedGrid(40, 40, 0.05, 0.02, 0.045);
  const int n = grid.NumberOfVertices();
  const SparseMatrix extrinsic = CotangentLaplacian(grid.Vertices, grid.Faces);
  ASSERT_LT(SmallestOffDiagonal(extrinsic), -0.1); // the input's weights: strongly negative
  const IntrinsicTriangulation triangulation = IntrinsicDelaunay(grid.Vertices, grid.Faces);
  EXPECT_GT(triangulation.Flips, 40 * 40 / 2);
  EXPECT_GE(SmallestOffDiagonal(IntrinsicCotangentLaplacian(triangulation, n)), -1e-10);
  const Eigen::VectorXd areas = IntrinsicFaceAreas(triangulation);
  EXPECT_NEAR(areas.sum(), FaceAreas(grid.Vertices, grid.Faces).sum(), 1e-12);
  EXPECT_GT(areas.minCoeff(), 0.0);
  // Flat: u = x and u = y have orthogonal unit gradients on every intrinsic face (in its own
  // layout), which a layout that is not isometric would not give.
  const SparseMatrix G = IntrinsicGradient(triangulation, n);
  const Eigen::VectorXd gx = G * grid.Vertices.col(0), gy = G * grid.Vertices.col(1);
  const Eigen::Index faces = triangulation.Faces.rows();
  double worst = 0.0;
  for (Eigen::Index f = 0; f < faces; ++f)
  {
    worst = std::max(worst, std::abs(std::hypot(gx[f], gx[f + faces]) - 1.0));
    worst = std::max(worst, std::abs(std::hypot(gy[f], gy[f + faces]) - 1.0));
    worst = std::max(worst, std::abs(gx[f] * gy[f] + gx[f + faces] * gy[f + faces]));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_TRUE(triangulation.Delaunay);
  // Every intrinsic edge is no longer than the straight segment between its ends could be: in
  // the plane, an intrinsic edge is that segment.
  double lengthError = 0.0;
  for (Eigen::Index f = 0; f < faces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double chord = (grid.Vertices.row(triangulation.Faces(f, (c + 1) % 3)) -
        grid.Vertices.row(triangulation.Faces(f, (c + 2) % 3)))
                             .norm();
      lengthError = std::max(lengthError, std::abs(triangulation.Lengths(f, c) - chord));
    }
  }
  EXPECT_LT(lengthError, 1e-12);

  // Heat distances from the middle against Euclidean distances, beyond ten spacings.
  const int source = 20 * 41 + 20;
  double worstExtrinsic = 0.0, worstIntrinsic = 0.0;
  for (const bool intrinsic : { false, true })
  {
    HeatGeodesicSolver solver;
    ASSERT_TRUE(solver.Precompute(grid.Vertices, grid.Faces, 1.0, intrinsic));
    const Eigen::VectorXd d = solver.Compute({ source });
    double& error = intrinsic ? worstIntrinsic : worstExtrinsic;
    for (int v = 0; v < n; ++v)
    {
      const double exact = (grid.Vertices.row(v) - grid.Vertices.row(source)).norm();
      if (exact > 0.2)
      {
        error = std::max(error, std::abs(d[v] - exact) / exact);
      }
    }
  }
  std::printf("sheared grid: worst relative heat error beyond 0.2: extrinsic %.4f, intrinsic "
              "Delaunay %.4f (%d flips)\n",
    worstExtrinsic, worstIntrinsic, triangulation.Flips);
  EXPECT_LT(worstIntrinsic, 0.1); // measured 0.032 (extrinsic: 0.94)
  EXPECT_LT(worstIntrinsic, worstExtrinsic);
}

TEST(IntrinsicDelaunay, StrayPointsAndBoundariesKeepTheHeatMethodWorking)
{
  // An unreferenced point, and an open sheared grid (its boundary edges are never flipped): the
  // intrinsic operators still store every diagonal entry, so the factorisations succeed and the
  // stray point is unreachable.
  TriangleMesh grid = ShearedGrid(10, 10, 0.05, 0.02, 0.045);
  const int n = grid.NumberOfVertices();
  grid.Vertices.conservativeResize(n + 1, 3);
  grid.Vertices.row(n) << 5.0, 5.0, 5.0;
  HeatGeodesicSolver solver;
  ASSERT_TRUE(solver.Precompute(grid.Vertices, grid.Faces, 1.0, true));
  const Eigen::VectorXd d = solver.Compute({ 0 });
  EXPECT_EQ(d[0], 0.0);
  EXPECT_TRUE(std::isinf(d[n]));
  EXPECT_TRUE(d.head(n).allFinite());
  const SparseMatrix L =
    IntrinsicCotangentLaplacian(IntrinsicDelaunay(grid.Vertices, grid.Faces), n + 1);
  for (int v = 0; v <= n; ++v)
  {
    bool stored = false;
    for (SparseMatrix::InnerIterator it(L, v); it; ++it)
    {
      stored = stored || it.row() == v;
    }
    EXPECT_TRUE(stored) << v;
  }
}
