// SPDX-License-Identifier: GPL-3.0-or-later
// The segmentation kernels (Algorithms.md §6): capacities on hand-built hinges, the cut and the
// components on a path, the maxflow's errors, the terminal links of one map and the overlap rule
// between maps.
#include "selfsimError.h"
#include "selfsimMinCut.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimSegmentFamilies.h"
#include "selfsimTestMeshes.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace
{
constexpr double Pi = 3.141592653589793;

/// Two triangles (a, b, c) and (b, a, d) about the edge a = (0,0,0), b = (1,0,0), with d
/// rotated by the given bend out of the plane (positive: folds down, a convex crease).
vtkSmartPointer<vtkPolyData> Hinge(double bend)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0.5, 1, 0);
  points->InsertNextPoint(0.5, -std::cos(bend), -std::sin(bend));
  vtkNew<vtkCellArray> polys;
  const vtkIdType t0[3] = { 0, 1, 2 }, t1[3] = { 1, 0, 3 };
  polys->InsertNextCell(3, t0);
  polys->InsertNextCell(3, t1);
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

selfsim::CutGraph GraphOf(const selfsim::TriangleMesh& mesh, double eta = 1.0, double gamma = 1.0)
{
  Eigen::VectorXi faceNode(mesh.NumberOfFaces());
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    faceNode[f] = f;
  }
  selfsim::DualGraphOptions options;
  options.DihedralWeight = eta;
  options.LengthWeight = gamma;
  return selfsim::BuildCutGraph(mesh.Vertices, mesh.Faces, selfsim::ComputeEdgeTopology(mesh.Faces),
    faceNode, mesh.NumberOfFaces(), options);
}
} // namespace

// The interior dihedral convention: π flat, below π convex, above π concave.
TEST(MinCut, DihedralConvention)
{
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0.5, 1, 0);
  for (double bend : { 0.0, 0.3, 1.0, 2.0, -0.3, -1.0, -2.0 })
  {
    const Eigen::Vector3d d(0.5, -std::cos(bend), -std::sin(bend));
    EXPECT_NEAR(selfsim::InteriorDihedralAngle(a, b, c, d), Pi - bend, 1e-12) << bend;
  }
  // A cube's edges are convex right angles, whichever face comes first.
  const Eigen::Vector3d top(0.5, 0.5, 0), side(0.5, 0, -0.5);
  EXPECT_NEAR(selfsim::InteriorDihedralAngle(a, b, top, side), 0.5 * Pi, 1e-12);
  EXPECT_NEAR(selfsim::InteriorDihedralAngle(b, a, side, top), 0.5 * Pi, 1e-12);
  // Degenerate triangles count as flat.
  EXPECT_NEAR(selfsim::InteriorDihedralAngle(a, b, Eigen::Vector3d(2, 0, 0), side), Pi, 0.0);
}

// e = η(2π − θ)/(2π) + γ d/d̄ on two triangles: one interior edge of length 1, d̄ the mean of
// all five edges.
TEST(MinCut, TwoTriangleCapacities)
{
  for (double bend : { 0.0, 0.5 * Pi, -0.5 * Pi })
  {
    selfsim::TriangleMesh mesh;
    ASSERT_EQ(selfsim::PolyDataToTriangleMesh(Hinge(bend), false, mesh).Status,
      selfsim::ConversionStatus::Ok);
    const selfsim::CutGraph graph = GraphOf(mesh, 2.0, 0.5);
    ASSERT_EQ(graph.Edges.rows(), 1);
    EXPECT_EQ(graph.Edges(0, 0), 0);
    EXPECT_EQ(graph.Edges(0, 1), 1);
    const double side = std::sqrt(1.25);
    const double mean = (1.0 + 4.0 * side) / 5.0;
    EXPECT_NEAR(graph.MeanEdgeLength, mean, 1e-12);
    const double theta = Pi - bend;
    EXPECT_NEAR(graph.Capacities[0], 2.0 * (2 * Pi - theta) / (2 * Pi) + 0.5 * 1.0 / mean, 1e-12)
      << bend;
  }
  // Flat: 1/2 + d/d̄; a convex right angle costs more than flat, a concave one less.
  selfsim::TriangleMesh flat, convex, concave;
  selfsim::PolyDataToTriangleMesh(Hinge(0.0), false, flat);
  selfsim::PolyDataToTriangleMesh(Hinge(0.5 * Pi), false, convex);
  selfsim::PolyDataToTriangleMesh(Hinge(-0.5 * Pi), false, concave);
  const double e0 = GraphOf(flat).Capacities[0], e1 = GraphOf(convex).Capacities[0],
               e2 = GraphOf(concave).Capacities[0];
  EXPECT_NEAR(e1 - e0, 0.25, 1e-12);
  EXPECT_NEAR(e0 - e2, 0.25, 1e-12);
}

// Four triangles around an apex over a unit square: four interior edges, each convex when
// the apex is raised and concave when it is lowered, by the same angle.
TEST(MinCut, FourTriangleCapacities)
{
  for (double height : { 0.5, -0.5, 0.0 })
  {
    selfsim::TriangleMesh mesh;
    mesh.Vertices.resize(5, 3);
    mesh.Vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.5, height;
    mesh.Faces.resize(4, 3);
    mesh.Faces << 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4;
    const selfsim::CutGraph graph = GraphOf(mesh);
    ASSERT_EQ(graph.Edges.rows(), 4);
    // The dihedral at an apex edge, from the two face normals.
    const Eigen::Vector3d apex(0.5, 0.5, height);
    const Eigen::Vector3d n0 =
      (Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(0, 0, 0)).cross(apex).normalized();
    const Eigen::Vector3d n1 = (Eigen::Vector3d(1, 1, 0) - Eigen::Vector3d(1, 0, 0))
                                 .cross(apex - Eigen::Vector3d(1, 0, 0))
                                 .normalized();
    const double bend = std::acos(std::clamp(n0.dot(n1), -1.0, 1.0));
    const double theta = height > 0 ? Pi - bend : Pi + bend;
    const double slant = std::sqrt(0.5 + height * height);
    const double mean = (4.0 + 4.0 * slant) / 8.0;
    for (int e = 0; e < 4; ++e)
    {
      EXPECT_NEAR(graph.Capacities[e], (2 * Pi - theta) / (2 * Pi) + slant / mean, 1e-12) << height;
    }
    // Every face has two neighbours.
    for (int f = 0; f < 4; ++f)
    {
      EXPECT_EQ(
        graph.Offsets[static_cast<size_t>(f) + 1] - graph.Offsets[static_cast<size_t>(f)], 2);
    }
  }
}

// The cut and the components on a path of four nodes: source at one end, sink at the other,
// the cheapest edge is cut; the soft sink links move the cut; components are numbered in
// node order.
TEST(MinCut, CutAndComponents)
{
  selfsim::CutGraph graph;
  graph.NumberOfNodes = 5;
  graph.Edges.resize(3, 2);
  graph.Edges << 0, 1, 1, 2, 2, 3; // node 4 is isolated
  graph.Capacities.resize(3);
  graph.Capacities << 3.0, 1.0, 2.0;
  graph.Offsets = { 0, 1, 3, 5, 6, 6 };
  graph.Neighbours = { 1, 0, 2, 1, 3, 2 };
  using selfsim::TerminalLink;
  std::vector<TerminalLink> terminal = { TerminalLink::Source, TerminalLink::None,
    TerminalLink::None, TerminalLink::Sink, TerminalLink::None };
  std::vector<unsigned char> side;
  EXPECT_DOUBLE_EQ(
    selfsim::MinimumCut(graph, terminal, Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(5), side),
    1.0);
  EXPECT_EQ(side, (std::vector<unsigned char>{ 1, 1, 0, 0, 0 })); // the free node 4: sink side
  // Without the sink at node 3, a soft link of 0.5 on node 1 leaves 1 and 2 to the source...
  terminal[3] = TerminalLink::None;
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(5);
  weights[1] = 0.5;
  EXPECT_DOUBLE_EQ(
    selfsim::MinimumCut(graph, terminal, Eigen::VectorXd::Zero(5), weights, side), 0.5);
  EXPECT_EQ(side, (std::vector<unsigned char>{ 1, 1, 1, 1, 0 }));
  // ... and one of 4 on node 1 cuts it off (at the cheaper of the edges around it).
  weights[1] = 4.0;
  EXPECT_DOUBLE_EQ(
    selfsim::MinimumCut(graph, terminal, Eigen::VectorXd::Zero(5), weights, side), 3.0);
  EXPECT_EQ(side, (std::vector<unsigned char>{ 1, 0, 0, 0, 0 }));
  Eigen::VectorXi segment;
  EXPECT_EQ(selfsim::ConnectedNodes(graph, { 1, 0, 1, 1, 1 }, segment), 3);
  EXPECT_EQ(segment, (Eigen::VectorXi(5) << 0, -1, 1, 1, 2).finished());
}

// The library's error callback throws instead of letting it call exit(1); sizes beyond its
// int counters are refused before it is called.
TEST(MinCut, MaxflowErrorsThrow)
{
  EXPECT_THROW(selfsim::ReserveMaxflowGraph(10, 2'000'000'000LL), selfsim::Error);
  EXPECT_THROW(selfsim::ReserveMaxflowGraph(-1, 1), selfsim::Error);
#if !defined(__SANITIZE_ADDRESS__)
  // About 100 GB of nodes: malloc fails, the callback throws.
  EXPECT_THROW(selfsim::ReserveMaxflowGraph(2'000'000'000LL, 1'000'000'000LL), selfsim::Error);
#endif
  EXPECT_NO_THROW(selfsim::ReserveMaxflowGraph(100, 100));
}

// The terminal-link policy of one map: labels win, similar cells hard (or soft with a weight),
// the rest soft to the sink by their score relative to the median.
TEST(SegmentFamilies, TerminalLinks)
{
  using selfsim::TerminalLink;
  const std::vector<signed char> labels = { 1, 2, 0, 0, 0, 0 };
  const std::vector<unsigned char> similar = { 1, 0, 1, 0, 0, 0 };
  Eigen::VectorXd score(6);
  score << 1.0, -5.0, 0.5, -1.0, -3.0, std::numeric_limits<double>::quiet_NaN();
  selfsim::TerminalPolicy policy;
  policy.OutsideWeight = 2.0;
  selfsim::TerminalLinks links = selfsim::ComputeTerminalLinks(labels, similar, score, policy);
  EXPECT_EQ(links.Terminal[0], TerminalLink::Source); // labeled similar
  EXPECT_EQ(links.Terminal[1], TerminalLink::Sink);   // labeled dissimilar
  EXPECT_EQ(links.Terminal[2], TerminalLink::Source); // similar, SimilarWeight 0: hard
  EXPECT_EQ(links.Sources, 2);
  // Outside cells: −score over its median (1 and 3: median 3), times the weight; NaN none.
  EXPECT_DOUBLE_EQ(links.SinkWeights[3], 2.0 * 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(links.SinkWeights[4], 2.0);
  EXPECT_EQ(links.SinkWeights[5], 0.0);
  policy.SimilarWeight = 0.7;
  links = selfsim::ComputeTerminalLinks(labels, similar, score, policy);
  EXPECT_EQ(links.Terminal[2], TerminalLink::None);
  EXPECT_EQ(links.SourceWeights[2], 0.7);
  EXPECT_EQ(links.Sources, 2);
}

// One map's segments leave the nodes an earlier map took: the overlap rule.
TEST(SegmentFamilies, EarlierMapsKeepTheirNodes)
{
  selfsim::CutGraph graph;
  graph.NumberOfNodes = 4;
  graph.Edges.resize(3, 2);
  graph.Edges << 0, 1, 1, 2, 2, 3;
  graph.Capacities = Eigen::Vector3d(1.0, 1.0, 1.0);
  graph.Offsets = { 0, 1, 3, 5, 6 };
  graph.Neighbours = { 1, 0, 2, 1, 3, 2 };
  const Eigen::MatrixXd centroids = Eigen::MatrixXd::Zero(4, 3);
  const std::vector<signed char> labels = { 1, 0, 0, 1 };
  const std::vector<unsigned char> similar = { 1, 1, 1, 1 };
  const selfsim::TerminalLinks links =
    selfsim::ComputeTerminalLinks(labels, similar, Eigen::VectorXd::Zero(4), {});
  selfsim::FamilySegments alone =
    selfsim::SegmentFamily(graph, centroids, links, labels, { 0, 0, 0, 0 }, false, {});
  EXPECT_EQ(alone.Count, 1);
  const selfsim::FamilySegments after =
    selfsim::SegmentFamily(graph, centroids, links, labels, { 0, 1, 0, 0 }, false, {});
  EXPECT_EQ(after.Count, 2); // node 1 was taken: 0 and 2–3 are apart
  EXPECT_EQ(after.Segment[1], -1);
  EXPECT_EQ(after.Segment[0], 0);
  EXPECT_EQ(after.Segment[2], 1);
}
