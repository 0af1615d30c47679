// SPDX-License-Identifier: GPL-3.0-or-later
// SelfSim::Core's shared pieces: the dual graph and its Dijkstra, surface points, the label
// history, the geometry key, the multi-scale names and grid segments, the error type.
#include "selfsimDualGraph.h"
#include "selfsimError.h"
#include "selfsimFiles.h"
#include "selfsimGeometryKey.h"
#include "selfsimLabelHistory.h"
#include "selfsimLabels.h"
#include "selfsimMeshTopology.h"
#include "selfsimMultiScaleSignature.h"
#include "selfsimSurfacePoint.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace selfsim;

namespace
{
/// A regular octahedron: 6 vertices, 8 faces, every face adjacent to 3.
void Octahedron(VertexMatrix& V, FaceMatrix& F)
{
  V.resize(6, 3);
  V << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  F.resize(8, 3);
  F << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
}

Eigen::MatrixXd Centroids(const VertexMatrix& V, const FaceMatrix& F)
{
  Eigen::MatrixXd centroids(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    centroids.row(f) = (V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))) / 3.0;
  }
  return centroids;
}
} // namespace

TEST(DualGraph, OctahedronAdjacencyAndGrouping)
{
  VertexMatrix V;
  FaceMatrix F;
  Octahedron(V, F);
  const EdgeTopology topology = ComputeEdgeTopology(F);
  const DualGraph graph = BuildDualGraph(topology, Eigen::VectorXi(), 8);
  EXPECT_EQ(graph.NumberOfNodes, 8);
  EXPECT_EQ(graph.Edges.rows(), 12); // one row per edge: every edge has two faces
  for (int f = 0; f < 8; ++f)
  {
    EXPECT_EQ(graph.Offsets[f + 1] - graph.Offsets[f], 3) << f;
  }
  for (Eigen::Index r = 0; r < graph.Edges.rows(); ++r)
  {
    EXPECT_LT(graph.Edges(r, 0), graph.Edges(r, 1));
    const int e = graph.MeshEdges[r];
    EXPECT_EQ(topology.EdgeFaceCount(e), 2);
  }
  // Two groups (upper and lower faces): only the 4 equator edges join them.
  Eigen::VectorXi group(8);
  group << 0, 0, 0, 0, 1, 1, 1, 1;
  const DualGraph grouped = BuildDualGraph(topology, group, 2);
  EXPECT_EQ(grouped.Edges.rows(), 4);
  Eigen::VectorXi component;
  EXPECT_EQ(ConnectedNodes(graph, { 1, 1, 1, 0, 0, 0, 0, 0 }, component), 1);
  EXPECT_EQ(ConnectedNodes(graph, { 1, 0, 1, 0, 0, 0, 0, 0 }, component), 2);
  EXPECT_EQ(component[1], -1);
}

TEST(DualGraph, DijkstraRadiusTargetPathAndReuse)
{
  VertexMatrix V;
  FaceMatrix F;
  Octahedron(V, F);
  const DualGraph graph = BuildDualGraph(ComputeEdgeTopology(F), Eigen::VectorXi(), 8);
  const std::vector<double> lengths = CentroidLengths(graph, Centroids(V, F));
  const double step = lengths[0]; // all centroid steps are equal on the octahedron
  for (double length : lengths)
  {
    EXPECT_NEAR(length, step, 1e-12);
  }
  GraphDijkstra search;
  search.Run(graph, lengths, { { 0, 0.0 } });
  EXPECT_EQ(search.Settled().size(), 8u);
  EXPECT_NEAR(search.Distance(6), 3.0 * step, 1e-12); // face 6 is opposite face 0
  const std::vector<int> path = search.PathTo(6);
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path.front(), 0);
  EXPECT_EQ(path.back(), 6);
  // A radius: the start and its three neighbours only; a reused object forgets the last run.
  search.Run(graph, lengths, { { 0, 0.0 } }, 1.5 * step);
  EXPECT_EQ(search.Settled().size(), 4u);
  EXPECT_EQ(search.Distance(6), GraphDijkstra::Infinity);
  EXPECT_TRUE(search.PathTo(6).empty());
  // A target stops the search when it is settled; a starting distance counts.
  search.Run(graph, lengths, { { 0, 2.0 } }, GraphDijkstra::Infinity, 1);
  EXPECT_EQ(search.Settled().back(), 1);
  EXPECT_NEAR(search.Distance(1), 2.0 + step, 1e-12);
  // Uncrossable entries (+∞) and a length callback agree with the vector.
  std::vector<double> blocked = lengths;
  for (int k = graph.Offsets[0]; k < graph.Offsets[1]; ++k)
  {
    blocked[static_cast<size_t>(k)] = GraphDijkstra::Infinity;
  }
  search.Run(graph, blocked, { { 0, 0.0 } });
  EXPECT_EQ(search.Settled().size(), 1u);
  search.Run(
    graph, [&](int, int k, int) { return lengths[static_cast<size_t>(k)]; }, { { 0, 0.0 } });
  EXPECT_NEAR(search.Distance(6), 3.0 * step, 1e-12);
}

TEST(SurfacePoint, CornersEdgesInterpolationAndChecks)
{
  VertexMatrix V;
  FaceMatrix F;
  Octahedron(V, F);
  const SurfacePoint corner = SurfacePoint::AtCorner(0, 2);
  EXPECT_TRUE(SurfacePosition(V, F, corner).isApprox(Eigen::Vector3d(0, 0, 1)));
  // The edge opposite corner 2: weight 0.25 at corner 0 (vertex 0), 0.75 at corner 1 (vertex 2).
  const SurfacePoint edge = SurfacePoint::OnEdge(0, 2, 0.25);
  EXPECT_TRUE(SurfacePosition(V, F, edge)
                .isApprox(0.25 * V.row(0).transpose() + 0.75 * V.row(2).transpose()));
  Eigen::VectorXd height = V.col(2);
  EXPECT_NEAR(InterpolateAt(F, height, SurfacePoint::FromUV(0, 0.2, 0.3)), 0.3, 1e-15);
  EXPECT_EQ(CheckSurfacePoint(F, corner), "");
  EXPECT_NE(CheckSurfacePoint(F, SurfacePoint::AtCorner(9, 0)), "");
  SurfacePoint outside = corner;
  outside.Barycentric = Eigen::Vector3d(1.5, -0.5, 0.0);
  EXPECT_NE(CheckSurfacePoint(F, outside), "");
  // The closest point of a triangle: inside, on an edge, at a corner.
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(ClosestBarycentric(Eigen::Vector3d(0.2, 0.2, 5), a, b, c)
                .isApprox(Eigen::Vector3d(0.6, 0.2, 0.2)));
  EXPECT_TRUE(ClosestBarycentric(Eigen::Vector3d(0.5, -1, 0), a, b, c)
                .isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
  EXPECT_TRUE(
    ClosestBarycentric(Eigen::Vector3d(-1, -1, 0), a, b, c).isApprox(Eigen::Vector3d(1, 0, 0)));
}

TEST(LabelHistory, StepsUndoAndLimits)
{
  LabelHistory history(2);
  history.Begin();
  history.Record(5, 0.0);
  history.Record(5, 1.0); // only the first value before the step counts
  history.Record(3, 2.0);
  EXPECT_EQ(history.End(), 2);
  history.Begin();
  EXPECT_EQ(history.End(), 0); // nothing changed: no step
  EXPECT_EQ(history.NumberOfSteps(), 1);
  const std::vector<LabelHistory::Change> undo = history.Undo();
  ASSERT_EQ(undo.size(), 2u);
  EXPECT_EQ(undo[0], LabelHistory::Change(3, 2.0)); // in cell order
  EXPECT_EQ(undo[1], LabelHistory::Change(5, 0.0));
  EXPECT_TRUE(history.Undo().empty());
  for (int step = 0; step < 3; ++step)
  {
    history.Begin();
    history.Record(step, 0.0);
    history.End();
  }
  EXPECT_EQ(history.NumberOfSteps(), 2); // the oldest is forgotten
  EXPECT_EQ(history.Undo().front().first, 2);
  history.SetMaximumSteps(0);
  EXPECT_EQ(history.NumberOfSteps(), 0);
  // With no undo kept, the last step is still there to hand on (the brush under a session).
  history.Begin();
  history.Record(9, 1.0);
  history.Record(4, 2.0);
  EXPECT_EQ(history.CellsInStep(), 2);
  EXPECT_EQ(history.End(), 2);
  EXPECT_EQ(history.NumberOfSteps(), 0);
  ASSERT_EQ(history.LastStep().size(), 2u);
  EXPECT_EQ(history.LastStep()[0], LabelHistory::Change(4, 2.0));
  EXPECT_EQ(history.CellsInStep(), 2);
}

TEST(Conventions, LabelsKeysNamesAndErrors)
{
  EXPECT_EQ(LabelFromValue(0.0), Unlabeled);
  EXPECT_EQ(LabelFromValue(2.0), DissimilarLabel);
  EXPECT_EQ(LabelFromValue(0.5), -1);
  EXPECT_EQ(LabelFromValue(std::nan("")), -1);
  GeometryKey a, b;
  EXPECT_TRUE(a.IsEmpty());
  b.Time = 7;
  EXPECT_NE(a, b);
  a.Time = 7;
  EXPECT_EQ(a, b);
  EXPECT_EQ(ScalesArrayName("SSDS"), "SSDSScales");
  EXPECT_EQ(ScaleKindArrayName("HKS"), "HKSScaleKind");
  EXPECT_EQ(AtSimilarityScaleArrayName("SSDS"), "SSDSAtSimilarityScale");
  ScaleKind kind = ScaleKind::Linear;
  ASSERT_TRUE(ParseScaleKind("log-length", kind));
  EXPECT_EQ(ScaleKindName(kind), "log-length");
  EXPECT_FALSE(ParseScaleKind("cubic", kind));
  int j = -1;
  double weight = -1.0;
  const Eigen::Vector3d grid(0.0, 1.0, 3.0);
  GridSegment(grid, 2.0, j, weight);
  EXPECT_EQ(j, 1);
  EXPECT_DOUBLE_EQ(weight, 0.5);
  GridSegment(grid, 9.0, j, weight); // clamped
  EXPECT_EQ(j, 1);
  EXPECT_DOUBLE_EQ(weight, 1.0);
  Eigen::VectorXd out;
  EXPECT_NE(ScaleGrid(ScaleKind::Log, Eigen::Vector2d(-1.0, 1.0), out), "");
  MultiScaleSignature signature;
  EXPECT_THROW(
    signature.Set("S", Eigen::MatrixXd::Ones(3, 1), Eigen::VectorXd::Ones(1), ScaleKind::Linear),
    Error);
  try
  {
    signature.Set("S", Eigen::MatrixXd::Ones(3, 2), Eigen::Vector2d(1.0, 2.0), ScaleKind::Linear);
    FAIL() << "a constant signature was accepted";
  }
  catch (const Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("constant"), std::string::npos);
  }
}

TEST(Files, Utf8Validation)
{
  EXPECT_TRUE(selfsim::IsValidUtf8(""));
  EXPECT_TRUE(selfsim::IsValidUtf8("arm"));
  EXPECT_TRUE(selfsim::IsValidUtf8("Temp\xC3\xA9rature")); // é
  EXPECT_TRUE(selfsim::IsValidUtf8("\xE2\x82\xAC"));       // €
  EXPECT_TRUE(selfsim::IsValidUtf8("\xF0\x9F\xA6\xB4"));   // U+1F9B4, a bone
  EXPECT_FALSE(selfsim::IsValidUtf8("Temp\xE9rature"));    // Latin-1 é
  EXPECT_FALSE(selfsim::IsValidUtf8("\x80"));              // a lone continuation byte
  EXPECT_FALSE(selfsim::IsValidUtf8("\xC0\xAF"));          // overlong '/'
  EXPECT_FALSE(selfsim::IsValidUtf8("\xE0\x80\xAF"));      // overlong, three bytes
  EXPECT_FALSE(selfsim::IsValidUtf8("\xED\xA0\x80"));      // a UTF-16 surrogate
  EXPECT_FALSE(selfsim::IsValidUtf8("\xF4\x90\x80\x80"));  // beyond U+10FFFF
  EXPECT_FALSE(selfsim::IsValidUtf8("\xE2\x82"));          // cut short
}
