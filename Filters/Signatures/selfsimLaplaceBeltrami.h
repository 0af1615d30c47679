// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimLaplaceBeltrami.h
 * @brief The smallest eigenpairs of the Laplace–Beltrami operator, −L φ = λ M φ (Algorithms.md
 * §4.1–4.2), with Spectra's shift-invert Lanczos and one sparse LDLT factorisation.
 *
 * Computed on a unit-area copy of the mesh (the shift is in those units, as in pyFM), then
 * returned in the mesh's units: λ scales like size⁻², φ like size⁻¹ so that φᵀMφ = 1.
 * Vertices used by no face are left out (their eigenvector entries are 0).
 */
#ifndef selfsimLaplaceBeltrami_h
#define selfsimLaplaceBeltrami_h

#include "SelfSimSignaturesModule.h"
#include "selfsimMeshOperators.h"
#include "selfsimTriangleMesh.h"

#include <string>

namespace selfsim
{

struct EigenpairOptions
{
  /// Number of eigenpairs (clamped below the number of vertices).
  int Count = 200;
  /// Shift of the shift-invert transform, unit-area units (pyFM: −0.01).
  double Shift = -0.01;
  /// Spectra's relative tolerance on the Ritz values (of each slice).
  double Tolerance = 1e-10;
  int MaximumIterations = 1000;
  MassMatrixType Mass = MassMatrixType::Voronoi;
  /// Spectrum slices solved independently and in parallel (0: about one per 50 eigenpairs).
  int Slices = 0;
};

struct EigenpairResult
{
  bool Converged = false;
  /// Why it failed (names k, the tolerance and the iterations reached), or a clamping note.
  std::string Message;
  /// k eigenvalues, ascending (mesh units⁻²). One ~0 per connected component.
  Eigen::VectorXd Values;
  /// #V×k eigenvectors, M-orthonormal.
  Eigen::MatrixXd Vectors;
  /// Restarts of the slowest slice.
  int Iterations = 0;
};

SELFSIMSIGNATURES_EXPORT EigenpairResult LaplaceBeltramiEigenpairs(
  const VertexMatrix& V, const FaceMatrix& F, const EigenpairOptions& options = {});

} // namespace selfsim

#endif
