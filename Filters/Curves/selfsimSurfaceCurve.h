// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSurfaceCurve.h
 * @brief Curves on triangle meshes as surface points, their unrolling into a tangent plane, rigid
 * motions that keep them on the surface, and the curve energy with its analytic gradient
 * (Algorithms.md §7.1–7.4).
 *
 * No VTK inside. A curve is a list of surface points (face, barycentric coordinates), open or
 * closed. Unrolling lays the face of the first point into the plane (corner 0 at the origin,
 * corner 1 on the positive x axis, corner 2 above) and every later face into the same plane:
 * a face adjacent to the last unrolled one is rotated about the shared edge; a face further
 * away is reached by the shortest path of faces (Dijkstra on the graph of medial triangles:
 * faces adjacent across an edge of exactly two faces, weighted by the distance between their
 * edge-midpoint triangles' centres, i.e. the face centroids), each face on the path unrolled in
 * turn. The cover lists the unrolled
 * faces (a face may appear several times) and, per point, the cover face it lies in and its
 * 2-D position. A rigid motion (x, y, θ) of the unrolled points about the first point is put
 * back on the surface by walking straight segments across unrolled edges, first from the old to
 * the new first point, then from point to point; a walk that meets the mesh boundary makes the
 * placement invalid (reported, never clipped).
 */
#ifndef selfsimSurfaceCurve_h
#define selfsimSurfaceCurve_h

#include "SelfSimCurvesModule.h"
#include "selfsimMeshTopology.h"
#include "selfsimDualGraph.h"
#include "selfsimSurfacePoint.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace selfsim
{

struct SurfaceCurve
{
  std::vector<SurfacePoint> Points;
  /// The last point connects back to the first.
  bool Closed = false;
};

/// One face laid into the plane: its corners' 2-D positions, in the face's corner order.
struct UnrolledFace
{
  int Face = -1;
  Eigen::Vector2d Corner[3];
};

struct CurveCover
{
  std::vector<UnrolledFace> Faces;
  /// Per curve point: the index into Faces of its face, and its 2-D position.
  std::vector<int> PointFace;
  std::vector<Eigen::Vector2d> Point2D;
};

/// A rigid motion of the plane: rotation by Angle about the first point, then Translation.
struct SELFSIMCURVES_EXPORT PlaneMotion
{
  Eigen::Vector2d Translation = Eigen::Vector2d::Zero();
  double Angle = 0.0;
};

class SELFSIMCURVES_EXPORT CurveSurface
{
public:
  /// V #V×3, F #F×3 (copied).
  CurveSurface(const VertexMatrix& V, const FaceMatrix& F);

  int NumberOfFaces() const { return static_cast<int>(this->Faces.rows()); }
  Eigen::Vector3d Position(const SurfacePoint& point) const;

  /// The closest surface point to x (every face examined: meant for the few points of a curve).
  SurfacePoint Project(const Eigen::Vector3d& x) const;

  /// "" if every point has a valid face and barycentric coordinates (≥ −1e-9, sum 1 ± 1e-9).
  std::string Check(const SurfaceCurve& curve) const;

  /// Unrolls curve (Check must pass; at least one point). Throws selfsim::Error when a
  /// face is not reachable from the previous one (another connected component).
  CurveCover Unroll(const SurfaceCurve& curve) const;

  /**
   * Moves the unrolled curve by motion and walks it back onto the surface. On success returns
   * true and fills moved (same number of points, same Closed flag) and movedCover (its faces in
   * the plane of cover); false, with why, when a walk leaves the surface through a boundary.
   */
  bool Move(const SurfaceCurve& curve, const CurveCover& cover, const PlaneMotion& motion,
    SurfaceCurve& moved, CurveCover& movedCover, std::string* why = nullptr) const;

  /**
   * Walks from start (a 2-D point inside the unrolled face startFace) through targets in turn
   * and records where each lands: the general form of Move, used to lay a curve's shape down
   * anywhere (startFace from FirstFace). False, with why, at a boundary.
   */
  bool Walk(const UnrolledFace& startFace, const Eigen::Vector2d& start,
    const std::vector<Eigen::Vector2d>& targets, bool closed, SurfaceCurve& out,
    CurveCover& outCover, std::string* why = nullptr) const;

  /// Lays face `face` across the edge it shares with `from` (unrolled); the shared corners
  /// keep their positions.
  UnrolledFace UnrollAcross(const UnrolledFace& from, int face) const;

  /// Lays face `face` into the plane on its own: corner 0 at the origin, corner 1 on +x.
  UnrolledFace FirstFace(int face) const;

  const FaceMatrix& GetFaces() const { return this->Faces; }

private:
  std::vector<int> FacePath(GraphDijkstra& search, int from, int to) const;

  VertexMatrix Vertices;
  FaceMatrix Faces;
  EdgeTopology Topology;
  Eigen::MatrixXd Centroids;
  DualGraph Graph;
  std::vector<double> Lengths;
};

/// The moved points' 2-D positions: R(θ)(p − p₀) + p₀ + t.
SELFSIMCURVES_EXPORT std::vector<Eigen::Vector2d> MovedPoints(
  const std::vector<Eigen::Vector2d>& points, const PlaneMotion& motion);

/**
 * E(P, Q) = Σ_i (φ(P_i) − φ(Q_i))² for the source values sourceValues (one per point) and the
 * moved curve's values from phi (#V, barycentric interpolation); gradient (optional) in
 * (x, y, θ) from φ's affine form in each unrolled face of movedCover (eqs. 8–12).
 */
SELFSIMCURVES_EXPORT double CurveEnergy(const FaceMatrix& F, const Eigen::VectorXd& phi,
  const std::vector<double>& sourceValues, const SurfaceCurve& moved, const CurveCover& movedCover,
  const std::vector<Eigen::Vector2d>& unmovedPoints, const PlaneMotion& motion,
  Eigen::Vector3d* gradient = nullptr);

/// φ at every point of curve.
SELFSIMCURVES_EXPORT std::vector<double> CurveValues(
  const FaceMatrix& F, const Eigen::VectorXd& phi, const SurfaceCurve& curve);

} // namespace selfsim

#endif
