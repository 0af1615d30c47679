// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimSemanticMeshProblem.h"

#include "selfsimCurvature.h"
#include "selfsimError.h"
#include "selfsimHeatGeodesics.h"
#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"
#include "selfsimSemanticDescriptor.h"
#include "selfsimShapeDiameter.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace selfsim
{
std::vector<std::string> GeometricFeatureNames()
{
  std::vector<std::string> names = { "AreaFraction" };
  for (const char* signal : { "ShapeDiameter", "ShapeIndex" })
  {
    for (const char* moment : { "Mean", "StandardDeviation", "Skewness", "Kurtosis" })
    {
      names.push_back(std::string(signal) + moment);
    }
  }
  return names;
}

SemanticMeshProblem MeasureSemanticMesh(const VertexMatrix& V, const FaceMatrix& F,
  const std::vector<int>& faceIds, const SemanticMeshOptions& options)
{
  if (static_cast<Eigen::Index>(faceIds.size()) != F.rows())
  {
    throw Error("the segment ids have " + std::to_string(faceIds.size()) + " values for " +
      std::to_string(F.rows()) + " faces");
  }
  RequireManifoldEdges(F);
  // Ids to dense indices, so SegmentsOfLabels splits each id into its connected pieces.
  std::map<int, int> dense;
  std::vector<int> denseIds(faceIds.size(), -1);
  for (size_t f = 0; f < faceIds.size(); ++f)
  {
    if (faceIds[f] < -1)
    {
      throw Error("face " + std::to_string(f) + " has the segment id " +
        std::to_string(faceIds[f]) + " (ids are -1 for none or from 0)");
    }
    if (faceIds[f] >= 0)
    {
      denseIds[f] = dense.emplace(faceIds[f], static_cast<int>(dense.size())).first->second;
    }
  }
  if (dense.empty())
  {
    throw Error("no face belongs to a segment");
  }
  std::vector<int> original(dense.size());
  for (const auto& entry : dense)
  {
    original[static_cast<size_t>(entry.second)] = entry.first;
  }
  SemanticMeshProblem problem;
  std::vector<int> pieceIds;
  problem.Segments = SegmentsOfLabels(F, denseIds, pieceIds);
  for (int id : pieceIds)
  {
    problem.SegmentIds.push_back(original[static_cast<size_t>(id)]);
  }
  problem.SegmentOfFace.assign(faceIds.size(), -1);
  const Eigen::VectorXd faceAreas = FaceAreas(V, F);
  problem.Areas = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(problem.Segments.size()));
  for (size_t s = 0; s < problem.Segments.size(); ++s)
  {
    for (int f : problem.Segments[s])
    {
      problem.SegmentOfFace[static_cast<size_t>(f)] = static_cast<int>(s);
      problem.Areas[static_cast<Eigen::Index>(s)] += faceAreas[f];
    }
  }
  HeatGeodesicSolver solver;
  if (!solver.Precompute(V, F, options.HeatTimeFactor, options.IntrinsicDelaunay))
  {
    throw Error("the heat-method systems could not be factorised; the mesh is probably badly "
                "degenerate (run vtkMeshValidator with RemoveDegenerateFaces first)");
  }
  problem.Distances = MeasureSegments(V, F, problem.Segments, solver, options.Seed, true);
  if (options.Geometric)
  {
    const double meshArea = faceAreas.sum();
    FaceMatrix oriented;
    OrientFaces(V, F, ComputeEdgeTopology(F), oriented, true);
    Eigen::MatrixXd signals(V.rows(), 2);
    signals.col(0) =
      ShapeDiameterPerVertex(V, F, ShapeDiameterOptions()).Values / std::sqrt(meshArea);
    const Curvatures curvatures = EstimateCurvatures(V, oriented, VertexNormals(V, oriented));
    for (Eigen::Index v = 0; v < V.rows(); ++v)
    {
      signals(v, 1) = ShapeIndex(curvatures.Maximum[v], curvatures.Minimum[v]);
    }
    const Eigen::MatrixXd moments = SegmentSignalMoments(problem.Distances, F, signals);
    problem.Geometric.resize(moments.rows(), 1 + moments.cols());
    problem.Geometric.col(0) = problem.Areas / meshArea;
    problem.Geometric.rightCols(moments.cols()) = moments;
  }
  return problem;
}
} // namespace selfsim
