// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkSemanticDistanceMap
 * @brief The semantic metric from one point: every point's distance to it in descriptor space.
 *
 * The L2 distance ‖d(q) − d(p)‖ between semantic descriptors (Documentation/Algorithms.md
 * §11.3; Léon et al. 2016, §3.3 and Figures 7–8) from the picked point p (SourceVertex) to
 * every point q, over the labels the mesh has. Its isolines (vtkContourFilter on
 * `SemanticMetric`) run through the places that are "as far from every labeled part" as p, which
 * is how both shoulders come from one pick. A cheap filter after vtkSemanticSignature.
 *
 * Output: the input with
 * - point `SemanticMetric` (double; in the descriptor's units: unitless when it was normalised
 *   by size): the distance, 0 at the source, +∞ where either point has an infinite component
 *   (another connected component);
 * - field `SemanticSourceVertex` (vtkIdType).
 *
 * @warning The input needs the point array `SemanticDistance`; SourceVertex must be a point.
 *
 * @sa vtkSemanticSignature vtkSemanticCorrespondence
 */
#ifndef vtkSemanticDistanceMap_h
#define vtkSemanticDistanceMap_h

#include "SelfSimSemanticModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMSEMANTIC_EXPORT vtkSemanticDistanceMap : public vtkPolyDataAlgorithm
{
public:
  static vtkSemanticDistanceMap* New();
  vtkTypeMacro(vtkSemanticDistanceMap, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The picked point. Default 0, range [0, VTK_ID_MAX].
  vtkSetClampMacro(SourceVertex, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(SourceVertex, vtkIdType);
  ///@}

protected:
  vtkSemanticDistanceMap() = default;
  ~vtkSemanticDistanceMap() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType SourceVertex = 0;

private:
  vtkSemanticDistanceMap(const vtkSemanticDistanceMap&) = delete;
  void operator=(const vtkSemanticDistanceMap&) = delete;
};

#endif
