// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimSmoothShapeDiameter.h"

#include "selfsimMeshTopology.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>

#include <omp.h>

#include <Eigen/CholmodSupport>

#include <algorithm>
#include <cmath>
#include <new>
#include <numeric>
#include <vector>

namespace selfsim
{
namespace
{
/**
 * The anchors' factorisation: CHOLMOD's supernodal Cholesky (dense BLAS-3 blocks, OpenBLAS). On
 * the 176k-vertex CT cranium it brought the whole SSDS from 49 s to 16.9 s against Eigen's
 * simplicial LDLT, and the creature's smoothing from 1.22 s to 0.70 s (Performance.md, "SSDS on
 * isosurface meshes"). M + λ_a Q is positive definite (isolated rows are identity rows), but at
 * large λ_a on sliver meshes a pivot may be lost to roundoff, where CHOLMOD stops: Eigen's
 * simplicial LDLT takes over then, as before.
 */
class Factorization
{
public:
  /// Factorises A; false when neither factorisation could be made (out of memory), and the
  /// caller then falls back to the diagonal preconditioner. Both work on 64-bit indices: with
  /// int indices CHOLMOD refuses a factor of more than 2^31 entries (a few million vertices) and
  /// Eigen's simplicial factorisation would overflow its size count.
  bool compute(const SparseMatrix& A)
  {
    this->Mode = Kind::None;
    try
    {
      const WideSparseMatrix wide = A;
      this->Supernodal.cholmod().print = 0; // CHOLMOD would print its refusal on stdout
      this->Supernodal.analyzePattern(wide);
      if (this->Supernodal.cholmod().status >= CHOLMOD_OK)
      {
        this->Supernodal.factorize(wide);
        if (this->Supernodal.info() == Eigen::Success &&
          this->Supernodal.cholmod().status >= CHOLMOD_OK)
        {
          this->Mode = Kind::Supernodal;
          return true;
        }
      }
      this->Simplicial.compute(wide);
      if (this->Simplicial.info() == Eigen::Success)
      {
        this->Mode = Kind::Simplicial;
      }
    }
    catch (const std::bad_alloc&)
    {
      // Inside a parallel loop: must not leave this function.
      this->Mode = Kind::None;
    }
    return this->Mode != Kind::None;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const
  {
    return this->Mode == Kind::Supernodal ? Eigen::VectorXd(this->Supernodal.solve(b))
                                          : Eigen::VectorXd(this->Simplicial.solve(b));
  }

private:
  using WideSparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, SuiteSparse_long>;
  enum class Kind
  {
    None,
    Supernodal,
    Simplicial
  };
  Eigen::CholmodSupernodalLLT<WideSparseMatrix> Supernodal;
  Eigen::SimplicialLDLT<WideSparseMatrix> Simplicial;
  Kind Mode = Kind::None;
};
/// The per-scale peer (the published code's method) keeps Eigen's simplicial LDLT.
using DirectFactorization = Eigen::SimplicialLDLT<SparseMatrix>;

/// Largest smoothing length of the log-length grid (unit-area units).
constexpr double MaximumSmoothingLength = 0.3;
/// Anchors stop at this λ (unit-area units): beyond it the factorisation of M + λQ loses the
/// kernel directions to roundoff, while with the kernel split off M + λQ is already ≈ λQ on
/// the rest, so the capped anchor stays an excellent preconditioner.
constexpr double MaximumAnchor = 1e4;

/// Everything the scales share: operators of the unit-area mesh and the kernel of Q.
struct SmoothingSystem
{
  SparseMatrix Q;
  Eigen::VectorXd Mass;
  Eigen::VectorXi Isolated; // 1 for decoupled vertices (no area, or no Hessian sample): f = s
  Eigen::MatrixXd Kernel;   // #V×k, M-orthonormal basis of ker Q
  Eigen::VectorXd DiagonalQ;
  SparseMatrix AbsoluteQ; // |Q| entry by entry, for the roundoff floor of a residual
  double Unit = 0.0;      // (most entries of a row of Q + 2) · machine epsilon
};

VertexMatrix UnitArea(const VertexMatrix& V, const FaceMatrix& F)
{
  const double area = FaceAreas(V, F).sum();
  return area > 0.0 ? VertexMatrix(V / std::sqrt(area)) : V;
}

/// Per component, the functions among {1, x, y, z} that Q annihilates (numerically).
Eigen::MatrixXd KernelBasis(const VertexMatrix& V, const FaceMatrix& F, const SparseMatrix& Q,
  const Eigen::VectorXd& mass, const Eigen::VectorXi& isolated)
{
  const int numberOfVertices = static_cast<int>(V.rows());
  Eigen::VectorXi faceComponent;
  const int components = ConnectedComponents(F, numberOfVertices, faceComponent);
  Eigen::VectorXi vertexComponent = Eigen::VectorXi::Constant(numberOfVertices, -1);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      vertexComponent[F(f, c)] = faceComponent[f];
    }
  }
  std::vector<Eigen::VectorXd> basis;
  for (int component = 0; component < components; ++component)
  {
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(numberOfVertices, 4);
    Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
    double weight = 0.0;
    for (int v = 0; v < numberOfVertices; ++v)
    {
      if (vertexComponent[v] == component && !isolated[v])
      {
        centre += mass[v] * V.row(v);
        weight += mass[v];
      }
    }
    if (!(weight > 0.0))
    {
      continue;
    }
    centre /= weight;
    for (int v = 0; v < numberOfVertices; ++v)
    {
      if (vertexComponent[v] == component && !isolated[v])
      {
        C(v, 0) = 1.0;
        C.block<1, 3>(v, 1) = V.row(v) - centre;
      }
    }
    const Eigen::MatrixXd gram = C.transpose() * mass.asDiagonal() * C;
    const Eigen::MatrixXd energy = C.transpose() * (Q * C);
    // Drop candidates that are dependent in the M inner product (e.g. a planar component's
    // normal coordinate), then take the generalised eigenvectors with zero energy.
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> gramEigen(gram);
    const double largest = gramEigen.eigenvalues().maxCoeff();
    std::vector<int> kept;
    for (int k = 0; k < 4; ++k)
    {
      if (gramEigen.eigenvalues()[k] > 1e-12 * largest)
      {
        kept.push_back(k);
      }
    }
    Eigen::MatrixXd reduce(4, static_cast<Eigen::Index>(kept.size()));
    for (size_t k = 0; k < kept.size(); ++k)
    {
      reduce.col(static_cast<Eigen::Index>(k)) =
        gramEigen.eigenvectors().col(kept[k]) / std::sqrt(gramEigen.eigenvalues()[kept[k]]);
    }
    // In the reduced basis the Gram matrix is the identity: an ordinary eigenproblem.
    const Eigen::MatrixXd reducedEnergy = reduce.transpose() * energy * reduce;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> energyEigen(reducedEnergy);
    for (Eigen::Index k = 0; k < energyEigen.eigenvalues().size(); ++k)
    {
      // Unit-area units: curvature-induced energies are O(1); roundoff is ~1e-12.
      if (energyEigen.eigenvalues()[k] < 1e-8)
      {
        basis.push_back(C * (reduce * energyEigen.eigenvectors().col(k)));
      }
    }
  }
  Eigen::MatrixXd kernel(numberOfVertices, static_cast<Eigen::Index>(basis.size()));
  for (size_t k = 0; k < basis.size(); ++k)
  {
    kernel.col(static_cast<Eigen::Index>(k)) = basis[k];
  }
  return kernel;
}

SmoothingSystem Prepare(const VertexMatrix& V, const FaceMatrix& F, MassMatrixType massType)
{
  SmoothingSystem system;
  const VertexMatrix unit = UnitArea(V, F);
  system.Q = HessianEnergy(unit, F);
  system.Mass = VertexAreas(unit, F, massType);
  system.DiagonalQ = system.Q.diagonal();
  system.AbsoluteQ = system.Q.cwiseAbs();
  Eigen::Index widest = 0;
  for (Eigen::Index c = 0; c < system.Q.outerSize(); ++c)
  {
    widest =
      std::max<Eigen::Index>(widest, system.Q.outerIndexPtr()[c + 1] - system.Q.outerIndexPtr()[c]);
  }
  system.Unit = static_cast<double>(widest + 2) * std::numeric_limits<double>::epsilon();
  // Vertices without area, and vertices no Hessian sample sees (all their faces lie on the
  // boundary, e.g. a grid corner cut off by a diagonal), are decoupled: f = s there for every
  // t, and each is a kernel direction of Q of its own.
  system.Isolated.resize(V.rows());
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    system.Isolated[v] = (system.Mass[v] > 0.0 && system.DiagonalQ[v] > 0.0) ? 0 : 1;
  }
  system.Kernel = KernelBasis(unit, F, system.Q, system.Mass, system.Isolated);
  return system;
}

Eigen::VectorXd Project(const SmoothingSystem& system, const Eigen::VectorXd& s)
{
  return system.Kernel * (system.Kernel.transpose() * system.Mass.cwiseProduct(s));
}

/// (1−t)M + tQ with identity rows for isolated vertices (pattern of Q plus the diagonal).
SparseMatrix ScaledSystem(const SmoothingSystem& system, double massWeight, double energyWeight)
{
  SparseMatrix A = energyWeight * system.Q;
  Eigen::VectorXd diagonal = massWeight * system.Mass;
  for (Eigen::Index v = 0; v < diagonal.size(); ++v)
  {
    if (system.Isolated[v])
    {
      diagonal[v] = 1.0;
    }
  }
  A += SparseMatrix(diagonal.asDiagonal());
  return A;
}

/// Largest eigenvalue of M⁻¹Q, by power iteration (an upper estimate, 10% margin).
double SpectralRadius(const SmoothingSystem& system)
{
  const Eigen::Index n = system.Mass.size();
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    x[i] = system.Isolated[i] ? 0.0 : std::sin(1.0 + 12.9898 * static_cast<double>(i));
  }
  double estimate = 0.0;
  for (int iteration = 0; iteration < 60; ++iteration)
  {
    Eigen::VectorXd y = system.Q * x;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      y[i] = system.Isolated[i] ? 0.0 : y[i] / system.Mass[i];
    }
    const double norm = y.norm();
    if (!(norm > 0.0))
    {
      return 0.0;
    }
    estimate = norm / x.norm();
    x = y / norm;
  }
  return 1.1 * estimate;
}

struct Window
{
  double Anchor = 0.0;      // λ of the factorised preconditioner; 0: diagonal preconditioner
  std::vector<int> Columns; // indices into the scale list, in solve order
};

/**
 * The smallest residual of (M + λQ) x = b that means anything: computing b − (M + λQ)x in
 * floating point errs by up to γ·(|b| + (M + λ|Q|)|x|) entry by entry (γ ≈ (nonzeros of a row)
 * · ε; Higham, Accuracy and Stability of Numerical Algorithms, §3.5 and §7.1), so no solver
 * can be asked for less; a direct factorisation ends there too. On meshes with nearly
 * degenerate triangles (marching-cubes isosurfaces) ‖M⁻¹Q‖ reaches 10¹⁶ in unit-area units and
 * this floor lies far above Tolerance·‖M s‖: iterating toward the fixed tolerance only
 * stagnated there, at 20–100 extra anchor solves per scale (Documentation/Performance.md,
 * "SSDS on isosurface meshes").
 */
double ResidualFloor(
  const SmoothingSystem& system, double lambda, const Eigen::VectorXd& b, const Eigen::VectorXd& x)
{
  const Eigen::VectorXd magnitude = x.cwiseAbs();
  const Eigen::VectorXd bound =
    b.cwiseAbs() + system.Mass.cwiseProduct(magnitude) + lambda * (system.AbsoluteQ * magnitude);
  return system.Unit * bound.norm();
}

/// Preconditioned conjugate gradients on (M + λQ) x = b; x holds the warm start. Stops when the
/// residual is below absoluteTolerance or below the roundoff floor (ResidualFloor).
int ConjugateGradients(const SmoothingSystem& system, double lambda, const Eigen::VectorXd& b,
  const Factorization* anchor, Eigen::VectorXd& x, double absoluteTolerance, int maximumIterations,
  double& residualNorm)
{
  const Eigen::Index n = b.size();
  Eigen::VectorXd jacobi;
  if (!anchor)
  {
    jacobi = system.Mass + lambda * system.DiagonalQ;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      jacobi[i] = jacobi[i] > 0.0 ? 1.0 / jacobi[i] : 0.0;
    }
  }
  auto apply = [&](const Eigen::VectorXd& p)
  {
    Eigen::VectorXd result = system.Mass.cwiseProduct(p) + lambda * (system.Q * p);
    for (Eigen::Index i = 0; i < n; ++i)
    {
      if (system.Isolated[i])
      {
        result[i] = 0.0;
      }
    }
    return result;
  };
  auto precondition = [&](const Eigen::VectorXd& r)
  { return anchor ? Eigen::VectorXd(anchor->solve(r)) : Eigen::VectorXd(jacobi.cwiseProduct(r)); };
  int iteration = 0;
  // Restart from the true residual when the recursive one has drifted (ill-conditioned λ).
  for (int restart = 0; restart < 4 && iteration < maximumIterations; ++restart)
  {
    Eigen::VectorXd r = b - apply(x);
    residualNorm = r.norm();
    double tolerance = std::max(absoluteTolerance, ResidualFloor(system, lambda, b, x));
    if (residualNorm <= tolerance)
    {
      break;
    }
    Eigen::VectorXd z = precondition(r);
    Eigen::VectorXd p = z;
    double rz = r.dot(z);
    while (iteration < maximumIterations)
    {
      ++iteration;
      const Eigen::VectorXd Ap = apply(p);
      const double curvature = p.dot(Ap);
      if (!(curvature > 0.0))
      {
        break;
      }
      const double alpha = rz / curvature;
      x += alpha * p;
      r -= alpha * Ap;
      if (r.norm() <= tolerance)
      {
        break;
      }
      if (iteration % 8 == 0)
      {
        tolerance = std::max(absoluteTolerance, ResidualFloor(system, lambda, b, x));
      }
      z = precondition(r);
      const double rzNext = r.dot(z);
      p = z + (rzNext / rz) * p;
      rz = rzNext;
    }
  }
  residualNorm = (b - apply(x)).norm();
  return iteration;
}

/**
 * Solves (M + λ_k Q) f_k = b for all λ_k ≤ λ_a at once. With A_a = M + λ_a Q and B = A_a⁻¹M
 * (self-adjoint and positive in the M inner product), M + λQ = A_a((1−μ)B + μI), μ = λ/λ_a, so
 * every scale is the shifted system (B + σI) y = A_a⁻¹b, σ = μ/(1−μ), f = y/(1−μ): one Krylov
 * space serves them all (multi-shift CG, Jegerlehner 1996), one anchor solve per iteration
 * whatever the number of scales. Returns the number of iterations.
 */
int MultiShiftConjugateGradients(const SmoothingSystem& system, const Factorization& anchor,
  double anchorLambda, const std::vector<double>& lambdas, const Eigen::VectorXd& b,
  double absoluteTolerance, int maximumIterations, std::vector<Eigen::VectorXd>& solutions)
{
  const Eigen::Index n = b.size();
  const size_t count = lambdas.size();
  const Eigen::VectorXd& m = system.Mass;
  auto inner = [&m](const Eigen::VectorXd& u, const Eigen::VectorXd& v)
  { return (u.array() * m.array() * v.array()).sum(); };
  const Eigen::VectorXd c = anchor.solve(b);
  solutions.assign(count, Eigen::VectorXd::Zero(n));
  std::vector<double> mu(count), sigma(count);
  double lowest = std::numeric_limits<double>::infinity();
  std::vector<size_t> shifted;
  for (size_t k = 0; k < count; ++k)
  {
    mu[k] = lambdas[k] / anchorLambda;
    if (mu[k] >= 1.0 - 1e-12)
    {
      solutions[k] = c; // the anchor itself
      continue;
    }
    sigma[k] = mu[k] / (1.0 - mu[k]);
    lowest = std::min(lowest, sigma[k]);
    shifted.push_back(k);
  }
  if (shifted.empty())
  {
    return 0;
  }
  // Seed: B + σ_min I; the other systems are shifted from it by σ_k − σ_min ≥ 0.
  std::vector<Eigen::VectorXd> directions(count);
  std::vector<double> zeta(count, 1.0), zetaPrevious(count, 1.0);
  std::vector<char> done(count, 0);
  std::vector<double> floors(count, 0.0); // ResidualFloor of each scale, refreshed every 8 steps
  for (size_t k : shifted)
  {
    directions[k] = c;
  }
  Eigen::VectorXd r = c, p = c;
  double rr = inner(r, r);
  // The residual of scale k in its original system is −ζ_k A_a r (r the seed residual): stop
  // on that, so that the results need no polishing.
  auto anchorTimes = [&](const Eigen::VectorXd& v)
  {
    Eigen::VectorXd result = m.cwiseProduct(v) + anchorLambda * (system.Q * v);
    for (Eigen::Index i = 0; i < n; ++i)
    {
      if (system.Isolated[i])
      {
        result[i] = v[i];
      }
    }
    return result;
  };
  double alphaPrevious = 1.0, betaPrevious = 0.0;
  int iteration = 0;
  while (iteration < maximumIterations)
  {
    ++iteration;
    const Eigen::VectorXd w = Eigen::VectorXd(anchor.solve(m.cwiseProduct(p))) + lowest * p;
    const double alpha = rr / inner(p, w);
    std::vector<double> zetaNext(count, 0.0);
    for (size_t k : shifted)
    {
      if (done[k])
      {
        continue;
      }
      const double shift = sigma[k] - lowest;
      zetaNext[k] = zeta[k] * zetaPrevious[k] * alphaPrevious /
        (alpha * betaPrevious * (zetaPrevious[k] - zeta[k]) +
          zetaPrevious[k] * alphaPrevious * (1.0 + shift * alpha));
      solutions[k] += (alpha * zetaNext[k] / zeta[k]) * directions[k];
    }
    r -= alpha * w;
    const double rrNext = inner(r, r);
    const double beta = rrNext / rr;
    const double originalResidual = anchorTimes(r).norm();
    bool all = true;
    for (size_t k : shifted)
    {
      if (done[k])
      {
        continue;
      }
      const double ratio = zetaNext[k] / zeta[k];
      directions[k] = zetaNext[k] * r + beta * ratio * ratio * directions[k];
      zetaPrevious[k] = zeta[k];
      zeta[k] = zetaNext[k];
      if (iteration % 8 == 0)
      {
        floors[k] = ResidualFloor(system, lambdas[k], b, solutions[k] / (1.0 - mu[k]));
      }
      done[k] = std::abs(zeta[k]) * originalResidual <= std::max(0.5 * absoluteTolerance, floors[k])
        ? 1
        : 0;
      all = all && done[k];
    }
    p = r + beta * p;
    alphaPrevious = alpha;
    betaPrevious = beta;
    rr = rrNext;
    if (all)
    {
      break;
    }
  }
  for (size_t k : shifted)
  {
    solutions[k] /= (1.0 - mu[k]);
  }
  return iteration;
}
} // namespace

Eigen::VectorXd PaperScaleGrid(int count)
{
  count = std::max(1, count);
  Eigen::VectorXd t(count);
  for (int i = 0; i < count; ++i)
  {
    t[i] = static_cast<double>(i) / count;
  }
  return t;
}

double SmoothingLength(double t)
{
  if (t <= 0.0)
  {
    return 0.0;
  }
  if (t >= 1.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  return std::pow(t / (1.0 - t), 0.25);
}

Eigen::VectorXd LogLengthScaleGrid(const VertexMatrix& V, const FaceMatrix& F, int count)
{
  count = std::max(1, count);
  const VertexMatrix unit = UnitArea(V, F);
  // From one mean edge length to 0.3 unit-area units, where measured fields (an ellipsoid's
  // and a human body's shape diameter) keep about 1% of their spread: beyond it every column
  // would be nearly constant.
  const double shortest = std::max(MeanEdgeLength(unit, F), 1e-12);
  const double longest = std::max(MaximumSmoothingLength, 2.0 * shortest);
  Eigen::VectorXd t(count);
  for (int i = 0; i < count; ++i)
  {
    const double fraction = count > 1 ? static_cast<double>(i) / (count - 1) : 0.0;
    const double length = shortest * std::pow(longest / shortest, fraction);
    const double lambda = std::pow(length, 4.0);
    t[i] = lambda / (1.0 + lambda);
  }
  return t;
}

Eigen::MatrixXd SmoothShapeDiameter(const VertexMatrix& V, const FaceMatrix& F,
  const Eigen::VectorXd& s, const Eigen::VectorXd& scales,
  const SmoothShapeDiameterOptions& options, SmoothShapeDiameterStatistics* statistics,
  const ProgressCallback& progress)
{
  SmoothShapeDiameterStatistics stats;
  const Eigen::Index n = V.rows();
  const int count = static_cast<int>(scales.size());
  Eigen::MatrixXd result(n, count);
  const SmoothingSystem system = Prepare(V, F, options.Mass);
  const Eigen::VectorXd kernelPart = Project(system, s);
  auto keepIsolated = [&](Eigen::VectorXd f)
  {
    for (Eigen::Index v = 0; v < n; ++v)
    {
      if (system.Isolated[v])
      {
        f[v] = s[v];
      }
    }
    return f;
  };

  std::vector<int> interior; // scales with 0 < t < 1
  for (int j = 0; j < count; ++j)
  {
    const double t = scales[j];
    if (!(t > 0.0))
    {
      result.col(j) = s;
    }
    else if (!(t < 1.0))
    {
      result.col(j) = keepIsolated(kernelPart);
    }
    else
    {
      interior.push_back(j);
    }
  }

  if (options.Solver == SmoothingSolver::Direct)
  {
    for (size_t k = 0; k < interior.size(); ++k)
    {
      const int j = interior[k];
      const double t = scales[j];
      DirectFactorization solver(ScaledSystem(system, 1.0 - t, t));
      ++stats.NumberOfFactorizations;
      Eigen::VectorXd rhs = (1.0 - t) * system.Mass.cwiseProduct(s);
      for (Eigen::Index v = 0; v < n; ++v)
      {
        if (system.Isolated[v])
        {
          rhs[v] = s[v];
        }
      }
      result.col(j) = solver.solve(rhs);
      if (progress && !progress(static_cast<double>(k + 1) / interior.size()))
      {
        break;
      }
    }
    if (statistics)
    {
      *statistics = stats;
    }
    return result;
  }

  // Anchored: the deflated right-hand side M(s − Πs), the same for every scale.
  Eigen::VectorXd rhs = system.Mass.cwiseProduct(s - kernelPart);
  for (Eigen::Index v = 0; v < n; ++v)
  {
    if (system.Isolated[v])
    {
      rhs[v] = 0.0;
    }
  }
  const double absoluteTolerance = options.Tolerance * system.Mass.cwiseProduct(s).norm();
  const double radius = SpectralRadius(system);

  // Group the scales: small λ need only the diagonal preconditioner; the rest go to windows
  // of λ-ratio AnchorRatio, each factorised once at the top of its range (all its scales are
  // then solved together by multi-shift CG); beyond the largest anchor, capped-anchor PCG.
  std::vector<int> order = interior;
  auto lambdaOf = [&scales](int j) { return scales[j] / (1.0 - scales[j]); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lambdaOf(a) < lambdaOf(b); });
  std::vector<Window> windows;
  const double ratio = std::max(options.AnchorRatio, 2.0);
  Window diagonal;
  size_t next = 0;
  while (next < order.size() && lambdaOf(order[next]) * radius <= 3.0)
  {
    diagonal.Columns.push_back(order[next++]);
  }
  if (!diagonal.Columns.empty())
  {
    windows.push_back(diagonal);
  }
  // As few windows as cover the rest at ratio AnchorRatio, allowed to grow by up to 25% each so
  // that a range just wider than a power of the ratio does not cost a factorisation for its
  // last scale or two; the windows split the range evenly in log λ.
  if (next < order.size())
  {
    const double first = lambdaOf(order[next]);
    const double last = std::min(lambdaOf(order.back()), MaximumAnchor);
    const double span = std::max(last / first, 1.0);
    const int count =
      std::max(1, static_cast<int>(std::ceil(std::log(span) / std::log(1.25 * ratio))));
    const double width = std::pow(span, 1.0 / count) * (1.0 + 1e-12);
    double low = first;
    while (next < order.size())
    {
      Window window;
      double high = lambdaOf(order[next]);
      while (next < order.size() &&
        (lambdaOf(order[next]) <= low * width || lambdaOf(order[next]) >= MaximumAnchor))
      {
        high = lambdaOf(order[next]);
        window.Columns.push_back(order[next++]);
      }
      window.Anchor = std::min(high, MaximumAnchor);
      windows.push_back(window);
      low = next < order.size() ? lambdaOf(order[next]) : low;
    }
  }

  // Windows are independent: solve them side by side, in waves so that progress is reported
  // from this thread between waves.
  const int wave = std::max(1, omp_get_max_threads());
  std::vector<int> iterations(windows.size(), 0), factorizations(windows.size(), 0);
  std::vector<double> residuals(windows.size(), 0.0);
  // One window: false when its anchor could not be factorised and lastResort is off (the
  // caller retries it alone). As the last resort the diagonal preconditioner solves it: the
  // same system, but at large λ CG may stop at MaximumIterations (LargestResidual above 1).
  auto solveWindow = [&](int w, bool lastResort)
  {
    const Window& window = windows[w];
    Factorization anchor;
    double anchorLambda = window.Anchor;
    if (anchorLambda > 0.0)
    {
      bool made = false;
      try
      {
        made = anchor.compute(ScaledSystem(system, 1.0, anchorLambda));
      }
      catch (const std::bad_alloc&)
      {
        made = false; // inside a parallel loop: must not leave this function
      }
      if (!made && !lastResort)
      {
        return false;
      }
      factorizations[w] = made ? 1 : 0;
      anchorLambda = made ? anchorLambda : 0.0;
    }
    const Factorization* preconditioner = anchorLambda > 0.0 ? &anchor : nullptr;
    // Scales at or below the anchor: one multi-shift solve gives first answers for all.
    std::vector<int> below;
    std::vector<double> belowLambdas;
    for (int j : window.Columns)
    {
      if (anchorLambda > 0.0 && lambdaOf(j) <= anchorLambda)
      {
        below.push_back(j);
        belowLambdas.push_back(lambdaOf(j));
      }
    }
    std::vector<Eigen::VectorXd> starts;
    if (!below.empty())
    {
      iterations[w] += MultiShiftConjugateGradients(system, anchor, anchorLambda, belowLambdas, rhs,
        absoluteTolerance, options.MaximumIterations, starts);
    }
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    for (int j : window.Columns)
    {
      const auto found = std::find(below.begin(), below.end(), j);
      if (found != below.end())
      {
        x = starts[static_cast<size_t>(found - below.begin())];
      }
      // Polishes (usually zero iterations) and checks the true residual; scales above the
      // capped anchor are solved here, warm-started from their neighbour.
      double residual = 0.0;
      iterations[w] += ConjugateGradients(system, lambdaOf(j), rhs, preconditioner, x,
        absoluteTolerance, options.MaximumIterations, residual);
      residuals[w] =
        std::max(residuals[w], residual / std::max(absoluteTolerance / options.Tolerance, 1e-300));
      // Remove what roundoff put into the kernel, then add the exact kernel part back.
      const Eigen::VectorXd g = x - Project(system, x);
      result.col(j) = keepIsolated(kernelPart + g);
    }
    return true;
  };
  for (size_t first = 0; first < windows.size(); first += static_cast<size_t>(wave))
  {
    const int last = static_cast<int>(std::min(windows.size(), first + static_cast<size_t>(wave)));
    std::vector<char> deferred(windows.size(), 0);
#pragma omp parallel for schedule(dynamic, 1)
    for (int w = static_cast<int>(first); w < last; ++w)
    {
      deferred[static_cast<size_t>(w)] = solveWindow(w, false) ? 0 : 1;
    }
    // An anchor that did not fit beside the others' is factorised again alone.
    for (int w = static_cast<int>(first); w < last; ++w)
    {
      if (deferred[static_cast<size_t>(w)])
      {
        solveWindow(w, true);
      }
    }
    if (progress && !progress(static_cast<double>(last) / windows.size()))
    {
      break;
    }
  }
  for (size_t w = 0; w < windows.size(); ++w)
  {
    stats.NumberOfIterations += iterations[w];
    stats.NumberOfFactorizations += factorizations[w];
    stats.LargestResidual = std::max(stats.LargestResidual, residuals[w]);
  }
  if (statistics)
  {
    *statistics = stats;
  }
  return result;
}

} // namespace selfsim
