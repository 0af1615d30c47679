// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimCurvature.h"

#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace selfsim
{

Curvatures EstimateCurvatures(
  const VertexMatrix& V, const FaceMatrix& F, const Eigen::MatrixXd& N, int rings)
{
  const int n = static_cast<int>(V.rows());
  std::vector<int> offsets, neighbours;
  VertexNeighbours(F, n, offsets, neighbours);
  Curvatures result;
  result.Mean.setZero(n);
  result.Gaussian.setZero(n);
  result.Maximum.setZero(n);
  result.Minimum.setZero(n);
#pragma omp parallel
  {
    std::vector<int> stamp(static_cast<size_t>(n), -1), ring, next, gathered;
#pragma omp for schedule(dynamic, 256)
    for (int v = 0; v < n; ++v)
    {
      const Eigen::Vector3d normal = N.row(v).transpose();
      if (normal.squaredNorm() < 0.5 || offsets[static_cast<size_t>(v) + 1] == offsets[static_cast<size_t>(v)])
      {
        continue;
      }
      // Breadth-first over edge rings.
      gathered.clear();
      ring.assign(1, v);
      stamp[static_cast<size_t>(v)] = v;
      for (int depth = 0; depth < rings + 2; ++depth)
      {
        next.clear();
        for (int w : ring)
        {
          for (int k = offsets[static_cast<size_t>(w)]; k < offsets[static_cast<size_t>(w) + 1]; ++k)
          {
            const int x = neighbours[static_cast<size_t>(k)];
            if (stamp[static_cast<size_t>(x)] != v)
            {
              stamp[static_cast<size_t>(x)] = v;
              next.push_back(x);
            }
          }
        }
        gathered.insert(gathered.end(), next.begin(), next.end());
        ring.swap(next);
        if (depth + 1 >= rings && gathered.size() >= 6)
        {
          break;
        }
      }
      if (gathered.size() < 5)
      {
        continue;
      }
      // Local frame (t1, t2, normal).
      Eigen::Vector3d t1 = normal.unitOrthogonal();
      const Eigen::Vector3d t2 = normal.cross(t1);
      Eigen::MatrixXd A(static_cast<Eigen::Index>(gathered.size()), 5);
      Eigen::VectorXd h(static_cast<Eigen::Index>(gathered.size()));
      for (size_t i = 0; i < gathered.size(); ++i)
      {
        const Eigen::Vector3d d = (V.row(gathered[i]) - V.row(v)).transpose();
        const double u = d.dot(t1), w = d.dot(t2);
        A.row(static_cast<Eigen::Index>(i)) << u * u, u * w, w * w, u, w;
        h[static_cast<Eigen::Index>(i)] = d.dot(normal);
      }
      // Columns scaled to comparable size for conditioning.
      const Eigen::VectorXd scale = A.colwise().norm().cwiseMax(1e-300).cwiseInverse();
      const Eigen::VectorXd x =
        scale.asDiagonal() * (A * scale.asDiagonal()).colPivHouseholderQr().solve(h);
      const double fuu = 2.0 * x[0], fuv = x[1], fvv = 2.0 * x[2], fu = x[3], fv = x[4];
      const double E = 1.0 + fu * fu, Fm = fu * fv, G = 1.0 + fv * fv;
      const double root = std::sqrt(1.0 + fu * fu + fv * fv);
      const double L = fuu / root, M = fuv / root, Nn = fvv / root;
      const double det = E * G - Fm * Fm;
      const double K = (L * Nn - M * M) / det;
      // Outward normal: a convex surface bends away from it, so negate for convex-positive.
      const double H = -(E * Nn - 2.0 * Fm * M + G * L) / (2.0 * det);
      const double spread = std::sqrt(std::max(0.0, H * H - K));
      result.Mean[v] = H;
      result.Gaussian[v] = K;
      result.Maximum[v] = H + spread;
      result.Minimum[v] = H - spread;
    }
  }
  return result;
}

double ShapeIndex(double k1, double k2)
{
  constexpr double twoOverPi = 0.6366197723675814;
  if (k1 < k2)
  {
    std::swap(k1, k2);
  }
  if (k1 == k2)
  {
    return k1 > 0.0 ? 1.0 : (k1 < 0.0 ? -1.0 : 0.0);
  }
  return twoOverPi * std::atan((k1 + k2) / (k1 - k2));
}

double Curvedness(double k1, double k2, double floor)
{
  constexpr double twoOverPi = 0.6366197723675814;
  return twoOverPi * std::log(std::max(std::sqrt(0.5 * (k1 * k1 + k2 * k2)), floor));
}

} // namespace selfsim
