// SPDX-License-Identifier: GPL-3.0-or-later
// Builds a regular octahedron with SelfSim::Core alone and prints facts its kernels compute:
// edges, the dual graph's shortest face path, a surface point and a multi-scale column.
#include <selfsimDualGraph.h>
#include <selfsimError.h>
#include <selfsimLabels.h>
#include <selfsimMeshOperators.h>
#include <selfsimMeshTopology.h>
#include <selfsimMultiScaleSignature.h>
#include <selfsimSurfacePoint.h>

#include <iostream>

int main()
{
  selfsim::VertexMatrix V(6, 3);
  V << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  selfsim::FaceMatrix F(8, 3);
  F << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  const selfsim::EdgeTopology topology = selfsim::ComputeEdgeTopology(F);
  const selfsim::DualGraph graph = selfsim::BuildDualGraph(topology, Eigen::VectorXi(), 8);
  Eigen::MatrixXd centroids(8, 3);
  for (int f = 0; f < 8; ++f)
  {
    centroids.row(f) = (V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))) / 3.0;
  }
  selfsim::GraphDijkstra search;
  search.Run(graph, selfsim::CentroidLengths(graph, centroids), { { 0, 0.0 } });
  const selfsim::SurfacePoint point = selfsim::SurfacePoint::AtCorner(0, 2);
  selfsim::MultiScaleSignature signature;
  Eigen::MatrixXd values(6, 2);
  values << 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6;
  std::string error;
  try
  {
    signature.Set("Height", values, Eigen::Vector2d(1.0, 4.0), selfsim::ScaleKind::Log);
  }
  catch (const selfsim::Error& failure)
  {
    error = failure.what();
  }
  Eigen::VectorXd column;
  signature.Column(selfsim::GridVariable(selfsim::ScaleKind::Log, 2.0), column);
  std::cout << "edges " << topology.NumberOfEdges() << " path " << search.PathTo(6).size()
            << " corner " << selfsim::SurfacePosition(V, F, point).transpose() << " area "
            << selfsim::FaceAreas(V, F).sum() << " column " << column[0] * signature.Unit()
            << " similar " << static_cast<int>(selfsim::SimilarLabel) << " error '" << error
            << "'\n";
  return error.empty() ? 0 : 1;
}
