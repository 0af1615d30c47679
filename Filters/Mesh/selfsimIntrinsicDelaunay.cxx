// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimIntrinsicDelaunay.h"

#include "selfsimMeshTopology.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace selfsim
{
namespace
{
/// The area of a triangle of side lengths a, b, c (Heron, in the stable ordering of Kahan).
double TriangleArea(double a, double b, double c)
{
  double s[3] = { a, b, c };
  std::sort(s, s + 3, [](double x, double y) { return x > y; });
  const double x = s[0], y = s[1], z = s[2];
  const double product = (x + (y + z)) * (z - (x - y)) * (z + (x - y)) * (x + (y - z));
  return product > 0.0 ? 0.25 * std::sqrt(product) : 0.0;
}

/// A face too flat for its cotangents: twice its area at most 1e-14 of its longest side squared
/// (the extrinsic operators' threshold; Heron's formula cannot resolve flatter ones).
bool Degenerate(double a, double b, double c, double area)
{
  const double longest = std::max({ a, b, c });
  return !(2.0 * area > 1e-14 * longest * longest);
}

/// The cotangent of the angle opposite side a in a triangle of sides a, b, c (area > 0).
double CotangentOpposite(double a, double b, double c, double area)
{
  return (b * b + c * c - a * a) / (4.0 * area);
}

/// The angle between sides b and c, opposite side a.
double AngleOpposite(double a, double b, double c)
{
  return std::acos(std::clamp((b * b + c * c - a * a) / (2.0 * b * c), -1.0, 1.0));
}

struct FlipMesh
{
  FaceMatrix F;
  Eigen::MatrixXd L;
  /// Across the edge opposite corner c of face f: the neighbouring face and its corner
  /// opposite the same edge (−1: not flippable).
  Eigen::MatrixXi Neighbour, NeighbourCorner;

  double Area(int f) const { return TriangleArea(this->L(f, 0), this->L(f, 1), this->L(f, 2)); }

  /// The sum of the cotangents opposite the edge (f, c) in its two faces; +∞ when either face is
  /// degenerate (never flipped).
  double CotangentSum(int f, int c) const
  {
    const int g = this->Neighbour(f, c), d = this->NeighbourCorner(f, c);
    const double areaF = this->Area(f), areaG = this->Area(g);
    const double scale = std::max(this->L(f, c) * this->L(f, c), 1e-300);
    if (!(areaF > 1e-14 * scale) || !(areaG > 1e-14 * scale))
    {
      return std::numeric_limits<double>::infinity();
    }
    return CotangentOpposite(
             this->L(f, c), this->L(f, (c + 1) % 3), this->L(f, (c + 2) % 3), areaF) +
      CotangentOpposite(this->L(g, d), this->L(g, (d + 1) % 3), this->L(g, (d + 2) % 3), areaG);
  }

  /// Points the outside neighbour across (f, c) back at (f, c).
  void Link(int f, int c, int g, int d)
  {
    this->Neighbour(f, c) = g;
    this->NeighbourCorner(f, c) = d;
    if (g >= 0)
    {
      this->Neighbour(g, d) = f;
      this->NeighbourCorner(g, d) = c;
    }
  }

  /// Replaces the edge opposite corner c of f (shared with g, opposite its corner d) by the
  /// other diagonal: f = (A, B, C) and g = (D, C, B) become (A, B, D) and (D, C, A).
  void Flip(int f, int c)
  {
    const int g = this->Neighbour(f, c), d = this->NeighbourCorner(f, c);
    const int c1 = (c + 1) % 3, c2 = (c + 2) % 3, d1 = (d + 1) % 3, d2 = (d + 2) % 3;
    const int A = this->F(f, c), B = this->F(f, c1), C = this->F(f, c2), D = this->F(g, d);
    const double ab = this->L(f, c2), ca = this->L(f, c1), bc = this->L(f, c);
    const double dc = this->L(g, d2), bd = this->L(g, d1);
    // The new diagonal in the two triangles laid out flat about BC: the angle at B is the sum.
    const double atB = AngleOpposite(ca, ab, bc) + AngleOpposite(dc, bd, bc);
    const double ad = std::sqrt(std::max(0.0, ab * ab + bd * bd - 2.0 * ab * bd * std::cos(atB)));
    // The outer edges and their neighbours before relinking.
    const int nAB = this->Neighbour(f, c2), cAB = this->NeighbourCorner(f, c2);
    const int nCA = this->Neighbour(f, c1), cCA = this->NeighbourCorner(f, c1);
    const int nBD = this->Neighbour(g, d1), cBD = this->NeighbourCorner(g, d1);
    const int nDC = this->Neighbour(g, d2), cDC = this->NeighbourCorner(g, d2);
    // f = (A, B, D): opposite A is BD, opposite B is DA, opposite D is AB.
    this->F.row(f) << A, B, D;
    this->L.row(f) << bd, ad, ab;
    // g = (D, C, A): opposite D is CA, opposite C is AD, opposite A is DC.
    this->F.row(g) << D, C, A;
    this->L.row(g) << ca, ad, dc;
    this->Link(f, 0, nBD, cBD);
    this->Link(f, 2, nAB, cAB);
    this->Link(g, 0, nCA, cCA);
    this->Link(g, 2, nDC, cDC);
    this->Link(f, 1, g, 1); // the new diagonal
  }
};
} // namespace

IntrinsicTriangulation IntrinsicDelaunay(const VertexMatrix& V, const FaceMatrix& F)
{
  const int faces = static_cast<int>(F.rows());
  FlipMesh mesh;
  mesh.F = F;
  mesh.L.resize(faces, 3);
  for (int f = 0; f < faces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      mesh.L(f, c) = (V.row(F(f, (c + 1) % 3)) - V.row(F(f, (c + 2) % 3))).norm();
    }
  }
  const EdgeTopology topology = ComputeEdgeTopology(F);
  mesh.Neighbour = Eigen::MatrixXi::Constant(faces, 3, -1);
  mesh.NeighbourCorner = Eigen::MatrixXi::Constant(faces, 3, -1);
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (topology.EdgeFaceCount(e) != 2)
    {
      continue;
    }
    const int first = topology.EdgeFaceCorners[topology.EdgeFaceOffsets[e]];
    const int second = topology.EdgeFaceCorners[topology.EdgeFaceOffsets[e] + 1];
    const int f = first / 3, c = first % 3, g = second / 3, d = second % 3;
    // Flipping needs the two faces to run along the edge in opposite directions.
    if (f != g && F(f, (c + 1) % 3) == F(g, (d + 2) % 3) && F(f, (c + 2) % 3) == F(g, (d + 1) % 3))
    {
      mesh.Neighbour(f, c) = g;
      mesh.NeighbourCorner(f, c) = d;
      mesh.Neighbour(g, d) = f;
      mesh.NeighbourCorner(g, d) = c;
    }
  }
  // Every interior edge once in the queue (from its lower face), then the edges around a flip.
  std::vector<std::pair<int, int>> queue;
  for (int f = 0; f < faces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (mesh.Neighbour(f, c) > f)
      {
        queue.emplace_back(f, c);
      }
    }
  }
  IntrinsicTriangulation result;
  // Flips terminate (each one lowers the Dirichlet energy of the piecewise-linear functions);
  // the cap only guards against rounding cycling between two nearly co-circular diagonals.
  const long long cap = 100LL * faces + 1000;
  while (!queue.empty() && result.Flips < cap)
  {
    const auto [f, c] = queue.back();
    queue.pop_back();
    if (mesh.Neighbour(f, c) < 0 || !(mesh.CotangentSum(f, c) < -1e-12))
    {
      continue;
    }
    const int g = mesh.Neighbour(f, c);
    bool tangled = false; // two faces that share more than this edge: leave them
    for (int k = 0; k < 3; ++k)
    {
      tangled = tangled || (k != c && (mesh.Neighbour(f, k) == g || mesh.Neighbour(f, k) == f));
      tangled = tangled ||
        (k != mesh.NeighbourCorner(f, c) &&
          (mesh.Neighbour(g, k) == f || mesh.Neighbour(g, k) == g));
    }
    if (tangled)
    {
      continue;
    }
    mesh.Flip(f, c);
    ++result.Flips;
    for (const int face : { f, g })
    {
      for (const int corner : { 0, 2 })
      {
        if (mesh.Neighbour(face, corner) >= 0)
        {
          queue.emplace_back(face, corner);
        }
      }
    }
  }
  result.Delaunay = queue.empty();
  result.Faces = mesh.F;
  result.Lengths = mesh.L;
  return result;
}

Eigen::VectorXd IntrinsicFaceAreas(const IntrinsicTriangulation& triangulation)
{
  const Eigen::MatrixXd& L = triangulation.Lengths;
  Eigen::VectorXd areas(L.rows());
  for (Eigen::Index f = 0; f < L.rows(); ++f)
  {
    areas[f] = TriangleArea(L(f, 0), L(f, 1), L(f, 2));
  }
  return areas;
}

SparseMatrix IntrinsicCotangentLaplacian(const IntrinsicTriangulation& triangulation, int vertices)
{
  const FaceMatrix& F = triangulation.Faces;
  const Eigen::MatrixXd& L = triangulation.Lengths;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(F.rows()) * 12 + static_cast<size_t>(vertices));
  // Every diagonal entry stored, also of vertices in no (or only degenerate) faces: the heat
  // method replaces such rows by the identity and needs the entry there.
  for (int v = 0; v < vertices; ++v)
  {
    entries.emplace_back(v, v, 0.0);
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    const double area = TriangleArea(L(f, 0), L(f, 1), L(f, 2));
    if (Degenerate(L(f, 0), L(f, 1), L(f, 2), area))
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      // The edge opposite corner c, weighted by half the cotangent of the angle at c.
      const double w = 0.5 * CotangentOpposite(L(f, c), L(f, (c + 1) % 3), L(f, (c + 2) % 3), area);
      const int i = F(f, (c + 1) % 3), j = F(f, (c + 2) % 3);
      entries.emplace_back(i, j, w);
      entries.emplace_back(j, i, w);
      entries.emplace_back(i, i, -w);
      entries.emplace_back(j, j, -w);
    }
  }
  SparseMatrix laplacian(vertices, vertices);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  return laplacian;
}

SparseMatrix IntrinsicGradient(const IntrinsicTriangulation& triangulation, int vertices)
{
  const FaceMatrix& F = triangulation.Faces;
  const Eigen::MatrixXd& L = triangulation.Lengths;
  const Eigen::Index faces = F.rows();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(faces) * 6);
  for (Eigen::Index f = 0; f < faces; ++f)
  {
    const double area = TriangleArea(L(f, 0), L(f, 1), L(f, 2));
    if (Degenerate(L(f, 0), L(f, 1), L(f, 2), area))
    {
      continue;
    }
    // Corner 0 at the origin, corner 1 at (|01|, 0), corner 2 above the x axis.
    const double l01 = L(f, 2), l02 = L(f, 1), l12 = L(f, 0);
    const double x2 = (l01 * l01 + l02 * l02 - l12 * l12) / (2.0 * l01);
    const double y2 = 2.0 * area / l01;
    const Eigen::Vector2d p[3] = { { 0.0, 0.0 }, { l01, 0.0 }, { x2, y2 } };
    for (int c = 0; c < 3; ++c)
    {
      // ∇φ_c is the opposite edge turned by +90° (counter-clockwise face), over twice the area.
      const Eigen::Vector2d e = p[(c + 2) % 3] - p[(c + 1) % 3];
      const Eigen::Vector2d g = Eigen::Vector2d(-e.y(), e.x()) / (2.0 * area);
      entries.emplace_back(static_cast<int>(f), F(f, c), g.x());
      entries.emplace_back(static_cast<int>(f + faces), F(f, c), g.y());
    }
  }
  SparseMatrix gradient(2 * faces, vertices);
  gradient.setFromTriplets(entries.begin(), entries.end());
  return gradient;
}
} // namespace selfsim
