// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimMeshValidation.h
 * @brief Counts what is wrong with a triangle mesh, and repairs what can be repaired without
 * guessing (unreferenced points, duplicate points, degenerate faces, orientation).
 */
#ifndef selfsimMeshValidation_h
#define selfsimMeshValidation_h

#include "SelfSimMeshModule.h"
#include "selfsimTriangleMesh.h"

#include <string>
#include <vector>

namespace selfsim
{

struct ValidationOptions
{
  /// A face is degenerate when its area is below this times the squared bounding-box diagonal.
  double DegenerateAreaTolerance = 1e-12;
  /// Two vertices are near duplicates when closer than this times the bounding-box diagonal.
  double DuplicateTolerance = 1e-6;
};

struct ValidationReport
{
  int NumberOfVertices = 0;
  int NumberOfFaces = 0;
  int NumberOfEdges = 0;
  int NumberOfComponents = 0;
  int NumberOfBoundaryLoops = 0;
  int NumberOfBoundaryEdges = 0;
  /// Edges shared by more than two faces.
  int NumberOfNonManifoldEdges = 0;
  /// Vertices whose faces form more than one fan (see NonManifoldVertices()).
  int NumberOfNonManifoldVertices = 0;
  int NumberOfDegenerateFaces = 0;
  /// Vertices at exactly the position of a vertex with a lower index.
  int NumberOfDuplicateVertices = 0;
  /// Vertices merged away when clustering within DuplicateTolerance (includes exact ones).
  int NumberOfNearDuplicateVertices = 0;
  int NumberOfUnreferencedVertices = 0;
  int NumberOfNonFiniteCoordinates = 0;
  /// Two-face edges whose faces traverse them in the same direction.
  int NumberOfInconsistentEdges = 0;
  /// Edge-connected patches that cannot be oriented consistently.
  int NumberOfNonOrientablePatches = 0;
  /// V − E + F over referenced vertices.
  int EulerCharacteristic = 0;
  /// Σ over components of (2 − χ_c − b_c)/2; −1 when undefined (non-manifold or non-orientable).
  int Genus = -1;
  bool OrientationConsistent = true;
  /// Closed components enclose positive volume (only meaningful when orientation is consistent).
  bool OutwardOriented = true;
  double BoundingBoxDiagonal = 0.0;

  bool IsEdgeManifold() const { return this->NumberOfNonManifoldEdges == 0; }
  bool IsClosed() const { return this->NumberOfBoundaryEdges == 0; }
};

/// Validates V (#V×3) and F (#F×3). Coordinates that are not finite are counted and everything
/// geometric is skipped (the report then only holds counts).
SELFSIMMESH_EXPORT ValidationReport ValidateMesh(
  const VertexMatrix& V, const FaceMatrix& F, const ValidationOptions& options = {});

/// Multi-line human-readable report.
SELFSIMMESH_EXPORT std::string FormatReport(const ValidationReport& report);

/**
 * Clusters vertices closer than absoluteTolerance (0: identical coordinates only). Writes #V
 * representatives (the lowest index of every cluster) and returns the number of clusters.
 */
SELFSIMMESH_EXPORT int ClusterVertices(
  const VertexMatrix& V, double absoluteTolerance, Eigen::VectorXi& representative);

struct RepairOptions
{
  bool RemoveUnreferencedVertices = false;
  bool MergeDuplicateVertices = false;
  /// Relative to the bounding-box diagonal; 0 merges exact duplicates only.
  double DuplicateTolerance = 0.0;
  bool RemoveDegenerateFaces = false;
  double DegenerateAreaTolerance = 1e-12;
  bool MakeOrientationConsistent = false;
  /// Keep the connected component (through shared vertices) with the most faces only.
  bool KeepLargestComponent = false;
};

struct RepairResult
{
  int NumberOfMergedVertices = 0;
  int NumberOfRemovedVertices = 0;
  int NumberOfRemovedFaces = 0;
  int NumberOfFlippedFaces = 0;
  int NumberOfPatchesTurnedOutward = 0;
  int NumberOfNonOrientablePatches = 0;
  int NumberOfRemovedComponents = 0;
  /// For every output vertex, the input vertex it came from.
  std::vector<int> VertexSource;
  /// For every output face, the input face it came from.
  std::vector<int> FaceSource;
};

/**
 * Repairs in this order: merge duplicates (faces that collapse are dropped), drop degenerate
 * faces, keep the largest component (most faces; the first such on a tie), drop unreferenced
 * vertices, orient consistently (outward for closed patches).
 * Writes the repaired V and F.
 */
SELFSIMMESH_EXPORT RepairResult RepairMesh(const VertexMatrix& V, const FaceMatrix& F,
  const RepairOptions& options, VertexMatrix& repairedV, FaceMatrix& repairedF);

} // namespace selfsim

#endif
