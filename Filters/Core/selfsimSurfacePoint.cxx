// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimSurfacePoint.h"

#include <algorithm>
#include <cmath>

namespace selfsim
{
Eigen::Vector3d SurfacePosition(
  const VertexMatrix& V, const FaceMatrix& F, const SurfacePoint& point)
{
  const int f = point.Face;
  return point.Barycentric[0] * V.row(F(f, 0)).transpose() +
    point.Barycentric[1] * V.row(F(f, 1)).transpose() +
    point.Barycentric[2] * V.row(F(f, 2)).transpose();
}

double InterpolateAt(const FaceMatrix& F, const Eigen::VectorXd& values, const SurfacePoint& point)
{
  const int f = point.Face;
  return point.Barycentric[0] * values[F(f, 0)] + point.Barycentric[1] * values[F(f, 1)] +
    point.Barycentric[2] * values[F(f, 2)];
}

Eigen::RowVectorXd InterpolateAt(
  const FaceMatrix& F, const Eigen::MatrixXd& values, const SurfacePoint& point)
{
  const int f = point.Face;
  return point.Barycentric[0] * values.row(F(f, 0)) + point.Barycentric[1] * values.row(F(f, 1)) +
    point.Barycentric[2] * values.row(F(f, 2));
}

Eigen::Vector3d ClosestBarycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
    return { 1, 0, 0 };
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
    return { 0, 1, 0 };
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double v = d1 / (d1 - d3);
    return { 1 - v, v, 0 };
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
    return { 0, 0, 1 };
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double w = d2 / (d2 - d6);
    return { 1 - w, 0, w };
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return { 0, 1 - w, w };
  }
  const double denominator = 1.0 / (va + vb + vc);
  const double v = vb * denominator, w = vc * denominator;
  return { 1 - v - w, v, w };
}

std::string CheckSurfacePoint(const FaceMatrix& F, const SurfacePoint& point, double tolerance)
{
  if (point.Face < 0 || point.Face >= F.rows())
  {
    return "face " + std::to_string(point.Face) + " is not a face of the mesh (it has " +
      std::to_string(F.rows()) + ")";
  }
  const Eigen::Vector3d& w = point.Barycentric;
  if (!w.allFinite() || w.minCoeff() < -tolerance || std::abs(w.sum() - 1.0) > tolerance)
  {
    return "the barycentric coordinates in face " + std::to_string(point.Face) +
      " are not in the triangle (each ≥ 0, sum 1)";
  }
  return {};
}
} // namespace selfsim
