// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSemanticLabeling.h
 * @brief Labeling a segmented mesh as an inverse problem (Léon et al. 2016, §4;
 * Documentation/Algorithms.md §11.6): the labeling h of the m segments that maximises
 * Σ_i log P(h(i) | features of segment i under h), found exactly.
 *
 * No VTK inside. The features of a segment under h are its descriptor moments (SegmentFeatures,
 * from the distance table measured once) followed by its label-independent geometric features.
 * ExhaustiveLabeling tries all |L|^m labelings. SearchLabeling is a depth-first branch and bound
 * over the segments in an order that keeps neighbours together: at a partial labeling, every
 * sample's distance to label ℓ lies between the distance to the nearest segment already given ℓ
 * and the nearest of those plus the unlabeled ones; that interval bounds each feature (exact once
 * nothing unlabeled can come nearer), each tree's reachable leaves bound the class margins, and
 * the margins bound each segment's log-probability. A branch whose bound is not above the best
 * complete labeling found is cut, so the result has the exhaustive maximum. The search starts
 * from an incumbent found by greedy descents, ICM and (on large problems) an iterated local
 * search (Algorithms.md §11.6); it is the result when a node limit stops the search.
 */
#ifndef selfsimSemanticLabeling_h
#define selfsimSemanticLabeling_h

#include "SelfSimSemanticModule.h"
#include "selfsimSemanticClassifier.h"
#include "selfsimSemanticMeshProblem.h"
#include "selfsimSemanticSegments.h"

#include <Eigen/Core>

#include <vector>

namespace selfsim
{
struct LabelingProblem
{
  const SegmentDistances* Distances = nullptr;
  /// #segments × g label-independent features (g may be 0), after the descriptor's.
  Eigen::MatrixXd Geometric;
  const TreeEnsemble* Trees = nullptr;
  int Labels = 0;
  bool IncludeOwnSegment = true;
};

/// The problem of labeling a measured mesh with a classifier (both must outlive it).
SELFSIMSEMANTIC_EXPORT LabelingProblem MakeLabelingProblem(
  const SemanticMeshProblem& mesh, const SemanticClassifier& classifier);

/// Segment i's features under labeling: 4·Labels descriptor moments, then row i of Geometric.
SELFSIMSEMANTIC_EXPORT void LabelingFeatures(
  const LabelingProblem& problem, const std::vector<int>& labeling, int i, double* features);

/// Σ_i log P(labeling(i) | segment i's features under labeling).
SELFSIMSEMANTIC_EXPORT double LabelingLogScore(
  const LabelingProblem& problem, const std::vector<int>& labeling);

struct LabelingResult
{
  std::vector<int> Labels;
  double LogScore = 0.0;
  /// Labelings scored (exhaustive) or search nodes visited (branch and bound).
  long long Work = 0;
  /// False when a limit stopped the search: Labels is then the best labeling found, not
  /// necessarily the best there is.
  bool Complete = true;
};

/**
 * Tries every labeling (in lexicographic order; the first maximum wins). Stops after limit
 * labelings (≤ 0: no limit). Throws selfsim::Error for an inconsistent problem.
 */
SELFSIMSEMANTIC_EXPORT LabelingResult ExhaustiveLabeling(
  const LabelingProblem& problem, long long limit = 0);

/**
 * Branch and bound (see the file comment); stops after nodeLimit nodes (≤ 0: no limit). Its
 * score equals ExhaustiveLabeling's whenever Complete. The incumbent's descents and kicks run
 * when |L|^m > localSearchAbove (10⁵; the tests lower it); they are not counted against the node
 * limit (their number is fixed: |L| descents and 4m kicks, each with its ICM). Work counts the
 * nodes and the labelings the local search scored.
 */
SELFSIMSEMANTIC_EXPORT LabelingResult SearchLabeling(
  const LabelingProblem& problem, long long nodeLimit = 0, double localSearchAbove = 1e5);

/// Per segment the probability of every label under labeling (#segments × Labels).
SELFSIMSEMANTIC_EXPORT Eigen::MatrixXd LabelingProbabilities(
  const LabelingProblem& problem, const std::vector<int>& labeling);
} // namespace selfsim

#endif
