// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimRings.h
 * @brief Concentric rings around a vertex (Algorithms.md §8.2; Heider et al. 2011, §2, "determining
 * a local neighborhood"): by intersecting spheres, by geodesic disks, or by discrete exponential
 * maps, resampled evenly by arc length.
 *
 * No VTK inside. Three samplers, one distance d(x) from the centre p each; ring k is the contour
 * d = (k + 1)·r of the region {d < (k + 1)·r} connected to p:
 * - Sphere: d = |x − p|. The region is the connected component of the ball holding p (through
 *   mesh edges), so far-away pieces the sphere also cuts are ignored; the contour crosses mesh
 *   edges at the exact sphere–edge intersections.
 * - Geodesic: d = geodesic distance, by fast marching on the triangles from p (the one-ring
 *   exactly; each triangle update unfolds the triangle and uses the virtual source of its two
 *   known corners, falling back to edge paths when the source's ray misses the opposite
 *   edge; exact on a flat mesh), stopped past the largest radius; contour by linear
 *   interpolation of d along edges.
 * - ExponentialMap: d = |u(x)|, u the discrete exponential map of Schmidt, Grimm and Wyvill
 *   (SIGGRAPH 2006): p's tangent coordinates carried outwards in Dijkstra order of |u|, each
 *   edge's vector projected into the tangent plane at its inner end and turned into p's plane
 *   by the rotation aligning the normals; exact on a flat mesh. Contour by linear interpolation.
 * The crossing segments, one per cut face, are chained into loops through the shared edges. A
 * chain that reaches the mesh boundary stays open and the ring is *partial*: its samples cover
 * only the part on the surface and its length is the length of that part. A ring with no
 * crossing (the whole component inside) is *empty*.
 */
#ifndef selfsimRings_h
#define selfsimRings_h

#include "SelfSimDescriptorsModule.h"
#include "selfsimMeshTopology.h"
#include "selfsimSurfacePoint.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace selfsim
{

/// A sample of a ring: a surface point and its position.
struct RingSample : SurfacePoint
{
  Eigen::Vector3d Point = Eigen::Vector3d::Zero();
};

struct Ring
{
  /// Evenly spaced samples, loop after loop, each loop in order along it.
  std::vector<RingSample> Samples;
  /// Samples[LoopStart[i] .. LoopStart[i+1]) is loop i; LoopClosed[i] says whether it closes.
  std::vector<int> LoopStart;
  std::vector<char> LoopClosed;
  /// Length of the contour and surface area inside it.
  double Length = 0.0, Area = 0.0;
  /// Some loop is cut open by the mesh boundary.
  bool Partial = false;
  bool Empty() const { return this->Samples.empty(); }
};

enum class RingSampler
{
  Sphere,
  Geodesic,
  ExponentialMap
};

class SELFSIMDESCRIPTORS_EXPORT SurfaceRings
{
public:
  /// V #V×3, F #F×3 (copied); N #V×3 unit vertex normals, used by ExponentialMap (computed
  /// from the faces when empty).
  SurfaceRings(const VertexMatrix& V, const FaceMatrix& F,
    RingSampler sampler = RingSampler::Sphere, const Eigen::MatrixXd& N = Eigen::MatrixXd());

  /// Per-thread work space (marks sized to the mesh).
  struct Scratch
  {
    std::vector<int> VertexStamp, FaceStamp, BlockedStamp, EdgeStamp, EdgeEnd;
    std::vector<double> Distance;
    std::vector<unsigned char> Level;
    std::vector<int> Region, Blocked, Frontier;
    std::vector<std::pair<double, int>> Heap;
    std::vector<Eigen::Vector2d>
      Tangent; ///< exponential map: u, or its weighted sum until accepted
    std::vector<double> Weight;
    int Run = 0;
  };
  Scratch MakeScratch() const;

  /**
   * The rings of vertex center at radii (k + 1)·spacing, k < count, each resampled every
   * sampleSpacing along its loops (a loop of length L gets max(1, round(L / sampleSpacing))
   * samples at the middles of equal parts). Without computeArea, Ring::Area stays 0 and only
   * the faces at the edge of each inside component are visited (faster).
   */
  void Compute(int center, int count, double spacing, double sampleSpacing, Scratch& scratch,
    std::vector<Ring>& rings, bool computeArea = true) const;

  /**
   * The vertices of the region {d < radius} connected to center, with their distances d (the
   * sampler's distance). Valid until the next call with the same scratch.
   */
  void Neighbourhood(int center, double radius, Scratch& scratch,
    std::vector<std::pair<int, double>>& vertices) const;

  RingSampler Sampler() const { return this->Kind; }

  /// After Compute: the vertices inside the largest ring (input ids) and the first ring whose
  /// region holds each (0-based).
  void RegionOf(
    const Scratch& scratch, std::vector<int>& vertices, std::vector<unsigned char>& levels) const;

private:
  /// Fills scratch.Region (in order of discovery) and the levels: the first ring whose region
  /// holds each vertex (255: none); Distance holds d² (Sphere) or d (the others).
  void Grow(int center, int count, double spacing, Scratch& scratch) const;
  void March(int center, int count, double spacing, Scratch& scratch) const;

  struct Segment
  {
    int Face;
    int Edge[2];
    Eigen::Vector3d End[2];
  };
  /// Chains the cut segments of one ring into loops and resamples them.
  void Chain(
    const std::vector<Segment>& segments, double sampleSpacing, Scratch& scratch, Ring& ring) const;

  RingSampler Kind = RingSampler::Sphere;
  /// Internal vertex v is input vertex VertexOrder[v]; input vertex u is internal VertexRank[u];
  /// internal face f is input face FaceOrder[f].
  std::vector<int> VertexOrder, VertexRank, FaceOrder;
  std::vector<Eigen::Vector3d> Normals;
  // Compact row-major copies: each vertex or face is one cache line, not three.
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 3>> Corners, Edges; // per face: vertices, edge opposite each corner
  std::vector<int> NeighbourOffsets, Neighbours;
  std::vector<int> FaceOffsets, Faces;
  std::vector<double> FaceArea;
  int NumberOfEdges = 0;
};

} // namespace selfsim

#endif
