// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimShapeDiameter.h
 * @brief Shape diameter function (Shapira, Shamir, Cohen-Or 2008; Algorithms.md §3.1–3.7): the mean
 * length of rays cast from a surface point into the inward cone around its normal.
 *
 * Ray directions are deterministic (golden-angle spirals), so results repeat exactly and do
 * not depend on the number of threads. A ray counts only when its first hit meets the hit face
 * from the inside (CGAL's test); misses are dropped. Optionally only rays within 1.5 MAD of the
 * median are averaged (CGAL's rule, weighted mean, the median when none is left).
 */
#ifndef selfsimShapeDiameter_h
#define selfsimShapeDiameter_h

#include "SelfSimSignaturesModule.h"
#include "selfsimMeshOperators.h"
#include "selfsimTriangleMesh.h"

namespace selfsim
{
class RayCaster;

enum class ConeSampler
{
  /// CGAL's default: golden-angle disk samples at radius i/N (biased to the axis), weight 1,
  /// mapped to the cone by tan θ = R·tan(cone/2).
  Biased,
  /// CGAL's uniform variant: radius √(i/N), weight exp(−½(R/3)²).
  Uniform,
  /// Uniform in solid angle over the cone (golden spiral on the spherical cap), weight 1;
  /// the only sampler that reaches a full hemisphere (the published code's choice).
  SolidAngle
};

struct ShapeDiameterOptions
{
  /// Full opening angle of the cone, radians, in (0, π].
  double ConeAngle = 2.0 * M_PI / 3.0;
  int NumberOfRays = 64;
  ConeSampler Sampler = ConeSampler::Biased;
  /// Keep only rays within 1.5·MAD of the median (CGAL's rule).
  bool RejectOutliers = true;
  /// Use the sampler's weights in the mean (otherwise a plain mean).
  bool UseWeights = true;
  VertexNormalWeighting Normals = VertexNormalWeighting::Angle;
  /// Ray start offset, relative to the bounding-box diagonal.
  double RelativeOffset = 1e-6;
};

/// #K×3 unit directions in the local frame whose z axis is the cone axis, and #K weights.
SELFSIMSIGNATURES_EXPORT void ConeDirections(
  const ShapeDiameterOptions& options, Eigen::MatrixXd& localDirections, Eigen::VectorXd& weights);

struct ShapeDiameterResult
{
  /// #samples values (mesh units). Samples without an accepted ray get their neighbours' mean.
  Eigen::VectorXd Values;
  /// #samples: 1 where at least one ray was accepted, 0 where the value was filled in.
  Eigen::VectorXi Valid;
  /// Rays cast in all.
  long long NumberOfRays = 0;
};

/**
 * Shape diameter at #P sample points (origins #P×3) along inward axes (#P×3, unit; a zero row
 * casts nothing) with the given local directions (#K×3) and weights (#K). The local x axis of
 * every sample is its reference direction (#P×3, projected onto the plane normal to the axis)
 * so that the rays turn with the mesh under rigid motions; with an empty references matrix,
 * or where a reference is parallel to the axis, an arbitrary perpendicular is used. Values of
 * samples without an accepted ray are left 0 with Valid 0 (see FillInvalidFromNeighbours).
 */
SELFSIMSIGNATURES_EXPORT ShapeDiameterResult ShapeDiameterAtPoints(const RayCaster& caster,
  const Eigen::MatrixXd& origins, const Eigen::MatrixXd& inwardAxes,
  const Eigen::MatrixXd& references, const Eigen::MatrixXd& localDirections,
  const Eigen::VectorXd& weights, bool rejectOutliers, bool useWeights,
  const ProgressCallback& progress = {});

/**
 * Replaces values with Valid 0 by the mean of valid neighbours, repeatedly, so that values
 * spread into invalid regions; what no valid value reaches gets the mean of all valid values
 * (0 if none). adjacency is CSC-like: neighbours of i are adjacency[offsets[i] .. offsets[i+1]).
 */
SELFSIMSIGNATURES_EXPORT void FillInvalidFromNeighbours(const Eigen::VectorXi& offsets,
  const Eigen::VectorXi& adjacency, Eigen::VectorXd& values, const Eigen::VectorXi& valid);

/**
 * Per-vertex shape diameter of the mesh (V #V×3, F #F×3). The faces are first oriented
 * consistently and outward (closed patches exactly, open patches by the centroid-volume
 * guess), so the result does not depend on the input's orientation. Unreferenced vertices
 * get the mean (Valid 0).
 */
SELFSIMSIGNATURES_EXPORT ShapeDiameterResult ShapeDiameterPerVertex(const VertexMatrix& V,
  const FaceMatrix& F, const ShapeDiameterOptions& options, const ProgressCallback& progress = {});

/// Per-face shape diameter, rays from the face centroids along the inward face normals.
SELFSIMSIGNATURES_EXPORT ShapeDiameterResult ShapeDiameterPerFace(const VertexMatrix& V,
  const FaceMatrix& F, const ShapeDiameterOptions& options, const ProgressCallback& progress = {});

} // namespace selfsim

#endif
