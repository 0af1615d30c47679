// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimStraightestGeodesics.h
 * @brief Straightest geodesics on a triangle mesh, traced from a vertex in a direction of its
 * conformal tangent plane (Documentation/Algorithms.md §10.2; Polthier & Schmies, "Straightest
 * geodesics on polyhedral surfaces", 1998).
 *
 * No VTK inside. Across a face the path is straight in the face's plane; across an edge the next
 * face is unfolded about the edge, so the path stays straight in the unfolded plane; through a
 * vertex of total angle Θ it leaves at Θ/2 from where it came in, measured on either side (the
 * same rule for saddles, Θ > 2π, and cone points, Θ < 2π). A path that reaches the mesh
 * boundary, or a vertex on it, stops there.
 *
 * Directions at a vertex v live in its conformal plane: the faces around v in counter-clockwise
 * order (seen from outside a consistently oriented mesh) from the edge to the first neighbour of
 * v's first face (a boundary vertex: from its boundary edge where the fan begins), their corner
 * angles summing to Θ_v; the conformal angle φ ∈ [0, 2π) is the surface angle rescaled by
 * 2π/Θ_v (π/Θ_v at a boundary vertex, whose directions then span [0, π]). φ = 0 is along that
 * first edge, which depends on the connectivity only, never on the pose.
 */
#ifndef selfsimStraightestGeodesics_h
#define selfsimStraightestGeodesics_h

#include "SelfSimFansModule.h"
#include "selfsimMeshTopology.h"
#include "selfsimSurfacePoint.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <vector>

namespace selfsim
{
class SELFSIMFANS_EXPORT StraightestGeodesics
{
public:
  /// V #V×3, F #F×3 (copied), consistently oriented for counter-clockwise angles.
  StraightestGeodesics(const VertexMatrix& V, const FaceMatrix& F);

  int NumberOfVertices() const { return static_cast<int>(this->Vertices.rows()); }
  /// v's incident faces form one fan joined across two-face edges (else v has no directions).
  bool IsManifold(int v) const { return this->Manifold[static_cast<size_t>(v)] != 0; }
  bool IsBoundary(int v) const { return this->Boundary[static_cast<size_t>(v)] != 0; }
  /// v is a corner of some face (an unreferenced point is not, and has no fan either).
  bool HasFaces(int v) const
  {
    return this->RingStart[static_cast<size_t>(v) + 1] > this->RingStart[static_cast<size_t>(v)];
  }
  /// Θ_v: the sum of v's corner angles (radians).
  double AngleSum(int v) const { return this->Sum[static_cast<size_t>(v)]; }
  /// The largest conformal angle at v: 2π inside, π on the boundary.
  double ConformalRange(int v) const;

  /// The unit 3-D direction leaving v at conformal angle phi, in the plane of the face it
  /// enters; false when v is not manifold or phi is outside ConformalRange(v).
  bool Direction(int v, double phi, Eigen::Vector3d& direction) const;

  /**
   * Traces from vertex v at conformal angle phi and records the surface points at the arc
   * lengths lengths[0..count) (increasing, > 0) into points. Returns how many were reached
   * (the rest lie beyond a boundary, or v has no such direction). direction (optional) receives
   * the unit 3-D start direction; path (optional) the polyline of the walk: v, every point
   * where it crosses an edge or passes a vertex, and its end (the last sample reached, or where
   * it stopped). Thread-safe (const, no shared state).
   */
  int Trace(int v, double phi, const double* lengths, int count, SurfacePoint* points,
    Eigen::Vector3d* direction = nullptr, std::vector<SurfacePoint>* path = nullptr) const;

  const VertexMatrix& GetVertices() const { return this->Vertices; }
  const FaceMatrix& GetFaces() const { return this->Faces; }

private:
  /// Where a direction leaves a vertex: ring entry k of the vertex, at angle beta (radians)
  /// from the entry's first edge inside its face.
  bool Locate(int v, double surfaceAngle, int& entry, double& beta) const;
  struct Layout
  {
    int Face = -1;
    Eigen::Vector2d Corner[3];
  };
  /// Face f laid out with corner `corner` at the origin and the ring entry's first edge on +x.
  Layout StartLayout(int entry) const;
  /// Face next laid out across from's edge opposite edgeCorner, on the side heading points to.
  Layout UnfoldAcross(
    const Layout& from, int edgeCorner, int next, const Eigen::Vector2d& heading) const;

  VertexMatrix Vertices;
  FaceMatrix Faces;
  /// #F×3: the length of the edge opposite each corner (the unfolding needs only lengths).
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> EdgeLengths;
  EdgeTopology Topology;
  /// Per vertex, its ring (CSR): faces in counter-clockwise order, each with v's corner, the
  /// corner of its first edge's far vertex, its corner angle and the angle before it.
  std::vector<int> RingStart, RingFace, RingCorner, RingFirst;
  std::vector<double> RingAngle, RingBefore, Sum;
  /// Per face corner (3f + c): its entry in the corner vertex's ring (−1: not in a ring).
  std::vector<int> CornerEntry;
  std::vector<unsigned char> Manifold, Boundary;
};
} // namespace selfsim

#endif
