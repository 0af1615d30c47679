// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimRings.h
 * @brief Concentric rings around a vertex by intersecting spheres (paper 003 §3, "Sampling the
 * surface" 1): the contour |x − p| = ρ on the part of the surface connected to p inside the
 * sphere, resampled evenly by arc length.
 *
 * No VTK inside. The region inside a sphere is the connected component of {x : |x − p| < ρ}
 * holding p (through mesh edges), so far-away pieces the sphere also cuts are ignored. Its
 * boundary crosses mesh edges at the exact sphere–edge intersections; the crossing segments,
 * one per cut face, are chained into loops through the shared edges. A chain that reaches the
 * mesh boundary stays open and the ring is *partial*: its samples cover only the part on the
 * surface and its length is the length of that part. A ring with no crossing (the whole
 * component inside the sphere) is *empty*.
 */
#ifndef selfsimRings_h
#define selfsimRings_h

#include "selfsimMeshTopology.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace selfsim
{

struct RingSample
{
  int Face = -1;
  /// Barycentric coordinates in Face (for its corners 0, 1, 2).
  Eigen::Vector3d Barycentric = Eigen::Vector3d::Zero();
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

class SphereRings
{
public:
  /// V #V×3, F #F×3 (copied).
  SphereRings(const VertexMatrix& V, const FaceMatrix& F);

  /// Per-thread work space (marks sized to the mesh).
  struct Scratch
  {
    std::vector<int> VertexStamp, FaceStamp, BlockedStamp, EdgeStamp, EdgeEnd;
    std::vector<double> Distance;
    std::vector<unsigned char> Level;
    std::vector<int> Region, Blocked;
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

private:
  struct Segment
  {
    int Face;
    int Edge[2];
    Eigen::Vector3d End[2];
  };
  /// Chains the cut segments of one ring into loops and resamples them.
  void Chain(const std::vector<Segment>& segments, double sampleSpacing, Scratch& scratch,
    Ring& ring) const;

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
