// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimInstanceSplit.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace selfsim
{
void GroupDepth(const DualGraph& graph, const Eigen::MatrixXd& centroids,
  const Eigen::VectorXi& group, Eigen::VectorXd& depth)
{
  const int n = graph.NumberOfNodes;
  // Every node at its group's border is a source; only edges within a group may be crossed.
  std::vector<std::pair<int, double>> sources;
  for (int i = 0; i < n; ++i)
  {
    if (group[i] < 0)
    {
      continue;
    }
    for (int k = graph.Offsets[static_cast<size_t>(i)];
         k < graph.Offsets[static_cast<size_t>(i) + 1]; ++k)
    {
      if (group[graph.Neighbours[static_cast<size_t>(k)]] != group[i])
      {
        sources.emplace_back(i, 0.0);
        break;
      }
    }
  }
  GraphDijkstra dijkstra;
  dijkstra.Run(
    graph,
    [&](int i, int, int j)
    {
      return group[j] == group[i] ? (centroids.row(i) - centroids.row(j)).norm()
                                  : GraphDijkstra::Infinity;
    },
    sources);
  depth.resize(n);
  for (int i = 0; i < n; ++i)
  {
    depth[i] = group[i] < 0 ? 0.0 : dijkstra.Distance(i);
  }
}

InstanceSplitResult SplitInstances(const CutGraph& graph, const Eigen::MatrixXd& centroids,
  const Eigen::VectorXi& segment, int count, const std::vector<unsigned char>& reference,
  const InstanceSplitOptions& options, Eigen::VectorXi& split)
{
  const int n = graph.NumberOfNodes;
  InstanceSplitResult result;
  result.NumberOfSegments = count;
  split = segment;

  // R: how deep the labeled cells reach inside their segments (a stroke along a finger
  // reaches the finger's tip, however narrow the stroke is).
  int referenceNodes = 0;
  for (int i = 0; i < n; ++i)
  {
    referenceNodes += reference[static_cast<size_t>(i)] != 0;
  }
  if (referenceNodes == 0)
  {
    return result;
  }
  Eigen::VectorXd depth;
  GroupDepth(graph, centroids, segment, depth);
  double reach = 0.0;
  for (int i = 0; i < n; ++i)
  {
    if (reference[static_cast<size_t>(i)] && segment[i] >= 0 && std::isfinite(depth[i]))
    {
      reach = std::max(reach, depth[i]);
    }
  }
  result.ReferenceDepth = reach;
  if (!(reach > 0.0))
  {
    return result;
  }

  // Cores: deep nodes of each segment, one connected piece per copy.
  const double threshold = options.CoreFraction * reach;
  std::vector<unsigned char> core(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i)
  {
    core[static_cast<size_t>(i)] = segment[i] >= 0 && depth[i] >= threshold;
  }
  // Cores: connected within one segment.
  Eigen::VectorXi component;
  const int cores = ConnectedNodes(
    graph, core, component, [&segment](int i, int j) { return segment[i] == segment[j]; });
  std::vector<int> coreSize(static_cast<size_t>(cores), 0),
    coreSegment(static_cast<size_t>(cores), -1);
  for (int i = 0; i < n; ++i)
  {
    const int c = component[i];
    if (c >= 0)
    {
      ++coreSize[static_cast<size_t>(c)];
      coreSegment[static_cast<size_t>(c)] = segment[i];
    }
  }
  // A core of one or two cells is noise, not a copy (each core costs a cut).
  const double minimumSize = std::max(3.0, options.MinimumCoreFraction * referenceNodes);
  std::vector<std::vector<int>> segmentCores(static_cast<size_t>(count));
  for (int c = 0; c < cores; ++c)
  {
    if (coreSize[static_cast<size_t>(c)] >= minimumSize)
    {
      segmentCores[static_cast<size_t>(coreSegment[static_cast<size_t>(c)])].push_back(c);
    }
  }

  // Each segment with several cores: one cut per core on the segment's own subgraph.
  std::vector<int> label(static_cast<size_t>(n), -1); // provisional: segment or core key
  for (int i = 0; i < n; ++i)
  {
    label[static_cast<size_t>(i)] = segment[i] >= 0 ? segment[i] : -1;
  }
  std::vector<int> local(static_cast<size_t>(n), -1);
  for (int s = 0; s < count; ++s)
  {
    const std::vector<int>& mine = segmentCores[static_cast<size_t>(s)];
    if (mine.size() < 2)
    {
      continue;
    }
    ++result.SplitSegments;
    std::vector<int> nodes;
    for (int i = 0; i < n; ++i)
    {
      if (segment[i] == s)
      {
        local[static_cast<size_t>(i)] = static_cast<int>(nodes.size());
        nodes.push_back(i);
      }
    }
    CutGraph sub;
    sub.NumberOfNodes = static_cast<int>(nodes.size());
    std::vector<Eigen::Index> rows;
    for (Eigen::Index e = 0; e < graph.Edges.rows(); ++e)
    {
      if (segment[graph.Edges(e, 0)] == s && segment[graph.Edges(e, 1)] == s)
      {
        rows.push_back(e);
      }
    }
    sub.Edges.resize(static_cast<Eigen::Index>(rows.size()), 2);
    sub.Capacities.resize(static_cast<Eigen::Index>(rows.size()));
    for (size_t r = 0; r < rows.size(); ++r)
    {
      const Eigen::Index e = rows[r];
      sub.Edges(static_cast<Eigen::Index>(r), 0) = local[static_cast<size_t>(graph.Edges(e, 0))];
      sub.Edges(static_cast<Eigen::Index>(r), 1) = local[static_cast<size_t>(graph.Edges(e, 1))];
      sub.Capacities[static_cast<Eigen::Index>(r)] = graph.Capacities[e];
    }
    const Eigen::VectorXd none = Eigen::VectorXd::Zero(sub.NumberOfNodes);
    std::vector<unsigned char> kept(static_cast<size_t>(cores), 0); // this segment's cores
    for (int c : mine)
    {
      kept[static_cast<size_t>(c)] = 1;
    }
    std::vector<int> owner(nodes.size(), -1);
    for (int c : mine)
    {
      std::vector<TerminalLink> terminal(nodes.size(), TerminalLink::None);
      for (size_t k = 0; k < nodes.size(); ++k)
      {
        const int other = component[nodes[k]];
        if (other == c)
        {
          terminal[k] = TerminalLink::Source;
        }
        else if (other >= 0 && kept[static_cast<size_t>(other)])
        {
          terminal[k] = TerminalLink::Sink;
        }
      }
      std::vector<unsigned char> side;
      MinimumCut(sub, terminal, none, none, side);
      for (size_t k = 0; k < nodes.size(); ++k)
      {
        if (side[k] && owner[k] < 0)
        {
          owner[k] = c;
        }
      }
    }
    // Provisional keys past every segment id: count + core index; the bridge is background.
    for (size_t k = 0; k < nodes.size(); ++k)
    {
      label[static_cast<size_t>(nodes[k])] = owner[k] >= 0 ? count + owner[k] : -1;
    }
  }

  // Renumber by smallest node (a cut side need not be connected: its pieces stay one segment).
  std::vector<int> renumber(static_cast<size_t>(count + cores), -1);
  int next = 0;
  split.setConstant(n, -1);
  for (int i = 0; i < n; ++i)
  {
    const int key = label[static_cast<size_t>(i)];
    if (key < 0)
    {
      continue;
    }
    int& id = renumber[static_cast<size_t>(key)];
    if (id < 0)
    {
      id = next++;
    }
    split[i] = id;
  }
  result.NumberOfSegments = next;
  return result;
}

} // namespace selfsim
