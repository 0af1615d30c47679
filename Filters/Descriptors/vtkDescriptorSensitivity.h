// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDescriptorSensitivity
 * @brief   The survey's sensitivity study: spread and rank of hand-picked corresponding points.
 *
 * Heider et al. 2011, §5 (Algorithms.md §8.10): on several meshes of one kind (mandibles, ears)
 * sets of corresponding points are picked; a good descriptor gives the points of a set close
 * values and the points of different sets distant ones. Every mesh (the repeatable input port
 * 0) gets each descriptor (vtkRingDescriptors), by default after scaling every mesh to unit
 * surface area (the survey's "scaling the object to a default size", so that curvatures
 * compare), all at one ring spacing 0.0375·B/R with B the median of the meshes' bounding-box
 * diagonals; the
 * survey's reduction (PCA, or KL + MDS for AS) is fitted on all meshes' vertices pooled, so
 * that the normalised coordinates are comparable across the cohort, and applied to the picked
 * points. Then per descriptor:
 * - Spread: Σ over sets of the mean distance of the set's points from their mean (0 best);
 * - Rank: the mean over points of the number of points of other sets closer than the nearest
 *   point of its own set (0 best).
 *
 * Input port 1: a vtkTable of the points with integer columns `Mesh` (the input connection's
 * index, from 0), `Vertex` (a point id of that mesh) and `Set` (any integer).
 *
 * Output: a vtkTable with one row per descriptor and columns `Descriptor` (vtkStringArray),
 * `Spread`, `Rank`, and `SpreadRelative`, `RankRelative` (each divided by its mean over the
 * descriptors, as the survey's Figure 3 plots them) (vtkDoubleArray).
 *
 * @warning Needs at least one set with two points. SDF descriptors need the ShapeDiameter
 * array on every mesh.
 *
 * @sa vtkRingDescriptors vtkDescriptorReduction vtkDescriptorStability
 */
#ifndef vtkDescriptorSensitivity_h
#define vtkDescriptorSensitivity_h

#include "SelfSimDescriptorsModule.h"
#include "vtkRingDescriptors.h" // for its sampler values

#include <vtkTableAlgorithm.h>

class SELFSIMDESCRIPTORS_EXPORT vtkDescriptorSensitivity : public vtkTableAlgorithm
{
public:
  static vtkDescriptorSensitivity* New();
  vtkTypeMacro(vtkDescriptorSensitivity, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Comma-separated descriptors. Default
  /// "ND-HIST,DP-HIST,Mean-HIST,Gauss-HIST,SI-HIST,CI-HIST,Mean-VERT,Gauss-VERT".
  vtkSetStringMacro(Descriptors);
  vtkGetStringMacro(Descriptors);
  ///@}

  ///@{
  /// R, the number of rings. Default 5, range [1, 50].
  vtkSetClampMacro(NumberOfRings, int, 1, 50);
  vtkGetMacro(NumberOfRings, int);
  ///@}

  ///@{
  /// Scale every mesh to unit surface area before the descriptors, the survey's "scaling the
  /// object to a default size": curvatures and DP are then comparable across meshes of
  /// different sizes. Default on.
  vtkSetMacro(NormalizeScale, vtkTypeBool);
  vtkGetMacro(NormalizeScale, vtkTypeBool);
  vtkBooleanMacro(NormalizeScale, vtkTypeBool);
  ///@}

  ///@{
  /// The ring sampler: vtkRingDescriptors::SphereSampler (default), GeodesicSampler or
  /// ExponentialMapSampler.
  vtkSetClampMacro(RingSampler, int, 0, 2);
  vtkGetMacro(RingSampler, int);
  void SetRingSamplerToSphere() { this->SetRingSampler(vtkRingDescriptors::SphereSampler); }
  void SetRingSamplerToGeodesic() { this->SetRingSampler(vtkRingDescriptors::GeodesicSampler); }
  void SetRingSamplerToExponentialMap()
  {
    this->SetRingSampler(vtkRingDescriptors::ExponentialMapSampler);
  }
  ///@}

  /// The points table (port 1).
  void SetPointsData(vtkTable* points);
  void SetPointsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkDescriptorSensitivity();
  ~vtkDescriptorSensitivity() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* Descriptors = nullptr;
  int NumberOfRings = 5;
  int RingSampler = vtkRingDescriptors::SphereSampler;
  vtkTypeBool NormalizeScale = 1;

private:
  vtkDescriptorSensitivity(const vtkDescriptorSensitivity&) = delete;
  void operator=(const vtkDescriptorSensitivity&) = delete;
};

#endif
