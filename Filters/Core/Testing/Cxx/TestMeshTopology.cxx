// SPDX-License-Identifier: GPL-3.0-or-later
// Edge topology, boundary loops, components, non-manifold vertices, orientation.
#include "selfsimMeshTopology.h"
#include "selfsimMeshValidation.h"
#include "selfsimTestMeshes.h"

#include <gtest/gtest.h>

using namespace selfsim;

TEST(MeshTopology, TetrahedronEdgesAndAdjacency)
{
  FaceMatrix F(4, 3);
  F << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2;
  const EdgeTopology topology = ComputeEdgeTopology(F);
  EXPECT_EQ(topology.NumberOfEdges(), 6);
  for (int e = 0; e < 6; ++e)
  {
    EXPECT_EQ(topology.EdgeFaceCount(e), 2);
    EXPECT_LT(topology.Edges(e, 0), topology.Edges(e, 1));
  }
  for (int f = 0; f < 4; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int g = topology.FaceAdjacency(f, c);
      ASSERT_GE(g, 0);
      EXPECT_NE(g, f);
      // The edge opposite corner c is shared with g.
      const int e = topology.FaceEdges(f, c);
      const int a = topology.Edges(e, 0), b = topology.Edges(e, 1);
      EXPECT_TRUE((F(f, (c + 1) % 3) == a && F(f, (c + 2) % 3) == b) ||
        (F(f, (c + 1) % 3) == b && F(f, (c + 2) % 3) == a));
    }
  }
  EXPECT_EQ(CountInconsistentlyOrientedEdges(F, topology), 0);
}

TEST(MeshTopology, GridBoundaryLoop)
{
  const TriangleMesh grid = test::Grid(5);
  const EdgeTopology topology = ComputeEdgeTopology(grid.Faces);
  const auto loops = BoundaryLoops(grid.Faces, topology);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 20u);
  EXPECT_EQ(BoundaryVertexMask(grid.Faces, topology, grid.NumberOfVertices()).sum(), 20);
  // Consecutive loop vertices share a boundary edge.
  for (size_t i = 0; i < loops[0].size(); ++i)
  {
    const int a = loops[0][i], b = loops[0][(i + 1) % loops[0].size()];
    EXPECT_NEAR((grid.Vertices.row(a) - grid.Vertices.row(b)).norm(), 0.2, 1e-12);
  }
  const TriangleMesh tube = test::Cylinder(12, 4, 1.0, 1.0);
  EXPECT_EQ(BoundaryLoops(tube.Faces, ComputeEdgeTopology(tube.Faces)).size(), 2u);
}

TEST(MeshTopology, ComponentsAndBowtie)
{
  // Two triangles touching at vertex 2 (a bowtie), plus a separate triangle.
  FaceMatrix F(3, 3);
  F << 0, 1, 2, 2, 3, 4, 5, 6, 7;
  Eigen::VectorXi faceComponent;
  EXPECT_EQ(ConnectedComponents(F, 8, faceComponent), 2);
  EXPECT_EQ(faceComponent[0], faceComponent[1]);
  EXPECT_NE(faceComponent[0], faceComponent[2]);
  const auto nonManifold = NonManifoldVertices(F, ComputeEdgeTopology(F), 8);
  ASSERT_EQ(nonManifold.size(), 1u);
  EXPECT_EQ(nonManifold[0], 2);
}

TEST(MeshTopology, EdgeWithThreeFaces)
{
  FaceMatrix F(3, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  const EdgeTopology topology = ComputeEdgeTopology(F);
  int nonManifoldEdges = 0;
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    nonManifoldEdges += topology.EdgeFaceCount(e) > 2 ? 1 : 0;
  }
  EXPECT_EQ(nonManifoldEdges, 1);
  EXPECT_EQ(NonManifoldVertices(F, topology, 5).size(), 2u);
}

TEST(MeshTopology, OrientationRepairTurnsSphereOutward)
{
  const TriangleMesh sphere = test::Icosphere(2);
  // Reverse every face: consistent but inward.
  FaceMatrix inward = sphere.Faces;
  inward.col(1).swap(inward.col(2));
  FaceMatrix oriented;
  OrientationResult result =
    OrientFaces(sphere.Vertices, inward, ComputeEdgeTopology(inward), oriented);
  EXPECT_EQ(result.NumberOfPatchesTurnedOutward, 1);
  EXPECT_EQ(result.NumberOfFlippedFaces, sphere.NumberOfFaces());
  EXPECT_EQ(oriented, sphere.Faces);

  // Flip every third face: inconsistent; the repair restores the original.
  FaceMatrix scrambled = sphere.Faces;
  for (int f = 0; f < scrambled.rows(); f += 3)
  {
    std::swap(scrambled(f, 1), scrambled(f, 2));
  }
  EXPECT_GT(CountInconsistentlyOrientedEdges(scrambled, ComputeEdgeTopology(scrambled)), 0);
  result = OrientFaces(sphere.Vertices, scrambled, ComputeEdgeTopology(scrambled), oriented);
  EXPECT_EQ(result.NumberOfNonOrientablePatches, 0);
  EXPECT_EQ(oriented, sphere.Faces);
}

TEST(MeshTopology, MoebiusStripIsNonOrientable)
{
  const int n = 12;
  VertexMatrix V(2 * n, 3);
  for (int i = 0; i < n; ++i)
  {
    const double u = 2.0 * M_PI * i / n;
    for (int s = 0; s < 2; ++s)
    {
      const double w = s == 0 ? -0.3 : 0.3;
      V.row(2 * i + s) << (1 + w * std::cos(u / 2)) * std::cos(u),
        (1 + w * std::cos(u / 2)) * std::sin(u), w * std::sin(u / 2);
    }
  }
  FaceMatrix F(2 * n, 3);
  for (int i = 0; i < n; ++i)
  {
    const int a = 2 * i, b = 2 * i + 1;
    // The last strip joins with a half twist.
    const int c = i + 1 < n ? 2 * (i + 1) : 1, d = i + 1 < n ? 2 * (i + 1) + 1 : 0;
    F.row(2 * i) << a, c, b;
    F.row(2 * i + 1) << b, c, d;
  }
  FaceMatrix oriented;
  const OrientationResult result = OrientFaces(V, F, ComputeEdgeTopology(F), oriented);
  EXPECT_EQ(result.NumberOfNonOrientablePatches, 1);
  const ValidationReport report = ValidateMesh(V, F);
  EXPECT_EQ(report.Genus, -1);
  EXPECT_EQ(report.NumberOfBoundaryLoops, 1);
}

TEST(MeshTopology, VertexFaceIncidence)
{
  const TriangleMesh sphere = test::Icosphere(1);
  const VertexFaceIncidence incidence =
    ComputeVertexFaceIncidence(sphere.Faces, sphere.NumberOfVertices());
  EXPECT_EQ(incidence.Offsets[sphere.NumberOfVertices()], 3 * sphere.NumberOfFaces());
  for (int v = 0; v < sphere.NumberOfVertices(); ++v)
  {
    for (int k = incidence.Offsets[v]; k < incidence.Offsets[v + 1]; ++k)
    {
      const int corner = incidence.FaceCorners[k];
      EXPECT_EQ(sphere.Faces(corner / 3, corner % 3), v);
    }
  }
}
