// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSpectralSignatures.h
 * @brief Heat and wave kernel signatures from Laplace–Beltrami eigenpairs (Algorithms.md §4.3–4.4).
 *
 * Inputs: k eigenvalues (ascending) and the #V×k M-orthonormal eigenvectors. Eigenvalues
 * below ZeroEigenvalue(λ) (the constants of each component) are skipped where the formulas
 * say so (time and energy ranges, WKS); HKS sums over all of them, as Sun et al.
 */
#ifndef selfsimSpectralSignatures_h
#define selfsimSpectralSignatures_h

#include "SelfSimSignaturesModule.h"

#include <Eigen/Core>

namespace selfsim
{

/// Eigenvalues at most this are treated as zero: 1e-8 times the largest one.
SELFSIMSIGNATURES_EXPORT double ZeroEigenvalueThreshold(const Eigen::VectorXd& eigenvalues);

/// count times log-spaced in [4 ln 10 / λ_max, 4 ln 10 / λ_first non-zero] (Sun et al. 2009).
SELFSIMSIGNATURES_EXPORT Eigen::VectorXd HeatKernelTimes(
  const Eigen::VectorXd& eigenvalues, int count);

/// #V×#times HKS(x, t) = Σ_k exp(−λ_k t) φ_k(x)². With heatTraceScaling each column is
/// divided by the heat trace Σ_k exp(−λ_k t) and multiplied by the mesh area: its
/// area-weighted mean is then 1 and it does not change when the mesh is scaled.
SELFSIMSIGNATURES_EXPORT Eigen::MatrixXd HeatKernelSignature(const Eigen::VectorXd& eigenvalues,
  const Eigen::MatrixXd& eigenvectors, const Eigen::VectorXd& times, bool heatTraceScaling = false,
  double area = 1.0);

enum class WaveKernelVariant
{
  /// Aubry et al. 2011: energies linear in [log λ₂, log λ_max / 1.02], σ = 6·(e₂ − e₁).
  Aubry,
  /// pyFM: σ = 7·(log λ_max − log λ₂)/N, energies in [log λ₂ + 2σ, log λ_max − 2σ].
  PyFM
};

/// count energies (log-eigenvalue units) and writes the Gaussian width sigma.
SELFSIMSIGNATURES_EXPORT Eigen::VectorXd WaveKernelEnergies(
  const Eigen::VectorXd& eigenvalues, int count, WaveKernelVariant variant, double& sigma);

/// #V×#energies WKS(x, e) = C_e Σ_k φ_k(x)² exp(−(e − log λ_k)²/(2σ²)), C_e = 1/Σ_k exp(…),
/// over the non-zero eigenvalues: a weighted mean of φ_k², so Σ_x M_xx WKS(x, e) = 1.
SELFSIMSIGNATURES_EXPORT Eigen::MatrixXd WaveKernelSignature(const Eigen::VectorXd& eigenvalues,
  const Eigen::MatrixXd& eigenvectors, const Eigen::VectorXd& energies, double sigma);

} // namespace selfsim

#endif
