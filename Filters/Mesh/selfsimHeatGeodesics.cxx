// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimHeatGeodesics.h"

#include "selfsimIntrinsicDelaunay.h"
#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"

#include <cmath>
#include <limits>

namespace selfsim
{
using Factorization = Eigen::SimplicialLDLT<SparseMatrix>;

struct HeatGeodesicSolver::Internals
{
  SparseMatrix G;
  /// The gradient's components per face: 3 (extrinsic) or 2 (each intrinsic face's layout).
  int Dimension = 3;
  Eigen::VectorXd FaceAreas;
  Eigen::VectorXi VertexComponent; // -1 for unreferenced vertices
  int NumberOfComponents = 0;
  Eigen::VectorXi Boundary;
  Eigen::VectorXi Pinned; // 1 where a row was replaced by the identity in the Poisson system
  bool HasBoundary = false;
  double Time = 0.0;
  Factorization HeatNeumann;
  Factorization HeatDirichlet;
  Factorization Poisson;
};

namespace
{
/// Replaces rows and columns of the marked vertices by the identity. The pattern is kept
/// (explicit zeros), so the result stays symmetric and every variant has A's sparsity. A must
/// store its diagonal.
SparseMatrix WithIdentityRows(const SparseMatrix& A, const Eigen::VectorXi& marked)
{
  SparseMatrix B = A;
  for (int k = 0; k < B.outerSize(); ++k)
  {
    for (SparseMatrix::InnerIterator it(B, k); it; ++it)
    {
      if (marked[it.row()] || marked[it.col()])
      {
        it.valueRef() = it.row() == it.col() ? 1.0 : 0.0;
      }
    }
  }
  return B;
}
} // namespace

HeatGeodesicSolver::HeatGeodesicSolver() = default;
HeatGeodesicSolver::~HeatGeodesicSolver() = default;

bool HeatGeodesicSolver::IsReady() const
{
  return this->Impl != nullptr;
}

double HeatGeodesicSolver::GetTime() const
{
  return this->Impl ? this->Impl->Time : 0.0;
}

bool HeatGeodesicSolver::Precompute(
  const VertexMatrix& V, const FaceMatrix& F, double timeFactor, bool intrinsicDelaunay)
{
  this->Impl.reset();
  auto impl = std::make_unique<Internals>();
  const int numberOfVertices = static_cast<int>(V.rows());
  const double h = MeanEdgeLength(V, F);
  impl->Time = timeFactor * h * h;
  SparseMatrix L;
  Eigen::VectorXd areas;
  if (intrinsicDelaunay)
  {
    const IntrinsicTriangulation triangulation = IntrinsicDelaunay(V, F);
    impl->G = IntrinsicGradient(triangulation, numberOfVertices);
    impl->Dimension = 2;
    impl->FaceAreas = IntrinsicFaceAreas(triangulation);
    L = IntrinsicCotangentLaplacian(triangulation, numberOfVertices);
    areas = Eigen::VectorXd::Zero(numberOfVertices);
    for (Eigen::Index f = 0; f < triangulation.Faces.rows(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        areas[triangulation.Faces(f, c)] += impl->FaceAreas[f] / 3.0;
      }
    }
  }
  else
  {
    impl->G = Gradient(V, F);
    impl->FaceAreas = FaceAreas(V, F);
    L = CotangentLaplacian(V, F);
    areas = VertexAreas(V, F, MassMatrixType::Voronoi);
  }

  const EdgeTopology topology = ComputeEdgeTopology(F);
  impl->Boundary = BoundaryVertexMask(F, topology, numberOfVertices);
  impl->HasBoundary = impl->Boundary.any();

  Eigen::VectorXi faceComponent;
  impl->NumberOfComponents = ConnectedComponents(F, numberOfVertices, faceComponent);
  impl->VertexComponent = Eigen::VectorXi::Constant(numberOfVertices, -1);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      impl->VertexComponent[F(f, c)] = faceComponent[f];
    }
  }

  // Vertices without area (unreferenced, or only on degenerate faces) take no part.
  Eigen::VectorXi isolated(numberOfVertices);
  for (int v = 0; v < numberOfVertices; ++v)
  {
    isolated[v] = (impl->VertexComponent[v] < 0 || !(areas[v] > 0.0)) ? 1 : 0;
  }

  SparseMatrix heat = -impl->Time * L;
  heat += SparseMatrix(areas.asDiagonal());

  // Poisson: −L φ = div X is singular once per component; pin the first vertex of each.
  impl->Pinned = isolated;
  std::vector<char> componentPinned(static_cast<size_t>(impl->NumberOfComponents), 0);
  for (int v = 0; v < numberOfVertices; ++v)
  {
    const int component = impl->VertexComponent[v];
    if (!isolated[v] && !componentPinned[component])
    {
      componentPinned[component] = 1;
      impl->Pinned[v] = 1;
    }
  }
  const SparseMatrix neumann = WithIdentityRows(heat, isolated);
  const SparseMatrix dirichlet = impl->HasBoundary
    ? WithIdentityRows(heat, (isolated.array() + impl->Boundary.array()).cwiseMin(1).matrix())
    : SparseMatrix();
  const SparseMatrix poisson = WithIdentityRows(SparseMatrix(-L), impl->Pinned);

  // The factorisations are independent and each is serial: run them side by side.
  bool ok[3] = { true, true, true };
#pragma omp parallel sections
  {
#pragma omp section
    {
      impl->HeatNeumann.compute(neumann);
      ok[0] = impl->HeatNeumann.info() == Eigen::Success;
    }
#pragma omp section
    {
      impl->Poisson.compute(poisson);
      ok[1] = impl->Poisson.info() == Eigen::Success;
    }
#pragma omp section
    {
      if (impl->HasBoundary)
      {
        impl->HeatDirichlet.compute(dirichlet);
        ok[2] = impl->HeatDirichlet.info() == Eigen::Success;
      }
    }
  }
  if (!ok[0] || !ok[1] || !ok[2])
  {
    return false;
  }
  this->Impl = std::move(impl);
  return true;
}

Eigen::VectorXd HeatGeodesicSolver::Compute(const std::vector<int>& sources) const
{
  const double infinity = std::numeric_limits<double>::infinity();
  if (!this->Impl)
  {
    return Eigen::VectorXd();
  }
  const Internals& impl = *this->Impl;
  const Eigen::Index numberOfVertices = impl.VertexComponent.size();
  const Eigen::Index numberOfFaces = impl.FaceAreas.size();

  Eigen::VectorXd initial = Eigen::VectorXd::Zero(numberOfVertices);
  std::vector<char> hasSource(static_cast<size_t>(impl.NumberOfComponents), 0);
  std::vector<int> validSources;
  for (int s : sources)
  {
    if (s >= 0 && s < numberOfVertices && impl.VertexComponent[s] >= 0)
    {
      initial[s] = 1.0;
      hasSource[impl.VertexComponent[s]] = 1;
      validSources.push_back(s);
    }
  }
  Eigen::VectorXd neumannRhs = initial;
  for (Eigen::Index v = 0; v < numberOfVertices; ++v)
  {
    if (impl.VertexComponent[v] < 0)
    {
      neumannRhs[v] = 0.0;
    }
  }
  Eigen::VectorXd u = impl.HeatNeumann.solve(neumannRhs);
  if (impl.HasBoundary)
  {
    Eigen::VectorXd dirichletRhs = neumannRhs;
    for (Eigen::Index v = 0; v < numberOfVertices; ++v)
    {
      if (impl.Boundary[v])
      {
        dirichletRhs[v] = 0.0;
      }
    }
    u = 0.5 * (u + impl.HeatDirichlet.solve(dirichletRhs));
  }

  // Unit field pointing away from the sources, then its integrated divergence.
  const Eigen::VectorXd gradient = impl.G * u;
  const int dimension = impl.Dimension;
  Eigen::VectorXd field(dimension * numberOfFaces);
  for (Eigen::Index f = 0; f < numberOfFaces; ++f)
  {
    double length = 0.0;
    for (int d = 0; d < dimension; ++d)
    {
      length += gradient[f + d * numberOfFaces] * gradient[f + d * numberOfFaces];
    }
    length = std::sqrt(length);
    for (int d = 0; d < dimension; ++d)
    {
      field[f + d * numberOfFaces] =
        length > 0.0 ? -impl.FaceAreas[f] * gradient[f + d * numberOfFaces] / length : 0.0;
    }
  }
  Eigen::VectorXd divergence = impl.G.transpose() * field;
  for (Eigen::Index v = 0; v < numberOfVertices; ++v)
  {
    if (impl.Pinned[v])
    {
      divergence[v] = 0.0;
    }
  }
  Eigen::VectorXd distance = impl.Poisson.solve(divergence);

  std::vector<double> shift(static_cast<size_t>(impl.NumberOfComponents), infinity);
  for (int s : validSources)
  {
    double& value = shift[impl.VertexComponent[s]];
    value = std::min(value, distance[s]);
  }
  for (Eigen::Index v = 0; v < numberOfVertices; ++v)
  {
    const int component = impl.VertexComponent[v];
    distance[v] =
      (component >= 0 && hasSource[component]) ? distance[v] - shift[component] : infinity;
  }
  return distance;
}

} // namespace selfsim
