// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkFanSimilarityMap
 * @brief How similar every vertex's neighbourhood is to one vertex's, by their geodesic fans:
 * the cheap step after vtkGeodesicFans, run again for every picked vertex.
 *
 * Zelinka and Garland, "Similarity-based surface modelling using geodesic fans" (SGP 2004),
 * as Documentation/Algorithms.md §10.3 and §10.6 state it: D(p, q) is the smallest, over the
 * cyclic shifts of q's spokes, sum of squared differences of the fans' available samples
 * (scaled to a whole fan where a boundary masks some); the similarity of q is
 * clamp((α − D(p, q))/α, 0, 1) for the threshold α. The best shift also says which direction at
 * q matches p's polar base (FanRotation, refined between spokes), what editing transports a
 * displacement or a brush along.
 *
 * Input: a vtkGeodesicFans output (its FanValues, FanMask and fan field data). Output: the
 * input with
 * - point `FanDistance` (double, D(p, q), unitless; +∞ where the fans share no sample);
 * - point `FanShift` (int): p's spoke s matches q's spoke (s + FanShift) mod S;
 * - point `FanRotation` (double, radians in [0, 2π)): the continuous rotation from p's polar
 *   base to the matching direction at q, in q's conformal angles;
 * - point `FanSimilarity` (double, [0, 1]): the similarity, smoothed SmoothingIterations times;
 * - field `FanAlpha` (double: α as used) and `FanSourceVertex` (the picked point id).
 *
 * @warning SourceVertex must be a point of the input; the picked vertex has distance 0, shift 0,
 * rotation 0 and similarity 1 (also after smoothing, and with quantised spokes).
 * @sa vtkGeodesicFans vtkSimilarityMap
 */
#ifndef vtkFanSimilarityMap_h
#define vtkFanSimilarityMap_h

#include "SelfSimEditingModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory> // for the codebook cache

class SELFSIMEDITING_EXPORT vtkFanSimilarityMap : public vtkPolyDataAlgorithm
{
public:
  static vtkFanSimilarityMap* New();
  vtkTypeMacro(vtkFanSimilarityMap, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The picked vertex p (a point id of the input). Default 0.
  vtkSetClampMacro(SourceVertex, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(SourceVertex, vtkIdType);
  ///@}

  ///@{
  /// The threshold α on D (unitless, as FanDistance); 0 chooses it from SimilarFraction.
  /// Default 0, range [0, 1e30].
  vtkSetClampMacro(Alpha, double, 0.0, 1e30);
  vtkGetMacro(Alpha, double);
  ///@}

  ///@{
  /// With Alpha 0: α is the distance below which this fraction of the other vertices with a
  /// finite distance lie. Default 0.05, range [1e-6, 1].
  vtkSetClampMacro(SimilarFraction, double, 1e-6, 1.0);
  vtkGetMacro(SimilarFraction, double);
  ///@}

  ///@{
  /// With N > 0, spokes are quantised to N codewords (a tree-structured vector quantiser trained
  /// on the input's spokes once, kept while the fans stay the same) and fans compared by lookups
  /// (Algorithms.md §10.5): about 3× faster, at a few percent of error in D. 0 compares exactly.
  /// Default 0, range [0, 65535] (values below 2 mean 0).
  vtkSetClampMacro(NumberOfCodewords, int, 0, 65535);
  vtkGetMacro(NumberOfCodewords, int);
  ///@}

  ///@{
  /// Times the similarity is replaced by its mean over each vertex and its edge neighbours
  /// (for noisy meshes). Default 0, range [0, 100].
  vtkSetClampMacro(SmoothingIterations, int, 0, 100);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

protected:
  vtkFanSimilarityMap();
  ~vtkFanSimilarityMap() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType SourceVertex = 0;
  double Alpha = 0.0;
  double SimilarFraction = 0.05;
  int SmoothingIterations = 0;
  int NumberOfCodewords = 0;

private:
  struct Codebook;
  std::unique_ptr<Codebook> Quantized;
  vtkFanSimilarityMap(const vtkFanSimilarityMap&) = delete;
  void operator=(const vtkFanSimilarityMap&) = delete;
};

#endif
