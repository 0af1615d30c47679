// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSemanticMeshProblem.h
 * @brief One segmented mesh measured for the semantic labeling, once: its segments, the
 * distance table between their samples and their label-independent geometric features
 * (Documentation/Algorithms.md §11.5). Training rows and the labeling search both start here.
 *
 * No VTK inside.
 */
#ifndef selfsimSemanticMeshProblem_h
#define selfsimSemanticMeshProblem_h

#include "SelfSimSemanticModule.h"
#include "selfsimSemanticSegments.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace selfsim
{
struct SemanticMeshOptions
{
  std::uint64_t Seed = 0;
  /// Also the geometric features (GeometricFeatureNames).
  bool Geometric = false;
  /// The heat method's time factor and operators (as vtkSemanticSignature's defaults).
  double HeatTimeFactor = 0.25;
  bool IntrinsicDelaunay = true;
};

struct SemanticMeshProblem
{
  /// Per segment, its faces (connected pieces of faces with equal ids).
  std::vector<std::vector<int>> Segments;
  /// Per segment, the id it had in the input.
  std::vector<int> SegmentIds;
  /// Per face, its segment (−1: none).
  std::vector<int> SegmentOfFace;
  SegmentDistances Distances;
  /// #segments × GeometricFeatureNames().size(), or #segments × 0.
  Eigen::MatrixXd Geometric;
  /// Per segment, its area (mesh units²).
  Eigen::VectorXd Areas;
};

/// The geometric features, in order: the segment's share of the mesh's area, then the mean,
/// standard deviation, skewness and kurtosis over its samples of the shape diameter (divided by
/// √area(mesh)) and of the shape index.
SELFSIMSEMANTIC_EXPORT std::vector<std::string> GeometricFeatureNames();

/**
 * Measures (V, F) with faceIds (#F; ≥ 0 a segment id, −1 none): segments are the connected
 * pieces of equal ids. Throws selfsim::Error when no face has an id, an id is below −1, or the
 * heat method cannot factorise the mesh.
 */
SELFSIMSEMANTIC_EXPORT SemanticMeshProblem MeasureSemanticMesh(const VertexMatrix& V,
  const FaceMatrix& F, const std::vector<int>& faceIds, const SemanticMeshOptions& options);
} // namespace selfsim

#endif
