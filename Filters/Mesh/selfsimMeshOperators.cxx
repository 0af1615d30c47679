// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimMeshOperators.h"

#include "selfsimMeshTopology.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace selfsim
{
namespace
{
using Triplets = std::vector<Eigen::Triplet<double>>;

inline Eigen::Vector3d Corner(const VertexMatrix& V, const FaceMatrix& F, int f, int c)
{
  return V.row(F(f, c)).transpose();
}

/// Twice the area below this, relative to the squared longest edge, counts as degenerate.
constexpr double DegenerateRatio = 1e-14;

inline bool IsDegenerate(double doubleArea, double longestEdgeSquared)
{
  return !(doubleArea > DegenerateRatio * longestEdgeSquared);
}

/// Per-face cotangents of the three corner angles; false for degenerate faces.
bool FaceCotangents(const VertexMatrix& V, const FaceMatrix& F, int f, double cot[3])
{
  const Eigen::Vector3d p[3] = { Corner(V, F, f, 0), Corner(V, F, f, 1), Corner(V, F, f, 2) };
  const double doubleArea = (p[1] - p[0]).cross(p[2] - p[0]).norm();
  const double longest = std::max({ (p[1] - p[0]).squaredNorm(), (p[2] - p[1]).squaredNorm(),
    (p[0] - p[2]).squaredNorm() });
  if (IsDegenerate(doubleArea, longest))
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    const Eigen::Vector3d u = p[(c + 1) % 3] - p[c];
    const Eigen::Vector3d w = p[(c + 2) % 3] - p[c];
    cot[c] = u.dot(w) / doubleArea;
  }
  return true;
}
} // namespace

Eigen::VectorXd FaceAreas(const VertexMatrix& V, const FaceMatrix& F)
{
  Eigen::VectorXd areas(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    areas[f] = 0.5 * (b - a).cross(c - a).norm();
  }
  return areas;
}

Eigen::MatrixXd FaceNormals(const VertexMatrix& V, const FaceMatrix& F)
{
  Eigen::MatrixXd normals = Eigen::MatrixXd::Zero(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double length = n.norm();
    if (length > 0.0)
    {
      normals.row(f) = n / length;
    }
  }
  return normals;
}

Eigen::MatrixXd CornerAngles(const VertexMatrix& V, const FaceMatrix& F)
{
  Eigen::MatrixXd angles(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Eigen::Vector3d p = V.row(F(f, c));
      const Eigen::Vector3d u = Eigen::Vector3d(V.row(F(f, (c + 1) % 3))) - p;
      const Eigen::Vector3d w = Eigen::Vector3d(V.row(F(f, (c + 2) % 3))) - p;
      // atan2 of |u×w| and u·w is accurate for angles near 0 and π, unlike acos.
      angles(f, c) = std::atan2(u.cross(w).norm(), u.dot(w));
    }
  }
  return angles;
}

Eigen::MatrixXd VertexNormals(
  const VertexMatrix& V, const FaceMatrix& F, VertexNormalWeighting weighting)
{
  const Eigen::MatrixXd faceNormals = FaceNormals(V, F);
  const Eigen::VectorXd areas = FaceAreas(V, F);
  const Eigen::MatrixXd angles =
    weighting == VertexNormalWeighting::Angle ? CornerAngles(V, F) : Eigen::MatrixXd();
  Eigen::MatrixXd normals = Eigen::MatrixXd::Zero(V.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    if (faceNormals.row(f).squaredNorm() == 0.0)
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      double weight = 1.0;
      if (weighting == VertexNormalWeighting::Angle)
      {
        weight = angles(f, c);
      }
      else if (weighting == VertexNormalWeighting::Area)
      {
        weight = areas[f];
      }
      normals.row(F(f, c)) += weight * faceNormals.row(f);
    }
  }
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    const double length = normals.row(v).norm();
    if (length > 0.0)
    {
      normals.row(v) /= length;
    }
  }
  return normals;
}

Eigen::VectorXd AngleDefects(const VertexMatrix& V, const FaceMatrix& F)
{
  const Eigen::MatrixXd angles = CornerAngles(V, F);
  const EdgeTopology topology = ComputeEdgeTopology(F);
  const Eigen::VectorXi boundary = BoundaryVertexMask(F, topology, static_cast<int>(V.rows()));
  Eigen::VectorXd defects(V.rows());
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    defects[v] = boundary[v] ? M_PI : 2.0 * M_PI;
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      defects[F(f, c)] -= angles(f, c);
    }
  }
  return defects;
}

SparseMatrix CotangentLaplacian(const VertexMatrix& V, const FaceMatrix& F)
{
  Triplets triplets;
  triplets.reserve(static_cast<size_t>(F.rows()) * 12);
  for (int f = 0; f < static_cast<int>(F.rows()); ++f)
  {
    double cot[3];
    if (!FaceCotangents(V, F, f, cot))
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      const int i = F(f, (c + 1) % 3);
      const int j = F(f, (c + 2) % 3);
      const double w = 0.5 * cot[c];
      triplets.emplace_back(i, j, w);
      triplets.emplace_back(j, i, w);
      triplets.emplace_back(i, i, -w);
      triplets.emplace_back(j, j, -w);
    }
  }
  SparseMatrix L(V.rows(), V.rows());
  L.setFromTriplets(triplets.begin(), triplets.end());
  return L;
}

Eigen::VectorXd VertexAreas(const VertexMatrix& V, const FaceMatrix& F, MassMatrixType type)
{
  Eigen::VectorXd areas = Eigen::VectorXd::Zero(V.rows());
  for (int f = 0; f < static_cast<int>(F.rows()); ++f)
  {
    const Eigen::Vector3d p[3] = { Corner(V, F, f, 0), Corner(V, F, f, 1), Corner(V, F, f, 2) };
    const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    if (type == MassMatrixType::Barycentric)
    {
      for (int c = 0; c < 3; ++c)
      {
        areas[F(f, c)] += area / 3.0;
      }
      continue;
    }
    double cot[3];
    if (!FaceCotangents(V, F, f, cot))
    {
      // Zero area: nothing to distribute.
      continue;
    }
    int obtuse = -1;
    for (int c = 0; c < 3; ++c)
    {
      const Eigen::Vector3d u = p[(c + 1) % 3] - p[c];
      const Eigen::Vector3d w = p[(c + 2) % 3] - p[c];
      if (u.dot(w) < 0.0)
      {
        obtuse = c;
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      double share;
      if (obtuse < 0)
      {
        // Voronoi region: (|e_ij|² cot γ_k + |e_ik|² cot γ_j) / 8.
        const int j = (c + 1) % 3, k = (c + 2) % 3;
        share = ((p[j] - p[c]).squaredNorm() * cot[k] + (p[k] - p[c]).squaredNorm() * cot[j]) / 8.0;
      }
      else
      {
        share = obtuse == c ? area / 2.0 : area / 4.0;
      }
      areas[F(f, c)] += share;
    }
  }
  return areas;
}

SparseMatrix MassMatrix(const VertexMatrix& V, const FaceMatrix& F, MassMatrixType type)
{
  const Eigen::VectorXd areas = VertexAreas(V, F, type);
  SparseMatrix M(V.rows(), V.rows());
  M.reserve(Eigen::VectorXi::Ones(V.rows()));
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    M.insert(v, v) = areas[v];
  }
  M.makeCompressed();
  return M;
}

SparseMatrix Gradient(const VertexMatrix& V, const FaceMatrix& F)
{
  const Eigen::Index numberOfFaces = F.rows();
  Triplets triplets;
  triplets.reserve(static_cast<size_t>(numberOfFaces) * 9);
  for (int f = 0; f < static_cast<int>(numberOfFaces); ++f)
  {
    const Eigen::Vector3d p[3] = { Corner(V, F, f, 0), Corner(V, F, f, 1), Corner(V, F, f, 2) };
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    const double doubleArea = n.norm();
    const double longest = std::max({ (p[1] - p[0]).squaredNorm(), (p[2] - p[1]).squaredNorm(),
      (p[0] - p[2]).squaredNorm() });
    if (IsDegenerate(doubleArea, longest))
    {
      continue;
    }
    const Eigen::Vector3d unitNormal = n / doubleArea;
    for (int c = 0; c < 3; ++c)
    {
      // ∇φ_c = n × e_c / (2A), e_c the opposite edge traversed counter-clockwise.
      const Eigen::Vector3d e = p[(c + 2) % 3] - p[(c + 1) % 3];
      const Eigen::Vector3d g = unitNormal.cross(e) / doubleArea;
      for (int d = 0; d < 3; ++d)
      {
        triplets.emplace_back(static_cast<int>(f + d * numberOfFaces), F(f, c), g[d]);
      }
    }
  }
  SparseMatrix G(3 * numberOfFaces, V.rows());
  G.setFromTriplets(triplets.begin(), triplets.end());
  return G;
}

SparseMatrix HessianEnergy(const VertexMatrix& V, const FaceMatrix& F)
{
  const Eigen::Index numberOfFaces = F.rows();
  const Eigen::Index numberOfVertices = V.rows();
  const SparseMatrix G = Gradient(V, F);
  const Eigen::VectorXd faceAreas = FaceAreas(V, F);

  // S: inverse Voronoi areas, zero on boundary vertices (natural boundary conditions).
  const Eigen::VectorXd areas = VertexAreas(V, F, MassMatrixType::Voronoi);
  const Eigen::VectorXi boundary =
    BoundaryVertexMask(F, ComputeEdgeTopology(F), static_cast<int>(numberOfVertices));
  Eigen::VectorXd inverseAreas(numberOfVertices);
  for (Eigen::Index v = 0; v < numberOfVertices; ++v)
  {
    inverseAreas[v] = (boundary[v] == 0 && areas[v] > 0.0) ? 1.0 / areas[v] : 0.0;
  }

  SparseMatrix Gd[3];
  for (int d = 0; d < 3; ++d)
  {
    Gd[d] = G.middleRows(d * numberOfFaces, numberOfFaces);
  }
  // H_aj = G_jᵀ A G_a is the (a, j) Hessian component, sampled at every vertex;
  // Q = Σ_aj H_ajᵀ S H_aj.
  SparseMatrix Q(numberOfVertices, numberOfVertices);
  for (int a = 0; a < 3; ++a)
  {
    const SparseMatrix weighted = faceAreas.asDiagonal() * Gd[a];
    for (int j = 0; j < 3; ++j)
    {
      const SparseMatrix H = (Gd[j].transpose() * weighted).pruned();
      const SparseMatrix SH = inverseAreas.asDiagonal() * H;
      Q += SparseMatrix(H.transpose() * SH);
    }
  }
  // Exact symmetry (the sum above is symmetric up to roundoff only).
  SparseMatrix Qt = Q.transpose();
  Q = 0.5 * (Q + Qt);
  return Q;
}

double MeanEdgeLength(const VertexMatrix& V, const FaceMatrix& F)
{
  const EdgeTopology topology = ComputeEdgeTopology(F);
  if (topology.NumberOfEdges() == 0)
  {
    return 0.0;
  }
  double sum = 0.0;
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    sum += (V.row(topology.Edges(e, 0)) - V.row(topology.Edges(e, 1))).norm();
  }
  return sum / topology.NumberOfEdges();
}

double BoundingBoxDiagonal(const VertexMatrix& V)
{
  if (V.rows() == 0)
  {
    return 0.0;
  }
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

} // namespace selfsim
