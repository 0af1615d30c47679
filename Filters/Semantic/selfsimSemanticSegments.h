// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSemanticSegments.h
 * @brief Segments of a labeled mesh and their description under a labeling: what the labeling
 * of Léon et al. 2016 (§4) learns from and searches over (Documentation/Algorithms.md §11.4).
 *
 * No VTK inside. A segment is a set of faces. Each gets samples by the rule of the label samples
 * (round(10 + 100·area(s)/area(mesh)), by area, uniform in a face; SampleLabels with the
 * segments as labels), and one heat-method distance field from its samples. The distances from
 * the samples of segment i to the nearest sample of segment j (D_i, #samples_i × m) are computed
 * once; under a labeling h (a label per segment), the distance of sample k of segment i to label
 * ℓ is min over the segments j with h(j) = ℓ of D_i(k, j), exactly the descriptor d_ℓ at that
 * sample had the segments of label ℓ been sampled this way. Segment i's features are, per
 * label, the mean, standard deviation, skewness and kurtosis (excess) of those distances over
 * its samples: 4·|L| values, NaN for a label no segment has.
 */
#ifndef selfsimSemanticSegments_h
#define selfsimSemanticSegments_h

#include "SelfSimSemanticModule.h"
#include "selfsimSurfacePoint.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace selfsim
{
class HeatGeodesicSolver;

/// The connected pieces of faces sharing a label (across edges of exactly two faces): the
/// segments of a ground-truth labeling (Léon et al.'s protocol). segmentLabels receives each
/// segment's label; faces labeled −1 belong to no segment.
SELFSIMSEMANTIC_EXPORT std::vector<std::vector<int>> SegmentsOfLabels(
  const FaceMatrix& F, const std::vector<int>& faceLabels, std::vector<int>& segmentLabels);

struct SegmentDistances
{
  /// Per segment, its samples.
  std::vector<std::vector<SurfacePoint>> Samples;
  /// Per segment i: #samples_i × m, the distance from each of its samples to the nearest sample
  /// of every segment (mesh units, or divided by Normalization).
  std::vector<Eigen::MatrixXd> ToSegments;
  /// What the distances were divided by (√area(mesh), or 1).
  double Normalization = 1.0;

  int NumberOfSegments() const { return static_cast<int>(this->Samples.size()); }
};

/**
 * Samples every segment (segments: lists of faces of (V, F); seeded as SampleLabels) and
 * measures the distances with solver (factorised for (V, F)): one solve per segment, in
 * parallel; values read at the samples by barycentric interpolation. normalize divides them by
 * √area(mesh). Throws selfsim::Error for an empty segment list or a face out of range.
 */
SELFSIMSEMANTIC_EXPORT SegmentDistances MeasureSegments(const VertexMatrix& V, const FaceMatrix& F,
  const std::vector<std::vector<int>>& segments, const HeatGeodesicSolver& solver,
  std::uint64_t seed, bool normalize);

/// The number of features of one segment for labels labels.
inline int SegmentFeatureCount(int labels)
{
  return 4 * labels;
}

/**
 * Segment i's features under labeling (a label in [0, labels) per segment): for each label ℓ,
 * at 4ℓ .. 4ℓ+3, the mean, standard deviation, skewness and excess kurtosis of its samples'
 * distances to ℓ (NaN ×4 for a label no segment has; skewness and kurtosis 0 when the
 * distances do not vary). features receives SegmentFeatureCount(labels) values. Without
 * includeOwnSegment, segment i's distances to its own label are to the other segments of that
 * label only (NaN when it has none).
 */
SELFSIMSEMANTIC_EXPORT void SegmentFeatures(const SegmentDistances& distances,
  const std::vector<int>& labeling, int labels, int i, double* features,
  bool includeOwnSegment = true);

/// The mean, standard deviation, skewness and excess kurtosis (population moments) of the
/// finite values into out[0..3]; NaN ×4 when none is finite; skewness and kurtosis 0 when the
/// values do not vary.
SELFSIMSEMANTIC_EXPORT void DistanceMoments(const std::vector<double>& values, double* out);
/**
 * Label-independent features of every segment from per-vertex signals (pointValues #V×c, e.g.
 * the shape diameter): per signal, at 4s .. 4s+3, the moments (DistanceMoments) of its values
 * interpolated at the segment's samples. Returns #segments × 4c.
 */
SELFSIMSEMANTIC_EXPORT Eigen::MatrixXd SegmentSignalMoments(
  const SegmentDistances& distances, const FaceMatrix& F, const Eigen::MatrixXd& pointValues);
} // namespace selfsim

#endif
