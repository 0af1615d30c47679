// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimInstanceSplit.h
 * @brief One segment per similar part: splits segments that hold several copies of the
 * labeled part (joined through a few similar cells) at their cheapest cuts
 * (Documentation/Architecture.md, "Segmentation", instance splitting).
 *
 * No VTK inside. Works on the dual graph of selfsimMinCut.h. A copy of the labeled part is
 * recognised by its *depth*: the distance along the surface (through node centroids) from a
 * node to the border of its segment. The deepest labeled node gives the scale R (a stroke
 * along a finger reaches the finger's tip): the nodes deeper than CoreFraction·R in a segment
 * form cores, one per copy, while the cells that bridge two copies are shallow. A segment with two
 * or more cores is cut once per core (that core tied to the source, the other cores to the
 * sink, on the segment's own subgraph, the BK maxflow), so each copy ends at its cheapest
 * closed cut (a concave crease at its base); cells no cut gives to a core (the bridge) become
 * background.
 */
#ifndef selfsimInstanceSplit_h
#define selfsimInstanceSplit_h

#include "SelfSimSegmentationModule.h"
#include "selfsimMinCut.h"

#include <Eigen/Core>

#include <vector>

namespace selfsim
{
struct InstanceSplitOptions
{
  /// Core nodes are at least this fraction of the labeled part's depth inside their segment.
  double CoreFraction = 0.4;
  /// Cores of fewer nodes than this fraction of the labeled nodes (and than 3) are ignored.
  double MinimumCoreFraction = 0.05;
};

struct InstanceSplitResult
{
  /// Segments after the split.
  int NumberOfSegments = 0;
  /// Segments of the input that held two or more cores and were split.
  int SplitSegments = 0;
  /// R: the largest depth of a labeled node inside its segment (0 when none).
  double ReferenceDepth = 0.0;
};

/**
 * Depth of every node with group[i] ≥ 0 (group, #nodes): the shortest path (edges weighted by
 * the distance between node centroids) to a node of the same group that has a neighbour of
 * another group; +∞ where a group has no such border. depth is #nodes, 0 where group[i] < 0.
 */
SELFSIMSEGMENTATION_EXPORT void GroupDepth(const DualGraph& graph, const Eigen::MatrixXd& centroids,
  const Eigen::VectorXi& group, Eigen::VectorXd& depth);

/**
 * Splits segments (#nodes, −1 background, ids 0..count−1 as ConnectedNodes gives them) into
 * one segment per copy of the labeled part; reference (#nodes) marks the nodes labeled
 * similar; centroids is #nodes×3. split (#nodes) gets the new ids, numbered in the order of each
 * segment's smallest node, −1 background. Segments with fewer than two cores are kept whole;
 * without reference nodes (or when they have no border) nothing is split. Deterministic.
 * Throws like MinimumCut.
 */
SELFSIMSEGMENTATION_EXPORT InstanceSplitResult SplitInstances(const CutGraph& graph,
  const Eigen::MatrixXd& centroids, const Eigen::VectorXi& segment, int count,
  const std::vector<unsigned char>& reference, const InstanceSplitOptions& options,
  Eigen::VectorXi& split);

} // namespace selfsim

#endif
