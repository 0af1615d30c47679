// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkSimilarityFilter
 * @brief Smooths (or sharpens) every similar place at once, with a kernel that samples each
 * vertex's geodesic fan.
 *
 * Zelinka and Garland, "Similarity-based surface modelling using geodesic fans" (SGP 2004),
 * §4.3, as Documentation/Algorithms.md §10.6 states it: the filtered position of q is the mean
 * of its fan's sample points (and q itself) weighted by a Gaussian of their arc length r from q,
 * exp(−r²/(2σ²)), σ = KernelWidth × the fan extent; the change is applied where similar:
 * q' = q + Strength·s(q)·(mean(q) − q). A negative Strength sharpens (moves away from the mean).
 *
 * Input: a mesh with a similarity point array (SimilarityArrayName, values in [0, 1]). The fan
 * is traced on this mesh with the field data of a vtkGeodesicFans output when present
 * (`FanSpokes`, `FanSamplesPerSpoke`, `FanExtent`), else with NumberOfSpokes, SamplesPerSpoke
 * and Extent (a fraction of the bounding-box diagonal in principal axes). Only vertices with
 * s > 0 are traced.
 *
 * Output: the input with the filtered points and the point array `SimilarityDisplacement`
 * (3 components, mesh units): q' − q.
 *
 * @warning Triangle meshes; faces are oriented consistently first.
 * @sa vtkFanSimilarityMap vtkSimilarityDeform vtkSimilarityPaint
 */
#ifndef vtkSimilarityFilter_h
#define vtkSimilarityFilter_h

#include "SelfSimEditingModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>

class SELFSIMEDITING_EXPORT vtkSimilarityFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkSimilarityFilter* New();
  vtkTypeMacro(vtkSimilarityFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The point array holding the similarity in [0, 1]. Default "FanSimilarity".
  vtkSetStringMacro(SimilarityArrayName);
  vtkGetStringMacro(SimilarityArrayName);
  ///@}

  ///@{
  /// How far towards the fan's weighted mean (negative: away from it, sharpening). Default 0.5,
  /// range [−1, 1].
  vtkSetClampMacro(Strength, double, -1.0, 1.0);
  vtkGetMacro(Strength, double);
  ///@}

  ///@{
  /// σ of the Gaussian as a fraction of the fan extent. Default 0.5, range [0.05, 10].
  vtkSetClampMacro(KernelWidth, double, 0.05, 10.0);
  vtkGetMacro(KernelWidth, double);
  ///@}

  ///@{
  /// The fan, when the input carries no vtkGeodesicFans field data: spokes (default 12, range
  /// [3, 64]), samples per spoke (default 8, range [1, 64]) and the extent as a fraction of the
  /// principal-box diagonal (default 0.02, range [1e-4, 0.5]).
  vtkSetClampMacro(NumberOfSpokes, int, 3, 64);
  vtkGetMacro(NumberOfSpokes, int);
  vtkSetClampMacro(SamplesPerSpoke, int, 1, 64);
  vtkGetMacro(SamplesPerSpoke, int);
  vtkSetClampMacro(Extent, double, 1e-4, 0.5);
  vtkGetMacro(Extent, double);
  ///@}

protected:
  vtkSimilarityFilter();
  ~vtkSimilarityFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* SimilarityArrayName = nullptr;
  double Strength = 0.5;
  double KernelWidth = 0.5;
  int NumberOfSpokes = 12;
  int SamplesPerSpoke = 8;
  double Extent = 0.02;

private:
  vtkSimilarityFilter(const vtkSimilarityFilter&) = delete;
  void operator=(const vtkSimilarityFilter&) = delete;

  /// The traced surface, kept while the input's points and cells stay the same (a new
  /// similarity or strength then only averages again).
  struct Internals;
  std::unique_ptr<Internals> Cache;
};

#endif
