// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimCurvature.h
 * @brief Per-vertex curvatures by a local quadric fit, and Koenderink's shape index and
 * curvedness (Algorithms.md §8.1).
 *
 * No VTK inside. At every vertex the neighbours within a few edge rings are written in the
 * frame of the vertex normal and h(u, v) = a u² + b uv + c v² + d u + e v is fitted by least
 * squares (the linear terms absorb an imprecise normal); the curvatures are those of the fitted
 * height field at the vertex (Monge patch formulas). Convex is positive: a sphere of radius R
 * with outward normals has mean curvature 1/R and Gaussian curvature 1/R². Boundary vertices
 * fit their one-sided neighbourhood (no angle defect is involved, unlike vtkCurvatures).
 */
#ifndef selfsimCurvature_h
#define selfsimCurvature_h

#include "SelfSimDescriptorsModule.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <vector>

namespace selfsim
{

struct Curvatures
{
  /// #V mean curvature H = (k1 + k2)/2 (1/length), positive where convex.
  Eigen::VectorXd Mean;
  /// #V Gaussian curvature K = k1·k2 (1/length²).
  Eigen::VectorXd Gaussian;
  /// #V principal curvatures, k1 ≥ k2.
  Eigen::VectorXd Maximum, Minimum;
};

/**
 * Curvatures of (V #V×3, F #F×3) with N (#V×3, unit, outward) the vertex normals, fitting the
 * neighbours within `rings` edge rings (more where fewer than 6 neighbours are found, up to
 * rings + 2). Vertices without enough neighbours get 0. Parallel; independent of the thread
 * count.
 */
SELFSIMDESCRIPTORS_EXPORT Curvatures EstimateCurvatures(
  const VertexMatrix& V, const FaceMatrix& F, const Eigen::MatrixXd& N, int rings = 2);

/**
 * Mean and Gaussian curvature at p (normal unit, outward) of the height field
 * h = a u² + b uv + c v² + d u + e v fitted to points (at least 5) by least squares, rows
 * weighted by weights (empty: all 1), in the frame of the normal. Convex positive. False (and
 * 0) when there are too few points or the fit degenerates.
 */
SELFSIMDESCRIPTORS_EXPORT bool FitQuadraticPatch(const Eigen::Vector3d& p,
  const Eigen::Vector3d& normal, const std::vector<Eigen::Vector3d>& points,
  const std::vector<double>& weights, double& H, double& K);

/**
 * Goldfeather & Interrante's cubic-order fit (ACM TOG 2004, "ANCE"): the height field
 * ½a u² + b uv + ½c v² + d u³ + e u²v + f uv² + g v³ fitted to the positions and normals of
 * points (normals per point, unit), each giving its height and two slopes; curvatures from the
 * Weingarten matrix [[a, b], [b, c]]. Convex positive. False with fewer than 7 equations.
 */
SELFSIMDESCRIPTORS_EXPORT bool FitCubicPatch(const Eigen::Vector3d& p,
  const Eigen::Vector3d& normal, const std::vector<Eigen::Vector3d>& points,
  const std::vector<Eigen::Vector3d>& normals, double& H, double& K);

/// Koenderink & van Doorn's shape index (2/π)·atan((k1 + k2)/(k1 − k2)), in [−1, 1]: 1 a cap,
/// 0 a saddle, −1 a cup (±1 at umbilics by the sign of k1 + k2; 0 at flat points).
SELFSIMDESCRIPTORS_EXPORT double ShapeIndex(double k1, double k2);

/// Koenderink & van Doorn's curvedness on a log scale, (2/π)·ln max(√((k1² + k2²)/2), floor),
/// as the survey uses it ("arctan and log"); floor (1/length, > 0) keeps flat points finite.
SELFSIMDESCRIPTORS_EXPORT double Curvedness(double k1, double k2, double floor);

} // namespace selfsim

#endif
