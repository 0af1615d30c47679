// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSurfacePoint.h
 * @brief The one "point on a triangle mesh" of SelfSim: a face and barycentric coordinates.
 *
 * Curves, ring samples, ray hits and picks are all surface points. A vertex is the point with
 * weight 1 at one corner of any incident face, a point on an edge has a zero weight at the
 * opposite corner; both stay valid in either face across the edge.
 */
#ifndef selfsimSurfacePoint_h
#define selfsimSurfacePoint_h

#include "SelfSimCoreModule.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <string>

namespace selfsim
{
struct SurfacePoint
{
  int Face = -1;
  /// Weights of the face's corners 0, 1, 2 (sum 1).
  Eigen::Vector3d Barycentric = Eigen::Vector3d::Constant(1.0 / 3.0);

  bool IsValid() const { return this->Face >= 0; }

  /// The point at corner `corner` (0, 1, 2) of face.
  static SurfacePoint AtCorner(int face, int corner);
  /// The point on the edge opposite corner `corner` of face, at weight t of the corner after
  /// it, (corner + 1) % 3, and 1 − t of the corner before it, (corner + 2) % 3.
  static SurfacePoint OnEdge(int face, int corner, double t);
  /// From the weights of corners 1 and 2 (the ray-casting convention: (1 − u − v, u, v)).
  static SurfacePoint FromUV(int face, double u, double v);
};

/// The position of point on (V #V×3, F #F×3).
SELFSIMCORE_EXPORT Eigen::Vector3d SurfacePosition(
  const VertexMatrix& V, const FaceMatrix& F, const SurfacePoint& point);

/// A per-vertex signal (#V) at point, interpolated with the barycentric weights.
SELFSIMCORE_EXPORT double InterpolateAt(
  const FaceMatrix& F, const Eigen::VectorXd& values, const SurfacePoint& point);

/// A per-vertex signal of several components (#V×k) at point (k values).
SELFSIMCORE_EXPORT Eigen::RowVectorXd InterpolateAt(
  const FaceMatrix& F, const Eigen::MatrixXd& values, const SurfacePoint& point);

/// The closest point of triangle (a, b, c) to p, as barycentric coordinates (Ericson,
/// "Real-Time Collision Detection", 2005, §5.1.5).
SELFSIMCORE_EXPORT Eigen::Vector3d ClosestBarycentric(const Eigen::Vector3d& p,
  const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// "" if point has a face of F and weights ≥ −tolerance summing to 1 ± tolerance, else why.
SELFSIMCORE_EXPORT std::string CheckSurfacePoint(
  const FaceMatrix& F, const SurfacePoint& point, double tolerance = 1e-9);

inline SurfacePoint SurfacePoint::AtCorner(int face, int corner)
{
  SurfacePoint point;
  point.Face = face;
  point.Barycentric.setZero();
  point.Barycentric[corner] = 1.0;
  return point;
}

inline SurfacePoint SurfacePoint::OnEdge(int face, int corner, double t)
{
  SurfacePoint point;
  point.Face = face;
  point.Barycentric.setZero();
  point.Barycentric[(corner + 1) % 3] = t;
  point.Barycentric[(corner + 2) % 3] = 1.0 - t;
  return point;
}

inline SurfacePoint SurfacePoint::FromUV(int face, double u, double v)
{
  SurfacePoint point;
  point.Face = face;
  point.Barycentric = Eigen::Vector3d(1.0 - u - v, u, v);
  return point;
}
} // namespace selfsim

#endif
