// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkRingDescriptors
 * @brief   The survey's ring-based and expanding local shape descriptors, any subset in one pass.
 *
 * Heider, Pierre-Pierre, Li, Grimm, "Local shape descriptors, a survey and evaluation", 3DOR
 * 2011, §2–3 (Algorithms.md §8.2–8.5): around every vertex p, R concentric rings (default 5) at
 * radii r, 2r, …, Rr (r = 0.0375·B/R by default, B the diagonal of the bounding box in the mesh's
 * principal axes, so that r does not change when the mesh turns), resampled evenly every 2πr/20,
 * and a metric sampled on them is summarised per ring. Rings come from one of three samplers
 * (RingSampler): intersecting spheres on the part of the surface connected to p inside each
 * sphere (far-away pieces ignored; exact sphere–edge crossings), isolines of the geodesic
 * distance (fast marching from p), or isolines of the radius of the discrete exponential map
 * (Schmidt, Grimm, Wyvill 2006, with upwind averaging). Descriptors are named
 * `<Metric>-<Sampling>`:
 * - metrics: `DP` (signed distance of the samples to the ring's fitted plane), `ND` (two
 *   normal angles per sample, rotation independent, §3.1), and the vertex fields `Mean`,
 *   `Gauss` (quadric-fit curvatures, convex positive), `SI`, `CI` (Koenderink's shape index
 *   and log curvedness), `SDF` (the point array ShapeDiameterArrayName, e.g. from
 *   vtkShapeDiameterFunction);
 * - samplings: `VERT` (the vertex's value; fields only), `SAL` (mesh saliency of the field,
 *   Lee et al. 2005, with σ the ring's radius; fields only), `MIN`, `MAX`, `AVG`, `MMA`,
 *   `DIST` (0/10/50/90/100 %), `HIST` (0/10/30/50/70/90/100 %), `AS` (mean, standard
 *   deviation);
 * - the expanding descriptors `LEN` (ring length over radius), `AREA` (surface area inside
 *   the ring over radius²), `FIT` (mean and Gaussian curvature of a distance-weighted quadratic
 *   fit to the vertices inside the ring and its samples) and `ANCE` (the same from
 *   Goldfeather and Interrante's cubic fit to the vertex and the ring's samples with their
 *   normals), and the iterative `MOV` (distance moved after 3 umbrella smoothing steps of 1/3
 *   per ring, over r).
 * GetCatalogueEntry() lists them. HEAT is left to vtkHeatKernelSignature (its multi-scale
 * form). SAL looks 4·R·r far (the surround's 2σ cut-off; with spheres at every vertex within
 * that Euclidean distance, as Lee et al., connected or not): the slowest sampling, as in the
 * survey.
 *
 * Open meshes: a ring the boundary cuts is *partial* (any sampler): its samples cover the part
 * on the surface (LEN and AREA count only that part; FIT and ANCE fit what there is); counted
 * in `PartialRings`. A ring whose region holds the whole connected component is *empty*: its
 * samplings repeat the vertex's value (0 for DP and ND), LEN is 0; counted in `EmptyRings`.
 *
 * Output arrays (the input's arrays passed through):
 * - `<Metric>_<Sampling>` or `LEN`, `AREA` (point, vtkDoubleArray): one per requested
 *   descriptor (array names keep the survey's names, an exception to PascalCase), R × S
 *   components named `R<k>_<statistic>` (`R1_P0` … `R5_P100`, `R2_Min`, `R3_StdDev`; ND:
 *   `ND1_R1_P10`, `ND2_…`; LEN/AREA/MOV: `R<k>`; FIT/ANCE: `R<k>_Mean`, `R<k>_Gauss`; SAL:
 *   `R<k>_Saliency`), VERT one component `Value`. Units: DP in the
 *   mesh's length unit, ND radians, Mean 1/length, Gauss 1/length², SI and CI dimensionless,
 *   SDF as its array, FIT and ANCE 1/length and 1/length², SAL as its field, LEN, AREA and MOV
 *   dimensionless.
 * - `RingSpacing` (field, vtkDoubleArray, 1): r used.
 * - `PartialRings`, `EmptyRings` (field, vtkIdTypeArray, 1): (vertex, ring) pairs.
 *
 * @warning Faces are oriented consistently first (closed components outward); the largest ring
 * (R·r) must not exceed B. SDF descriptors need the ShapeDiameter point array.
 *
 * @sa vtkShapeDiameterFunction
 */
#ifndef vtkRingDescriptors_h
#define vtkRingDescriptors_h

#include "SelfSimDescriptorsModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMDESCRIPTORS_EXPORT vtkRingDescriptors : public vtkPolyDataAlgorithm
{
public:
  static vtkRingDescriptors* New();
  vtkTypeMacro(vtkRingDescriptors, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Comma-separated descriptor names from the catalogue, e.g. "ND-HIST,Mean-DIST,LEN".
  /// Default "ND-HIST".
  vtkSetStringMacro(Descriptors);
  vtkGetStringMacro(Descriptors);
  ///@}

  ///@{
  /// R, the number of rings. Default 5, range [1, 50].
  vtkSetClampMacro(NumberOfRings, int, 1, 50);
  vtkGetMacro(NumberOfRings, int);
  ///@}

  ///@{
  /// r, the ring spacing in the mesh's length unit; 0 uses the survey's 0.0375·B/R (B in the
  /// principal axes). A shape whose principal moments are equal but which is not round (a
  /// cube, a jack) has no preferred axes, so its B changes as it turns: set r there (as
  /// vtkDescriptorSensitivity does for a cohort). Default 0, range [0, 1e300].
  vtkSetClampMacro(RingSpacing, double, 0.0, 1e300);
  vtkGetMacro(RingSpacing, double);
  ///@}

  ///@{
  /// Samples per ring length 2πr: samples are taken every 2πr/SamplesPerRing along the rings
  /// (ring k gets about k·SamplesPerRing). Default 20 (the survey), range [3, 1000].
  vtkSetClampMacro(SamplesPerRing, int, 3, 1000);
  vtkGetMacro(SamplesPerRing, int);
  ///@}

  enum RingSamplers
  {
    SphereSampler = 0,
    GeodesicSampler = 1,
    ExponentialMapSampler = 2
  };

  ///@{
  /// How rings are found (Algorithms.md §8.2): SphereSampler intersects spheres |x − p| = ρ
  /// (Euclidean); GeodesicSampler takes isolines of the geodesic distance from p (fast marching);
  /// ExponentialMapSampler isolines of |u| for the discrete exponential map u (Schmidt et al.
  /// 2006). Default SphereSampler, range [0, 2]. The same distance bounds the SAL neighbourhoods.
  vtkSetClampMacro(RingSampler, int, SphereSampler, ExponentialMapSampler);
  vtkGetMacro(RingSampler, int);
  void SetRingSamplerToSphere() { this->SetRingSampler(SphereSampler); }
  void SetRingSamplerToGeodesic() { this->SetRingSampler(GeodesicSampler); }
  void SetRingSamplerToExponentialMap() { this->SetRingSampler(ExponentialMapSampler); }
  ///@}

  ///@{
  /// Edge rings of neighbours in each vertex's curvature fit. Default 2, range [1, 5].
  vtkSetClampMacro(CurvatureRings, int, 1, 5);
  vtkGetMacro(CurvatureRings, int);
  ///@}

  ///@{
  /// The point array used as the SDF metric. Default `ShapeDiameter`.
  vtkSetStringMacro(ShapeDiameterArrayName);
  vtkGetStringMacro(ShapeDiameterArrayName);
  ///@}

  /// The catalogue: every descriptor name, in a fixed order.
  static int GetNumberOfCatalogueEntries();
  static const char* GetCatalogueEntry(int i);

protected:
  vtkRingDescriptors();
  ~vtkRingDescriptors() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* Descriptors = nullptr;
  int NumberOfRings = 5;
  double RingSpacing = 0.0;
  int SamplesPerRing = 20;
  int CurvatureRings = 2;
  int RingSampler = SphereSampler;
  char* ShapeDiameterArrayName = nullptr;

private:
  vtkRingDescriptors(const vtkRingDescriptors&) = delete;
  void operator=(const vtkRingDescriptors&) = delete;
};

#endif
