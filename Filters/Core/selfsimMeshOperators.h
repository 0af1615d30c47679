// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimMeshOperators.h
 * @brief Discrete differential operators on triangle meshes (Eigen sparse), following the
 * conventions of Algorithms.md §2.
 *
 * All functions take the #V×3 vertex matrix V and the #F×3 face matrix F first. Degenerate
 * faces (zero area) contribute nothing to any operator: no infinite cotangents, zero gradients.
 */
#ifndef selfsimMeshOperators_h
#define selfsimMeshOperators_h

#include "SelfSimCoreModule.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Sparse>

namespace selfsim
{

using SparseMatrix = Eigen::SparseMatrix<double>;

enum class MassMatrixType
{
  /// Mixed Voronoi areas (Meyer et al. 2003): the default everywhere.
  Voronoi,
  /// One third of every incident face's area.
  Barycentric
};

enum class VertexNormalWeighting
{
  /// Incident face normals weighted by the corner angle (the default).
  Angle,
  /// Weighted by face area (the paper's published code).
  Area,
  /// Unweighted mean.
  Uniform
};

/// Barycentric coordinates of x (projected onto the plane of a, b, c) in that triangle;
/// (1/3, 1/3, 1/3) for a degenerate triangle.
SELFSIMCORE_EXPORT Eigen::Vector3d BarycentricCoordinates(const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& x);

/**
 * The diagonal of the mesh's bounding box in its principal axes (V #V×3): a size of the mesh
 * that, unlike the axis-aligned box's, does not change under rotation.
 */
SELFSIMCORE_EXPORT double PrincipalBoxDiagonal(const VertexMatrix& V);

/// #F face areas.
SELFSIMCORE_EXPORT Eigen::VectorXd FaceAreas(const VertexMatrix& V, const FaceMatrix& F);

/// #F×3 unit face normals (right-hand rule); zero rows for degenerate faces.
SELFSIMCORE_EXPORT Eigen::MatrixXd FaceNormals(const VertexMatrix& V, const FaceMatrix& F);

/// #V×3 unit vertex normals; zero rows for vertices without a non-degenerate face.
SELFSIMCORE_EXPORT Eigen::MatrixXd VertexNormals(const VertexMatrix& V, const FaceMatrix& F,
  VertexNormalWeighting weighting = VertexNormalWeighting::Angle);

/// #F×3 interior angle at each corner (radians).
SELFSIMCORE_EXPORT Eigen::MatrixXd CornerAngles(const VertexMatrix& V, const FaceMatrix& F);

/// #V angle defect: 2π − Σθ at interior vertices, π − Σθ on the boundary (integrated Gaussian
/// curvature plus boundary geodesic curvature, so the sum is 2π·χ for any mesh).
SELFSIMCORE_EXPORT Eigen::VectorXd AngleDefects(const VertexMatrix& V, const FaceMatrix& F);

/// #V×#V matrix holding the diagonal and every edge (i, j), i ≠ j, as explicit zeros (CSC,
/// sorted). Operators with this pattern (L, M − tL) share one symbolic factorisation.
SELFSIMCORE_EXPORT SparseMatrix VertexAdjacencyPattern(const FaceMatrix& F, int numberOfVertices);

/// #V×#V cotangent Laplacian, L_ij = ½(cot α_ij + cot β_ij), L_ii = −Σ_j L_ij (negative
/// semi-definite, scale-invariant).
SELFSIMCORE_EXPORT SparseMatrix CotangentLaplacian(const VertexMatrix& V, const FaceMatrix& F);

/// #V lumped vertex areas (the diagonal of the mass matrix).
SELFSIMCORE_EXPORT Eigen::VectorXd VertexAreas(
  const VertexMatrix& V, const FaceMatrix& F, MassMatrixType type = MassMatrixType::Voronoi);

/// #V×#V diagonal mass matrix.
SELFSIMCORE_EXPORT SparseMatrix MassMatrix(
  const VertexMatrix& V, const FaceMatrix& F, MassMatrixType type = MassMatrixType::Voronoi);

/// 3#F×#V per-face gradient of piecewise-linear functions, rows stacked as all x components,
/// then all y, then all z: (G u)[f + d·#F] = (∇u)_f,d.
SELFSIMCORE_EXPORT SparseMatrix Gradient(const VertexMatrix& V, const FaceMatrix& F);

/// #V×#V Hessian energy with natural boundary conditions (Stein et al. 2018): Q = Hᵀ S H with
/// H the mixed-FEM Hessian (9#V×#V) and S the inverse Voronoi areas, zero on boundary vertices.
/// Symmetric positive semi-definite; affine functions are in its kernel on flat meshes.
SELFSIMCORE_EXPORT SparseMatrix HessianEnergy(const VertexMatrix& V, const FaceMatrix& F);

/// Mean length over unique edges.
SELFSIMCORE_EXPORT double MeanEdgeLength(const VertexMatrix& V, const FaceMatrix& F);

/// Length of the diagonal of the axis-aligned bounding box of the rows of V.
SELFSIMCORE_EXPORT double BoundingBoxDiagonal(const VertexMatrix& V);

} // namespace selfsim

#endif
