// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimMeshOperators.h"

#include "selfsimMeshTopology.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <vector>

namespace selfsim
{
namespace
{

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
  const double longest = std::max(
    { (p[1] - p[0]).squaredNorm(), (p[2] - p[1]).squaredNorm(), (p[0] - p[2]).squaredNorm() });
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

Eigen::Vector3d BarycentricCoordinates(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
  const Eigen::Vector3d& c, const Eigen::Vector3d& x)
{
  const Eigen::Vector3d v0 = b - a, v1 = c - a, v2 = x - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1);
  const double d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double denominator = d00 * d11 - d01 * d01;
  if (!(denominator > 0.0))
  {
    return Eigen::Vector3d::Constant(1.0 / 3.0);
  }
  const double s = (d11 * d20 - d01 * d21) / denominator;
  const double t = (d00 * d21 - d01 * d20) / denominator;
  return Eigen::Vector3d(1.0 - s - t, s, t);
}

double PrincipalBoxDiagonal(const VertexMatrix& V)
{
  if (V.rows() == 0)
  {
    return 0.0;
  }
  const Eigen::RowVector3d centroid = V.colwise().mean();
  const Eigen::MatrixXd centred = V.rowwise() - centroid;
  const Eigen::Matrix3d covariance = centred.transpose() * centred;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::MatrixXd rotated = centred * eigen.eigenvectors();
  return (rotated.colwise().maxCoeff() - rotated.colwise().minCoeff()).norm();
}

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

namespace
{
/// A square CSC matrix from per-column sorted row lists (and values; zeros when null).
SparseMatrix AssembleColumns(
  const std::vector<std::vector<int>>& rows, const std::vector<std::vector<double>>* values)
{
  const int size = static_cast<int>(rows.size());
  Eigen::Index nonZeros = 0;
  for (const auto& column : rows)
  {
    nonZeros += static_cast<Eigen::Index>(column.size());
  }
  SparseMatrix A(size, size);
  A.resizeNonZeros(nonZeros);
  int* outer = A.outerIndexPtr();
  outer[0] = 0;
  for (int c = 0; c < size; ++c)
  {
    outer[c + 1] = outer[c] + static_cast<int>(rows[c].size());
    std::copy(rows[c].begin(), rows[c].end(), A.innerIndexPtr() + outer[c]);
    if (values)
    {
      std::copy((*values)[c].begin(), (*values)[c].end(), A.valuePtr() + outer[c]);
    }
    else
    {
      std::fill(A.valuePtr() + outer[c], A.valuePtr() + outer[c + 1], 0.0);
    }
  }
  return A;
}
} // namespace

SparseMatrix VertexAdjacencyPattern(const FaceMatrix& F, int numberOfVertices)
{
  const VertexFaceIncidence incidence = ComputeVertexFaceIncidence(F, numberOfVertices);
  // Per column: the vertex itself and its neighbours, sorted and unique.
  std::vector<std::vector<int>> columns(static_cast<size_t>(numberOfVertices));
#pragma omp parallel for schedule(static)
  for (int v = 0; v < numberOfVertices; ++v)
  {
    std::vector<int>& rows = columns[v];
    rows.push_back(v);
    for (int k = incidence.Offsets[v]; k < incidence.Offsets[v + 1]; ++k)
    {
      const int f = incidence.FaceCorners[k] / 3, c = incidence.FaceCorners[k] % 3;
      rows.push_back(F(f, (c + 1) % 3));
      rows.push_back(F(f, (c + 2) % 3));
    }
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  }
  return AssembleColumns(columns, nullptr);
}

namespace
{
/// Adds value to entry (row, column) of a matrix whose pattern already holds it.
inline void AddToColumn(SparseMatrix& A, int row, int column, double value)
{
  const int* inner = A.innerIndexPtr();
  double* values = A.valuePtr();
  for (int k = A.outerIndexPtr()[column]; k < A.outerIndexPtr()[column + 1]; ++k)
  {
    if (inner[k] == row)
    {
      values[k] += value;
      return;
    }
  }
}
} // namespace

SparseMatrix CotangentLaplacian(const VertexMatrix& V, const FaceMatrix& F)
{
  const int numberOfVertices = static_cast<int>(V.rows());
  SparseMatrix L = VertexAdjacencyPattern(F, numberOfVertices);
  const VertexFaceIncidence incidence = ComputeVertexFaceIncidence(F, numberOfVertices);
  // Gather per column: every write of column j happens in iteration j, so the loop runs in
  // parallel without races and sums in the same order for any thread count.
#pragma omp parallel for schedule(dynamic, 1024)
  for (int j = 0; j < numberOfVertices; ++j)
  {
    for (int k = incidence.Offsets[j]; k < incidence.Offsets[j + 1]; ++k)
    {
      const int f = incidence.FaceCorners[k] / 3, c = incidence.FaceCorners[k] % 3;
      double cot[3];
      if (!FaceCotangents(V, F, f, cot))
      {
        continue;
      }
      const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      // Edge (j, F(f,c1)) is opposite corner c2, edge (j, F(f,c2)) opposite corner c1.
      AddToColumn(L, F(f, c1), j, 0.5 * cot[c2]);
      AddToColumn(L, F(f, c2), j, 0.5 * cot[c1]);
      AddToColumn(L, j, j, -0.5 * (cot[c1] + cot[c2]));
    }
  }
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

namespace
{
/// #F×9: the gradients of the three hat functions of every face, (∇φ_c)_d at column 3c + d;
/// zero rows for degenerate faces.
Eigen::MatrixXd HatGradients(const VertexMatrix& V, const FaceMatrix& F)
{
  const int numberOfFaces = static_cast<int>(F.rows());
  Eigen::MatrixXd hat(numberOfFaces, 9);
#pragma omp parallel for schedule(static)
  for (int f = 0; f < numberOfFaces; ++f)
  {
    const Eigen::Vector3d p[3] = { Corner(V, F, f, 0), Corner(V, F, f, 1), Corner(V, F, f, 2) };
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    const double doubleArea = n.norm();
    const double longest = std::max(
      { (p[1] - p[0]).squaredNorm(), (p[2] - p[1]).squaredNorm(), (p[0] - p[2]).squaredNorm() });
    if (IsDegenerate(doubleArea, longest))
    {
      hat.row(f).setZero();
      continue;
    }
    const Eigen::Vector3d unitNormal = n / doubleArea;
    for (int c = 0; c < 3; ++c)
    {
      // ∇φ_c = n × e_c / (2A), e_c the opposite edge traversed counter-clockwise.
      const Eigen::Vector3d e = p[(c + 2) % 3] - p[(c + 1) % 3];
      const Eigen::Vector3d g = unitNormal.cross(e) / doubleArea;
      hat(f, 3 * c) = g[0];
      hat(f, 3 * c + 1) = g[1];
      hat(f, 3 * c + 2) = g[2];
    }
  }
  return hat;
}
} // namespace

SparseMatrix Gradient(const VertexMatrix& V, const FaceMatrix& F)
{
  const int numberOfFaces = static_cast<int>(F.rows());
  const int numberOfVertices = static_cast<int>(V.rows());
  // Scattered into CSC columns directly: column v holds, for its incident faces in increasing
  // order, the x rows, then the y rows, then the z rows.
  const Eigen::MatrixXd hat = HatGradients(V, F);
  const VertexFaceIncidence incidence = ComputeVertexFaceIncidence(F, numberOfVertices);
  SparseMatrix G(3 * static_cast<Eigen::Index>(numberOfFaces), numberOfVertices);
  G.resizeNonZeros(3 * incidence.FaceCorners.size());
  int* outer = G.outerIndexPtr();
  int* inner = G.innerIndexPtr();
  double* values = G.valuePtr();
  for (int v = 0; v <= numberOfVertices; ++v)
  {
    outer[v] = 3 * incidence.Offsets[v];
  }
#pragma omp parallel for schedule(static)
  for (int v = 0; v < numberOfVertices; ++v)
  {
    const int begin = incidence.Offsets[v], count = incidence.Offsets[v + 1] - begin;
    for (int d = 0; d < 3; ++d)
    {
      for (int k = 0; k < count; ++k)
      {
        const int corner = incidence.FaceCorners[begin + k];
        const int f = corner / 3, c = corner % 3;
        const int slot = 3 * begin + d * count + k;
        inner[slot] = f + d * numberOfFaces;
        values[slot] = hat(f, 3 * c + d);
      }
    }
  }
  return G;
}

SparseMatrix HessianEnergy(const VertexMatrix& V, const FaceMatrix& F)
{
  // Q = Hᵀ S H assembled vertex by vertex. The Hessian sample at an interior vertex k,
  // H_k(u)_aj = Σ_{f∋k} A_f (∂_a u)_f (∂_j φ_k)_f, depends only on u over k's one-ring N(k):
  // H_k = D_k u|N(k) with D_k a dense 9×|N(k)| block. Then Q = Σ_k D_kᵀ D_k / m_k, a sum of
  // small dense blocks, gathered column by column (no races, the same summation order for any
  // number of threads, and exactly symmetric).
  const int numberOfVertices = static_cast<int>(V.rows());
  const Eigen::MatrixXd hat = HatGradients(V, F);
  const Eigen::VectorXd faceAreas = FaceAreas(V, F);
  const Eigen::VectorXd areas = VertexAreas(V, F, MassMatrixType::Voronoi);
  const Eigen::VectorXi boundary = BoundaryVertexMask(F, ComputeEdgeTopology(F), numberOfVertices);
  const VertexFaceIncidence incidence = ComputeVertexFaceIncidence(F, numberOfVertices);
  const SparseMatrix ring = VertexAdjacencyPattern(F, numberOfVertices);
  const int* ringOffsets = ring.outerIndexPtr();
  const int* ringVertices = ring.innerIndexPtr();

  auto slotOf = [ringOffsets, ringVertices](int k, int w)
  {
    return static_cast<int>(
      std::lower_bound(ringVertices + ringOffsets[k], ringVertices + ringOffsets[k + 1], w) -
      (ringVertices + ringOffsets[k]));
  };

  // D blocks, 9 values per (k, slot), and 1/m_k (0 on the boundary: no Hessian sample).
  std::vector<double> blocks(9 * static_cast<size_t>(ring.nonZeros()), 0.0);
  std::vector<double> inverseArea(static_cast<size_t>(numberOfVertices), 0.0);
#pragma omp parallel for schedule(dynamic, 1024)
  for (int k = 0; k < numberOfVertices; ++k)
  {
    if (boundary[k] || !(areas[k] > 0.0))
    {
      continue;
    }
    inverseArea[k] = 1.0 / areas[k];
    double* block = blocks.data() + 9 * static_cast<size_t>(ringOffsets[k]);
    for (int q = incidence.Offsets[k]; q < incidence.Offsets[k + 1]; ++q)
    {
      const int f = incidence.FaceCorners[q] / 3, c = incidence.FaceCorners[q] % 3;
      const double gk[3] = { hat(f, 3 * c), hat(f, 3 * c + 1), hat(f, 3 * c + 2) };
      for (int i = 0; i < 3; ++i)
      {
        double* column = block + 9 * slotOf(k, F(f, i));
        for (int a = 0; a < 3; ++a)
        {
          const double weighted = faceAreas[f] * hat(f, 3 * i + a);
          for (int j = 0; j < 3; ++j)
          {
            column[3 * a + j] += weighted * gk[j];
          }
        }
      }
    }
  }

  // Column c of Q: Σ over interior k ∈ N(c) of D_k[:, s]·D_k[:, slot of c] / m_k, rows N(k).
  std::vector<std::vector<int>> columnRows(static_cast<size_t>(numberOfVertices));
  std::vector<std::vector<double>> columnValues(static_cast<size_t>(numberOfVertices));
#pragma omp parallel
  {
    std::vector<double> accumulator(static_cast<size_t>(numberOfVertices), 0.0);
    std::vector<char> touched(static_cast<size_t>(numberOfVertices), 0);
    std::vector<int> rows;
#pragma omp for schedule(dynamic, 512)
    for (int c = 0; c < numberOfVertices; ++c)
    {
      rows.clear();
      rows.push_back(c); // keep the diagonal in the pattern even where it is zero
      touched[c] = 1;
      for (int q = ringOffsets[c]; q < ringOffsets[c + 1]; ++q)
      {
        const int k = ringVertices[q];
        if (inverseArea[k] == 0.0)
        {
          continue;
        }
        const double* block = blocks.data() + 9 * static_cast<size_t>(ringOffsets[k]);
        const double* dc = block + 9 * slotOf(k, c);
        for (int s = 0; s < ringOffsets[k + 1] - ringOffsets[k]; ++s)
        {
          const int i = ringVertices[ringOffsets[k] + s];
          const double* di = block + 9 * s;
          double dot = 0.0;
          for (int e = 0; e < 9; ++e)
          {
            dot += di[e] * dc[e];
          }
          if (!touched[i])
          {
            touched[i] = 1;
            rows.push_back(i);
          }
          accumulator[i] += dot * inverseArea[k];
        }
      }
      std::sort(rows.begin(), rows.end());
      columnRows[c] = rows;
      columnValues[c].reserve(rows.size());
      for (int i : rows)
      {
        columnValues[c].push_back(accumulator[i]);
        accumulator[i] = 0.0;
        touched[i] = 0;
      }
    }
  }

  return AssembleColumns(columnRows, &columnValues);
}

double MeanEdgeLength(const VertexMatrix& V, const FaceMatrix& F)
{
  const SparseMatrix pattern = VertexAdjacencyPattern(F, static_cast<int>(V.rows()));
  double sum = 0.0;
  long long count = 0;
  for (int j = 0; j < pattern.outerSize(); ++j)
  {
    for (SparseMatrix::InnerIterator it(pattern, j); it; ++it)
    {
      if (it.row() < j)
      {
        sum += (V.row(it.row()) - V.row(j)).norm();
        ++count;
      }
    }
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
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
