// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimMinCut.h
 * @brief Min-cut segmentation kernel: the cut graph (Core's dual graph with capacities, Zelinka
 * & Garland's "Surfacing by Numbers", Graus et al. 2021 eq. 13) and the BK maxflow
 * (Algorithms.md §6).
 *
 * No VTK inside. Nodes are groups of faces (one per input cell: a polygon's triangles stay
 * together); an edge joins two nodes across every interior mesh edge between them.
 */
#ifndef selfsimMinCut_h
#define selfsimMinCut_h

#include "SelfSimSegmentationModule.h"
#include "selfsimDualGraph.h"
#include "selfsimMeshTopology.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace selfsim
{

/**
 * Interior dihedral angle at the edge (a, b) shared by the triangle (a, b, c) and a triangle
 * (b, a, d) of the same orientation: π where they are coplanar, below π at a convex (outward)
 * crease, above π at a concave one, in [0, 2π].
 */
SELFSIMSEGMENTATION_EXPORT double InteriorDihedralAngle(const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d);

/// e = η(2π − θ)/(2π) + γ·d/d̄ (Graus et al. 2021 eq. 13; Algorithms.md §6.1).
inline double CutCapacity(double dihedralWeight, double lengthWeight, double interiorAngle,
  double edgeLength, double meanEdgeLength)
{
  constexpr double twoPi = 6.283185307179586;
  return dihedralWeight * (twoPi - interiorAngle) / twoPi +
    lengthWeight * edgeLength / meanEdgeLength;
}

struct DualGraphOptions
{
  /// η, the weight of the dihedral term.
  double DihedralWeight = 1.0;
  /// γ, the weight of the edge-length term.
  double LengthWeight = 1.0;
};

/// The dual graph with the cut's capacities.
struct CutGraph : DualGraph
{
  /// #E capacities e_ij (both directions), one per row of Edges.
  Eigen::VectorXd Capacities;
  /// d̄: the mean length of all mesh edges (boundary ones included).
  double MeanEdgeLength = 0.0;
  /// Mesh edges shared by more than two faces (every pair joined, dihedral taken as flat).
  int NumberOfNonManifoldEdges = 0;
};

/**
 * The dual graph of (V #V×3, F #F×3, consistently oriented) with its capacities, from the edge
 * topology of F (or of the same faces before some were flipped: only which faces share an edge
 * is used) with faceNode (#F, values in [0, numberOfNodes)) grouping faces into nodes (see
 * selfsim::BuildDualGraph). O(#E), parallel, independent of the thread count.
 */
SELFSIMSEGMENTATION_EXPORT CutGraph BuildCutGraph(const VertexMatrix& V, const FaceMatrix& F,
  const EdgeTopology& topology, const Eigen::VectorXi& faceNode, int numberOfNodes,
  const DualGraphOptions& options);

enum class TerminalLink : unsigned char
{
  None = 0,
  Source = 1, ///< tied to the source ("infinite" capacity)
  Sink = 2    ///< tied to the sink
};

/**
 * Minimum s-t cut of graph with the hard links terminal (#nodes) and soft links sourceWeights
 * and sinkWeights (#nodes each, ≥ 0, used for nodes without a hard link). "Infinite" is the
 * finite 1 + Σ capacities + Σ soft links. sourceSide (#nodes) gets 1 for the nodes left on the
 * source side, which is the smallest minimum cut's source set (nodes not reachable from the
 * source in the residual graph go to the sink). Returns the cut's capacity.
 * Throws selfsim::Error when the maxflow library reports an error (its error callback
 * throws, so that the library never reaches its exit(1)) or the graph is too large for it.
 */
SELFSIMSEGMENTATION_EXPORT double MinimumCut(const CutGraph& graph,
  const std::vector<TerminalLink>& terminal, const Eigen::VectorXd& sourceWeights,
  const Eigen::VectorXd& sinkWeights, std::vector<unsigned char>& sourceSide);

/// Reserves a maxflow graph of the given size and frees it: for tests of the error path.
/// Throws like MinimumCut.
SELFSIMSEGMENTATION_EXPORT void ReserveMaxflowGraph(
  long long numberOfNodes, long long numberOfEdges);

} // namespace selfsim

#endif
