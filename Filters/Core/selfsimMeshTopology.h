// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimMeshTopology.h
 * @brief Edge topology of a triangle soup: unique edges, edge–face incidence, face adjacency,
 * boundary loops, connected components, non-manifold vertices and orientation.
 *
 * Conventions: edge c of face f is the edge *opposite* corner c, i.e. between F(f,(c+1)%3) and
 * F(f,(c+2)%3), traversed in that order by the face. Nothing here assumes a manifold input.
 */
#ifndef selfsimMeshTopology_h
#define selfsimMeshTopology_h

#include "SelfSimCoreModule.h"
#include "selfsimTriangleMesh.h"

#include <vector>

namespace selfsim
{

struct EdgeTopology
{
  /// #E×2 unique undirected edges with Edges(e,0) < Edges(e,1), sorted lexicographically.
  Eigen::MatrixXi Edges;
  /// #F×3 edge index of the edge opposite each corner.
  Eigen::MatrixXi FaceEdges;
  /// #E+1 offsets into EdgeFaceCorners (CSR): the faces of edge e are
  /// EdgeFaceCorners[EdgeFaceOffsets[e] .. EdgeFaceOffsets[e+1]) as f*3+c.
  Eigen::VectorXi EdgeFaceOffsets;
  Eigen::VectorXi EdgeFaceCorners;
  /// #F×3 the face across edge c when exactly two faces share that edge, else -1.
  Eigen::MatrixXi FaceAdjacency;

  int NumberOfEdges() const { return static_cast<int>(this->Edges.rows()); }
  int EdgeFaceCount(int e) const { return this->EdgeFaceOffsets[e + 1] - this->EdgeFaceOffsets[e]; }
};

/// Builds the edge topology of F (any triangle soup; faces must not repeat a vertex).
SELFSIMCORE_EXPORT EdgeTopology ComputeEdgeTopology(const FaceMatrix& faces);

/// #V mask: 1 for vertices on an edge with exactly one face.
SELFSIMCORE_EXPORT Eigen::VectorXi BoundaryVertexMask(
  const FaceMatrix& faces, const EdgeTopology& topology, int numberOfVertices);

/// Boundary loops as ordered vertex lists (each loop closes back to its first vertex). Walks
/// boundary edges without using their direction, so inconsistent orientation does not break it.
SELFSIMCORE_EXPORT std::vector<std::vector<int>> BoundaryLoops(
  const FaceMatrix& faces, const EdgeTopology& topology);

/// Connected components through shared vertices. Writes #F component ids (0..count-1, numbered
/// in order of first face) and returns the count. Unreferenced vertices belong to none.
SELFSIMCORE_EXPORT int ConnectedComponents(
  const FaceMatrix& faces, int numberOfVertices, Eigen::VectorXi& faceComponent);

/// Vertices whose incident faces form more than one fan, faces being joined only across edges
/// shared by exactly two faces (a bowtie, or the endpoints of an edge with three or more faces).
SELFSIMCORE_EXPORT std::vector<int> NonManifoldVertices(
  const FaceMatrix& faces, const EdgeTopology& topology, int numberOfVertices);

/// Number of two-face edges whose faces traverse them in the same direction.
SELFSIMCORE_EXPORT int CountInconsistentlyOrientedEdges(
  const FaceMatrix& faces, const EdgeTopology& topology);

struct OrientationResult
{
  int NumberOfFlippedFaces = 0;
  /// Edge-connected patches that admit no consistent orientation (e.g. a Moebius strip).
  int NumberOfNonOrientablePatches = 0;
  /// Closed patches turned inside out so that their signed volume is positive.
  int NumberOfPatchesTurnedOutward = 0;
};

/// Makes the orientation consistent within every edge-connected patch (breadth-first from its
/// first face), then turns every closed patch so that it encloses positive volume. With
/// guessOpenPatches, open patches are turned too, by the sign of the volume they sweep seen from
/// their centroid: exact for closed patches, a guess for open ones (right for a scan with holes,
/// meaningless for a flat sheet), so repairs leave it off. Writes the reoriented faces (same
/// order, corners 1 and 2 swapped where flipped).
SELFSIMCORE_EXPORT OrientationResult OrientFaces(const VertexMatrix& vertices,
  const FaceMatrix& faces, const EdgeTopology& topology, FaceMatrix& orientedFaces,
  bool guessOpenPatches = false);

/// Vertex neighbours through edges (CSR, each list sorted, no repeats): the neighbours of v are
/// neighbours[offsets[v] .. offsets[v+1]).
SELFSIMCORE_EXPORT void VertexNeighbours(const FaceMatrix& faces, int numberOfVertices,
  std::vector<int>& offsets, std::vector<int>& neighbours);

/// Vertex-to-face incidence (CSR): faces of v are FaceCorners[Offsets[v] .. Offsets[v+1]) as f*3+c.
struct VertexFaceIncidence
{
  Eigen::VectorXi Offsets;
  Eigen::VectorXi FaceCorners;
};
SELFSIMCORE_EXPORT VertexFaceIncidence ComputeVertexFaceIncidence(
  const FaceMatrix& faces, int numberOfVertices);

} // namespace selfsim

#endif
