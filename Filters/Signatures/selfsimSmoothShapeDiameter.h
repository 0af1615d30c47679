// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSmoothShapeDiameter.h
 * @brief The smoothed shape diameter signature (Algorithms.md §3.8–3.13): for every scale
 * t, f_t minimises (1−t)∫(f − s)² + t∫‖Hess f‖², i.e. ((1−t)M + tQ) f = (1−t) M s.
 *
 * The mesh is scaled to unit area first (Q ∝ size⁻², M ∝ size², so without it the same t
 * smooths a mesh differently at another size). With λ = t/(1−t) every system is
 * (M + λQ) f = M s; its component in the kernel of Q (constants, and affine functions on flat
 * components) is exactly that of s for every λ, so the solver splits it off, solves for the
 * rest and keeps the M-weighted mean of s exactly; t = 1 is the limit, that projection alone.
 */
#ifndef selfsimSmoothShapeDiameter_h
#define selfsimSmoothShapeDiameter_h

#include "SelfSimSignaturesModule.h"
#include "selfsimMeshOperators.h"
#include "selfsimTriangleMesh.h"

#include <string>

namespace selfsim
{

enum class SmoothingSolver
{
  /// A new SimplicialLDLT of (1−t)M + tQ for every scale: the published code's method, kept
  /// as the reference.
  Direct,
  /// Factorise at a few anchor values of λ, solve every scale by conjugate gradients
  /// preconditioned with the nearest anchor (warm-started along the scales); scales with a
  /// small λ need no factorisation at all (M-diagonal preconditioner). The default.
  Anchored
};

struct SmoothShapeDiameterOptions
{
  MassMatrixType Mass = MassMatrixType::Voronoi;
  SmoothingSolver Solver = SmoothingSolver::Anchored;
  /// Ratio of λ a window of scales sharing one factorisation spans, each window allowed 25%
  /// more (CG's condition number in a window ≤ 1.25·ratio).
  double AnchorRatio = 100.0;
  /// Stop when ‖residual‖ ≤ Tolerance·‖M s‖, or at the residual's roundoff floor when that is
  /// larger (sliver meshes). 1e-10 keeps columns within ~1e-10 of the exact solution where the
  /// floor is lower; 1e-12 costs 1.6× the time.
  double Tolerance = 1e-10;
  int MaximumIterations = 300;
};

struct SmoothShapeDiameterStatistics
{
  int NumberOfFactorizations = 0;
  long long NumberOfIterations = 0;
  /// Largest relative residual left by the iterative solves (0 for direct ones).
  double LargestResidual = 0.0;
};

/// t = i/count, i = 0..count−1 (Algorithm 1).
SELFSIMSIGNATURES_EXPORT Eigen::VectorXd PaperScaleGrid(int count);

/**
 * count scales uniform in log ℓ, ℓ the smoothing length, from the mean edge length of the mesh
 * scaled to unit area to 0.3 (where measured fields keep about 1% of their spread);
 * t = ℓ⁴/(1 + ℓ⁴).
 */
SELFSIMSIGNATURES_EXPORT Eigen::VectorXd LogLengthScaleGrid(
  const VertexMatrix& V, const FaceMatrix& F, int count);

/// ℓ = (t/(1−t))^{1/4}, the smoothing length of scale t in unit-area units.
SELFSIMSIGNATURES_EXPORT double SmoothingLength(double t);

/**
 * #V×#scales signature of s (#V) at the scales t (each in [0, 1]). Vertices used by no
 * face, and vertices that no Hessian sample sees (every face of theirs lies on the boundary,
 * e.g. a grid corner cut off by a diagonal), keep their value of s: they are decoupled. Columns are
 * computed independently (in parallel over anchors), so the result does not depend on the number of
 * threads.
 */
SELFSIMSIGNATURES_EXPORT Eigen::MatrixXd SmoothShapeDiameter(const VertexMatrix& V,
  const FaceMatrix& F, const Eigen::VectorXd& s, const Eigen::VectorXd& scales,
  const SmoothShapeDiameterOptions& options = {},
  SmoothShapeDiameterStatistics* statistics = nullptr, const ProgressCallback& progress = {});

} // namespace selfsim

#endif
