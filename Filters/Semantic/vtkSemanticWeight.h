// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkSemanticWeight
 * @brief How strongly a semantic-aware edit acts at every point: a weight in [0, 1] from a
 * picked label, a picked point, or a picked point and one of its isolines.
 *
 * Léon, Bonneel, Lavoué and Vandeborre, "Continuous semantic description of 3D meshes" (C&G
 * 2016), §5, as Documentation/Algorithms.md §11.7 states it. Distances are first normalised by
 * the mesh size, DistanceScale per √area(mesh) (100: percent of √area; the paper leaves the
 * normalisation unstated), and a descriptor-space distance also per label (the root mean square
 * over the m labels the mesh has, ‖d(q) − d(p)‖/√m), so that it is in the units of one
 * geodesic distance. Then, with x that normalised distance:
 * - Mode Label: x = d_ℓ − min_k d_k, the excess of the picked label's distance over the
 *   smallest component: 0 on the region where d_ℓ is the smallest, and the weight is
 *   exp(−x²/(2·LabelVariance)) (1 on the region, fading outside it);
 * - Mode Point: x = the descriptor-space distance from the picked point p (SourceVertex), and
 *   the weight exp(−x²/(2·PointVariance));
 * - Mode Isoline: the same x; 1 inside the isoline x = IsolineValue, fading outside it as
 *   exp(−(x − IsolineValue)²/(2·PointVariance)). Symmetric parts (both shoulders) are selected
 *   together, because they are as far from every labeled part.
 * The weight feeds vtkWeightedEdit (smoothing, noise, extrusion) and vtkSimilarityPaint (to show
 * it as the opacity of a colour).
 *
 * Output: the input with
 * - point `SemanticWeight` (double, 1 component, in [0, 1]; 0 where the distances are infinite);
 * - point `SemanticEditDistance` (double, 1 component, normalised units): the x the weight fell
 *   with (+∞ on parts the picked label or point does not reach); its isolines are those an
 *   IsolineValue picks;
 * - field `SemanticWeightMode` (string: Label, Point or Isoline) and, in the point modes,
 *   `SemanticSourceVertex` (vtkIdType).
 *
 * @warning The input needs the point array `SemanticDistance` of vtkSemanticSignature. When it
 * was normalised by size (field `SemanticNormalization` ≠ 1) it is used as it is, so a
 * descriptor carried through edits of the mesh keeps giving the same weights; else its values
 * are mesh units, normalised by the input's own √area (then the input needs triangles). Mode
 * Label needs LabelName, a component name of `SemanticDistance` the mesh has; the point modes
 * need a SourceVertex that every present label reaches.
 *
 * @sa vtkSemanticSignature vtkSemanticDistanceMap vtkWeightedEdit vtkSimilarityPaint
 */
#ifndef vtkSemanticWeight_h
#define vtkSemanticWeight_h

#include "SelfSimSemanticModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMSEMANTIC_EXPORT vtkSemanticWeight : public vtkPolyDataAlgorithm
{
public:
  static vtkSemanticWeight* New();
  vtkTypeMacro(vtkSemanticWeight, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    Label = 0,
    Point = 1,
    Isoline = 2
  };

  ///@{
  /// What the user picked: Label (0), Point (1) or Isoline (2). Default Point.
  vtkSetClampMacro(Mode, int, Label, Isoline);
  vtkGetMacro(Mode, int);
  void SetModeToLabel() { this->SetMode(Label); }
  void SetModeToPoint() { this->SetMode(Point); }
  void SetModeToIsoline() { this->SetMode(Isoline); }
  ///@}

  ///@{
  /// The picked label (Mode Label): a component name of `SemanticDistance`. Default none.
  vtkSetStringMacro(LabelName);
  vtkGetStringMacro(LabelName);
  ///@}

  ///@{
  /// The picked point (modes Point and Isoline). Default 0, range [0, VTK_ID_MAX].
  vtkSetClampMacro(SourceVertex, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(SourceVertex, vtkIdType);
  ///@}

  ///@{
  /// The picked isoline (Mode Isoline), in normalised distance units. Default 10, range
  /// [0, 1e6].
  vtkSetClampMacro(IsolineValue, double, 0.0, 1e6);
  vtkGetMacro(IsolineValue, double);
  ///@}

  ///@{
  /// σ² of the Gaussian on one geodesic distance (Mode Label), normalised units². Default 30
  /// (the paper's), range [1e-6, 1e12].
  vtkSetClampMacro(LabelVariance, double, 1e-6, 1e12);
  vtkGetMacro(LabelVariance, double);
  ///@}

  ///@{
  /// σ² of the Gaussian on descriptor-space distances (modes Point and Isoline), normalised
  /// units². Default 50 (the paper's), range [1e-6, 1e12].
  vtkSetClampMacro(PointVariance, double, 1e-6, 1e12);
  vtkGetMacro(PointVariance, double);
  ///@}

  ///@{
  /// The normalised distance of a length √area(mesh). Default 100, range [1e-6, 1e12].
  vtkSetClampMacro(DistanceScale, double, 1e-6, 1e12);
  vtkGetMacro(DistanceScale, double);
  ///@}

protected:
  vtkSemanticWeight();
  ~vtkSemanticWeight() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = Point;
  char* LabelName = nullptr;
  vtkIdType SourceVertex = 0;
  double IsolineValue = 10.0;
  double LabelVariance = 30.0;
  double PointVariance = 50.0;
  double DistanceScale = 100.0;

private:
  vtkSemanticWeight(const vtkSemanticWeight&) = delete;
  void operator=(const vtkSemanticWeight&) = delete;
};

#endif
