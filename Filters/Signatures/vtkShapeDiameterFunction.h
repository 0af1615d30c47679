// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkShapeDiameterFunction
 * @brief   Shape diameter function: the mean length of rays cast into the inside of the mesh.
 *
 * For every point (default, the choice of Graus, Jacobson and Gingold, "Interacting with
 * Self-Similarity", CAD 2021, §3.1) or every cell, rays are cast from the sample into the cone
 * of opening ConeAngle around the inward normal (Shapira, Shamir and Cohen-Or, "Consistent
 * mesh partitioning and skeletonisation using the shape diameter function", 2008), with Embree
 * on all cores. Directions are deterministic golden-angle spirals (Sampler), so results repeat
 * exactly for any number of threads. A ray counts only when its first hit meets the hit face
 * from the inside (CGAL's test); misses are dropped, so open meshes work. With RejectOutliers
 * only rays within 1.5 MAD of the median are averaged (CGAL's rule). Faces are oriented
 * consistently and outward internally, so an inward-oriented input gives the same values.
 * A sample whose rays all fail gets its neighbours' mean and is flagged 0 in
 * `ShapeDiameterValid`; no value is ever NaN.
 *
 * SetPresetToPaper() reproduces the published code's choices: full hemisphere, 1000 rays
 * uniform in solid angle, plain mean, area-weighted vertex normals.
 *
 * Output arrays (point data by default, cell data with SampleLocation Cells):
 * - `ShapeDiameter` (vtkDoubleArray, 1 component, mesh units).
 * - `ShapeDiameterValid` (vtkUnsignedCharArray, 1 component): 1 where at least one ray was
 *   accepted, 0 where the value was filled in from neighbours (or the cell is not a surface).
 * - With ComputeNormalizedValues: `ShapeDiameterNormalized` (linear map of the range onto
 *   [0, 1]) and `ShapeDiameterLog` (CGAL's log(5x + 1)/log 6 of the normalised value), both
 *   vtkDoubleArray, 1 component, dimensionless.
 *
 * @warning The input must be a surface of polygons or triangle strips. Values of polygons
 * split into several triangles are the area-weighted mean of their triangles.
 *
 * @sa vtkSmoothShapeDiameterSignature vtkMeshValidator
 */
#ifndef vtkShapeDiameterFunction_h
#define vtkShapeDiameterFunction_h

#include "SelfSimSignaturesModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMSIGNATURES_EXPORT vtkShapeDiameterFunction : public vtkPolyDataAlgorithm
{
public:
  static vtkShapeDiameterFunction* New();
  vtkTypeMacro(vtkShapeDiameterFunction, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SampleLocations
  {
    AtPoints = 0,
    AtCells = 1
  };
  enum Samplers
  {
    BiasedSampler = 0,
    UniformSampler = 1,
    SolidAngleSampler = 2
  };
  enum NormalWeightings
  {
    AngleWeighted = 0,
    AreaWeighted = 1,
    Unweighted = 2
  };

  ///@{
  /// Sample at points (default) or cells.
  vtkSetClampMacro(SampleLocation, int, AtPoints, AtCells);
  vtkGetMacro(SampleLocation, int);
  void SetSampleLocationToPoints() { this->SetSampleLocation(AtPoints); }
  void SetSampleLocationToCells() { this->SetSampleLocation(AtCells); }
  ///@}

  ///@{
  /// Full opening angle of the ray cone in degrees. Default 120, range [1, 180] (disk samplers
  /// stop at 179°).
  vtkSetClampMacro(ConeAngle, double, 1.0, 180.0);
  vtkGetMacro(ConeAngle, double);
  ///@}

  ///@{
  /// Rays per sample. Default 64, range [1, 10000].
  vtkSetClampMacro(NumberOfRays, int, 1, 10000);
  vtkGetMacro(NumberOfRays, int);
  ///@}

  ///@{
  /**
   * Direction sampler: BiasedSampler (default; CGAL's default, golden-angle disk at radius i/N),
   * UniformSampler (CGAL's uniform variant, radius √(i/N) with Gaussian weights) or
   * SolidAngleSampler (uniform in solid angle; reaches the full hemisphere).
   */
  vtkSetClampMacro(Sampler, int, BiasedSampler, SolidAngleSampler);
  vtkGetMacro(Sampler, int);
  void SetSamplerToBiased() { this->SetSampler(BiasedSampler); }
  void SetSamplerToUniform() { this->SetSampler(UniformSampler); }
  void SetSamplerToSolidAngle() { this->SetSampler(SolidAngleSampler); }
  ///@}

  ///@{
  /// Average only rays within 1.5 MAD of the median (CGAL's rule). Default on.
  vtkSetMacro(RejectOutliers, vtkTypeBool);
  vtkGetMacro(RejectOutliers, vtkTypeBool);
  vtkBooleanMacro(RejectOutliers, vtkTypeBool);
  ///@}

  ///@{
  /// Use the sampler's weights in the mean (only UniformSampler has non-unit ones). Default on.
  vtkSetMacro(UseWeights, vtkTypeBool);
  vtkGetMacro(UseWeights, vtkTypeBool);
  vtkBooleanMacro(UseWeights, vtkTypeBool);
  ///@}

  ///@{
  /// Vertex normal weighting: AngleWeighted (default), AreaWeighted, Unweighted.
  vtkSetClampMacro(NormalWeighting, int, AngleWeighted, Unweighted);
  vtkGetMacro(NormalWeighting, int);
  void SetNormalWeightingToAngleWeighted() { this->SetNormalWeighting(AngleWeighted); }
  void SetNormalWeightingToAreaWeighted() { this->SetNormalWeighting(AreaWeighted); }
  void SetNormalWeightingToUnweighted() { this->SetNormalWeighting(Unweighted); }
  ///@}

  ///@{
  /// Ray start offset relative to the bounding-box diagonal. Default 1e-6, range [0, 0.01].
  vtkSetClampMacro(RelativeRayOffset, double, 0.0, 0.01);
  vtkGetMacro(RelativeRayOffset, double);
  ///@}

  ///@{
  /// Also output `ShapeDiameterNormalized` and `ShapeDiameterLog`. Default off.
  vtkSetMacro(ComputeNormalizedValues, vtkTypeBool);
  vtkGetMacro(ComputeNormalizedValues, vtkTypeBool);
  vtkBooleanMacro(ComputeNormalizedValues, vtkTypeBool);
  ///@}

  /// The published code's choices (see the class description).
  void SetPresetToPaper();
  /// The defaults: 120°, 64 rays, BiasedSampler, outlier rejection, angle-weighted normals.
  void SetPresetToDefault();

  /// Rays cast by the last update.
  vtkGetMacro(NumberOfRaysCast, vtkIdType);

protected:
  vtkShapeDiameterFunction();
  ~vtkShapeDiameterFunction() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SampleLocation = AtPoints;
  double ConeAngle = 120.0;
  int NumberOfRays = 64;
  int Sampler = BiasedSampler;
  vtkTypeBool RejectOutliers = true;
  vtkTypeBool UseWeights = true;
  int NormalWeighting = AngleWeighted;
  double RelativeRayOffset = 1e-6;
  vtkTypeBool ComputeNormalizedValues = false;
  vtkIdType NumberOfRaysCast = 0;

private:
  vtkShapeDiameterFunction(const vtkShapeDiameterFunction&) = delete;
  void operator=(const vtkShapeDiameterFunction&) = delete;
};

#endif
