// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimDescriptorReduction.h
 * @brief PCA reduction and the survey's percentile normalisation of per-vertex descriptors
 * (paper 003 §3.2, ALGORITHMS.md §7), as a transform that can be fitted on one mesh, saved as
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
 */
#ifndef selfsimDescriptorReduction_h
#define selfsimDescriptorReduction_h

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace selfsim
{

/// The piecewise map of one coordinate onto [0, 1].
struct PercentileMap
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
PercentileMap FitPercentileMap(std::vector<double> values);

struct DescriptorTransform
{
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
DescriptorTransform FitDescriptorTransform(const std::string& descriptor, const Eigen::MatrixXd& X,
  const Eigen::VectorXd& orientation, const ReductionOptions& options);

/// Saves as versioned JSON (format "selfsim-descriptor-transform", version 1), atomically.
/// Returns "" or a message.
std::string SaveDescriptorTransform(const std::string& path, const DescriptorTransform& transform);

/// Loads and validates everything into transform only on success; "" or a message.
std::string LoadDescriptorTransform(const std::string& path, DescriptorTransform& transform);

} // namespace selfsim

#endif
