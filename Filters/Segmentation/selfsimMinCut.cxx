// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimMinCut.h"
#include "selfsimError.h"

#include <maxflow.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <string>

namespace selfsim
{
namespace
{
using MaxflowGraph = maxflow::Graph_DDD;

// The library calls exit(1) right after its error callback returns, so the callback must
// leave by throwing (the library is C++, so the exception unwinds through it).
void ThrowMaxflowError(const char* message)
{
  throw Error(std::string("the maxflow library failed: ") + message);
}

void CheckMaxflowSize(long long numberOfNodes, long long numberOfEdges)
{
  // The library keeps node and arc counts in int and allocates 2 arcs per edge.
  if (numberOfNodes < 0 || numberOfEdges < 0 || numberOfNodes > INT_MAX ||
    numberOfEdges > INT_MAX / 2)
  {
    throw Error("the graph (" + std::to_string(numberOfNodes) + " nodes, " +
      std::to_string(numberOfEdges) + " edges) is too large for the maxflow library (at most " +
      std::to_string(INT_MAX / 2) + " edges)");
  }
}

} // namespace

double InteriorDihedralAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
  const Eigen::Vector3d& c, const Eigen::Vector3d& d)
{
  const Eigen::Vector3d n1 = (b - a).cross(c - a);
  const Eigen::Vector3d n2 = (a - b).cross(d - b);
  const double l1 = n1.norm(), l2 = n2.norm();
  constexpr double pi = 3.141592653589793;
  if (!(l1 > 0.0) || !(l2 > 0.0))
  {
    return pi; // a degenerate triangle has no plane: treat the edge as flat
  }
  const Eigen::Vector3d u1 = n1 / l1, u2 = n2 / l2;
  const double bend = std::atan2(u1.cross(u2).norm(), u1.dot(u2)); // angle between normals
  const bool convex = (d - a).dot(u1) <= 0.0; // the other triangle bends away from the normal
  return convex ? pi - bend : pi + bend;
}

CutGraph BuildCutGraph(const VertexMatrix& V, const FaceMatrix& F, const EdgeTopology& topology,
  const Eigen::VectorXi& faceNode, int numberOfNodes, const DualGraphOptions& options)
{
  CutGraph graph;
  static_cast<DualGraph&>(graph) = BuildDualGraph(topology, faceNode, numberOfNodes);
  const int numberOfEdges = topology.NumberOfEdges();
  const Eigen::VectorXi& offsets = topology.EdgeFaceOffsets;
  // Edge lengths summed over fixed chunks (so that the mean, and everything after it, does not
  // depend on the thread count).
  constexpr int chunk = 1 << 16;
  const int chunks = (numberOfEdges + chunk - 1) / chunk;
  std::vector<double> lengthSums(static_cast<size_t>(chunks), 0.0);
  int nonManifold = 0;
#pragma omp parallel for schedule(static) reduction(+ : nonManifold)
  for (int k = 0; k < chunks; ++k)
  {
    double sum = 0.0;
    for (int e = k * chunk; e < std::min(numberOfEdges, (k + 1) * chunk); ++e)
    {
      sum += (V.row(topology.Edges(e, 0)) - V.row(topology.Edges(e, 1))).norm();
      nonManifold += offsets[e + 1] - offsets[e] > 2;
    }
    lengthSums[static_cast<size_t>(k)] = sum;
  }
  double lengthSum = 0.0;
  for (double sum : lengthSums)
  {
    lengthSum += sum;
  }
  graph.NumberOfNonManifoldEdges = nonManifold;
  graph.MeanEdgeLength = numberOfEdges ? lengthSum / numberOfEdges : 0.0;
  const double meanLength = graph.MeanEdgeLength > 0.0 ? graph.MeanEdgeLength : 1.0;
  const Eigen::Index rows = graph.Edges.rows();
  graph.Capacities.resize(rows);
  constexpr double pi = 3.141592653589793;
#pragma omp parallel for schedule(static, 4096)
  for (Eigen::Index row = 0; row < rows; ++row)
  {
    const int e = graph.MeshEdges[row];
    const int a = topology.Edges(e, 0), b = topology.Edges(e, 1);
    const double length = (V.row(a) - V.row(b)).norm();
    double angle = pi;
    if (offsets[e + 1] - offsets[e] == 2)
    {
      // The edge as the first face traverses it (F may be a reoriented copy of the faces the
      // topology was built from: only the opposite vertices are taken from it).
      const int f0 = graph.EdgeFaces(row, 0), f1 = graph.EdgeFaces(row, 1);
      int k0 = 0;
      while (F(f0, k0) == a || F(f0, k0) == b)
      {
        ++k0;
      }
      int k1 = 0;
      while (F(f1, k1) == a || F(f1, k1) == b)
      {
        ++k1;
      }
      const Eigen::Vector3d p = V.row(F(f0, (k0 + 1) % 3)).transpose();
      const Eigen::Vector3d q = V.row(F(f0, (k0 + 2) % 3)).transpose();
      angle =
        InteriorDihedralAngle(p, q, V.row(F(f0, k0)).transpose(), V.row(F(f1, k1)).transpose());
    }
    graph.Capacities[row] =
      CutCapacity(options.DihedralWeight, options.LengthWeight, angle, length, meanLength);
  }
  return graph;
}

double MinimumCut(const CutGraph& graph, const std::vector<TerminalLink>& terminal,
  const Eigen::VectorXd& sourceWeights, const Eigen::VectorXd& sinkWeights,
  std::vector<unsigned char>& sourceSide)
{
  const int n = graph.NumberOfNodes;
  const Eigen::Index numberOfEdges = graph.Edges.rows();
  CheckMaxflowSize(n, numberOfEdges);
  double infinite = 1.0 + graph.Capacities.sum();
  for (int i = 0; i < n; ++i)
  {
    if (terminal[static_cast<size_t>(i)] == TerminalLink::None)
    {
      infinite += sourceWeights[i] + sinkWeights[i];
    }
  }
  // An edge between two nodes tied to the same terminal is never cut: left out, so that
  // large similar regions cost the solver nothing.
  auto needed = [&](Eigen::Index e)
  {
    const TerminalLink a = terminal[static_cast<size_t>(graph.Edges(e, 0))];
    return a == TerminalLink::None || a != terminal[static_cast<size_t>(graph.Edges(e, 1))];
  };
  Eigen::Index used = 0;
  for (Eigen::Index e = 0; e < numberOfEdges; ++e)
  {
    used += needed(e);
  }
  MaxflowGraph cut(
    std::max(n, 1), static_cast<int>(std::max<Eigen::Index>(used, 1)), &ThrowMaxflowError);
  cut.add_node(n);
  for (Eigen::Index e = 0; e < numberOfEdges; ++e)
  {
    if (needed(e))
    {
      cut.add_edge(graph.Edges(e, 0), graph.Edges(e, 1), graph.Capacities[e], graph.Capacities[e]);
    }
  }
  for (int i = 0; i < n; ++i)
  {
    switch (terminal[static_cast<size_t>(i)])
    {
      case TerminalLink::Source:
        cut.add_tweights(i, infinite, 0.0);
        break;
      case TerminalLink::Sink:
        cut.add_tweights(i, 0.0, infinite);
        break;
      case TerminalLink::None:
        if (sourceWeights[i] > 0.0 || sinkWeights[i] > 0.0)
        {
          cut.add_tweights(i, sourceWeights[i], sinkWeights[i]);
        }
        break;
    }
  }
  const double flow = cut.maxflow();
  sourceSide.assign(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i)
  {
    sourceSide[static_cast<size_t>(i)] =
      cut.what_segment(i, MaxflowGraph::SINK) == MaxflowGraph::SOURCE;
  }
  return flow;
}

void ReserveMaxflowGraph(long long numberOfNodes, long long numberOfEdges)
{
  CheckMaxflowSize(numberOfNodes, numberOfEdges);
  MaxflowGraph graph(
    static_cast<int>(numberOfNodes), static_cast<int>(numberOfEdges), &ThrowMaxflowError);
}

} // namespace selfsim
