// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimWeightedEdit.h"

#include "selfsimMeshTopology.h"

#include <vector>

namespace selfsim
{
Eigen::MatrixXd WeightedLaplacianSmoothing(const VertexMatrix& V, const FaceMatrix& F,
  const Eigen::VectorXd& weights, int iterations, double relaxation,
  const std::function<bool(double)>& progress)
{
  const int n = static_cast<int>(V.rows());
  std::vector<int> offsets;
  std::vector<int> neighbours;
  VertexNeighbours(F, n, offsets, neighbours);
  Eigen::MatrixXd current = V;
  Eigen::MatrixXd next = V;
  for (int step = 0; step < iterations; ++step)
  {
#pragma omp parallel for schedule(static)
    for (int v = 0; v < n; ++v)
    {
      const int begin = offsets[static_cast<size_t>(v)];
      const int end = offsets[static_cast<size_t>(v) + 1];
      if (end == begin || !(weights[v] > 0.0))
      {
        next.row(v) = current.row(v);
        continue;
      }
      Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
      for (int k = begin; k < end; ++k)
      {
        mean += current.row(neighbours[static_cast<size_t>(k)]);
      }
      mean /= static_cast<double>(end - begin);
      next.row(v) = current.row(v) + relaxation * weights[v] * (mean - current.row(v));
    }
    current.swap(next);
    if (progress && !progress(static_cast<double>(step + 1) / iterations))
    {
      break;
    }
  }
  return current;
}
} // namespace selfsim
