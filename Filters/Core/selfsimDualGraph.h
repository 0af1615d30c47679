// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimDualGraph.h
 * @brief The dual graph of a triangle mesh (nodes are faces, or groups of faces) and shortest
 * paths over it (Documentation/Algorithms.md §2.3).
 *
 * Segmentation cuts it, curves unroll along its shortest paths, the label brush reaches
 * geodesically through it and the instance split measures depth in it: all use this graph and
 * this Dijkstra.
 */
#ifndef selfsimDualGraph_h
#define selfsimDualGraph_h

#include "SelfSimCoreModule.h"
#include "selfsimMeshTopology.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace selfsim
{
/// Searches (GraphDijkstra, ConnectedNodes) read only NumberOfNodes, Offsets and Neighbours: a
/// graph built another way for them (the picker's, over a polydata's cells) may leave the
/// per-edge rows empty.
struct DualGraph
{
  int NumberOfNodes = 0;
  /// #E×2 node pairs (first < second): one row per pair of faces of different nodes around an
  /// interior mesh edge. Rows of one mesh edge are consecutive, mesh edges in order.
  Eigen::MatrixXi Edges;
  /// #E: the mesh edge (of the EdgeTopology) each row crosses.
  Eigen::VectorXi MeshEdges;
  /// #E×2: the faces of each row, in the order the edge–face incidence lists them.
  Eigen::MatrixXi EdgeFaces;
  /// CSR adjacency: the neighbours of node i are Neighbours[Offsets[i] .. Offsets[i+1]) (a
  /// neighbour repeats when two nodes share several mesh edges).
  std::vector<int> Offsets, Neighbours;
};

/**
 * The dual graph of the faces whose edge topology is given, faceNode (#F, values in
 * [0, numberOfNodes)) grouping faces into nodes (empty: every face is its own node). Every pair
 * of faces of an edge is joined (a non-manifold edge joins all its faces); pairs within one
 * node are left out. Parallel, independent of the thread count.
 */
SELFSIMCORE_EXPORT DualGraph BuildDualGraph(
  const EdgeTopology& topology, const Eigen::VectorXi& faceNode, int numberOfNodes);

/// The length of every CSR entry: the distance between the two nodes' centroids (#nodes×3, any
/// Eigen matrix or map: a row-major map of packed points is read in place).
template <typename Derived>
std::vector<double> CentroidLengths(
  const DualGraph& graph, const Eigen::MatrixBase<Derived>& centroids);

/**
 * Connected components of the nodes with inside[i] != 0 (breadth-first), numbered from 0 in
 * the order of their smallest node; component (#nodes) gets −1 outside. Returns their count.
 */
SELFSIMCORE_EXPORT int ConnectedNodes(
  const DualGraph& graph, const std::vector<unsigned char>& inside, Eigen::VectorXi& component);

/// The same, two neighbours being connected only where joined(i, j) is true.
template <typename Derived>
std::vector<double> CentroidLengths(
  const DualGraph& graph, const Eigen::MatrixBase<Derived>& centroids)
{
  std::vector<double> lengths(graph.Neighbours.size());
  for (int i = 0; i < graph.NumberOfNodes; ++i)
  {
    for (int k = graph.Offsets[static_cast<size_t>(i)];
         k < graph.Offsets[static_cast<size_t>(i) + 1]; ++k)
    {
      const int j = graph.Neighbours[static_cast<size_t>(k)];
      lengths[static_cast<size_t>(k)] = (centroids.row(i) - centroids.row(j)).norm();
    }
  }
  return lengths;
}

template <typename Joined>
int ConnectedNodes(const DualGraph& graph, const std::vector<unsigned char>& inside,
  Eigen::VectorXi& component, Joined joined);

/**
 * Dijkstra's shortest paths over a DualGraph with one length per CSR entry. The object keeps
 * its buffers between runs and resets only the nodes a run touched, so many small searches on
 * a large mesh (a brush dab) cost what they visit.
 */
class SELFSIMCORE_EXPORT GraphDijkstra
{
public:
  static constexpr double Infinity = std::numeric_limits<double>::infinity();

  /**
   * Runs from sources (node, starting distance; every source is settled), over lengths (one per
   * entry of graph.Neighbours; +∞ for an entry that may not be crossed), reaching no node
   * further than radius, and stopping once target (≥ 0) is settled.
   */
  void Run(const DualGraph& graph, const std::vector<double>& lengths,
    const std::vector<std::pair<int, double>>& sources, double radius = Infinity, int target = -1);

  /// The same with the lengths from length(i, k, j) for the CSR entry k from node i to node j
  /// (computed only for the entries the search relaxes).
  template <typename Length>
  void Run(const DualGraph& graph, Length length,
    const std::vector<std::pair<int, double>>& sources, double radius = Infinity, int target = -1);

  /// Nodes in the order they were settled (nondecreasing distance).
  const std::vector<int>& Settled() const { return this->SettledNodes; }
  /// The distance of node from the nearest source, +∞ when the run did not reach it.
  double Distance(int node) const { return this->Distances[static_cast<size_t>(node)]; }
  /// The node before node on its shortest path, −1 for sources and unreached nodes.
  int Previous(int node) const { return this->Predecessors[static_cast<size_t>(node)]; }
  /// The nodes from a source to node (empty when node was not reached).
  std::vector<int> PathTo(int node) const;

private:
  void Reset(const DualGraph& graph);

  std::vector<double> Distances;
  std::vector<int> Predecessors;
  std::vector<int> Touched;
  std::vector<int> SettledNodes;
};
template <typename Length>
void GraphDijkstra::Run(const DualGraph& graph, Length length,
  const std::vector<std::pair<int, double>>& sources, double radius, int target)
{
  this->Reset(graph);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (const auto& [node, distance] : sources)
  {
    double& current = this->Distances[static_cast<size_t>(node)];
    if (current == Infinity)
    {
      this->Touched.push_back(node);
    }
    if (distance < current)
    {
      current = distance;
      queue.emplace(distance, node);
    }
  }
  while (!queue.empty())
  {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > this->Distances[static_cast<size_t>(i)])
    {
      continue;
    }
    this->SettledNodes.push_back(i);
    if (i == target)
    {
      break;
    }
    for (int k = graph.Offsets[static_cast<size_t>(i)];
         k < graph.Offsets[static_cast<size_t>(i) + 1]; ++k)
    {
      const int j = graph.Neighbours[static_cast<size_t>(k)];
      const double through = d + length(i, k, j);
      double& current = this->Distances[static_cast<size_t>(j)];
      if (through <= radius && through < current)
      {
        if (current == Infinity)
        {
          this->Touched.push_back(j);
        }
        current = through;
        this->Predecessors[static_cast<size_t>(j)] = i;
        queue.emplace(through, j);
      }
    }
  }
}

template <typename Joined>
int ConnectedNodes(const DualGraph& graph, const std::vector<unsigned char>& inside,
  Eigen::VectorXi& component, Joined joined)
{
  const int n = graph.NumberOfNodes;
  component.setConstant(n, -1);
  std::vector<int> queue;
  queue.reserve(static_cast<size_t>(n));
  int count = 0;
  for (int seed = 0; seed < n; ++seed)
  {
    if (!inside[static_cast<size_t>(seed)] || component[seed] >= 0)
    {
      continue;
    }
    queue.clear();
    queue.push_back(seed);
    component[seed] = count;
    for (size_t head = 0; head < queue.size(); ++head)
    {
      const int i = queue[head];
      for (int k = graph.Offsets[static_cast<size_t>(i)];
           k < graph.Offsets[static_cast<size_t>(i) + 1]; ++k)
      {
        const int j = graph.Neighbours[static_cast<size_t>(k)];
        if (inside[static_cast<size_t>(j)] && component[j] < 0 && joined(i, j))
        {
          component[j] = count;
          queue.push_back(j);
        }
      }
    }
    ++count;
  }
  return count;
}
} // namespace selfsim

#endif
