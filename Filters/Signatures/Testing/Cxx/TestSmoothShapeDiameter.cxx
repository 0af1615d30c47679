// SPDX-License-Identifier: GPL-3.0-or-later
// Smoothed shape diameter signature: dense reference, smoothing, mean preservation, the t = 1
// limit, scale invariance, grids, threads, and the vtkSmoothShapeDiameterSignature filter.
#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"
#include "selfsimShapeDiameter.h"
#include "selfsimSmoothShapeDiameter.h"
#include "selfsimTestMeshes.h"
#include "vtkShapeDiameterFunction.h"
#include "vtkSmoothShapeDiameterSignature.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

using namespace selfsim;

namespace
{
TriangleMesh Ellipsoid(int levels)
{
  TriangleMesh e = test::Icosphere(levels);
  e.Vertices.col(0) *= 1.8;
  e.Vertices.col(2) *= 0.7;
  return e;
}

/// A smooth, non-trivial signal (the shape diameter itself needs rays; this keeps the solver
/// tests exact and fast).
Eigen::VectorXd Signal(const VertexMatrix& V)
{
  return (3.0 * V.col(0)).array().sin() + V.col(1).array().square() + 0.5 * V.col(2).array() + 2.0;
}

double RelativeMax(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

/// Unit-area operators, as the kernel uses them.
void UnitOperators(const TriangleMesh& mesh, SparseMatrix& Q, Eigen::VectorXd& M,
  MassMatrixType type = MassMatrixType::Voronoi)
{
  const VertexMatrix unit = mesh.Vertices / std::sqrt(FaceAreas(mesh.Vertices, mesh.Faces).sum());
  Q = HessianEnergy(unit, mesh.Faces);
  M = VertexAreas(unit, mesh.Faces, type);
}
} // namespace

TEST(SmoothShapeDiameter, MatchesDenseReferenceOnPaperGrid)
{
  const TriangleMesh mesh = Ellipsoid(2); // 162 vertices
  const Eigen::VectorXd s = Signal(mesh.Vertices);
  const Eigen::VectorXd t = PaperScaleGrid(100);
  for (MassMatrixType type : { MassMatrixType::Voronoi, MassMatrixType::Barycentric })
  {
    SmoothShapeDiameterOptions options;
    options.Mass = type;
    const Eigen::MatrixXd fast = SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, t, options);
    options.Solver = SmoothingSolver::Direct;
    const Eigen::MatrixXd direct = SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, t, options);
    SparseMatrix Q;
    Eigen::VectorXd M;
    UnitOperators(mesh, Q, M, type);
    const Eigen::MatrixXd Qd(Q);
    EXPECT_EQ(fast.col(0), s); // t = 0 is the signal itself
    for (int j = 1; j < t.size(); ++j)
    {
      const Eigen::MatrixXd A = (1.0 - t[j]) * Eigen::MatrixXd(M.asDiagonal()) + t[j] * Qd;
      const Eigen::VectorXd reference = A.ldlt().solve((1.0 - t[j]) * M.cwiseProduct(s));
      EXPECT_LT(RelativeMax(fast.col(j), reference), 1e-8) << "t = " << t[j];
      EXPECT_LT(RelativeMax(direct.col(j), reference), 1e-8) << "t = " << t[j];
    }
  }
}

TEST(SmoothShapeDiameter, SmoothingGrowsAndTheMeanIsKept)
{
  const TriangleMesh mesh = Ellipsoid(3);
  const Eigen::VectorXd s = Signal(mesh.Vertices);
  Eigen::VectorXd t = PaperScaleGrid(100);
  t.conservativeResize(t.size() + 1);
  t[t.size() - 1] = 1.0 - 1e-7; // the published code's last sample
  const Eigen::MatrixXd f = SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, t);
  SparseMatrix Q;
  Eigen::VectorXd M;
  UnitOperators(mesh, Q, M);
  const double mean = M.dot(s);
  double previousEnergy = std::numeric_limits<double>::infinity();
  for (int j = 0; j < t.size(); ++j)
  {
    EXPECT_NEAR(M.dot(f.col(j)), mean, 1e-9 * std::abs(mean)) << "t = " << t[j];
    const double energy = f.col(j).dot(Q * f.col(j));
    EXPECT_LE(energy, previousEnergy * (1.0 + 1e-10) + 1e-14) << "t = " << t[j];
    previousEnergy = energy;
  }
  // Near t = 1 the field is nearly constant: the M-mean.
  const Eigen::VectorXd last = f.col(t.size() - 1);
  EXPECT_LT((last.array() - mean / M.sum()).abs().maxCoeff(), 1e-4 * std::abs(mean / M.sum()));
}

TEST(SmoothShapeDiameter, LimitAtOneIsTheKernelProjection)
{
  // Closed curved mesh: the constant M-mean.
  const TriangleMesh closed = Ellipsoid(3);
  const Eigen::VectorXd s = Signal(closed.Vertices);
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(1);
  const Eigen::MatrixXd limit = SmoothShapeDiameter(closed.Vertices, closed.Faces, s, one);
  SparseMatrix Q;
  Eigen::VectorXd M;
  UnitOperators(closed, Q, M);
  const double mean = M.dot(s) / M.sum();
  EXPECT_LT((limit.col(0).array() - mean).abs().maxCoeff(), 1e-12 * std::abs(mean));

  // Flat mesh: the M-weighted least-squares affine fit. Two grid corners are cut off by the
  // diagonals (no Hessian sample sees them): they are decoupled and keep s.
  const TriangleMesh flat = test::Grid(12, 2.0);
  const Eigen::VectorXd g =
    (2.0 * flat.Vertices.col(0)).array().exp() + flat.Vertices.col(1).array();
  const Eigen::MatrixXd affine = SmoothShapeDiameter(flat.Vertices, flat.Faces, g, one);
  SparseMatrix Qf;
  Eigen::VectorXd Mf;
  UnitOperators(flat, Qf, Mf);
  Eigen::VectorXd coupled = Mf;
  int decoupled = 0;
  for (int v = 0; v < flat.NumberOfVertices(); ++v)
  {
    if (Qf.coeff(v, v) == 0.0)
    {
      coupled[v] = 0.0;
      ++decoupled;
    }
  }
  EXPECT_EQ(decoupled, 2);
  Eigen::MatrixXd basis(flat.NumberOfVertices(), 3);
  basis << Eigen::VectorXd::Ones(flat.NumberOfVertices()), flat.Vertices.col(0),
    flat.Vertices.col(1);
  const Eigen::MatrixXd gram = basis.transpose() * coupled.asDiagonal() * basis;
  Eigen::VectorXd fit = basis * gram.ldlt().solve(basis.transpose() * coupled.cwiseProduct(g));
  for (int v = 0; v < flat.NumberOfVertices(); ++v)
  {
    fit[v] = coupled[v] == 0.0 ? g[v] : fit[v];
  }
  EXPECT_LT(RelativeMax(affine.col(0), fit), 1e-10);
  EXPECT_LT((Qf * affine.col(0)).norm(), 1e-8 * (Qf * g).norm());
  // And the solutions approach it as t → 1.
  Eigen::VectorXd near(1);
  near << 1.0 - 1e-9;
  EXPECT_LT(RelativeMax(SmoothShapeDiameter(flat.Vertices, flat.Faces, g, near).col(0), fit), 1e-5);
}

TEST(SmoothShapeDiameter, ScaleInvariant)
{
  const TriangleMesh mesh = Ellipsoid(3);
  const Eigen::VectorXd s = Signal(mesh.Vertices);
  const double k = 7.5;
  const Eigen::VectorXd t = LogLengthScaleGrid(mesh.Vertices, mesh.Faces, 30);
  EXPECT_LT(
    (LogLengthScaleGrid(k * mesh.Vertices, mesh.Faces, 30) - t).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::MatrixXd a = SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, t);
  const Eigen::MatrixXd b = SmoothShapeDiameter(k * mesh.Vertices, mesh.Faces, k * s, t);
  for (int j = 0; j < t.size(); ++j)
  {
    EXPECT_LT(RelativeMax(b.col(j), k * a.col(j)), 1e-8);
  }
}

TEST(SmoothShapeDiameter, LogLengthGridHasNoNearDuplicates)
{
  const TriangleMesh mesh = Ellipsoid(4);
  const Eigen::VectorXd s = ShapeDiameterPerVertex(mesh.Vertices, mesh.Faces, {}).Values;
  auto nearDuplicates = [&](const Eigen::VectorXd& t)
  {
    const Eigen::MatrixXd f = SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, t);
    int count = 0;
    for (int j = 0; j + 1 < t.size(); ++j)
    {
      // Adjacent columns that differ by less than 0.01% of the signal's range.
      count +=
        (f.col(j + 1) - f.col(j)).cwiseAbs().maxCoeff() < 1e-4 * (s.maxCoeff() - s.minCoeff()) ? 1
                                                                                               : 0;
    }
    return count;
  };
  const int logLength = nearDuplicates(LogLengthScaleGrid(mesh.Vertices, mesh.Faces, 100));
  const int paper = nearDuplicates(PaperScaleGrid(100));
  std::printf("near-duplicate or flat adjacent columns: log-length grid %d, paper grid %d\n",
    logLength, paper);
  EXPECT_EQ(logLength, 0);
  EXPECT_GT(paper, 50);
}

TEST(SmoothShapeDiameter, ThreadCountDoesNotMatter)
{
  const TriangleMesh mesh = Ellipsoid(4);
  const Eigen::VectorXd s = Signal(mesh.Vertices);
  const Eigen::VectorXd t = LogLengthScaleGrid(mesh.Vertices, mesh.Faces, 40);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const Eigen::MatrixXd one = SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, t);
  omp_set_num_threads(2);
  const Eigen::MatrixXd two = SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, t);
  omp_set_num_threads(threads);
  EXPECT_EQ(one, two);
}

TEST(SmoothShapeDiameter, AnchoredAgreesWithDirect)
{
  const TriangleMesh mesh = Ellipsoid(4);
  const Eigen::VectorXd s = ShapeDiameterPerVertex(mesh.Vertices, mesh.Faces, {}).Values;
  for (const Eigen::VectorXd& t :
    { LogLengthScaleGrid(mesh.Vertices, mesh.Faces, 100), PaperScaleGrid(100) })
  {
    SmoothShapeDiameterOptions options;
    SmoothShapeDiameterStatistics statistics;
    const Eigen::MatrixXd fast =
      SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, t, options, &statistics);
    EXPECT_LT(statistics.NumberOfFactorizations, 20);
    options.Solver = SmoothingSolver::Direct;
    const Eigen::MatrixXd direct = SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, t, options);
    // The arbiter: the direct solution polished by iterative refinement.
    SparseMatrix Q;
    Eigen::VectorXd M;
    UnitOperators(mesh, Q, M);
    double worstFast = 0.0, worstDirect = 0.0;
    for (int j = 1; j < t.size(); ++j)
    {
      const SparseMatrix A = SparseMatrix((1.0 - t[j]) * M.asDiagonal()) + t[j] * Q;
      const Eigen::VectorXd b = (1.0 - t[j]) * M.cwiseProduct(s);
      Eigen::SimplicialLDLT<SparseMatrix> ldlt(A);
      Eigen::VectorXd refined = ldlt.solve(b);
      for (int step = 0; step < 5; ++step)
      {
        refined += ldlt.solve(b - A * refined);
      }
      worstFast = std::max(worstFast, RelativeMax(fast.col(j), refined));
      worstDirect = std::max(worstDirect, RelativeMax(direct.col(j), refined));
    }
    std::printf(
      "against refined solutions: anchored %.2e, per-scale LDLT %.2e\n", worstFast, worstDirect);
    // Log-length grid (λ ≤ 0.008): both within 1e-10. Paper grid (λ up to 99, condition
    // number ~1e9 on this mesh): every double-precision solver lands within ~3e-7 of the
    // refined solution and of each other; 1e-8 is not reachable there.
    const bool paper = t[1] > 0.005;
    EXPECT_LT(worstFast, paper ? 1e-6 : 1e-8);
    EXPECT_LT(worstDirect, paper ? 1e-6 : 1e-8);
  }
}

// A marching-cubes surface (the bundled creature) has nearly degenerate triangles: ‖M⁻¹Q‖ is
// ~4e16 in unit-area units and most scales cannot be solved to Tolerance·‖M s‖ in double
// precision by any method. The solvers stop at the roundoff floor instead of iterating there:
// 3695 iterations before (9.5 s), ~170 after; the columns still agree with the per-scale LDLT.
TEST(SmoothShapeDiameter, IsosurfaceStopsAtTheRoundoffFloor)
{
  TriangleMesh mesh;
  ASSERT_TRUE(test::LoadCleanMesh(test::DataFile("creature.vtp"), mesh));
  const Eigen::VectorXd s = ShapeDiameterPerVertex(mesh.Vertices, mesh.Faces, {}).Values;
  const Eigen::VectorXd t = LogLengthScaleGrid(mesh.Vertices, mesh.Faces, 100);
  SmoothShapeDiameterOptions options;
  SmoothShapeDiameterStatistics statistics;
  const Eigen::MatrixXd fast =
    SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, t, options, &statistics);
  std::printf("creature: %d factorisations, %lld iterations\n", statistics.NumberOfFactorizations,
    statistics.NumberOfIterations);
  EXPECT_LE(statistics.NumberOfFactorizations, 4);
  EXPECT_LT(statistics.NumberOfIterations, 600);
  Eigen::VectorXd sampled(5);
  const int columns[5] = { 1, 25, 50, 75, 99 };
  for (int k = 0; k < 5; ++k)
  {
    sampled[k] = t[columns[k]];
  }
  options.Solver = SmoothingSolver::Direct;
  const Eigen::MatrixXd direct =
    SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, sampled, options);
  for (int k = 0; k < 5; ++k)
  {
    EXPECT_LT(RelativeMax(fast.col(columns[k]), direct.col(k)), 1e-4) << "scale " << columns[k];
  }
}

TEST(SmoothShapeDiameterSignature, FilterOutputsAndCache)
{
  vtkSmartPointer<vtkPolyData> input = test::ToPolyData(Ellipsoid(3));
  vtkNew<vtkSmoothShapeDiameterSignature> filter;
  filter->SetInputData(input);
  filter->SetNumberOfScales(20);
  filter->Update();
  vtkPolyData* output = filter->GetOutput();
  vtkDataArray* ssds = output->GetPointData()->GetArray("SSDS");
  ASSERT_NE(ssds, nullptr);
  EXPECT_TRUE(vtkFloatArray::SafeDownCast(ssds) != nullptr);
  EXPECT_EQ(ssds->GetNumberOfComponents(), 20);
  ASSERT_NE(output->GetPointData()->GetArray("ShapeDiameter"), nullptr);
  vtkDataArray* scales = output->GetFieldData()->GetArray("SSDSScales");
  ASSERT_NE(scales, nullptr);
  EXPECT_EQ(scales->GetNumberOfTuples(), 20);
  auto* kind =
    vtkStringArray::SafeDownCast(output->GetFieldData()->GetAbstractArray("SSDSScaleKind"));
  ASSERT_NE(kind, nullptr);
  EXPECT_EQ(kind->GetValue(0), "log-length");
  // First column (ℓ = one edge length) is close to the shape diameter.
  vtkDataArray* sdf = output->GetPointData()->GetArray("ShapeDiameter");
  EXPECT_NEAR(ssds->GetComponent(0, 0), sdf->GetTuple1(0), 0.05 * sdf->GetTuple1(0));

  // Only the scales change: the rays are not cast again.
  const vtkMTimeType sdfTime = filter->GetShapeDiameterFunction()->GetOutput()->GetMTime();
  filter->SetScaleGridToPaper();
  filter->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  filter->Update();
  EXPECT_EQ(filter->GetShapeDiameterFunction()->GetOutput()->GetMTime(), sdfTime);
  vtkDataArray* paper = filter->GetOutput()->GetPointData()->GetArray("SSDS");
  EXPECT_TRUE(vtkDoubleArray::SafeDownCast(paper) != nullptr);
  EXPECT_EQ(paper->GetComponent(5, 0), sdf->GetTuple1(5)); // t = 0
  kind = vtkStringArray::SafeDownCast(
    filter->GetOutput()->GetFieldData()->GetAbstractArray("SSDSScaleKind"));
  EXPECT_EQ(kind->GetValue(0), "linear");
  // A changed SDF parameter recomputes.
  filter->GetShapeDiameterFunction()->SetNumberOfRays(16);
  filter->Update();
  EXPECT_GT(filter->GetShapeDiameterFunction()->GetOutput()->GetMTime(), sdfTime);

  // Explicit scales and a named input array.
  vtkNew<vtkDoubleArray> explicitScales;
  explicitScales->InsertNextValue(0.0);
  explicitScales->InsertNextValue(0.5);
  explicitScales->InsertNextValue(1.0);
  vtkNew<vtkDoubleArray> signal;
  signal->SetName("MySignal");
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    signal->InsertNextValue(input->GetPoint(p)[0]);
  }
  input->GetPointData()->AddArray(signal);
  filter->SetScales(explicitScales);
  filter->SetShapeDiameterArrayName("MySignal");
  filter->Update();
  ssds = filter->GetOutput()->GetPointData()->GetArray("SSDS");
  EXPECT_EQ(ssds->GetNumberOfComponents(), 3);
  EXPECT_EQ(ssds->GetComponent(7, 0), input->GetPoint(7)[0]);
  EXPECT_EQ(filter->GetOutput()->GetPointData()->GetArray("ShapeDiameter"), nullptr);

  filter->SetPresetToPaper();
  EXPECT_EQ(filter->GetScaleGrid(), vtkSmoothShapeDiameterSignature::PaperGrid);
  EXPECT_EQ(filter->GetMassMatrix(), vtkSmoothShapeDiameterSignature::BarycentricMass);
  EXPECT_EQ(filter->GetShapeDiameterFunction()->GetNumberOfRays(), 1000);
  std::ostringstream printed;
  filter->Print(printed);
  for (const char* name : { "NumberOfScales", "ScaleGrid", "MassMatrix", "Solver",
         "OutputPrecision", "ShapeDiameterArrayName", "ShapeDiameterFunction" })
  {
    EXPECT_NE(printed.str().find(name), std::string::npos) << name;
  }
}

TEST(SmoothShapeDiameterSignature, Errors)
{
  vtkSmartPointer<vtkPolyData> input = test::ToPolyData(Ellipsoid(2));
  vtkNew<vtkSmoothShapeDiameterSignature> filter;
  filter->SetInputData(input);
  filter->SetShapeDiameterArrayName("Missing");
  filter->Update();
  EXPECT_NE(filter->GetErrorCode(), 0u);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  vtkNew<vtkPolyData> empty;
  filter->SetInputData(empty);
  filter->Update();
  EXPECT_NE(filter->GetErrorCode(), 0u);
}
