// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimTriangleMesh.h
 * @brief The kernel-level triangle mesh shared by every SelfSim kernel.
 *
 * Kernels take the vertex and face matrices directly (inputs first, outputs last); this struct
 * only bundles them with the maps back to the VTK input, so that filters can attach results to
 * the right input points and cells.
 */
#ifndef selfsimTriangleMesh_h
#define selfsimTriangleMesh_h

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>

namespace selfsim
{

/// #V×3 vertex positions (one row per vertex, double precision).
using VertexMatrix = Eigen::MatrixXd;
/// #F×3 vertex indices (one row per triangle, counter-clockwise seen from outside).
using FaceMatrix = Eigen::MatrixXi;

/// Called by long kernels from the calling thread with the fraction done (0..1); returning
/// false asks the kernel to stop early (its results are then incomplete).
using ProgressCallback = std::function<bool(double)>;

struct TriangleMesh
{
  /// #V×3 positions.
  VertexMatrix Vertices;
  /// #F×3 zero-based vertex indices.
  FaceMatrix Faces;
  /// #V: the input point id of every vertex (identity when the input was used as is).
  Eigen::VectorXi InputPointIds;
  /// #F: the input cell id each triangle came from (polygons and strips give several).
  Eigen::VectorXi InputCellIds;

  int NumberOfVertices() const { return static_cast<int>(this->Vertices.rows()); }
  int NumberOfFaces() const { return static_cast<int>(this->Faces.rows()); }
};

} // namespace selfsim

#endif
