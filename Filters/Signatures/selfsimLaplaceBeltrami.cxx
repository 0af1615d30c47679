// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimLaplaceBeltrami.h"

#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace selfsim
{
namespace
{
/// y = (K − σM)⁻¹ x with one sparse LDLT (Spectra's own SymShiftInvert uses a sparse LU).
class ShiftInvertLDLT
{
public:
  using Scalar = double;

  ShiftInvertLDLT(const SparseMatrix& K, const SparseMatrix& M)
    : K(K)
    , M(M)
  {
  }
  Eigen::Index rows() const { return this->K.rows(); }
  Eigen::Index cols() const { return this->K.cols(); }
  void set_shift(double sigma)
  {
    this->Solver.compute(SparseMatrix(this->K - sigma * this->M));
    if (this->Solver.info() != Eigen::Success)
    {
      throw std::invalid_argument("the shifted stiffness matrix could not be factorised");
    }
  }
  void perform_op(const double* in, double* out) const
  {
    Eigen::Map<const Eigen::VectorXd> x(in, this->rows());
    Eigen::Map<Eigen::VectorXd> y(out, this->rows());
    y = this->Solver.solve(x);
  }

private:
  const SparseMatrix& K;
  const SparseMatrix& M;
  Eigen::SimplicialLDLT<SparseMatrix> Solver;
};

/// Keeps the rows and columns of A whose index is in keep (keep[i] = new index or −1).
SparseMatrix Restrict(const SparseMatrix& A, const std::vector<int>& keep, int size)
{
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<size_t>(A.nonZeros()));
  for (int k = 0; k < A.outerSize(); ++k)
  {
    for (SparseMatrix::InnerIterator it(A, k); it; ++it)
    {
      const int r = keep[it.row()], c = keep[it.col()];
      if (r >= 0 && c >= 0)
      {
        triplets.emplace_back(r, c, it.value());
      }
    }
  }
  SparseMatrix B(size, size);
  B.setFromTriplets(triplets.begin(), triplets.end());
  return B;
}
} // namespace

EigenpairResult LaplaceBeltramiEigenpairs(
  const VertexMatrix& V, const FaceMatrix& F, const EigenpairOptions& options)
{
  EigenpairResult result;
  const double area = FaceAreas(V, F).sum();
  if (!(area > 0.0))
  {
    result.Message = "the mesh has no area";
    return result;
  }
  const VertexMatrix unit = V / std::sqrt(area);
  const Eigen::VectorXd mass = VertexAreas(unit, F, options.Mass);
  std::vector<int> keep(static_cast<size_t>(V.rows()), -1);
  int size = 0;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    if (mass[v] > 0.0)
    {
      keep[v] = size++;
    }
  }
  const SparseMatrix K = Restrict(SparseMatrix(-CotangentLaplacian(unit, F)), keep, size);
  const SparseMatrix M = Restrict(SparseMatrix(mass.asDiagonal()), keep, size);

  int count = std::max(1, options.Count);
  if (count > size - 2)
  {
    count = std::max(1, size - 2);
    result.Message = "k clamped to " + std::to_string(count) + " (the mesh has " +
      std::to_string(size) + " vertices with area)";
  }
  if (size < 3)
  {
    result.Message = "the mesh has fewer than 3 vertices with area";
    return result;
  }
  // A few more than asked: Lanczos can miss a member of a degenerate cluster at the top of the
  // wanted range (measured on an icosphere's l = 3 band); the extra ones are dropped.
  const int wanted = count;
  count = std::min(size - 2, count + std::max(4, count / 10));
  const int subspace = std::min(size, std::max(2 * count + 1, count + 20));
  try
  {
    ShiftInvertLDLT op(K, M);
    Spectra::SparseSymMatProd<double> bop(M);
    Spectra::SymGEigsShiftSolver<ShiftInvertLDLT, Spectra::SparseSymMatProd<double>,
      Spectra::GEigsMode::ShiftInvert>
      solver(op, bop, count, subspace, options.Shift);
    solver.init();
    solver.compute(Spectra::SortRule::LargestMagn, options.MaximumIterations, options.Tolerance,
      Spectra::SortRule::SmallestAlge);
    result.Iterations = static_cast<int>(solver.num_iterations());
    if (solver.info() != Spectra::CompInfo::Successful)
    {
      result.Message = "the eigensolver did not converge for k = " + std::to_string(count) +
        " (tolerance " + std::to_string(options.Tolerance) + ", " +
        std::to_string(result.Iterations) + " of " + std::to_string(options.MaximumIterations) +
        " iterations); raise MaximumIterations or the tolerance, or ask for fewer eigenpairs";
      return result;
    }
    const Eigen::VectorXd values = solver.eigenvalues();
    const Eigen::MatrixXd vectors = solver.eigenvectors();
    // Ascending eigenvalues; back to the mesh's units.
    std::vector<int> order(static_cast<size_t>(values.size()));
    std::iota(order.begin(), order.end(), 0);
    std::sort(
      order.begin(), order.end(), [&values](int a, int b) { return values[a] < values[b]; });
    order.resize(std::min(order.size(), static_cast<size_t>(wanted)));
    result.Values.resize(static_cast<Eigen::Index>(order.size()));
    result.Vectors = Eigen::MatrixXd::Zero(V.rows(), static_cast<Eigen::Index>(order.size()));
    for (size_t j = 0; j < order.size(); ++j)
    {
      result.Values[static_cast<Eigen::Index>(j)] = values[order[j]] / area;
      for (Eigen::Index v = 0; v < V.rows(); ++v)
      {
        if (keep[v] >= 0)
        {
          result.Vectors(v, static_cast<Eigen::Index>(j)) =
            vectors(keep[v], order[j]) / std::sqrt(area);
        }
      }
    }
    result.Converged = true;
  }
  catch (const std::exception& error)
  {
    result.Message = std::string("the eigensolver failed: ") + error.what();
  }
  return result;
}

} // namespace selfsim
