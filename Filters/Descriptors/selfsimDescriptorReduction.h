// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimDescriptorReduction.h
 * @brief PCA reduction and the survey's percentile normalisation of per-vertex descriptors
 * (Algorithms.md §8.6–8.8), as a transform that can be fitted on one mesh, saved as
 * JSON and applied to others.
 *
 * No VTK inside. PCA over all vertices; components are kept while their eigenvalue is at least
 * KeepFraction of the first (or a fixed count); the first component's sign makes it correlate
 * positively with the orientation field (mean curvature, or Gaussian for Gaussian-based
 * descriptors), every other one's makes its largest loading positive. Each kept coordinate is
 * then normalised: its sorted values are split at the 0, 10, 30, 70, 90, 100 % ranks, each bin
 * mapped linearly onto its own percentile range and bent 0–3 times by the normalised forms of
 * the survey's eq. 1, f₁(x) = (e^{x²} − 1)/(e − 1) or f₂(x) = 1 − (e^{(1−x)²} − 1)/(e − 1),
 * choosing the map closest to a line (least Σ|map(x) − rank|). Values outside the fitted range
 * (another mesh) are clamped to [0, 1].
 *
 * AS descriptors (mean μ and standard deviation s per ring, in consecutive pairs) are compared,
 * as the survey prescribes, by the symmetrised Kullback–Leibler divergence of the normal
 * distributions they describe, summed over the pairs:
 * KL(x, y) = Σ [(s_x² − s_y²)² + (μ_x − μ_y)²(s_x² + s_y²)] / (2 s_x² s_y²), with s² the
 * variance plus a floor (1% of the pair's median positive variance) so that a flat ring does not
 * divide by zero. KL grows like a squared distance (for equal s it is (μ_x − μ_y)²/s²), so it
 * is the squared dissimilarity of classical MDS: on L landmarks chosen by farthest-point
 * sampling in KL (the survey's 5R), B = −½ J D J is decomposed and coordinates kept by the same
 * rule as PCA's; every vertex (landmarks included) is then placed by landmark MDS (de Silva &
 * Tenenbaum 2004), y = −½ Λ^{−½} Vᵀ (δ − δ̄), δ its divergences to the landmarks and δ̄ the
 * landmarks' mean column, and normalised by the percentile maps.
 */
#ifndef selfsimDescriptorReduction_h
#define selfsimDescriptorReduction_h

#include "SelfSimDescriptorsModule.h"
#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace selfsim
{

/// The piecewise map of one coordinate onto [0, 1].
struct SELFSIMDESCRIPTORS_EXPORT PercentileMap
{
  /// Values at the 0, 10, 30, 70, 90, 100 % ranks.
  std::array<double, 6> Edges{};
  /// Per bin: 0 linear, 1 f₁, 2 f₂; applied Count times.
  std::array<int, 5> Function{}, Count{};
  double Apply(double value) const;
};

/// The percentile bounds 0, .1, .3, .7, .9, 1.
extern const std::array<double, 6> PercentileBounds;

/// Fits the map to values (any order, at least one).
SELFSIMDESCRIPTORS_EXPORT PercentileMap FitPercentileMap(std::vector<double> values);

/// How a transform reduces a descriptor: principal components, or for AS descriptors the
/// symmetric KL divergences to landmarks embedded by MDS (Algorithms.md §8.6–8.8).
enum class ReductionMethod
{
  PCA,
  KLMDS
};

/// The method's name in transform files: "pca" or "kl-mds".
SELFSIMDESCRIPTORS_EXPORT std::string ReductionMethodName(ReductionMethod method);

struct SELFSIMDESCRIPTORS_EXPORT DescriptorTransform
{
  ReductionMethod Method = ReductionMethod::PCA;
  std::string Descriptor;
  /// d: the descriptor's dimension.
  int InputDimension = 0;
  /// d: the mean removed before projecting.
  Eigen::VectorXd Mean;
  /// d×k: the kept components (columns, unit length, signed).
  Eigen::MatrixXd Components;
  /// d: every eigenvalue, largest first.
  Eigen::VectorXd Eigenvalues;
  /// k: the normalisation of each kept coordinate.
  std::vector<PercentileMap> Maps;

  /// kl-mds only. L×d: the landmarks' descriptors.
  Eigen::MatrixXd Landmarks;
  /// kl-mds only. d/2: the variance floor of each (mean, standard deviation) pair.
  Eigen::VectorXd VarianceFloors;
  /// kl-mds only. L: the mean of each column of the landmarks' divergence matrix.
  Eigen::VectorXd LandmarkMean;
  /// kl-mds only. k×L: −½ Λ^{−½} Vᵀ (the landmark MDS map; Eigenvalues holds B's, length L).
  Eigen::MatrixXd Projection;

  /// The divergences of the rows of X (n×d) to the landmarks (n×L). kl-mds only.
  Eigen::MatrixXd Divergences(const Eigen::MatrixXd& X) const;

  /// Projects and normalises X (n×d) → n×k in [0, 1].
  Eigen::MatrixXd Apply(const Eigen::MatrixXd& X) const;
};

struct ReductionOptions
{
  /// Keep components whose eigenvalue is at least this fraction of the first.
  double KeepFraction = 0.1;
  /// A fixed number of components instead (0: by KeepFraction).
  int NumberOfComponents = 0;
};

/**
 * Fits the transform to X (n×d, n ≥ 2) with orientation (n, may be empty: then the largest
 * loading rule is used for the first component too). Deterministic.
 */
SELFSIMDESCRIPTORS_EXPORT DescriptorTransform FitDescriptorTransform(const std::string& descriptor,
  const Eigen::MatrixXd& X, const Eigen::VectorXd& orientation, const ReductionOptions& options);

/**
 * Fits the KL + MDS transform of an AS descriptor X (n×d, d even: (mean, standard deviation)
 * pairs, n ≥ 2) with `landmarks` landmarks (clamped to [2, n]); the first coordinate is
 * oriented by orientation as PCA's is, the others so that their largest landmark coordinate is
 * positive. Deterministic: the first landmark is the vertex farthest from vertex 0.
 */
SELFSIMDESCRIPTORS_EXPORT DescriptorTransform FitDivergenceTransform(const std::string& descriptor,
  const Eigen::MatrixXd& X, const Eigen::VectorXd& orientation, int landmarks,
  const ReductionOptions& options);

/**
 * The survey's reduction for a descriptor array by its name: KL + MDS with 5R landmarks for
 * `*_AS` (R rings: d/2 pairs, d/4 for ND_AS; d must be even), PCA otherwise.
 */
SELFSIMDESCRIPTORS_EXPORT DescriptorTransform FitSurveyTransform(const std::string& arrayName,
  const Eigen::MatrixXd& X, const Eigen::VectorXd& orientation, const ReductionOptions& options);

/// The moments of a descriptor over many meshes: what a cohort's PCA needs, summed mesh by mesh
/// (and rank by rank) without moving the meshes (Algorithms.md §12.4).
struct SELFSIMDESCRIPTORS_EXPORT DescriptorMoments
{
  /// Rows summed.
  long long Count = 0;
  /// d: Σ x.
  Eigen::VectorXd Sum;
  /// d×d: Σ x xᵀ (symmetric).
  Eigen::MatrixXd Products;
  /// Adds the rows of X (n×d) in order; X's d must match earlier additions.
  void Add(const Eigen::MatrixXd& X);
  /// Adds other's moments (same d).
  void Add(const DescriptorMoments& other);
};

/**
 * Fits a PCA transform from moments (Count ≥ 2): mean Σx/n, covariance Σxxᵀ/n − x̄x̄ᵀ, the same
 * keep rule and largest-loading sign rule as FitDescriptorTransform without orientation; each
 * kept coordinate is normalised by the percentile bins of a normal distribution of its variance
 * (the values have not been kept to rank: edges at ±0.524, ±1.282 and ±3 standard
 * deviations, linear in each bin). Deterministic.
 */
SELFSIMDESCRIPTORS_EXPORT DescriptorTransform FitTransformFromMoments(
  const std::string& descriptor, const DescriptorMoments& moments, const ReductionOptions& options);

/// Whether the array name is an AS descriptor (`*_AS`).
SELFSIMDESCRIPTORS_EXPORT bool IsDivergenceDescriptor(const std::string& arrayName);

/// Symmetrised KL divergence between two AS rows (length d, pairs), with the variance floors.
SELFSIMDESCRIPTORS_EXPORT double SymmetricDivergence(
  const double* x, const double* y, const Eigen::VectorXd& floors);

/// Saves as versioned JSON (format "selfsim-descriptor-transform", version 2; version 1 files,
/// PCA only, are still read), atomically. Throws selfsim::Error when it cannot.
SELFSIMDESCRIPTORS_EXPORT void SaveDescriptorTransform(
  const std::string& path, const DescriptorTransform& transform);

/// Loads and validates everything, into transform only on success; throws selfsim::Error (with
/// what is wrong with the file) otherwise.
SELFSIMDESCRIPTORS_EXPORT void LoadDescriptorTransform(
  const std::string& path, DescriptorTransform& transform);

} // namespace selfsim

#endif
