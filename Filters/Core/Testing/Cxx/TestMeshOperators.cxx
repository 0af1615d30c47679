// SPDX-License-Identifier: GPL-3.0-or-later
// Analytic and invariance tests of the differential operators (selfsimMeshOperators.h).
#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"
#include "selfsimTestMeshes.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

using namespace selfsim;

namespace
{
double MaxAbs(const SparseMatrix& A)
{
  double m = 0.0;
  for (int k = 0; k < A.outerSize(); ++k)
  {
    for (SparseMatrix::InnerIterator it(A, k); it; ++it)
    {
      m = std::max(m, std::abs(it.value()));
    }
  }
  return m;
}

double MaxAbsDifference(const SparseMatrix& A, const SparseMatrix& B)
{
  return MaxAbs(SparseMatrix(A - B));
}

/// The Hessian energy exactly as Algorithms.md §2.2 writes it: GG = [Gx Gy Gz],
/// D = blockdiag(GG, GG, GG), H = Dᵀ Af G, Q = Hᵀ S H. Slow; the reference for the fast one.
SparseMatrix ReferenceHessianEnergy(const VertexMatrix& V, const FaceMatrix& F)
{
  const Eigen::Index nF = F.rows(), nV = V.rows();
  const SparseMatrix G = Gradient(V, F);
  std::vector<Eigen::Triplet<double>> gg, d;
  for (int k = 0; k < G.outerSize(); ++k)
  {
    for (SparseMatrix::InnerIterator it(G, k); it; ++it)
    {
      const Eigen::Index component = it.row() / nF, f = it.row() % nF;
      gg.emplace_back(static_cast<int>(f), static_cast<int>(component * nV + it.col()), it.value());
    }
  }
  for (const auto& t : gg)
  {
    for (int b = 0; b < 3; ++b)
    {
      d.emplace_back(
        static_cast<int>(t.row() + b * nF), static_cast<int>(t.col() + 3 * b * nV), t.value());
    }
  }
  SparseMatrix D(3 * nF, 9 * nV);
  D.setFromTriplets(d.begin(), d.end());
  const Eigen::VectorXd a = FaceAreas(V, F);
  Eigen::VectorXd af(3 * nF);
  af << a, a, a;
  const SparseMatrix H = D.transpose() * af.asDiagonal() * G;
  const Eigen::VectorXd m = VertexAreas(V, F);
  const Eigen::VectorXi boundary =
    BoundaryVertexMask(F, ComputeEdgeTopology(F), static_cast<int>(nV));
  Eigen::VectorXd s(9 * nV);
  for (Eigen::Index i = 0; i < 9 * nV; ++i)
  {
    const Eigen::Index v = i % nV;
    s[i] = (boundary[v] || m[v] <= 0.0) ? 0.0 : 1.0 / m[v];
  }
  return H.transpose() * s.asDiagonal() * H;
}

/// A mildly irregular flat mesh: the grid with interior vertices jittered in the plane.
TriangleMesh JitteredGrid(int n)
{
  TriangleMesh mesh = test::Grid(n);
  const Eigen::VectorXi boundary =
    BoundaryVertexMask(mesh.Faces, ComputeEdgeTopology(mesh.Faces), mesh.NumberOfVertices());
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    if (!boundary[v])
    {
      mesh.Vertices(v, 0) += 0.25 / n * std::sin(12.9898 * v);
      mesh.Vertices(v, 1) += 0.25 / n * std::cos(78.233 * v);
    }
  }
  return mesh;
}
} // namespace

TEST(MeshOperators, UnitSphereAreaWithinHalfPercent)
{
  const TriangleMesh sphere = test::Icosphere(5); // 10242 vertices
  ASSERT_EQ(sphere.NumberOfVertices(), 10242);
  const double exact = 4.0 * M_PI;
  EXPECT_NEAR(FaceAreas(sphere.Vertices, sphere.Faces).sum(), exact, 0.005 * exact);
  EXPECT_NEAR(VertexAreas(sphere.Vertices, sphere.Faces).sum(), exact, 0.005 * exact);
  EXPECT_NEAR(VertexAreas(sphere.Vertices, sphere.Faces, MassMatrixType::Barycentric).sum(), exact,
    0.005 * exact);
  // Both mass matrices partition the face areas exactly.
  const double faceSum = FaceAreas(sphere.Vertices, sphere.Faces).sum();
  EXPECT_NEAR(VertexAreas(sphere.Vertices, sphere.Faces).sum(), faceSum, 1e-12 * faceSum);
}

TEST(MeshOperators, GaussBonnet)
{
  const TriangleMesh sphere = test::Icosphere(3);
  EXPECT_NEAR(AngleDefects(sphere.Vertices, sphere.Faces).sum(), 4.0 * M_PI, 1e-9);
  const TriangleMesh torus = test::Torus(40, 20, 2.0, 0.7);
  EXPECT_NEAR(AngleDefects(torus.Vertices, torus.Faces).sum(), 0.0, 1e-9);
  const TriangleMesh disk = JitteredGrid(10); // χ = 1
  EXPECT_NEAR(AngleDefects(disk.Vertices, disk.Faces).sum(), 2.0 * M_PI, 1e-9);
  const TriangleMesh tube = test::Cylinder(24, 10, 1.0, 3.0); // χ = 0
  EXPECT_NEAR(AngleDefects(tube.Vertices, tube.Faces).sum(), 0.0, 1e-9);
  // The sphere's Gaussian curvature is 1 everywhere: defect / area → 1.
  const TriangleMesh fine = test::Icosphere(5);
  const Eigen::VectorXd K =
    AngleDefects(fine.Vertices, fine.Faces).cwiseQuotient(VertexAreas(fine.Vertices, fine.Faces));
  EXPECT_NEAR(K.mean(), 1.0, 0.01);
}

TEST(MeshOperators, LaplacianIsSymmetricWithConstantKernel)
{
  const TriangleMesh torus = test::Torus(30, 15, 2.0, 0.7);
  const SparseMatrix L = CotangentLaplacian(torus.Vertices, torus.Faces);
  EXPECT_LT(MaxAbsDifference(L, SparseMatrix(L.transpose())), 1e-14);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(torus.NumberOfVertices());
  EXPECT_LT((L * ones).cwiseAbs().maxCoeff(), 1e-12);
  // Negative semi-definite: every diagonal entry negative, uᵀLu ≤ 0 for some u.
  const Eigen::VectorXd u = torus.Vertices.col(0).array().sin();
  EXPECT_LT(u.dot(L * u), 0.0);
}

TEST(MeshOperators, LaplacianOfLinearFunctionVanishesOnPlane)
{
  const TriangleMesh plane = JitteredGrid(12);
  const SparseMatrix L = CotangentLaplacian(plane.Vertices, plane.Faces);
  const Eigen::VectorXi boundary =
    BoundaryVertexMask(plane.Faces, ComputeEdgeTopology(plane.Faces), plane.NumberOfVertices());
  const Eigen::VectorXd x = 2.0 * plane.Vertices.col(0) - 3.0 * plane.Vertices.col(1);
  const Eigen::VectorXd Lx = L * x;
  int interior = 0;
  for (int v = 0; v < plane.NumberOfVertices(); ++v)
  {
    if (!boundary[v])
    {
      EXPECT_NEAR(Lx[v], 0.0, 1e-12) << "vertex " << v;
      ++interior;
    }
  }
  EXPECT_EQ(interior, 11 * 11);
}

TEST(MeshOperators, GradientOfLinearFunctionIsExact)
{
  const TriangleMesh plane = JitteredGrid(8);
  const SparseMatrix G = Gradient(plane.Vertices, plane.Faces);
  const Eigen::VectorXd u =
    (2.0 * plane.Vertices.col(0) - 3.0 * plane.Vertices.col(1)).array() + 1.0;
  const Eigen::VectorXd g = G * u;
  const Eigen::Index F = plane.Faces.rows();
  for (Eigen::Index f = 0; f < F; ++f)
  {
    EXPECT_NEAR(g[f], 2.0, 1e-12);
    EXPECT_NEAR(g[f + F], -3.0, 1e-12);
    EXPECT_NEAR(g[f + 2 * F], 0.0, 1e-12);
  }
  // Gᵀ A G is the cotangent stiffness matrix −L.
  const Eigen::VectorXd areas = FaceAreas(plane.Vertices, plane.Faces);
  Eigen::VectorXd stacked(3 * F);
  stacked << areas, areas, areas;
  const SparseMatrix K = G.transpose() * stacked.asDiagonal() * G;
  EXPECT_LT(
    MaxAbsDifference(K, SparseMatrix(-CotangentLaplacian(plane.Vertices, plane.Faces))), 1e-10);
}

TEST(MeshOperators, HessianEnergyOfAffineFunctionVanishesOnFlatMesh)
{
  const TriangleMesh plane = JitteredGrid(12);
  const SparseMatrix Q = HessianEnergy(plane.Vertices, plane.Faces);
  const Eigen::VectorXd u =
    (0.5 * plane.Vertices.col(0) + 4.0 * plane.Vertices.col(1)).array() - 2.0;
  EXPECT_LT(std::abs(u.dot(Q * u)), 1e-10);
  EXPECT_LT((Q * u).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(MeshOperators, HessianEnergyOfQuadraticOnRegularGrid)
{
  // u = x² has Hessian diag(2, 0, 0): uᵀQu = Σ_interior (−2 M_kk)² / M_kk = 4 Σ_interior M_kk.
  for (int n : { 8, 16 })
  {
    const TriangleMesh grid = test::Grid(n, 2.0);
    const SparseMatrix Q = HessianEnergy(grid.Vertices, grid.Faces);
    const Eigen::VectorXd M = VertexAreas(grid.Vertices, grid.Faces);
    const Eigen::VectorXi boundary =
      BoundaryVertexMask(grid.Faces, ComputeEdgeTopology(grid.Faces), grid.NumberOfVertices());
    double interiorMass = 0.0;
    for (int v = 0; v < grid.NumberOfVertices(); ++v)
    {
      interiorMass += boundary[v] ? 0.0 : M[v];
    }
    const Eigen::VectorXd u = grid.Vertices.col(0).array().square();
    EXPECT_NEAR(u.dot(Q * u), 4.0 * interiorMass, 1e-9 * interiorMass) << "n = " << n;
  }
}

TEST(MeshOperators, HessianEnergyIsSymmetricPositiveSemidefinite)
{
  const TriangleMesh sphere = test::Icosphere(2); // 162 vertices: dense check is cheap
  const SparseMatrix Q = HessianEnergy(sphere.Vertices, sphere.Faces);
  EXPECT_LT(MaxAbsDifference(Q, SparseMatrix(Q.transpose())), 1e-12 * MaxAbs(Q));
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(sphere.NumberOfVertices());
  EXPECT_LT((Q * ones).cwiseAbs().maxCoeff(), 1e-10 * MaxAbs(Q));
  const Eigen::MatrixXd dense(Q);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(dense);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), -1e-10 * eigen.eigenvalues().maxCoeff());

  // Also with boundary (natural boundary conditions).
  const TriangleMesh open = JitteredGrid(6);
  const SparseMatrix Qo = HessianEnergy(open.Vertices, open.Faces);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigenOpen{ Eigen::MatrixXd(Qo) };
  EXPECT_GT(eigenOpen.eigenvalues().minCoeff(), -1e-10 * eigenOpen.eigenvalues().maxCoeff());
  const Eigen::VectorXd onesOpen = Eigen::VectorXd::Ones(open.NumberOfVertices());
  EXPECT_LT((Qo * onesOpen).cwiseAbs().maxCoeff(), 1e-10 * MaxAbs(Qo));
}

TEST(MeshOperators, HessianEnergyMatchesTheLiteralFormula)
{
  for (const TriangleMesh& mesh :
    { test::Torus(24, 12, 2.0, 0.7), JitteredGrid(9), test::Cylinder(16, 6, 1.0, 2.0) })
  {
    const SparseMatrix Q = HessianEnergy(mesh.Vertices, mesh.Faces);
    const SparseMatrix R = ReferenceHessianEnergy(mesh.Vertices, mesh.Faces);
    EXPECT_LT(MaxAbsDifference(Q, R), 1e-12 * MaxAbs(R));
    // Exactly symmetric, not just to roundoff.
    EXPECT_EQ(MaxAbsDifference(Q, SparseMatrix(Q.transpose())), 0.0);
  }
}

TEST(MeshOperators, InvariantUnderRigidMotion)
{
  const TriangleMesh torus = test::Torus(24, 12, 2.0, 0.7);
  const VertexMatrix moved = test::RigidMotion(torus.Vertices);
  const SparseMatrix L0 = CotangentLaplacian(torus.Vertices, torus.Faces);
  const SparseMatrix L1 = CotangentLaplacian(moved, torus.Faces);
  EXPECT_LT(MaxAbsDifference(L0, L1), 1e-10 * MaxAbs(L0));
  const SparseMatrix Q0 = HessianEnergy(torus.Vertices, torus.Faces);
  const SparseMatrix Q1 = HessianEnergy(moved, torus.Faces);
  EXPECT_LT(MaxAbsDifference(Q0, Q1), 1e-9 * MaxAbs(Q0));
  const Eigen::VectorXd M0 = VertexAreas(torus.Vertices, torus.Faces);
  const Eigen::VectorXd M1 = VertexAreas(moved, torus.Faces);
  EXPECT_LT((M0 - M1).cwiseAbs().maxCoeff(), 1e-12 * M0.maxCoeff());
}

TEST(MeshOperators, ScalingBehaviour)
{
  const TriangleMesh torus = test::Torus(24, 12, 2.0, 0.7);
  const double s = 3.5;
  const VertexMatrix scaled = s * torus.Vertices;
  const SparseMatrix L0 = CotangentLaplacian(torus.Vertices, torus.Faces);
  EXPECT_LT(MaxAbsDifference(L0, CotangentLaplacian(scaled, torus.Faces)), 1e-12 * MaxAbs(L0));
  const Eigen::VectorXd M0 = VertexAreas(torus.Vertices, torus.Faces);
  const Eigen::VectorXd Ms = VertexAreas(scaled, torus.Faces);
  EXPECT_LT((Ms - s * s * M0).cwiseAbs().maxCoeff(), 1e-12 * Ms.maxCoeff());
  const SparseMatrix Q0 = HessianEnergy(torus.Vertices, torus.Faces);
  const SparseMatrix Qs = HessianEnergy(scaled, torus.Faces);
  EXPECT_LT(MaxAbsDifference(Qs, SparseMatrix(Q0 / (s * s))), 1e-10 * MaxAbs(Qs));
}

TEST(MeshOperators, VoronoiMassOnObtuseTriangle)
{
  // One triangle obtuse at corner 0: it gets A/2, the others A/4.
  VertexMatrix V(3, 3);
  V << 0, 0, 0, 1, 0, 0, -0.8, 0.3, 0;
  FaceMatrix F(1, 3);
  F << 0, 1, 2;
  const double A = FaceAreas(V, F)[0];
  const Eigen::VectorXd M = VertexAreas(V, F);
  EXPECT_NEAR(M[0], A / 2, 1e-15);
  EXPECT_NEAR(M[1], A / 4, 1e-15);
  EXPECT_NEAR(M[2], A / 4, 1e-15);
  // Barycentric: A/3 each.
  const Eigen::VectorXd B = VertexAreas(V, F, MassMatrixType::Barycentric);
  EXPECT_NEAR(B[0], A / 3, 1e-15);
}

TEST(MeshOperators, DegenerateFacesContributeNothing)
{
  TriangleMesh plane = test::Grid(2);
  // Add a zero-area sliver between three collinear points.
  const Eigen::Index n = plane.Vertices.rows();
  plane.Vertices.conservativeResize(n + 1, 3);
  plane.Vertices.row(n) << 0.25, 0.0, 0.0;
  plane.Faces.conservativeResize(plane.Faces.rows() + 1, 3);
  plane.Faces.row(plane.Faces.rows() - 1) << 0, static_cast<int>(n), 1;
  const SparseMatrix L = CotangentLaplacian(plane.Vertices, plane.Faces);
  EXPECT_TRUE(std::isfinite(MaxAbs(L)));
  const SparseMatrix G = Gradient(plane.Vertices, plane.Faces);
  EXPECT_TRUE(std::isfinite(MaxAbs(G)));
  EXPECT_EQ(VertexAreas(plane.Vertices, plane.Faces)[n], 0.0);
}

TEST(MeshOperators, VertexNormalsOnSphere)
{
  const TriangleMesh sphere = test::Icosphere(3);
  for (auto weighting :
    { VertexNormalWeighting::Angle, VertexNormalWeighting::Area, VertexNormalWeighting::Uniform })
  {
    const Eigen::MatrixXd N = VertexNormals(sphere.Vertices, sphere.Faces, weighting);
    for (int v = 0; v < sphere.NumberOfVertices(); ++v)
    {
      EXPECT_GT(N.row(v).dot(sphere.Vertices.row(v)), 0.999);
    }
  }
  EXPECT_NEAR(BoundingBoxDiagonal(sphere.Vertices), 2.0 * std::sqrt(3.0), 0.05);
  EXPECT_GT(MeanEdgeLength(sphere.Vertices, sphere.Faces), 0.0);
}

TEST(MeshOperators, ResultsDoNotDependOnThreadCount)
{
  const TriangleMesh torus = test::Torus(80, 40, 2.0, 0.7);
  const int threads = omp_get_max_threads();
  SparseMatrix L[2], G[2], Q[2];
  for (int t = 0; t < 2; ++t)
  {
    omp_set_num_threads(t + 1);
    L[t] = CotangentLaplacian(torus.Vertices, torus.Faces);
    G[t] = Gradient(torus.Vertices, torus.Faces);
    Q[t] = HessianEnergy(torus.Vertices, torus.Faces);
  }
  omp_set_num_threads(threads);
  EXPECT_EQ(MaxAbsDifference(L[0], L[1]), 0.0);
  EXPECT_EQ(MaxAbsDifference(G[0], G[1]), 0.0);
  EXPECT_EQ(MaxAbsDifference(Q[0], Q[1]), 0.0);
}
