// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimStraightestGeodesics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace selfsim
{
namespace
{
constexpr double TwoPi = 6.283185307179586476925286766559;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

/// The corner of face row `face` holding vertex (−1 if none).
int CornerOf(const FaceMatrix& F, int face, int vertex)
{
  for (int c = 0; c < 3; ++c)
  {
    if (F(face, c) == vertex)
    {
      return c;
    }
  }
  return -1;
}

/// Barycentric coordinates of p in the 2-D triangle, clamped into it.
Eigen::Vector3d Barycentric(const Eigen::Vector2d* corner, const Eigen::Vector2d& p)
{
  const Eigen::Vector2d e1 = corner[1] - corner[0], e2 = corner[2] - corner[0];
  const double det = Cross(e1, e2);
  if (det == 0.0)
  {
    return Eigen::Vector3d::Constant(1.0 / 3.0);
  }
  const Eigen::Vector2d q = p - corner[0];
  const double u = Cross(q, e2) / det, v = Cross(e1, q) / det;
  Eigen::Vector3d w(1.0 - u - v, u, v);
  w = w.cwiseMax(0.0);
  return w / w.sum();
}
} // namespace

StraightestGeodesics::StraightestGeodesics(const VertexMatrix& V, const FaceMatrix& F)
  : Vertices(V)
  , Faces(F)
  , Topology(ComputeEdgeTopology(F))
{
  const int n = static_cast<int>(V.rows());
  this->EdgeLengths.resize(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->EdgeLengths(f, c) = (V.row(F(f, (c + 1) % 3)) - V.row(F(f, (c + 2) % 3))).norm();
    }
  }
  const VertexFaceIncidence incidence = ComputeVertexFaceIncidence(F, n);
  this->RingStart.assign(static_cast<size_t>(n) + 1, 0);
  this->Sum.assign(static_cast<size_t>(n), 0.0);
  this->Manifold.assign(static_cast<size_t>(n), 0);
  this->Boundary.assign(static_cast<size_t>(n), 0);
  this->CornerEntry.assign(static_cast<size_t>(3 * F.rows()), -1);
  auto corner = [&](int f, int c) -> Eigen::Vector3d { return V.row(F(f, c)).transpose(); };
  auto isBoundaryEdge = [&](int f, int oppositeCorner)
  { return this->Topology.EdgeFaceCount(this->Topology.FaceEdges(f, oppositeCorner)) == 1; };
  for (int v = 0; v < n; ++v)
  {
    this->RingStart[static_cast<size_t>(v)] = static_cast<int>(this->RingFace.size());
    const int first = incidence.Offsets[v], last = incidence.Offsets[v + 1];
    if (first == last)
    {
      this->RingStart[static_cast<size_t>(v) + 1] = static_cast<int>(this->RingFace.size());
      continue;
    }
    // Start where the fan begins: a face whose first (counter-clockwise) edge is a boundary.
    int startFace = incidence.FaceCorners[first] / 3;
    int startCorner = incidence.FaceCorners[first] % 3;
    bool boundary = false;
    for (int k = first; k < last && !boundary; ++k)
    {
      const int f = incidence.FaceCorners[k] / 3, c = incidence.FaceCorners[k] % 3;
      // The first edge, (v, F(f, c+1)), is opposite corner c+2.
      if (isBoundaryEdge(f, (c + 2) % 3))
      {
        startFace = f;
        startCorner = c;
        boundary = true;
      }
    }
    int face = startFace, c = startCorner, firstCorner = (startCorner + 1) % 3;
    bool closed = false, manifold = true;
    for (int steps = 0; steps <= last - first; ++steps)
    {
      const int otherCorner = 3 - c - firstCorner;
      const Eigen::Vector3d a = corner(face, firstCorner) - corner(face, c);
      const Eigen::Vector3d b = corner(face, otherCorner) - corner(face, c);
      const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
      const int entry = static_cast<int>(this->RingFace.size());
      if (this->CornerEntry[static_cast<size_t>(3 * face + c)] >= 0)
      {
        manifold = false; // the walk came back to a face it had left: not one fan
        break;
      }
      this->CornerEntry[static_cast<size_t>(3 * face + c)] = entry;
      this->RingFace.push_back(face);
      this->RingCorner.push_back(c);
      this->RingFirst.push_back(firstCorner);
      this->RingAngle.push_back(std::isfinite(angle) ? angle : 0.0);
      this->RingBefore.push_back(this->Sum[static_cast<size_t>(v)]);
      this->Sum[static_cast<size_t>(v)] += this->RingAngle.back();
      // Leave through the edge (v, F(face, otherCorner)), opposite firstCorner.
      const int next = this->Topology.FaceAdjacency(face, firstCorner);
      if (next < 0)
      {
        manifold = boundary && isBoundaryEdge(face, firstCorner);
        break;
      }
      const int nextCorner = CornerOf(F, next, v);
      const int nextFirst = CornerOf(F, next, F(face, otherCorner));
      if (next == startFace)
      {
        closed = !boundary && nextFirst == (startCorner + 1) % 3;
        manifold = closed;
        break;
      }
      face = next;
      c = nextCorner;
      firstCorner = nextFirst;
    }
    const int entries =
      static_cast<int>(this->RingFace.size()) - this->RingStart[static_cast<size_t>(v)];
    manifold = manifold && entries == last - first && (closed || boundary);
    this->Manifold[static_cast<size_t>(v)] = manifold;
    this->Boundary[static_cast<size_t>(v)] = boundary;
    this->RingStart[static_cast<size_t>(v) + 1] = static_cast<int>(this->RingFace.size());
  }
}

double StraightestGeodesics::ConformalRange(int v) const
{
  return this->IsBoundary(v) ? 0.5 * TwoPi : TwoPi;
}

bool StraightestGeodesics::Locate(int v, double surfaceAngle, int& entry, double& beta) const
{
  const int first = this->RingStart[static_cast<size_t>(v)];
  const int last = this->RingStart[static_cast<size_t>(v) + 1];
  if (first == last)
  {
    return false;
  }
  entry = last - 1;
  for (int k = first; k < last; ++k)
  {
    if (surfaceAngle <
      this->RingBefore[static_cast<size_t>(k)] + this->RingAngle[static_cast<size_t>(k)])
    {
      entry = k;
      break;
    }
  }
  beta = std::clamp(surfaceAngle - this->RingBefore[static_cast<size_t>(entry)], 0.0,
    this->RingAngle[static_cast<size_t>(entry)]);
  return true;
}

StraightestGeodesics::Layout StraightestGeodesics::StartLayout(int entry) const
{
  Layout layout;
  const int f = this->RingFace[static_cast<size_t>(entry)];
  const int c = this->RingCorner[static_cast<size_t>(entry)];
  const int a = this->RingFirst[static_cast<size_t>(entry)];
  const int b = 3 - c - a;
  const double toA = this->EdgeLengths(f, b), toB = this->EdgeLengths(f, a);
  const double angle = this->RingAngle[static_cast<size_t>(entry)];
  layout.Face = f;
  layout.Corner[c] = Eigen::Vector2d::Zero();
  layout.Corner[a] = Eigen::Vector2d(toA, 0.0);
  layout.Corner[b] = toB * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  return layout;
}

StraightestGeodesics::Layout StraightestGeodesics::UnfoldAcross(
  const Layout& from, int edgeCorner, int next, const Eigen::Vector2d& heading) const
{
  Layout layout;
  layout.Face = next;
  const int i0 = (edgeCorner + 1) % 3, i1 = (edgeCorner + 2) % 3;
  const int n0 = CornerOf(this->Faces, next, this->Faces(from.Face, i0));
  const int n1 = CornerOf(this->Faces, next, this->Faces(from.Face, i1));
  const int lone = 3 - n0 - n1;
  const Eigen::Vector2d s0 = from.Corner[i0], s1 = from.Corner[i1];
  layout.Corner[n0] = s0;
  layout.Corner[n1] = s1;
  // The lone corner's distances to the edge's ends: the edges opposite n1 and n0.
  const double d0 = this->EdgeLengths(next, n1), d1 = this->EdgeLengths(next, n0);
  const Eigen::Vector2d e = s1 - s0;
  const double length = e.norm();
  if (!(length > 0.0))
  {
    layout.Corner[lone] = s0;
    return layout;
  }
  const double along = (d0 * d0 - d1 * d1 + length * length) / (2.0 * length);
  const double height = std::sqrt(std::max(0.0, d0 * d0 - along * along));
  const Eigen::Vector2d unit = e / length, left(-unit.y(), unit.x());
  // On the side the path heads to (the other side from the face it came from, also when that
  // face is a sliver whose side cannot be told).
  const double side = Cross(e, heading) > 0.0 ? 1.0 : -1.0;
  layout.Corner[lone] = s0 + along * unit + side * height * left;
  return layout;
}

bool StraightestGeodesics::Direction(int v, double phi, Eigen::Vector3d& direction) const
{
  if (!this->IsManifold(v) || !(this->AngleSum(v) > 0.0))
  {
    return false; // no fan, or only degenerate faces (v on top of its neighbours)
  }
  const double range = this->ConformalRange(v);
  if (!this->IsBoundary(v))
  {
    phi = std::fmod(phi, TwoPi);
    phi = phi < 0.0 ? phi + TwoPi : phi;
  }
  if (!(phi >= -1e-12 && phi <= range + 1e-12))
  {
    return false;
  }
  int entry = -1;
  double beta = 0.0;
  if (!this->Locate(v, std::max(0.0, phi) * this->AngleSum(v) / range, entry, beta))
  {
    return false;
  }
  const int f = this->RingFace[static_cast<size_t>(entry)];
  const int c = this->RingCorner[static_cast<size_t>(entry)];
  const int a = this->RingFirst[static_cast<size_t>(entry)];
  const Eigen::Vector3d origin = this->Vertices.row(this->Faces(f, c)).transpose();
  const Eigen::Vector3d toA = this->Vertices.row(this->Faces(f, a)).transpose() - origin;
  const Eigen::Vector3d toB = this->Vertices.row(this->Faces(f, 3 - c - a)).transpose() - origin;
  const Eigen::Vector3d ea = toA.normalized();
  const Eigen::Vector3d up = (toB - toB.dot(ea) * ea).normalized();
  direction = std::cos(beta) * ea + std::sin(beta) * up;
  return direction.allFinite();
}

int StraightestGeodesics::Trace(int v, double phi, const double* lengths, int count,
  SurfacePoint* points, Eigen::Vector3d* direction, std::vector<SurfacePoint>* path) const
{
  if (path)
  {
    path->clear();
  }
  Eigen::Vector3d start;
  if (count <= 0 || !this->Direction(v, phi, start))
  {
    return 0;
  }
  if (direction)
  {
    *direction = start;
  }
  const double range = this->ConformalRange(v);
  if (!this->IsBoundary(v))
  {
    phi = std::fmod(phi, TwoPi);
    phi = phi < 0.0 ? phi + TwoPi : phi;
  }
  int entry = -1;
  double beta = 0.0;
  this->Locate(v, std::max(0.0, phi) * this->AngleSum(v) / range, entry, beta);
  Layout layout = this->StartLayout(entry);
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d heading(std::cos(beta), std::sin(beta));
  int atCorner = this->RingCorner[static_cast<size_t>(entry)];
  if (path)
  {
    path->push_back(SurfacePoint::AtCorner(layout.Face, atCorner));
  }
  int entryEdge = -1;
  double travelled = 0.0;
  int recorded = 0;
  const long long limit = 4 * static_cast<long long>(this->Faces.rows()) + 16;
  for (long long step = 0; step < limit; ++step)
  {
    // The edge the straight line leaves the face through: the nearest crossing ahead within an
    // edge; failing that (rounding in a sliver), the candidate that misses by the least.
    int exit = -1, closest = -1;
    double exitT = 0.0, exitU = 0.0, closestMiss = std::numeric_limits<double>::infinity();
    double closestT = 0.0, closestU = 0.0;
    const double scale = this->EdgeLengths.row(layout.Face).maxCoeff();
    for (int j = 0; j < 3; ++j)
    {
      if ((atCorner >= 0 && j != atCorner) || j == entryEdge)
      {
        continue;
      }
      const Eigen::Vector2d a = layout.Corner[(j + 1) % 3], b = layout.Corner[(j + 2) % 3];
      const Eigen::Vector2d e = b - a;
      const double denominator = Cross(heading, e);
      if (denominator == 0.0)
      {
        continue;
      }
      const double t = Cross(a - position, e) / denominator;
      const double u = Cross(a - position, heading) / denominator;
      if (t > -1e-12 * scale && u > -1e-9 && u < 1.0 + 1e-9 && (exit < 0 || t < exitT))
      {
        exit = j;
        exitT = std::max(0.0, t);
        exitU = std::clamp(u, 0.0, 1.0);
      }
      const double miss =
        std::max(0.0, -t) / std::max(scale, 1e-300) + std::max({ 0.0, -u, u - 1.0 });
      if (std::isfinite(miss) && miss < closestMiss)
      {
        closestMiss = miss;
        closest = j;
        closestT = std::max(0.0, t);
        closestU = std::clamp(u, 0.0, 1.0);
      }
    }
    if (exit < 0 && closest >= 0 && closestMiss < 1e-6)
    {
      exit = closest;
      exitT = closestT;
      exitU = closestU;
    }
    if (exit < 0 || !std::isfinite(exitT))
    {
      return recorded; // a degenerate face: the path cannot go on
    }
    const Eigen::Vector2d exitPoint = position + exitT * heading;
    while (recorded < count && lengths[recorded] <= travelled + exitT)
    {
      const Eigen::Vector2d q = position + (lengths[recorded] - travelled) * heading;
      points[recorded].Face = layout.Face;
      points[recorded].Barycentric = Barycentric(layout.Corner, q);
      ++recorded;
    }
    if (recorded == count)
    {
      if (path)
      {
        path->push_back(points[count - 1]);
      }
      return recorded;
    }
    if (path)
    {
      path->push_back({ layout.Face, Barycentric(layout.Corner, exitPoint) });
    }
    travelled += exitT;
    const int f = layout.Face;
    if (exitU < 1e-9 || exitU > 1.0 - 1e-9)
    {
      // Through a vertex: leave at half its total angle from where the path came in.
      const int wCorner = exitU < 1e-9 ? (exit + 1) % 3 : (exit + 2) % 3;
      const int w = this->Faces(f, wCorner);
      if (!this->IsManifold(w) || this->IsBoundary(w))
      {
        return recorded;
      }
      const int wEntry = this->CornerEntry[static_cast<size_t>(3 * f + wCorner)];
      const Eigen::Vector2d toFirst =
        layout.Corner[this->RingFirst[static_cast<size_t>(wEntry)]] - layout.Corner[wCorner];
      const Eigen::Vector2d back = -heading;
      const double gamma = std::clamp(std::atan2(std::abs(Cross(toFirst, back)), toFirst.dot(back)),
        0.0, this->RingAngle[static_cast<size_t>(wEntry)]);
      const double total = this->AngleSum(w);
      double out = this->RingBefore[static_cast<size_t>(wEntry)] + gamma + 0.5 * total;
      out = out >= total ? out - total : out;
      int next = -1;
      double nextBeta = 0.0;
      this->Locate(w, out, next, nextBeta);
      layout = this->StartLayout(next);
      position.setZero();
      heading = Eigen::Vector2d(std::cos(nextBeta), std::sin(nextBeta));
      atCorner = this->RingCorner[static_cast<size_t>(next)];
      entryEdge = -1;
      continue;
    }
    const int next = this->Topology.FaceAdjacency(f, exit);
    if (next < 0)
    {
      return recorded; // the mesh boundary (or an edge of three faces)
    }
    const Eigen::Vector2d a = layout.Corner[(exit + 1) % 3], b = layout.Corner[(exit + 2) % 3];
    position = a + exitU * (b - a);
    layout = this->UnfoldAcross(layout, exit, next, heading);
    entryEdge = -1;
    for (int c = 0; c < 3; ++c)
    {
      if (this->Faces(next, c) != this->Faces(f, (exit + 1) % 3) &&
        this->Faces(next, c) != this->Faces(f, (exit + 2) % 3))
      {
        entryEdge = c; // the edge opposite the new corner is the one crossed
      }
    }
    atCorner = -1;
  }
  return recorded;
}
} // namespace selfsim
