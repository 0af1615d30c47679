// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimSegmentFamilies.h"

#include "selfsimLabels.h"

#include <algorithm>
#include <cmath>

namespace selfsim
{
TerminalLinks ComputeTerminalLinks(const std::vector<signed char>& nodeLabel,
  const std::vector<unsigned char>& nodeSimilar, const Eigen::VectorXd& nodeScore,
  const TerminalPolicy& policy)
{
  const int nodes = static_cast<int>(nodeLabel.size());
  TerminalLinks links;
  links.Terminal.assign(static_cast<size_t>(nodes), TerminalLink::None);
  links.SourceWeights = Eigen::VectorXd::Zero(nodes);
  links.SinkWeights = Eigen::VectorXd::Zero(nodes);
  for (int i = 0; i < nodes; ++i)
  {
    const signed char label = nodeLabel[static_cast<size_t>(i)];
    const bool similar = nodeSimilar[static_cast<size_t>(i)] != 0;
    if (label == DissimilarLabel)
    {
      links.Terminal[static_cast<size_t>(i)] = TerminalLink::Sink;
    }
    else if (label == SimilarLabel || (similar && policy.SimilarWeight <= 0.0))
    {
      links.Terminal[static_cast<size_t>(i)] = TerminalLink::Source;
      ++links.Sources;
    }
    else if (similar)
    {
      links.SourceWeights[i] = policy.SimilarWeight;
      ++links.Sources;
    }
    else if (policy.OutsideWeight > 0.0)
    {
      const double mean = nodeScore[i];
      if (mean < 0.0 && std::isfinite(mean))
      {
        links.SinkWeights[i] = -mean;
      }
    }
  }
  // Distances relative to their median over the outside cells: the score's units depend on how
  // much the signature varies at the chosen scale, the capacities' do not.
  std::vector<double> outside;
  for (int i = 0; i < nodes; ++i)
  {
    if (links.SinkWeights[i] > 0.0)
    {
      outside.push_back(links.SinkWeights[i]);
    }
  }
  if (!outside.empty())
  {
    std::nth_element(outside.begin(), outside.begin() + outside.size() / 2, outside.end());
    links.SinkWeights *= policy.OutsideWeight / outside[outside.size() / 2];
  }
  return links;
}

FamilySegments SegmentFamily(const CutGraph& graph, const Eigen::MatrixXd& centroids,
  const TerminalLinks& links, const std::vector<signed char>& nodeLabel,
  const std::vector<unsigned char>& taken, bool split, const InstanceSplitOptions& splitOptions)
{
  const int nodes = graph.NumberOfNodes;
  FamilySegments result;
  std::vector<unsigned char> sourceSide;
  result.CutCost =
    MinimumCut(graph, links.Terminal, links.SourceWeights, links.SinkWeights, sourceSide);
  for (int i = 0; i < nodes; ++i)
  {
    if (taken[static_cast<size_t>(i)])
    {
      sourceSide[static_cast<size_t>(i)] = 0; // an earlier map's segment keeps it
    }
  }
  result.Count = ConnectedNodes(graph, sourceSide, result.Segment);
  if (split)
  {
    // The labeled similar cells are the part every copy should look like.
    std::vector<unsigned char> reference(static_cast<size_t>(nodes), 0);
    for (int i = 0; i < nodes; ++i)
    {
      reference[static_cast<size_t>(i)] =
        nodeLabel[static_cast<size_t>(i)] == SimilarLabel && sourceSide[static_cast<size_t>(i)];
    }
    Eigen::VectorXi segments;
    const InstanceSplitResult splitResult = SplitInstances(
      graph, centroids, result.Segment, result.Count, reference, splitOptions, segments);
    result.Segment = std::move(segments);
    result.Count = splitResult.NumberOfSegments;
    result.SplitSegments = splitResult.SplitSegments;
  }
  return result;
}
} // namespace selfsim
