// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSegmentFamilies.h
 * @brief From similarity maps to segments on the cut graph: the terminal links of one map
 * (its labels, its similar cells, its scores) and the segments of one map given what earlier
 * maps took (Documentation/Algorithms.md §6.2–6.4).
 *
 * No VTK inside. vtkMinCutSegmentation reads each connected map into per-node vectors and calls
 * these in order; a node segmented by an earlier map keeps that segment (the overlap rule).
 */
#ifndef selfsimSegmentFamilies_h
#define selfsimSegmentFamilies_h

#include "SelfSimSegmentationModule.h"
#include "selfsimInstanceSplit.h"
#include "selfsimMinCut.h"

#include <Eigen/Core>

#include <vector>

namespace selfsim
{
struct TerminalPolicy
{
  /// > 0: similar cells get a soft source link of this capacity; ≤ 0: a hard one.
  double SimilarWeight = 0.0;
  /// > 0: cells that are not similar get a soft sink link, their mean score's distance outside
  /// the interval relative to its median over those cells, times this weight.
  double OutsideWeight = 0.0;
};

struct TerminalLinks
{
  std::vector<TerminalLink> Terminal;
  Eigen::VectorXd SourceWeights, SinkWeights;
  /// Nodes tied to the source, hard or soft (0: the map has nothing similar).
  int Sources = 0;
};

/**
 * The links of one map: labeled dissimilar nodes to the sink, labeled similar nodes (and similar
 * ones when SimilarWeight ≤ 0) hard to the source, other similar nodes soft to the source,
 * the rest soft to the sink by their score (OutsideWeight > 0). nodeLabel, nodeSimilar and
 * nodeScore (mean signed score of the node's points, NaN when unknown; read only when
 * OutsideWeight > 0) have one entry per node.
 */
SELFSIMSEGMENTATION_EXPORT TerminalLinks ComputeTerminalLinks(
  const std::vector<signed char>& nodeLabel, const std::vector<unsigned char>& nodeSimilar,
  const Eigen::VectorXd& nodeScore, const TerminalPolicy& policy);

struct FamilySegments
{
  /// #nodes: segment ids 0..Count−1 of this map, −1 elsewhere.
  Eigen::VectorXi Segment;
  int Count = 0;
  double CutCost = 0.0;
  /// Segments the instance split cut apart (0 without the split).
  int SplitSegments = 0;
};

/**
 * The segments of one map: the minimum cut of links, minus the nodes taken (#nodes, != 0 where
 * an earlier map's segment holds the node), as connected pieces, each split into one segment
 * per copy of the labeled part when split is set (the labeled similar nodes are the reference).
 * Throws like MinimumCut.
 */
SELFSIMSEGMENTATION_EXPORT FamilySegments SegmentFamily(const CutGraph& graph,
  const Eigen::MatrixXd& centroids, const TerminalLinks& links,
  const std::vector<signed char>& nodeLabel, const std::vector<unsigned char>& taken, bool split,
  const InstanceSplitOptions& splitOptions);
} // namespace selfsim

#endif
