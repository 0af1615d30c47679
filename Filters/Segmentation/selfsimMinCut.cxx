// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimMinCut.h"

#include <maxflow.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>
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
  throw std::runtime_error(std::string("the maxflow library failed: ") + message);
}

void CheckMaxflowSize(long long numberOfNodes, long long numberOfEdges)
{
  // The library keeps node and arc counts in int and allocates 2 arcs per edge.
  if (numberOfNodes < 0 || numberOfEdges < 0 || numberOfNodes > INT_MAX ||
    numberOfEdges > INT_MAX / 2)
  {
    throw std::runtime_error("the graph (" + std::to_string(numberOfNodes) + " nodes, " +
      std::to_string(numberOfEdges) + " edges) is too large for the maxflow library (at most " +
      std::to_string(INT_MAX / 2) + " edges)");
  }
}

int Corner(const FaceMatrix& F, int f, int c)
{
  return F(f, c % 3);
}

struct HalfEdge
{
  int Other;  // the larger vertex of the edge
  int Corner; // f*3 + c, c the corner opposite the edge
};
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

DualGraph BuildDualGraph(const VertexMatrix& V, const FaceMatrix& F,
  const Eigen::VectorXi& faceNode, int numberOfNodes, const DualGraphOptions& options)
{
  const int numberOfFaces = static_cast<int>(F.rows());
  const int numberOfVertices = static_cast<int>(V.rows());
  // Counting sort of the half-edges by their smaller vertex: O(#F), no global sort.
  std::vector<int> start(static_cast<size_t>(numberOfVertices) + 1, 0);
  for (int f = 0; f < numberOfFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++start[static_cast<size_t>(std::min(Corner(F, f, c + 1), Corner(F, f, c + 2))) + 1];
    }
  }
  for (int v = 0; v < numberOfVertices; ++v)
  {
    start[static_cast<size_t>(v) + 1] += start[static_cast<size_t>(v)];
  }
  std::vector<HalfEdge> halfEdges(static_cast<size_t>(numberOfFaces) * 3);
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < numberOfFaces; ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        const int a = Corner(F, f, c + 1), b = Corner(F, f, c + 2);
        halfEdges[static_cast<size_t>(fill[static_cast<size_t>(std::min(a, b))]++)] = {
          std::max(a, b), 3 * f + c
        };
      }
    }
  }

  struct Pair
  {
    int Node0, Node1;
    double Angle, Length;
  };
  std::vector<Pair> pairs;
  pairs.reserve(static_cast<size_t>(numberOfFaces) * 3 / 2);
  double lengthSum = 0.0;
  long long edgeCount = 0;
  int nonManifold = 0;
  constexpr double pi = 3.141592653589793;
  for (int v = 0; v < numberOfVertices; ++v)
  {
    auto first = halfEdges.begin() + start[static_cast<size_t>(v)];
    auto last = halfEdges.begin() + start[static_cast<size_t>(v) + 1];
    std::sort(first, last,
      [](const HalfEdge& x, const HalfEdge& y)
      { return x.Other < y.Other || (x.Other == y.Other && x.Corner < y.Corner); });
    for (auto group = first; group != last;)
    {
      auto end = group;
      while (end != last && end->Other == group->Other)
      {
        ++end;
      }
      const long count = end - group;
      const double length = (V.row(v) - V.row(group->Other)).norm();
      lengthSum += length;
      ++edgeCount;
      if (count == 2)
      {
        const int f0 = group[0].Corner / 3, c0 = group[0].Corner % 3;
        const int f1 = group[1].Corner / 3, c1 = group[1].Corner % 3;
        const int n0 = faceNode[f0], n1 = faceNode[f1];
        if (n0 != n1)
        {
          const Eigen::Vector3d a = V.row(Corner(F, f0, c0 + 1)).transpose();
          const Eigen::Vector3d b = V.row(Corner(F, f0, c0 + 2)).transpose();
          const Eigen::Vector3d c = V.row(Corner(F, f0, c0)).transpose();
          const Eigen::Vector3d d = V.row(Corner(F, f1, c1)).transpose();
          pairs.push_back({ std::min(n0, n1), std::max(n0, n1),
            InteriorDihedralAngle(a, b, c, d), length });
        }
      }
      else if (count > 2)
      {
        ++nonManifold;
        for (auto i = group; i != end; ++i)
        {
          for (auto j = i + 1; j != end; ++j)
          {
            const int n0 = faceNode[i->Corner / 3], n1 = faceNode[j->Corner / 3];
            if (n0 != n1)
            {
              pairs.push_back({ std::min(n0, n1), std::max(n0, n1), pi, length });
            }
          }
        }
      }
      group = end;
    }
  }

  DualGraph graph;
  graph.NumberOfNodes = numberOfNodes;
  graph.NumberOfNonManifoldEdges = nonManifold;
  graph.MeanEdgeLength = edgeCount ? lengthSum / static_cast<double>(edgeCount) : 0.0;
  const double meanLength = graph.MeanEdgeLength > 0.0 ? graph.MeanEdgeLength : 1.0;
  const Eigen::Index numberOfEdges = static_cast<Eigen::Index>(pairs.size());
  graph.Edges.resize(numberOfEdges, 2);
  graph.Capacities.resize(numberOfEdges);
  graph.Offsets.assign(static_cast<size_t>(numberOfNodes) + 1, 0);
  for (Eigen::Index e = 0; e < numberOfEdges; ++e)
  {
    const Pair& p = pairs[static_cast<size_t>(e)];
    graph.Edges(e, 0) = p.Node0;
    graph.Edges(e, 1) = p.Node1;
    graph.Capacities[e] =
      CutCapacity(options.DihedralWeight, options.LengthWeight, p.Angle, p.Length, meanLength);
    ++graph.Offsets[static_cast<size_t>(p.Node0) + 1];
    ++graph.Offsets[static_cast<size_t>(p.Node1) + 1];
  }
  for (int i = 0; i < numberOfNodes; ++i)
  {
    graph.Offsets[static_cast<size_t>(i) + 1] += graph.Offsets[static_cast<size_t>(i)];
  }
  graph.Neighbours.resize(static_cast<size_t>(graph.Offsets.back()));
  std::vector<int> fill(graph.Offsets.begin(), graph.Offsets.end() - 1);
  for (Eigen::Index e = 0; e < numberOfEdges; ++e)
  {
    const int i = graph.Edges(e, 0), j = graph.Edges(e, 1);
    graph.Neighbours[static_cast<size_t>(fill[static_cast<size_t>(i)]++)] = j;
    graph.Neighbours[static_cast<size_t>(fill[static_cast<size_t>(j)]++)] = i;
  }
  return graph;
}

double MinimumCut(const DualGraph& graph, const std::vector<TerminalLink>& terminal,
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
  MaxflowGraph cut(std::max(n, 1), static_cast<int>(std::max<Eigen::Index>(numberOfEdges, 1)),
    &ThrowMaxflowError);
  cut.add_node(n);
  for (Eigen::Index e = 0; e < numberOfEdges; ++e)
  {
    cut.add_edge(graph.Edges(e, 0), graph.Edges(e, 1), graph.Capacities[e], graph.Capacities[e]);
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
    sourceSide[static_cast<size_t>(i)] = cut.what_segment(i, MaxflowGraph::SINK) == MaxflowGraph::SOURCE;
  }
  return flow;
}

int ConnectedSegments(
  const DualGraph& graph, const std::vector<unsigned char>& inside, Eigen::VectorXi& segment)
{
  const int n = graph.NumberOfNodes;
  segment.setConstant(n, -1);
  std::vector<int> queue;
  queue.reserve(static_cast<size_t>(n));
  int count = 0;
  for (int seed = 0; seed < n; ++seed)
  {
    if (!inside[static_cast<size_t>(seed)] || segment[seed] >= 0)
    {
      continue;
    }
    queue.clear();
    queue.push_back(seed);
    segment[seed] = count;
    for (size_t head = 0; head < queue.size(); ++head)
    {
      const int i = queue[head];
      for (int k = graph.Offsets[static_cast<size_t>(i)]; k < graph.Offsets[static_cast<size_t>(i) + 1]; ++k)
      {
        const int j = graph.Neighbours[static_cast<size_t>(k)];
        if (inside[static_cast<size_t>(j)] && segment[j] < 0)
        {
          segment[j] = count;
          queue.push_back(j);
        }
      }
    }
    ++count;
  }
  return count;
}

void ReserveMaxflowGraph(long long numberOfNodes, long long numberOfEdges)
{
  CheckMaxflowSize(numberOfNodes, numberOfEdges);
  MaxflowGraph graph(static_cast<int>(numberOfNodes), static_cast<int>(numberOfEdges),
    &ThrowMaxflowError);
}

} // namespace selfsim
