// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimLabels.h
 * @brief The one label convention of SelfSim: what a user marked on a face or a vertex.
 *
 * The cell array `Label` written by vtkLabelBrushWidget and read by vtkSimilarityMap,
 * vtkMinCutSegmentation and vtkCurvePropagation holds these values (as numbers: 0, 1, 2), and
 * the kernels classify with them (Documentation/Algorithms.md §5.1).
 */
#ifndef selfsimLabels_h
#define selfsimLabels_h

namespace selfsim
{
/// Unlabeled, similar to the query, dissimilar to it.
enum VertexLabel : signed char
{
  Unlabeled = 0,
  SimilarLabel = 1,
  DissimilarLabel = 2
};

/// The number of label values (labels are 0 .. NumberOfLabels − 1).
constexpr int NumberOfLabels = 3;

/// The label a stored value means, or −1 when the value is not a label (NaN, 0.5, 7 ...).
inline int LabelFromValue(double value)
{
  if (value == 0.0)
  {
    return Unlabeled;
  }
  if (value == 1.0)
  {
    return SimilarLabel;
  }
  if (value == 2.0)
  {
    return DissimilarLabel;
  }
  return -1;
}

/// The name of the cell array that holds labels unless a filter is told otherwise.
constexpr const char* DefaultLabelArrayName = "Label";
} // namespace selfsim

#endif
