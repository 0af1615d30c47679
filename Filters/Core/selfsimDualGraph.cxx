// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimDualGraph.h"

#include <algorithm>

namespace selfsim
{
DualGraph BuildDualGraph(
  const EdgeTopology& topology, const Eigen::VectorXi& faceNode, int numberOfNodes)
{
  const int numberOfEdges = topology.NumberOfEdges();
  const Eigen::VectorXi& offsets = topology.EdgeFaceOffsets;
  const Eigen::VectorXi& corners = topology.EdgeFaceCorners;
  const bool grouped = faceNode.size() > 0;
  auto nodeOf = [&](int k) { return grouped ? faceNode[corners[k] / 3] : corners[k] / 3; };
  // Pass 1: the number of rows of every edge, then their offsets (a serial prefix sum, so the
  // row order is the edge order whatever the thread count).
  std::vector<int> rowStart(static_cast<size_t>(numberOfEdges) + 1, 0);
#pragma omp parallel for schedule(static, 4096)
  for (int e = 0; e < numberOfEdges; ++e)
  {
    int pairs = 0;
    for (int i = offsets[e]; i < offsets[e + 1]; ++i)
    {
      for (int j = i + 1; j < offsets[e + 1]; ++j)
      {
        pairs += nodeOf(i) != nodeOf(j);
      }
    }
    rowStart[static_cast<size_t>(e) + 1] = pairs;
  }
  for (int e = 0; e < numberOfEdges; ++e)
  {
    rowStart[static_cast<size_t>(e) + 1] += rowStart[static_cast<size_t>(e)];
  }

  DualGraph graph;
  graph.NumberOfNodes = numberOfNodes;
  const Eigen::Index rows = rowStart.back();
  graph.Edges.resize(rows, 2);
  graph.MeshEdges.resize(rows);
  graph.EdgeFaces.resize(rows, 2);
  // Pass 2: each edge writes its own rows.
#pragma omp parallel for schedule(static, 4096)
  for (int e = 0; e < numberOfEdges; ++e)
  {
    Eigen::Index row = rowStart[static_cast<size_t>(e)];
    for (int i = offsets[e]; i < offsets[e + 1] && row < rowStart[static_cast<size_t>(e) + 1]; ++i)
    {
      for (int j = i + 1; j < offsets[e + 1]; ++j)
      {
        const int n0 = nodeOf(i), n1 = nodeOf(j);
        if (n0 == n1)
        {
          continue;
        }
        graph.Edges(row, 0) = std::min(n0, n1);
        graph.Edges(row, 1) = std::max(n0, n1);
        graph.MeshEdges[row] = e;
        graph.EdgeFaces(row, 0) = corners[i] / 3;
        graph.EdgeFaces(row, 1) = corners[j] / 3;
        ++row;
      }
    }
  }

  graph.Offsets.assign(static_cast<size_t>(numberOfNodes) + 1, 0);
  for (Eigen::Index e = 0; e < rows; ++e)
  {
    ++graph.Offsets[static_cast<size_t>(graph.Edges(e, 0)) + 1];
    ++graph.Offsets[static_cast<size_t>(graph.Edges(e, 1)) + 1];
  }
  for (int i = 0; i < numberOfNodes; ++i)
  {
    graph.Offsets[static_cast<size_t>(i) + 1] += graph.Offsets[static_cast<size_t>(i)];
  }
  graph.Neighbours.resize(static_cast<size_t>(graph.Offsets.back()));
  std::vector<int> fill(graph.Offsets.begin(), graph.Offsets.end() - 1);
  for (Eigen::Index e = 0; e < rows; ++e)
  {
    const int i = graph.Edges(e, 0), j = graph.Edges(e, 1);
    graph.Neighbours[static_cast<size_t>(fill[static_cast<size_t>(i)]++)] = j;
    graph.Neighbours[static_cast<size_t>(fill[static_cast<size_t>(j)]++)] = i;
  }
  return graph;
}

int ConnectedNodes(
  const DualGraph& graph, const std::vector<unsigned char>& inside, Eigen::VectorXi& component)
{
  return ConnectedNodes(graph, inside, component, [](int, int) { return true; });
}

void GraphDijkstra::Reset(const DualGraph& graph)
{
  const size_t n = static_cast<size_t>(graph.NumberOfNodes);
  if (this->Distances.size() != n)
  {
    this->Distances.assign(n, Infinity);
    this->Predecessors.assign(n, -1);
    this->Touched.clear();
  }
  for (int node : this->Touched)
  {
    this->Distances[static_cast<size_t>(node)] = Infinity;
    this->Predecessors[static_cast<size_t>(node)] = -1;
  }
  this->Touched.clear();
  this->SettledNodes.clear();
}

void GraphDijkstra::Run(const DualGraph& graph, const std::vector<double>& lengths,
  const std::vector<std::pair<int, double>>& sources, double radius, int target)
{
  this->Run(
    graph, [&lengths](int, int k, int) { return lengths[static_cast<size_t>(k)]; }, sources, radius,
    target);
}

std::vector<int> GraphDijkstra::PathTo(int node) const
{
  std::vector<int> path;
  if (this->Distance(node) == Infinity)
  {
    return path;
  }
  for (int i = node; i >= 0; i = this->Previous(i))
  {
    path.push_back(i);
  }
  std::reverse(path.begin(), path.end());
  return path;
}
} // namespace selfsim
