// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimExactGeodesics.h
 * @brief Exact polyhedral geodesic distances from surface points, by CGAL's
 * Surface_mesh_shortest_path (the algorithm of Chen and Han as improved by Xin and Wang): the
 * reference the heat method is measured against (Documentation/Algorithms.md §11.2).
 *
 * No VTK inside. Exact on the polyhedron (up to floating point), with sources anywhere inside
 * faces; O(n²) in the worst case, so much slower than the heat method on large meshes.
 */
#ifndef selfsimExactGeodesics_h
#define selfsimExactGeodesics_h

#include "SelfSimSemanticModule.h"
#include "selfsimSurfacePoint.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <vector>

namespace selfsim
{
/**
 * For every set of sources (samples[ℓ]), the distance from every vertex of (V #V×3, F #F×3) to
 * the nearest of them: #V × samples.size(), NaN for an empty set, +∞ for vertices no source
 * reaches (another connected component) and for vertices in no face. Sets in parallel. Throws
 * selfsim::Error when the faces do not form a manifold surface (CGAL's Surface_mesh refuses
 * them), or when progress asked to stop.
 */
SELFSIMSEMANTIC_EXPORT Eigen::MatrixXd ExactSemanticDistances(const VertexMatrix& V,
  const FaceMatrix& F, const std::vector<std::vector<SurfacePoint>>& samples,
  const ProgressCallback& progress = {});
} // namespace selfsim

#endif
