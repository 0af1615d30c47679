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
} // namespace selfsim

#endif
