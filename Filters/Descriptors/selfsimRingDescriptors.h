// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimRingDescriptors.h
 * @brief The survey's ring-based and expanding local descriptors (Algorithms.md §8.3–8.5) on
 * rings from any of the three samplers (selfsimRings.h): a catalogue of `<Metric>-<Sampling>`
 * names and one pass over the rings computing any subset of it.
 *
 * No VTK inside. Metrics: DP (signed distance of the ring samples to the plane fitted to the
 * ring, oriented by the vertex normal), ND (two angles per sample, Algorithms.md §8.3: the sample's
 * normal against the vertex normal in the plane of the normal and the sample; the next sample's
 * normal against this sample's in the plane of its normal and the step along the ring; both signed,
 * positive where the normals open up as on a convex surface), and vertex fields interpolated
 * barycentrically at the samples: Mean, Gauss, SI, CI, SDF. Samplings per ring: MIN, MAX, AVG,
 * MMA (min, max, average), DIST (0/10/50/90/100 %), HIST (0/10/30/50/70/90/100 %), AS (mean,
 * standard deviation); VERT is the vertex's own value and SAL Lee, Varshney and Jacobs' mesh
 * saliency (SIGGRAPH 2005) |G(σ) − G(2σ)| with σ the ring's radius, G(σ) the field's mean over
 * the vertices within 2σ weighted by exp(−d²/2σ²) — with spheres every vertex within the
 * Euclidean distance, as Lee et al. (connected or not), with geodesic disks and exponential
 * maps the sampler's neighbourhood (vertex fields only: DP and ND have no vertex value). Expanding:
 * LEN (ring length over its radius, 2π on a plane), AREA (surface area inside the ring over the
 * radius squared, π on a plane), FIT (mean and Gaussian curvature of the quadratic height field
 * over the vertex's tangent plane fitted to the vertices inside the ring and the ring's samples,
 * weighted by exp(−(d/ρ)²)) and ANCE (the same two from Goldfeather and Interrante's cubic fit to
 * the vertex and the ring's samples with their interpolated normals); iterative: MOV (the distance
 * a vertex has moved after 3k iterations of umbrella smoothing with step 1/3, over the ring spacing
 * r, for ring k). HEAT is not in the catalogue: the HKS (vtkHeatKernelSignature) is its multi-scale
 * form.
 */
#ifndef selfsimRingDescriptors_h
#define selfsimRingDescriptors_h

#include "SelfSimDescriptorsModule.h"
#include "selfsimRings.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace selfsim
{

/// The quantity sampled along a ring; None for the expanding descriptors.
enum class RingMetric
{
  None,
  DP,
  ND,
  Mean,
  Gauss,
  SI,
  CI,
  SDF
};

/// How the samples of a ring are summarised, or which expanding descriptor it is.
enum class RingSampling
{
  VERT,
  SAL,
  MIN,
  MAX,
  AVG,
  MMA,
  DIST,
  HIST,
  AS,
  LEN,
  AREA,
  FIT,
  ANCE,
  MOV
};

/// The catalogue's names of a metric ("" for None) and of a sampling.
SELFSIMDESCRIPTORS_EXPORT std::string RingMetricName(RingMetric metric);
SELFSIMDESCRIPTORS_EXPORT std::string RingSamplingName(RingSampling sampling);

struct SELFSIMDESCRIPTORS_EXPORT RingDescriptorSpec
{
  RingMetric Metric = RingMetric::None;
  RingSampling Sampling = RingSampling::VERT;
  /// The array name: `<Metric>_<Sampling>` or `LEN`, `AREA`, `FIT`, `ANCE`, `MOV`.
  std::string ArrayName() const;
  /// Values per ring (per vertex for VERT), times 2 for ND.
  int ComponentsPerRing() const;
  bool PerRing() const { return this->Sampling != RingSampling::VERT; }
  /// A metric read from a vertex field (Mean, Gauss, SI, CI, SDF: the fields' keys).
  bool FieldMetric() const;
};

/**
 * One step of umbrella smoothing: every vertex of V (#V×3) moves `step` of the way to the mean
 * of its neighbours (CSR from VertexNeighbours); isolated vertices stay. Parallel.
 */
SELFSIMDESCRIPTORS_EXPORT VertexMatrix UmbrellaSmoothingStep(const VertexMatrix& V,
  const std::vector<int>& offsets, const std::vector<int>& neighbours, double step);

/// Every descriptor name the catalogue holds (`ND-HIST`, `Mean-VERT`, `LEN`, …), in order.
SELFSIMDESCRIPTORS_EXPORT std::vector<std::string> RingDescriptorCatalogue();

/// The items of a comma-separated list, trimmed of blanks, empty ones left out.
SELFSIMDESCRIPTORS_EXPORT std::vector<std::string> SplitList(const std::string& text);

/// Parses one name (case as in the catalogue); "" on success, else a message.
SELFSIMDESCRIPTORS_EXPORT std::string ParseRingDescriptor(
  const std::string& name, RingDescriptorSpec& spec);

/// Component names of a descriptor with `rings` rings, e.g. R1_P0 … R5_P100, ND1_R1_Min …
SELFSIMDESCRIPTORS_EXPORT std::vector<std::string> RingDescriptorComponentNames(
  const RingDescriptorSpec& spec, int rings);

struct RingDescriptorOptions
{
  int NumberOfRings = 5;
  /// Ring spacing r (radii r, 2r, …); the survey's 0.0375·B/R.
  double Spacing = 0.0;
  /// Resampling step along the rings; the survey's 2πr/20.
  double SampleSpacing = 0.0;
  RingSampler Sampler = RingSampler::Sphere;
};

struct RingDescriptorStatistics
{
  long long PartialRings = 0; ///< (vertex, ring) pairs cut open by the mesh boundary
  long long EmptyRings = 0;   ///< (vertex, ring) pairs whose sphere holds the whole component
};

/**
 * Computes the descriptors specs for every vertex of (V, F) with unit outward normals N (#V×3)
 * and the vertex fields the specs need (by metric name: Mean, Gauss, SI, CI, SDF → #V).
 * values[i] gets #V × (components of specs[i]). An empty ring gives every sampling the
 * vertex's own value (0 for DP and ND), LEN 0 and AREA the whole component's area over ρ².
 * Throws selfsim::Error when a field a spec needs is missing.
 * Vertices are processed in parallel blocks; progress (if set) is called between blocks from
 * the calling thread and may stop the computation (returns false then).
 */
SELFSIMDESCRIPTORS_EXPORT bool ComputeRingDescriptors(const VertexMatrix& V, const FaceMatrix& F,
  const Eigen::MatrixXd& N, const std::map<std::string, Eigen::VectorXd>& fields,
  const std::vector<RingDescriptorSpec>& specs, const RingDescriptorOptions& options,
  std::vector<Eigen::MatrixXd>& values, RingDescriptorStatistics& statistics,
  const ProgressCallback& progress = nullptr);

} // namespace selfsim

#endif
