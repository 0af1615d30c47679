// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkSimilarityPaint
 * @brief Paints every similar place at once: a colour blended in with the similarity as its
 * opacity.
 *
 * Zelinka and Garland, "Similarity-based surface modelling using geodesic fans" (SGP 2004),
 * eq. 5, as Documentation/Algorithms.md §10.6 states it: a vertex q of similarity s(q) ∈ [0, 1]
 * takes the colour (1 − a)·c(q) + a·PaintColour with a = Opacity·s(q) (with InvertSimilarity,
 * a = Opacity·(1 − s(q)): "paint the dissimilar"). The paper prints an addition weighted by the
 * similarity and calls the weight an opacity; SelfSim blends, so that colours stay in range and
 * painting twice with the same colour changes nothing more than the opacity says.
 *
 * The similarity is any point array in [0, 1] (SimilarityArrayName): vtkFanSimilarityMap's
 * `FanSimilarity`, vtkSimilarityMap's `Similar` or `SimilarityScore` mapped to [0, 1], or a
 * semantic similarity. Values outside [0, 1] are clamped.
 *
 * Output: the input with the point array ColourArrayName (unsigned char, 3 components, RGB
 * 0–255) painted; it starts from the input's array of that name (3 or 4 components of 0–255, or
 * floating point 0–1) or, without one, from BaseColour.
 *
 * @warning The similarity array must have one component per point.
 * @sa vtkFanSimilarityMap vtkSimilarityDeform vtkSimilarityFilter
 */
#ifndef vtkSimilarityPaint_h
#define vtkSimilarityPaint_h

#include "SelfSimEditingModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMEDITING_EXPORT vtkSimilarityPaint : public vtkPolyDataAlgorithm
{
public:
  static vtkSimilarityPaint* New();
  vtkTypeMacro(vtkSimilarityPaint, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The point array holding the similarity in [0, 1]. Default "FanSimilarity".
  vtkSetStringMacro(SimilarityArrayName);
  vtkGetStringMacro(SimilarityArrayName);
  ///@}

  ///@{
  /// The colour array read and written. Default "Colour".
  vtkSetStringMacro(ColourArrayName);
  vtkGetStringMacro(ColourArrayName);
  ///@}

  ///@{
  /// The paint (RGB, each in [0, 1]; values outside are clamped). Default (0.85, 0.2, 0.1).
  vtkSetVector3Macro(PaintColour, double);
  vtkGetVector3Macro(PaintColour, double);
  ///@}

  ///@{
  /// The colour of points without one (RGB in [0, 1]). Default (0.8, 0.8, 0.8).
  vtkSetVector3Macro(BaseColour, double);
  vtkGetVector3Macro(BaseColour, double);
  ///@}

  ///@{
  /// The opacity at similarity 1. Default 1, range [0, 1].
  vtkSetClampMacro(Opacity, double, 0.0, 1.0);
  vtkGetMacro(Opacity, double);
  ///@}

  ///@{
  /// Paint the dissimilar places instead (opacity from 1 − similarity). Default off.
  vtkSetMacro(InvertSimilarity, vtkTypeBool);
  vtkGetMacro(InvertSimilarity, vtkTypeBool);
  vtkBooleanMacro(InvertSimilarity, vtkTypeBool);
  ///@}

protected:
  vtkSimilarityPaint();
  ~vtkSimilarityPaint() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* SimilarityArrayName = nullptr;
  char* ColourArrayName = nullptr;
  double PaintColour[3] = { 0.85, 0.2, 0.1 };
  double BaseColour[3] = { 0.8, 0.8, 0.8 };
  double Opacity = 1.0;
  vtkTypeBool InvertSimilarity = 0;

private:
  vtkSimilarityPaint(const vtkSimilarityPaint&) = delete;
  void operator=(const vtkSimilarityPaint&) = delete;
};

#endif
