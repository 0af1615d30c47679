// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimIntrinsicDelaunay.h
 * @brief The intrinsic Delaunay triangulation of a triangle mesh, by edge flips on edge lengths
 * (Bobenko and Springborn 2007; Fisher, Springborn, Schröder and Bobenko 2007), and the
 * operators the heat method needs on it (Documentation/Algorithms.md §2.4).
 *
 * No VTK inside. The surface stays the same polyhedron, with the same vertices; only its
 * triangulation changes: an edge whose two opposite angles sum to more than π is replaced by
 * the other diagonal of the two triangles laid out flat, its length measured in that layout.
 * On the result every cotangent weight is ≥ 0, so the cotangent Laplacian obeys the maximum
 * principle however poor the input's triangles are (slivers, fans of long thin triangles),
 * which is where the extrinsic operators make the heat method fail.
 */
#ifndef selfsimIntrinsicDelaunay_h
#define selfsimIntrinsicDelaunay_h

#include "SelfSimMeshModule.h"
#include "selfsimMeshOperators.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

namespace selfsim
{
struct IntrinsicTriangulation
{
  /// #F×3 vertex indices (the input's vertices; as many faces as the input).
  FaceMatrix Faces;
  /// #F×3: Lengths(f, c) is the length of the edge opposite corner c of face f.
  Eigen::MatrixXd Lengths;
  /// How many edges were flipped.
  int Flips = 0;
  /// False when the flips stopped at their cap (100 per face) before every flippable edge was
  /// Delaunay (only rounding between nearly co-circular diagonals could cause it).
  bool Delaunay = true;
};

/// The intrinsic Delaunay triangulation of (V #V×3, F #F×3). Boundary edges, edges of more than
/// two faces, edges between faces that run along them in the same direction and edges of
/// degenerate faces are not flipped, so the weights of those edges may stay negative.
SELFSIMMESH_EXPORT IntrinsicTriangulation IntrinsicDelaunay(
  const VertexMatrix& V, const FaceMatrix& F);

/// The cotangent Laplacian of a triangulation given by its edge lengths (#V×#V; negative
/// semi-definite, the convention of selfsim::CotangentLaplacian; every diagonal entry stored;
/// degenerate faces, as the extrinsic operators define them, left out).
SELFSIMMESH_EXPORT SparseMatrix IntrinsicCotangentLaplacian(
  const IntrinsicTriangulation& triangulation, int vertices);

/// The areas of its faces (#F, Heron's formula, 0 for degenerate lengths).
SELFSIMMESH_EXPORT Eigen::VectorXd IntrinsicFaceAreas(const IntrinsicTriangulation& triangulation);

/// The gradient operator (2·#F × #V): rows f and f + #F are the two components of the gradient
/// in face f's own flat layout (corner 0 at the origin, corner 1 on the +x axis, corner 2 above).
SELFSIMMESH_EXPORT SparseMatrix IntrinsicGradient(
  const IntrinsicTriangulation& triangulation, int vertices);
} // namespace selfsim

#endif
