// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimLaplaceBeltrami.h"
#include "selfsimError.h"

#include <Eigen/Eigenvalues>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace selfsim
{
namespace
{
using NaturalLDLT = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>>;

/// A number as a person writes it (std::to_string prints 1e-14 as 0.000000).
std::string Short(double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

/// Meshes up to this many vertices are solved densely (exact, and cheaper than Lanczos).
constexpr Eigen::Index DenseLimit = 800;
/// Rows per chunk of the dense products, so that sums do not depend on the thread count.
constexpr Eigen::Index RowChunk = 2048;

/// K − σM on K's pattern (K has a full diagonal, M is diagonal).
SparseMatrix Shifted(const SparseMatrix& K, const Eigen::VectorXd& mass, double sigma)
{
  SparseMatrix A = K;
  for (Eigen::Index i = 0; i < A.outerSize(); ++i)
  {
    A.coeffRef(i, i) -= sigma * mass[i];
  }
  return A;
}

/// y = (K − σM)⁻¹ x with one sparse LDLT on the already fill-reducing-ordered matrices.
class ShiftInvertLDLT
{
public:
  using Scalar = double;

  ShiftInvertLDLT(const SparseMatrix& K, const Eigen::VectorXd& mass)
    : K(K)
    , Mass(mass)
  {
  }
  Eigen::Index rows() const { return this->K.rows(); }
  Eigen::Index cols() const { return this->K.cols(); }
  void set_shift(double sigma)
  {
    this->Solver.compute(Shifted(this->K, this->Mass, sigma));
    if (this->Solver.info() != Eigen::Success)
    {
      throw Error("the shifted stiffness matrix could not be factorised");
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
  const Eigen::VectorXd& Mass;
  NaturalLDLT Solver;
};

/// Number of eigenvalues below σ (Sylvester's law of inertia on the LDLᵀ of K − σM).
int CountBelow(const SparseMatrix& K, const Eigen::VectorXd& mass, double sigma)
{
  NaturalLDLT solver(Shifted(K, mass, sigma));
  if (solver.info() != Eigen::Success)
  {
    throw Error("the shifted stiffness matrix could not be factorised");
  }
  return static_cast<int>((solver.vectorD().array() < 0.0).count());
}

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

/// Aᵀ D B summed over fixed row chunks (D diagonal, or identity when empty).
Eigen::MatrixXd WeightedInner(
  const Eigen::MatrixXd& A, const Eigen::VectorXd& weights, const Eigen::MatrixXd& B)
{
  const Eigen::Index rows = A.rows();
  const Eigen::Index chunks = (rows + RowChunk - 1) / RowChunk;
  std::vector<Eigen::MatrixXd> partial(static_cast<size_t>(chunks));
#pragma omp parallel for schedule(dynamic, 1)
  for (Eigen::Index c = 0; c < chunks; ++c)
  {
    const Eigen::Index begin = c * RowChunk, count = std::min(RowChunk, rows - begin);
    partial[static_cast<size_t>(c)] = A.middleRows(begin, count).transpose() *
      (weights.segment(begin, count).asDiagonal() * B.middleRows(begin, count));
  }
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(A.cols(), B.cols());
  for (const Eigen::MatrixXd& p : partial)
  {
    sum += p;
  }
  return sum;
}

/// A·Y by fixed row chunks, in parallel.
Eigen::MatrixXd RowChunkProduct(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Y)
{
  Eigen::MatrixXd out(A.rows(), Y.cols());
  const Eigen::Index chunks = (A.rows() + RowChunk - 1) / RowChunk;
#pragma omp parallel for schedule(dynamic, 1)
  for (Eigen::Index c = 0; c < chunks; ++c)
  {
    const Eigen::Index begin = c * RowChunk, count = std::min(RowChunk, A.rows() - begin);
    out.middleRows(begin, count).noalias() = A.middleRows(begin, count) * Y;
  }
  return out;
}

/// Sparse K times dense X, columns in parallel.
Eigen::MatrixXd SparseTimesDense(const SparseMatrix& K, const Eigen::MatrixXd& X)
{
  Eigen::MatrixXd out(X.rows(), X.cols());
#pragma omp parallel for schedule(static)
  for (Eigen::Index j = 0; j < X.cols(); ++j)
  {
    out.col(j).noalias() = K * X.col(j);
  }
  return out;
}

struct Slice
{
  double Lower = 0.0; // eigenvalues in [Lower, Upper)
  double Upper = 0.0;
  double Shift = 0.0;
  int Count = 0;
  Eigen::VectorXd Values;
  Eigen::MatrixXd Vectors;
  int Iterations = 0;
  std::string Failure;
};

/// Spectra's shift-invert Lanczos for the slice's Count eigenvalues nearest its shift; they are
/// exactly the slice's (the inertia counts say how many there are), which is checked.
void SolveSlice(const SparseMatrix& K, const Eigen::VectorXd& mass, const SparseMatrix& M,
  const EigenpairOptions& options, Slice& slice)
{
  const Eigen::Index size = K.rows();
  const double width = slice.Upper - slice.Lower;
  for (int attempt = 0; attempt < 2; ++attempt)
  {
    const int subspace = static_cast<int>(std::min<Eigen::Index>(size,
      attempt == 0 ? std::max(2 * slice.Count + 1, slice.Count + 20)
                   : std::max(3 * slice.Count + 1, slice.Count + 40)));
    ShiftInvertLDLT op(K, mass);
    Spectra::SparseSymMatProd<double> bop(M);
    Spectra::SymGEigsShiftSolver<ShiftInvertLDLT, Spectra::SparseSymMatProd<double>,
      Spectra::GEigsMode::ShiftInvert>
      solver(op, bop, slice.Count, subspace, slice.Shift);
    solver.init();
    solver.compute(Spectra::SortRule::LargestMagn, options.MaximumIterations, options.Tolerance,
      Spectra::SortRule::SmallestAlge);
    slice.Iterations += static_cast<int>(solver.num_iterations());
    if (solver.info() != Spectra::CompInfo::Successful)
    {
      slice.Failure = "the eigensolver did not converge for " + std::to_string(slice.Count) +
        " eigenpairs near " + Short(slice.Shift) + " (tolerance " + Short(options.Tolerance) +
        ", " + std::to_string(solver.num_iterations()) + " of " +
        std::to_string(options.MaximumIterations) +
        " iterations); raise MaximumIterations or the tolerance, or ask for fewer eigenpairs";
      return;
    }
    slice.Values = solver.eigenvalues();
    slice.Vectors = solver.eigenvectors();
    const double slack = 1e-6 * std::max(1.0, std::abs(slice.Upper)) + 1e-8 * width;
    const bool inside = (slice.Values.array() >= slice.Lower - slack).all() &&
      (slice.Values.array() <= slice.Upper + slack).all();
    if (inside)
    {
      slice.Failure.clear();
      return;
    }
    slice.Failure = "the eigensolver missed eigenvalues in [" + Short(slice.Lower) + ", " +
      Short(slice.Upper) + ")";
  }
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
  const Eigen::VectorXd vertexMass = VertexAreas(unit, F, options.Mass);
  std::vector<int> keep(static_cast<size_t>(V.rows()), -1);
  int size = 0;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    if (vertexMass[v] > 0.0)
    {
      keep[v] = size++;
    }
  }
  if (size < 3)
  {
    result.Message = "the mesh has fewer than 3 vertices with area";
    return result;
  }
  int count = std::max(1, options.Count);
  if (count > size - 2)
  {
    count = std::max(1, size - 2);
    result.Message = "k clamped to " + std::to_string(count) + " (the mesh has " +
      std::to_string(size) + " vertices with area)";
  }

  // Fill-reducing order once, shared by every factorisation below.
  const SparseMatrix stiffness = Restrict(SparseMatrix(-CotangentLaplacian(unit, F)), keep, size);
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;
  Eigen::AMDOrdering<int>()(stiffness, order); // order maps new to old
  const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> toNew = order.inverse();
  SparseMatrix K;
  K = stiffness.twistedBy(toNew);
  Eigen::VectorXd mass(size);
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    if (keep[v] >= 0)
    {
      mass[toNew.indices()[keep[v]]] = vertexMass[v];
    }
  }
  const SparseMatrix M = SparseMatrix(mass.asDiagonal());

  Eigen::VectorXd values;
  Eigen::MatrixXd vectors; // size × count, in the fill-reducing order, unit-area units
  try
  {
    if (size <= DenseLimit)
    {
      const Eigen::MatrixXd denseK(K), denseM(M);
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(denseK, denseM);
      if (dense.info() != Eigen::Success)
      {
        result.Message = "the dense eigensolver failed";
        return result;
      }
      values = dense.eigenvalues().head(count);
      vectors = dense.eigenvectors().leftCols(count);
    }
    else
    {
      // Spectrum slicing: the inertia of K − σM counts the eigenvalues below σ, so the range
      // holding the k smallest is cut into slices whose sizes are known exactly; each slice is
      // an independent shift-invert Lanczos run (cost ~ slice size², in parallel), and one
      // Rayleigh–Ritz step on all of them makes the vectors M-orthonormal across slices.
      // About 50 eigenpairs a slice (measured best for k = 100…300 on 20k–100k vertices), at
      // least two from k = 30 so both cores work; never from the thread count.
      const int slices = options.Slices > 0
        ? std::min(options.Slices, count)
        : std::min(16, std::max(count >= 30 ? 2 : 1, static_cast<int>(std::lround(count / 50.0))));
      // Slice boundaries at equal steps below a top bound first guessed from Weyl's law
      // (λ_n ≈ 4πn on a unit-area surface), all counted at once; the top is corrected until it
      // holds at least k eigenvalues and not many more.
      std::vector<double> bounds(static_cast<size_t>(slices) + 1, options.Shift);
      std::vector<int> counts(static_cast<size_t>(slices) + 1, 0);
      std::vector<double> trialBounds = bounds;
      std::vector<int> trialCounts = counts;
      double top = 4.0 * M_PI * (count + std::max(2.0, 0.02 * count));
      double low = 0.0, high = 0.0; // a top known too low / high enough (0: none yet)
      const int enough = count + std::max(10, count * 3 / 10);
      for (int round = 0; round < 12; ++round)
      {
        std::atomic<bool> failed(false);
#pragma omp parallel for schedule(dynamic, 1)
        for (int s = 1; s <= slices; ++s)
        {
          try
          {
            trialBounds[static_cast<size_t>(s)] = top * s / slices;
            trialCounts[static_cast<size_t>(s)] =
              CountBelow(K, mass, trialBounds[static_cast<size_t>(s)]);
          }
          catch (const std::exception&)
          {
            failed = true;
          }
        }
        if (failed)
        {
          throw Error("the shifted stiffness matrix could not be factorised");
        }
        const int below = trialCounts[static_cast<size_t>(slices)];
        if (below >= count)
        {
          high = top;
          bounds = trialBounds;
          counts = trialCounts;
          if (below <= enough)
          {
            break;
          }
          top = low > 0.0 ? 0.5 * (low + top) : top * std::max(0.5, (1.05 * count + 2.0) / below);
        }
        else
        {
          low = top;
          top = high > 0.0
            ? 0.5 * (top + high)
            : top * std::min(4.0, std::max(1.05, (count + 2.0) / std::max(below, 1)));
        }
      }
      if (!(high > 0.0))
      {
        result.Message = "could not bracket the " + std::to_string(count) + " smallest eigenvalues";
        return result;
      }
      const int below = counts[static_cast<size_t>(slices)];
      std::vector<Slice> parts(static_cast<size_t>(slices));
      for (int s = 0; s < slices; ++s)
      {
        Slice& slice = parts[static_cast<size_t>(s)];
        slice.Lower = s == 0 ? -std::numeric_limits<double>::infinity() : bounds[s];
        slice.Upper = bounds[static_cast<size_t>(s) + 1];
        slice.Shift = s == 0 ? options.Shift : 0.5 * (bounds[s] + bounds[s + 1]);
        slice.Count = counts[static_cast<size_t>(s) + 1] - counts[static_cast<size_t>(s)];
      }
#pragma omp parallel for schedule(dynamic, 1)
      for (int s = 0; s < slices; ++s)
      {
        Slice& slice = parts[static_cast<size_t>(s)];
        if (slice.Count == 0)
        {
          continue;
        }
        try
        {
          SolveSlice(K, mass, M, options, slice);
        }
        catch (const std::exception& error)
        {
          slice.Failure = error.what();
        }
      }
      Eigen::MatrixXd basis(size, below);
      Eigen::Index column = 0;
      for (const Slice& slice : parts)
      {
        result.Iterations = std::max(result.Iterations, slice.Iterations);
        if (!slice.Failure.empty())
        {
          result.Message = slice.Failure;
          return result;
        }
        if (slice.Count > 0)
        {
          basis.middleCols(column, slice.Count) = slice.Vectors;
          column += slice.Count;
        }
      }
      // Rayleigh–Ritz on the union of the slices.
      const Eigen::MatrixXd stiffBasis = SparseTimesDense(K, basis);
      const Eigen::MatrixXd projectedK =
        WeightedInner(basis, Eigen::VectorXd::Ones(size), stiffBasis);
      const Eigen::MatrixXd projectedM = WeightedInner(basis, mass, basis);
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ritz(
        0.5 * (projectedK + projectedK.transpose()), 0.5 * (projectedM + projectedM.transpose()));
      if (ritz.info() != Eigen::Success)
      {
        result.Message = "the Rayleigh–Ritz step failed (the slices' vectors are dependent)";
        return result;
      }
      values = ritz.eigenvalues().head(count);
      vectors = RowChunkProduct(basis, ritz.eigenvectors().leftCols(count));
    }
  }
  catch (const std::exception& error)
  {
    result.Message = std::string("the eigensolver failed: ") + error.what();
    return result;
  }

  // Back to the mesh's vertex order and units.
  result.Values = values / area;
  result.Vectors = Eigen::MatrixXd::Zero(V.rows(), count);
  const double scale = 1.0 / std::sqrt(area);
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    if (keep[v] >= 0)
    {
      result.Vectors.row(v) = scale * vectors.row(toNew.indices()[keep[v]]);
    }
  }
  // Eigenvectors have no intrinsic sign; fix it (largest-magnitude entry positive) so results
  // are reproducible across solvers and slicings.
  for (Eigen::Index j = 0; j < count; ++j)
  {
    Eigen::Index where = 0;
    result.Vectors.col(j).cwiseAbs().maxCoeff(&where);
    if (result.Vectors(where, j) < 0.0)
    {
      result.Vectors.col(j) *= -1.0;
    }
  }
  result.Converged = true;
  return result;
}

} // namespace selfsim
