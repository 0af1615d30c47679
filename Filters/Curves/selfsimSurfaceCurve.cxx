// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimSurfaceCurve.h"
#include "selfsimError.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace selfsim
{
namespace
{
/// Barycentric coordinates of p in the 2-D triangle (a, b, c); not clamped.
Eigen::Vector3d Barycentric2D(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
  const Eigen::Vector2d& c, const Eigen::Vector2d& p)
{
  const Eigen::Vector2d e1 = b - a, e2 = c - a, q = p - a;
  const double det = e1.x() * e2.y() - e1.y() * e2.x();
  if (det == 0.0)
  {
    return Eigen::Vector3d(1.0, 0.0, 0.0);
  }
  const double u = (q.x() * e2.y() - q.y() * e2.x()) / det;
  const double v = (e1.x() * q.y() - e1.y() * q.x()) / det;
  return Eigen::Vector3d(1.0 - u - v, u, v);
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

} // namespace

CurveSurface::CurveSurface(const VertexMatrix& V, const FaceMatrix& F)
  : Vertices(V)
  , Faces(F)
  , Topology(ComputeEdgeTopology(F))
{
  this->Centroids.resize(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    this->Centroids.row(f) = (V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))) / 3.0;
  }
  this->Graph = BuildDualGraph(this->Topology, Eigen::VectorXi(), static_cast<int>(F.rows()));
  this->Lengths = CentroidLengths(this->Graph, this->Centroids);
  // Paths unroll only across edges of exactly two faces, as the walk of Move does: a fin (an
  // edge of three or more faces) cannot be laid flat.
  for (int i = 0; i < this->Graph.NumberOfNodes; ++i)
  {
    for (int k = this->Graph.Offsets[static_cast<size_t>(i)];
         k < this->Graph.Offsets[static_cast<size_t>(i) + 1]; ++k)
    {
      const int j = this->Graph.Neighbours[static_cast<size_t>(k)];
      const auto across = this->Topology.FaceAdjacency.row(i);
      if (across[0] != j && across[1] != j && across[2] != j)
      {
        this->Lengths[static_cast<size_t>(k)] = GraphDijkstra::Infinity;
      }
    }
  }
}

Eigen::Vector3d CurveSurface::Position(const SurfacePoint& point) const
{
  return SurfacePosition(this->Vertices, this->Faces, point);
}

SurfacePoint CurveSurface::Project(const Eigen::Vector3d& x) const
{
  SurfacePoint best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (Eigen::Index f = 0; f < this->Faces.rows(); ++f)
  {
    const Eigen::Vector3d a = this->Vertices.row(this->Faces(f, 0)).transpose();
    const Eigen::Vector3d b = this->Vertices.row(this->Faces(f, 1)).transpose();
    const Eigen::Vector3d c = this->Vertices.row(this->Faces(f, 2)).transpose();
    const Eigen::Vector3d w = ClosestBarycentric(x, a, b, c);
    const double d = (w[0] * a + w[1] * b + w[2] * c - x).squaredNorm();
    if (d < bestDistance)
    {
      bestDistance = d;
      best.Face = static_cast<int>(f);
      best.Barycentric = w;
    }
  }
  return best;
}

std::string CurveSurface::Check(const SurfaceCurve& curve) const
{
  if (curve.Points.empty())
  {
    return "the curve has no points";
  }
  for (size_t i = 0; i < curve.Points.size(); ++i)
  {
    const std::string why = CheckSurfacePoint(this->Faces, curve.Points[i]);
    if (!why.empty())
    {
      return "point " + std::to_string(i) + ": " + why;
    }
  }
  return {};
}

UnrolledFace CurveSurface::FirstFace(int face) const
{
  UnrolledFace out;
  out.Face = face;
  const Eigen::Vector3d a = this->Vertices.row(this->Faces(face, 0)).transpose();
  const Eigen::Vector3d b = this->Vertices.row(this->Faces(face, 1)).transpose();
  const Eigen::Vector3d c = this->Vertices.row(this->Faces(face, 2)).transpose();
  const double length = (b - a).norm();
  const Eigen::Vector3d axis =
    length > 0.0 ? Eigen::Vector3d((b - a) / length) : Eigen::Vector3d::UnitX();
  const double along = (c - a).dot(axis);
  out.Corner[0] = Eigen::Vector2d::Zero();
  out.Corner[1] = Eigen::Vector2d(length, 0.0);
  out.Corner[2] = Eigen::Vector2d(along, ((c - a) - along * axis).norm());
  return out;
}

UnrolledFace CurveSurface::UnrollAcross(const UnrolledFace& from, int face) const
{
  UnrolledFace out;
  out.Face = face;
  int shared = 0, lone = -1, fromLone = 3 - 0;
  bool fromShared[3] = { false, false, false };
  for (int i = 0; i < 3; ++i)
  {
    bool found = false;
    for (int j = 0; j < 3; ++j)
    {
      if (this->Faces(face, i) == this->Faces(from.Face, j))
      {
        out.Corner[i] = from.Corner[j];
        fromShared[j] = true;
        found = true;
      }
    }
    shared += found;
    if (!found)
    {
      lone = i;
    }
  }
  if (shared != 2 || lone < 0)
  {
    throw Error("faces " + std::to_string(from.Face) + " and " + std::to_string(face) +
      " do not share an edge");
  }
  for (int j = 0; j < 3; ++j)
  {
    if (!fromShared[j])
    {
      fromLone = j;
    }
  }
  const int i0 = (lone + 1) % 3, i1 = (lone + 2) % 3;
  const Eigen::Vector2d s0 = out.Corner[i0], s1 = out.Corner[i1];
  const Eigen::Vector3d x = this->Vertices.row(this->Faces(face, lone)).transpose();
  const double d0 = (x - this->Vertices.row(this->Faces(face, i0)).transpose()).norm();
  const double d1 = (x - this->Vertices.row(this->Faces(face, i1)).transpose()).norm();
  const Eigen::Vector2d e = s1 - s0;
  const double length = e.norm();
  if (!(length > 0.0))
  {
    out.Corner[lone] = s0;
    return out;
  }
  const double along = (d0 * d0 - d1 * d1 + length * length) / (2.0 * length);
  const double height = std::sqrt(std::max(0.0, d0 * d0 - along * along));
  const Eigen::Vector2d unit = e / length, left(-unit.y(), unit.x());
  // On the other side of the shared edge from the face we came from.
  const double side = Cross(e, from.Corner[fromLone] - s0) > 0.0 ? -1.0 : 1.0;
  out.Corner[lone] = s0 + along * unit + side * height * left;
  return out;
}

std::vector<int> CurveSurface::FacePath(GraphDijkstra& search, int from, int to) const
{
  search.Run(this->Graph, this->Lengths, { { from, 0.0 } }, GraphDijkstra::Infinity, to);
  std::vector<int> path = search.PathTo(to);
  if (path.empty())
  {
    throw Error("face " + std::to_string(to) + " cannot be reached from face " +
      std::to_string(from) + " across the surface");
  }
  return path;
}

CurveCover CurveSurface::Unroll(const SurfaceCurve& curve) const
{
  CurveCover cover;
  cover.Faces.push_back(this->FirstFace(curve.Points.front().Face));
  GraphDijkstra search; // its buffers serve every gap of the curve
  for (const SurfacePoint& point : curve.Points)
  {
    if (point.Face != cover.Faces.back().Face)
    {
      const std::vector<int> path = this->FacePath(search, cover.Faces.back().Face, point.Face);
      for (size_t i = 1; i < path.size(); ++i)
      {
        cover.Faces.push_back(this->UnrollAcross(cover.Faces.back(), path[i]));
      }
    }
    const UnrolledFace& face = cover.Faces.back();
    cover.PointFace.push_back(static_cast<int>(cover.Faces.size()) - 1);
    cover.Point2D.push_back(point.Barycentric[0] * face.Corner[0] +
      point.Barycentric[1] * face.Corner[1] + point.Barycentric[2] * face.Corner[2]);
  }
  return cover;
}

std::vector<Eigen::Vector2d> MovedPoints(
  const std::vector<Eigen::Vector2d>& points, const PlaneMotion& motion)
{
  std::vector<Eigen::Vector2d> moved;
  if (points.empty())
  {
    return moved;
  }
  const double c = std::cos(motion.Angle), s = std::sin(motion.Angle);
  const Eigen::Vector2d origin = points.front();
  for (const Eigen::Vector2d& p : points)
  {
    const Eigen::Vector2d q = p - origin;
    moved.emplace_back(
      origin + Eigen::Vector2d(c * q.x() - s * q.y(), s * q.x() + c * q.y()) + motion.Translation);
  }
  return moved;
}

bool CurveSurface::Move(const SurfaceCurve& curve, const CurveCover& cover,
  const PlaneMotion& motion, SurfaceCurve& moved, CurveCover& movedCover, std::string* why) const
{
  return this->Walk(cover.Faces[static_cast<size_t>(cover.PointFace.front())],
    cover.Point2D.front(), MovedPoints(cover.Point2D, motion), curve.Closed, moved, movedCover,
    why);
}

bool CurveSurface::Walk(const UnrolledFace& startFace, const Eigen::Vector2d& start,
  const std::vector<Eigen::Vector2d>& targets, bool closed, SurfaceCurve& moved,
  CurveCover& movedCover, std::string* why) const
{
  moved = SurfaceCurve();
  moved.Closed = closed;
  movedCover = CurveCover();
  UnrolledFace current = startFace;
  movedCover.Faces.push_back(current);
  Eigen::Vector2d at = start;
  int entered = -1; // the corner opposite the edge the walk came in through
  const long long limit = 4 * static_cast<long long>(this->Faces.rows()) + 16;
  for (size_t i = 0; i < targets.size(); ++i)
  {
    const Eigen::Vector2d& target = targets[i];
    long long steps = 0;
    while (true)
    {
      const Eigen::Vector3d lt =
        Barycentric2D(current.Corner[0], current.Corner[1], current.Corner[2], target);
      if (lt.minCoeff() >= -1e-12)
      {
        break;
      }
      const Eigen::Vector3d ls =
        Barycentric2D(current.Corner[0], current.Corner[1], current.Corner[2], at);
      int exit = -1;
      double first = std::numeric_limits<double>::infinity();
      for (int j = 0; j < 3; ++j)
      {
        if (lt[j] < -1e-12 && j != entered)
        {
          const double u = std::clamp(ls[j] / (ls[j] - lt[j]), 0.0, 1.0);
          if (u < first)
          {
            first = u;
            exit = j;
          }
        }
      }
      if (exit < 0 || ++steps > limit)
      {
        if (why)
        {
          *why = "the walk to point " + std::to_string(i) + " lost its way in face " +
            std::to_string(current.Face);
        }
        return false;
      }
      const int next = this->Topology.FaceAdjacency(current.Face, exit);
      if (next < 0)
      {
        if (why)
        {
          *why = "point " + std::to_string(i) +
            " would leave the surface through a boundary edge of face " +
            std::to_string(current.Face);
        }
        return false;
      }
      at += first * (target - at);
      current = this->UnrollAcross(current, next);
      entered = -1;
      for (int c = 0; c < 3; ++c)
      {
        bool shared = false;
        for (int d = 0; d < 3; ++d)
        {
          shared = shared || this->Faces(next, c) == this->Faces(movedCover.Faces.back().Face, d);
        }
        if (!shared)
        {
          entered = c;
        }
      }
      movedCover.Faces.push_back(current);
    }
    Eigen::Vector3d w =
      Barycentric2D(current.Corner[0], current.Corner[1], current.Corner[2], target);
    w = w.cwiseMax(0.0);
    w /= w.sum();
    moved.Points.push_back({ current.Face, w });
    movedCover.PointFace.push_back(static_cast<int>(movedCover.Faces.size()) - 1);
    movedCover.Point2D.push_back(target);
    at = target;
    entered = -1;
  }
  return true;
}

std::vector<double> CurveValues(
  const FaceMatrix& F, const Eigen::VectorXd& phi, const SurfaceCurve& curve)
{
  std::vector<double> values;
  values.reserve(curve.Points.size());
  for (const SurfacePoint& p : curve.Points)
  {
    values.push_back(InterpolateAt(F, phi, p));
  }
  return values;
}

double CurveEnergy(const FaceMatrix& F, const Eigen::VectorXd& phi,
  const std::vector<double>& sourceValues, const SurfaceCurve& moved, const CurveCover& movedCover,
  const std::vector<Eigen::Vector2d>& unmovedPoints, const PlaneMotion& motion,
  Eigen::Vector3d* gradient)
{
  const std::vector<double> values = CurveValues(F, phi, moved);
  double energy = 0.0;
  if (gradient)
  {
    gradient->setZero();
  }
  const double c = std::cos(motion.Angle), s = std::sin(motion.Angle);
  for (size_t i = 0; i < values.size(); ++i)
  {
    const double residual = sourceValues[i] - values[i];
    energy += residual * residual;
    if (!gradient)
    {
      continue;
    }
    // φ is affine in the unrolled face: its gradient from the corner values (eq. 10).
    const UnrolledFace& face = movedCover.Faces[static_cast<size_t>(movedCover.PointFace[i])];
    Eigen::Matrix2d D;
    D.col(0) = face.Corner[1] - face.Corner[0];
    D.col(1) = face.Corner[2] - face.Corner[0];
    const Eigen::Vector2d differences(
      phi[F(face.Face, 1)] - phi[F(face.Face, 0)], phi[F(face.Face, 2)] - phi[F(face.Face, 0)]);
    const double det = D.determinant();
    if (det == 0.0)
    {
      continue;
    }
    const Eigen::Vector2d g = D.transpose().inverse() * differences;
    // dQ/dx = (1, 0), dQ/dy = (0, 1), dQ/dθ = R′(θ)(p − p₀) (eqs. 11–12).
    const Eigen::Vector2d q = unmovedPoints[i] - unmovedPoints.front();
    const Eigen::Vector2d dTheta(-s * q.x() - c * q.y(), c * q.x() - s * q.y());
    const double factor = -2.0 * residual;
    (*gradient)[0] += factor * g.x();
    (*gradient)[1] += factor * g.y();
    (*gradient)[2] += factor * g.dot(dTheta);
  }
  return energy;
}

} // namespace selfsim
