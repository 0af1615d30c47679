// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimWeightedEdit.h
 * @brief Geometric edits scaled by a per-vertex weight (Documentation/Algorithms.md §11.7):
 * Laplacian smoothing and displacement along the normals. No VTK inside.
 */
#ifndef selfsimWeightedEdit_h
#define selfsimWeightedEdit_h

#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <functional>

namespace selfsim
{
/**
 * iterations steps of weighted umbrella smoothing, each from the previous positions (Jacobi: the
 * result does not depend on the vertex order or the threads): v ← v + relaxation·w(v)·(mean of
 * v's edge neighbours − v). V is #V×3, F #F×3, weights #V in [0, 1]; returns the new #V×3.
 * Vertices without neighbours stay. progress(fraction) is called after every step and stops
 * the smoothing when it returns false (then the positions reached so far are returned).
 */
Eigen::MatrixXd WeightedLaplacianSmoothing(const VertexMatrix& V, const FaceMatrix& F,
  const Eigen::VectorXd& weights, int iterations, double relaxation,
  const std::function<bool(double)>& progress = {});
} // namespace selfsim

#endif
