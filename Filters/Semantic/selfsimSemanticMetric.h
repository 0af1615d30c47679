// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSemanticMetric.h
 * @brief Distances in descriptor space (Documentation/Algorithms.md §11.3): the semantic metric
 * from one point, and correspondence between two meshes described with the same labels.
 *
 * No VTK inside. Descriptors are #points × |L| (selfsimSemanticDescriptor.h): NaN in a column
 * means the mesh lacks that label, +∞ that the point is in a component the label does not reach.
 */
#ifndef selfsimSemanticMetric_h
#define selfsimSemanticMetric_h

#include "SelfSimSemanticModule.h"

#include <Eigen/Core>

namespace selfsim
{
/**
 * ‖d(q) − d(source)‖ for every q over the labels present (columns without NaN): #points values,
 * +∞ where either point has an infinite component. Throws selfsim::Error when source is not a
 * row or no label is present.
 */
SELFSIMSEMANTIC_EXPORT Eigen::VectorXd SemanticMetricFrom(
  const Eigen::MatrixXd& descriptors, int source);

/**
 * For every row of from, the nearest row of to in descriptor space over the labels both
 * present (kd-tree, exact): match (−1 where from's row or every row of to has an infinite
 * component) and its distance (+∞ then). Rows of to with an infinite component are never
 * matched. Throws selfsim::Error when the column counts differ or no label is in both.
 */
SELFSIMSEMANTIC_EXPORT void SemanticCorrespondence(const Eigen::MatrixXd& from,
  const Eigen::MatrixXd& to, Eigen::VectorXi& match, Eigen::VectorXd& distance);
/**
 * How far every row is outside the region of label (§11.7 scenario 1): d_label minus the
 * smallest finite component of the row, 0 on the region where d_label is the smallest; +∞ where
 * d_label is not finite. descriptors is #points × |L|; NaN columns (labels the mesh lacks) are
 * ignored. Throws selfsim::Error when label is not a column or the column is NaN.
 */
SELFSIMSEMANTIC_EXPORT Eigen::VectorXd SemanticLabelExcess(
  const Eigen::MatrixXd& descriptors, int label);

/// The number of columns of descriptors without NaN: the labels the mesh has.
SELFSIMSEMANTIC_EXPORT int PresentLabelCount(const Eigen::MatrixXd& descriptors);

/**
 * The edit strength of §11.7 from normalised distances x (#points): 1 where x ≤ plateau, else
 * exp(−(x − plateau)²/(2·variance)); 0 where x is not finite (NaN or +∞). plateau 0 gives the
 * Gaussian of scenarios 1 and 2, the picked isoline's value scenario 3. Throws selfsim::Error
 * when variance ≤ 0 or plateau < 0.
 */
SELFSIMSEMANTIC_EXPORT Eigen::VectorXd GaussianFalloff(
  const Eigen::VectorXd& x, double variance, double plateau);
} // namespace selfsim

#endif
