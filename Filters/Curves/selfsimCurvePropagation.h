// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimCurvePropagation.h
 * @brief The k placements of a curve's shape elsewhere on the surface where the signature along
 * it matches the source best (Algorithms.md §7.6): random seeds, L-BFGS on the
 * rigid motion (x, y, θ), non-maximum suppression.
 *
 * No VTK inside. The source curve is unrolled once; its shape is the unrolled points relative to
 * the first. Global step: Seeds random faces (deterministic from RandomSeed), the shape laid
 * down from each face's centroid at Orientations angles (the face's own unrolled frame), each
 * placement ranked by the energy E = Σ (φ(P_i) − φ(Q_i))². Local step: L-BFGS (LBFGSpp,
 * Nocedal–Wright strong-Wolfe line search) on (x, y, θ) from the best placements that do not
 * start on a taken face, with the analytic gradient; a placement that leaves the surface costs
 * +∞ to the line search, and a failed line search keeps the best point seen. Then the results in
 * order of energy, dropping any that shares a cover face with the source, a blocked face or one
 * already kept; while fewer than Suggestions survive, the next batch of seeds is refined (at
 * most Rounds batches).
 */
#ifndef selfsimCurvePropagation_h
#define selfsimCurvePropagation_h

#include "SelfSimCurvesModule.h"
#include "selfsimSurfaceCurve.h"

#include <vector>

namespace selfsim
{

struct PropagationOptions
{
  int Suggestions = 5;
  int Seeds = 500;
  unsigned int RandomSeed = 1;
  int Orientations = 8;
  /// How many of the best seeded placements are optimised per round (at least 4 · Suggestions).
  int Refine = 40;
  /// Rounds of refinement: another batch is refined while fewer than Suggestions survive.
  int Rounds = 4;
  int MaximumIterations = 50;
  /// Per face (empty, or one per face): 1 where no suggestion may lie (e.g. faces labeled by
  /// accepted or rejected suggestions).
  std::vector<char> Blocked;
  /// Central finite differences for the gradient instead of eqs. 8–12 (what the reference
  /// code does; for comparisons).
  bool FiniteDifferenceGradient = false;
};

struct CurveSuggestion
{
  SurfaceCurve Curve;
  CurveCover Cover;
  double Energy = 0.0;
};

struct PropagationStatistics
{
  int ValidSeeds = 0; ///< seeded placements that stayed on the surface
  int Optimised = 0;  ///< placements refined by L-BFGS
  int LineSearchFailures = 0;
  double SeedSeconds = 0.0, OptimiseSeconds = 0.0;
};

/**
 * Suggestions for source on surface with the vertex signature phi (#V). Fewer than asked when
 * fewer non-overlapping placements exist. Deterministic; seeds are optimised in parallel.
 */
SELFSIMCURVES_EXPORT std::vector<CurveSuggestion> PropagateCurve(const CurveSurface& surface,
  const Eigen::VectorXd& phi, const SurfaceCurve& source, const PropagationOptions& options,
  PropagationStatistics* statistics = nullptr);

} // namespace selfsim

#endif
