// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSemanticDescriptor.h
 * @brief The continuous semantic descriptor: per label, samples drawn on its faces and every
 * vertex's geodesic distance to the nearest of them (Documentation/Algorithms.md §11; Léon,
 * Bonneel, Lavoué and Vandeborre, "Continuous semantic description of 3D meshes", 2016).
 *
 * No VTK inside. A labeling gives every face a label in [0, L) or −1 (unlabeled). Label ℓ gets
 * round(10 + 100·area(ℓ)/area(mesh)) samples (none when it has no face, or its faces have no
 * area): faces drawn with
 * probability proportional to their area among ℓ's faces, a uniform point inside each, from a
 * generator seeded with (seed, ℓ) and implemented here, so the samples are the same on every
 * platform and do not change when another label is added. d_ℓ(v) is the geodesic distance
 * from vertex v to ℓ's nearest sample; a label with no face has no distance (NaN).
 */
#ifndef selfsimSemanticDescriptor_h
#define selfsimSemanticDescriptor_h

#include "SelfSimSemanticModule.h"
#include "selfsimSurfacePoint.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace selfsim
{
class HeatGeodesicSolver;

/**
 * Throws selfsim::Error, with the count and what to do, when an edge of F is shared by more than
 * two faces: geodesic distances (heat or exact) are not defined across such an edge, and the
 * semantic descriptor and labeling refuse it rather than return distances that depend on how
 * the solver happens to treat it. Non-manifold vertices (bowties) are accepted.
 */
SELFSIMSEMANTIC_EXPORT void RequireManifoldEdges(const FaceMatrix& F);

/// The number of samples of a label of area labelArea on a mesh of area meshArea (0 for none).
SELFSIMSEMANTIC_EXPORT int SemanticSampleCount(double labelArea, double meshArea);

/**
 * The samples of every label (labels entries; faceLabels #F values in [−1, labels)). Throws
 * selfsim::Error when a face label is out of range or the mesh has no area.
 */
SELFSIMSEMANTIC_EXPORT std::vector<std::vector<SurfacePoint>> SampleLabels(const VertexMatrix& V,
  const FaceMatrix& F, const std::vector<int>& faceLabels, int labels, std::uint64_t seed);

/**
 * d_ℓ for every vertex by the heat method (solver factorised for (V, F)): #V × labels, column ℓ
 * the distance to label ℓ's samples (mesh units), NaN for a label without samples and +∞ for
 * vertices in a component none of them reaches. The heat method's sources are vertices: each
 * sample enters as the corner of its face with the largest barycentric weight (Algorithms.md
 * §11.2). One solve per label, labels in parallel.
 */
SELFSIMSEMANTIC_EXPORT Eigen::MatrixXd HeatSemanticDistances(const HeatGeodesicSolver& solver,
  const FaceMatrix& F, const std::vector<std::vector<SurfacePoint>>& samples, int vertices);

/**
 * Reads part labels in the text format of Kalogerakis et al. 2010 (the PSB labels): a label
 * name on a line, the next line its 1-based face ids, repeated. Into names (in the order of
 * first appearance; a name repeated later adds faces to the same label) and faceLabels (#faces
 * entries, the index into names). Blank lines are skipped. Returns "" or what is wrong: a face id
 * outside [1, faces] or not a number, a face listed twice, faces that no label lists, face ids
 * where a name belongs, a name without a face line, no label at all.
 */
SELFSIMSEMANTIC_EXPORT std::string ReadKalogerakisLabels(
  std::istream& in, int faces, std::vector<std::string>& names, std::vector<int>& faceLabels);
} // namespace selfsim

#endif
