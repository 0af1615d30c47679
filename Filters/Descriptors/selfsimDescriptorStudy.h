// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimDescriptorStudy.h
 * @brief The survey's sensitivity measures (Algorithms.md §8.10): how tightly hand-picked sets of
 * corresponding points cluster in a descriptor's normalised space, and how distinctive they are.
 *
 * No VTK inside.
 * - Spread: for every set, the mean Euclidean distance of its points' features from the set's
 *   mean feature; summed over the sets (the survey sums per-set scores). 0 is best.
 * - Rank: for every point of a set with at least two points, all other points sorted by
 *   feature distance; the number of points of other sets strictly closer than the nearest point
 *   of its own set ("how far down the list we have to go"). Averaged over those points. 0 is
 *   best.
 */
#ifndef selfsimDescriptorStudy_h
#define selfsimDescriptorStudy_h

#include "SelfSimDescriptorsModule.h"
#include <Eigen/Core>

#include <vector>

namespace selfsim
{

struct SensitivityScores
{
  double Spread = 0.0;
  double Rank = 0.0;
  int Sets = 0;         ///< distinct sets
  int RankedPoints = 0; ///< points whose set has another point (the rank's average)
};

/**
 * features: m×k, one row per point; sets: m set ids (any integers). Points with a non-finite
 * feature are not allowed (the caller validates).
 */
SELFSIMDESCRIPTORS_EXPORT SensitivityScores SensitivityMeasures(
  const Eigen::MatrixXd& features, const std::vector<int>& sets);

} // namespace selfsim

#endif
