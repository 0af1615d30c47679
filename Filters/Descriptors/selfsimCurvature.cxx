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

namespace
{
/// The frame (t1, t2, normal) at a point.
void TangentFrame(const Eigen::Vector3d& normal, Eigen::Vector3d& t1, Eigen::Vector3d& t2)
{
  t1 = normal.unitOrthogonal();
  t2 = normal.cross(t1);
}

/// Solves the weighted least-squares problem A x ≈ b (rows weighted by w), columns scaled for
/// conditioning.
Eigen::VectorXd SolveScaled(Eigen::MatrixXd A, Eigen::VectorXd b, const Eigen::VectorXd& w)
{
  const Eigen::VectorXd root = w.cwiseSqrt();
  A = root.asDiagonal() * A;
  b = root.asDiagonal() * b;
  const Eigen::VectorXd scale = A.colwise().norm().cwiseMax(1e-300).cwiseInverse();
  return scale.asDiagonal() * (A * scale.asDiagonal()).colPivHouseholderQr().solve(b);
}
} // namespace

bool FitQuadraticPatch(const Eigen::Vector3d& p, const Eigen::Vector3d& normal,
  const std::vector<Eigen::Vector3d>& points, const std::vector<double>& weights, double& H,
  double& K)
{
  H = K = 0.0;
  if (points.size() < 5)
  {
    return false;
  }
  Eigen::Vector3d t1, t2;
  TangentFrame(normal, t1, t2);
  // Normal equations in coordinates scaled by the patch size (well conditioned, and a 5×5
  // solve instead of a tall QR: FIT fits thousands of points per ring).
  double size = 0.0;
  for (const Eigen::Vector3d& q : points)
  {
    size = std::max(size, (q - p).squaredNorm());
  }
  size = std::sqrt(size);
  if (!(size > 0.0))
  {
    return false;
  }
  Eigen::Matrix<double, 5, 5> normal5 = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> rhs = Eigen::Matrix<double, 5, 1>::Zero();
  for (size_t i = 0; i < points.size(); ++i)
  {
    const Eigen::Vector3d d = (points[i] - p) / size;
    const double u = d.dot(t1), v = d.dot(t2), w = weights.empty() ? 1.0 : weights[i];
    Eigen::Matrix<double, 5, 1> row;
    row << u * u, u * v, v * v, u, v;
    normal5.selfadjointView<Eigen::Lower>().rankUpdate(row, w);
    rhs += w * d.dot(normal) * row;
  }
  const Eigen::Matrix<double, 5, 5> full = normal5.selfadjointView<Eigen::Lower>();
  Eigen::Matrix<double, 5, 1> x = full.ldlt().solve(rhs);
  if (!x.allFinite() || !(full.ldlt().info() == Eigen::Success))
  {
    x = full.completeOrthogonalDecomposition().solve(rhs);
  }
  x.head<3>() /= size; // back to unscaled coordinates: h = a u² + … in the mesh's units
  const double fuu = 2.0 * x[0], fuv = x[1], fvv = 2.0 * x[2], fu = x[3], fv = x[4];
  const double E = 1.0 + fu * fu, Fm = fu * fv, G = 1.0 + fv * fv;
  const double root = std::sqrt(1.0 + fu * fu + fv * fv);
  const double L = fuu / root, M = fuv / root, Nn = fvv / root;
  const double det = E * G - Fm * Fm;
  K = (L * Nn - M * M) / det;
  // Outward normal: a convex surface bends away from it, so negate for convex-positive.
  H = -(E * Nn - 2.0 * Fm * M + G * L) / (2.0 * det);
  return std::isfinite(H) && std::isfinite(K);
}

bool FitCubicPatch(const Eigen::Vector3d& p, const Eigen::Vector3d& normal,
  const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& normals,
  double& H, double& K)
{
  H = K = 0.0;
  Eigen::Vector3d t1, t2;
  TangentFrame(normal, t1, t2);
  // Per point: its height and the two slopes its normal gives (normals nearly perpendicular to
  // p's are left out: their slopes are unbounded).
  std::vector<Eigen::Matrix<double, 1, 7>> rows;
  std::vector<double> values;
  for (size_t i = 0; i < points.size(); ++i)
  {
    const Eigen::Vector3d d = points[i] - p;
    const double x = d.dot(t1), y = d.dot(t2);
    Eigen::Matrix<double, 1, 7> row;
    row << 0.5 * x * x, x * y, 0.5 * y * y, x * x * x, x * x * y, x * y * y, y * y * y;
    rows.push_back(row);
    values.push_back(d.dot(normal));
    const Eigen::Vector3d& m = normals[i];
    const double nz = m.dot(normal);
    if (nz > 0.1)
    {
      row << x, y, 0.0, 3.0 * x * x, 2.0 * x * y, y * y, 0.0;
      rows.push_back(row);
      values.push_back(-m.dot(t1) / nz);
      row << 0.0, x, y, 0.0, x * x, 2.0 * x * y, 3.0 * y * y;
      rows.push_back(row);
      values.push_back(-m.dot(t2) / nz);
    }
  }
  if (rows.size() < 7)
  {
    return false;
  }
  Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), 7);
  Eigen::VectorXd b(static_cast<Eigen::Index>(rows.size()));
  for (size_t i = 0; i < rows.size(); ++i)
  {
    A.row(static_cast<Eigen::Index>(i)) = rows[i];
    b[static_cast<Eigen::Index>(i)] = values[i];
  }
  const Eigen::VectorXd c = SolveScaled(A, b, Eigen::VectorXd::Ones(A.rows()));
  // Weingarten matrix [[a, b], [b, c]] at p; convex positive as above.
  H = -(c[0] + c[2]) / 2.0;
  K = c[0] * c[2] - c[1] * c[1];
  return std::isfinite(H) && std::isfinite(K);
}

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
    std::vector<Eigen::Vector3d> points;
#pragma omp for schedule(dynamic, 256)
    for (int v = 0; v < n; ++v)
    {
      const Eigen::Vector3d normal = N.row(v).transpose();
      if (normal.squaredNorm() < 0.5 ||
        offsets[static_cast<size_t>(v) + 1] == offsets[static_cast<size_t>(v)])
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
          for (int k = offsets[static_cast<size_t>(w)]; k < offsets[static_cast<size_t>(w) + 1];
               ++k)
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
      points.clear();
      for (int x : gathered)
      {
        points.push_back(V.row(x).transpose());
      }
      double H = 0.0, K = 0.0;
      FitQuadraticPatch(V.row(v).transpose(), normal, points, {}, H, K);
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
