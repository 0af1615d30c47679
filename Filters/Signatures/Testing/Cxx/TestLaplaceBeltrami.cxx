// SPDX-License-Identifier: GPL-3.0-or-later
// Laplace–Beltrami eigenpairs: the sphere's and the square's spectra, orthonormality,
// residuals, components, scaling, and the vtkLaplaceBeltramiEigenpairs filter.
#include "selfsimLaplaceBeltrami.h"
#include "selfsimTestMeshes.h"
#include "vtkLaplaceBeltramiEigenpairs.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <sstream>

using namespace selfsim;

TEST(LaplaceBeltrami, UnitSphereSpectrum)
{
  const TriangleMesh sphere = test::Icosphere(5); // 10242 vertices
  EigenpairOptions options;
  options.Count = 16;
  const EigenpairResult result = LaplaceBeltramiEigenpairs(sphere.Vertices, sphere.Faces, options);
  ASSERT_TRUE(result.Converged) << result.Message;
  ASSERT_EQ(result.Values.size(), 16);
  // l(l+1) with multiplicity 2l+1.
  EXPECT_LT(std::abs(result.Values[0]), 1e-8);
  int index = 1;
  for (int l = 1; l <= 3; ++l)
  {
    for (int m = 0; m < 2 * l + 1; ++m, ++index)
    {
      EXPECT_NEAR(result.Values[index], l * (l + 1), 0.01 * l * (l + 1)) << "index " << index;
    }
  }
  const Eigen::VectorXd M = VertexAreas(sphere.Vertices, sphere.Faces);
  const Eigen::MatrixXd gram = result.Vectors.transpose() * M.asDiagonal() * result.Vectors;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(16, 16)).cwiseAbs().maxCoeff(), 1e-8);
  const SparseMatrix L = CotangentLaplacian(sphere.Vertices, sphere.Faces);
  for (int j = 0; j < 16; ++j)
  {
    const Eigen::VectorXd residual =
      L * result.Vectors.col(j) + result.Values[j] * M.cwiseProduct(result.Vectors.col(j));
    EXPECT_LT(residual.norm(), 1e-6 * std::max(1.0, result.Values[j])) << "pair " << j;
  }
}

TEST(LaplaceBeltrami, UnitSquareNeumannSpectrum)
{
  const TriangleMesh square = test::Grid(40, 1.0);
  EigenpairOptions options;
  options.Count = 8;
  const EigenpairResult result = LaplaceBeltramiEigenpairs(square.Vertices, square.Faces, options);
  ASSERT_TRUE(result.Converged) << result.Message;
  const double expected[8] = { 0, 1, 1, 2, 4, 4, 5, 5 }; // m² + n²
  for (int j = 0; j < 8; ++j)
  {
    EXPECT_NEAR(
      result.Values[j], M_PI * M_PI * expected[j], 0.02 * M_PI * M_PI * std::max(1.0, expected[j]));
  }
}

// Spectrum slicing: one Lanczos run or four slices give the same spectrum and an M-orthonormal
// basis across the slices' boundaries (the sphere's bands are near-degenerate clusters that a
// boundary may cut), and the thread count changes no bit.
TEST(LaplaceBeltrami, SlicesAgreeAndThreadCountDoesNotMatter)
{
  const TriangleMesh sphere = test::Icosphere(4); // 2562 vertices
  EigenpairOptions options;
  options.Count = 64;
  options.Slices = 1;
  const EigenpairResult one = LaplaceBeltramiEigenpairs(sphere.Vertices, sphere.Faces, options);
  options.Slices = 4;
  const EigenpairResult four = LaplaceBeltramiEigenpairs(sphere.Vertices, sphere.Faces, options);
  ASSERT_TRUE(one.Converged) << one.Message;
  ASSERT_TRUE(four.Converged) << four.Message;
  ASSERT_EQ(four.Values.size(), 64);
  for (int j = 1; j < 64; ++j)
  {
    EXPECT_NEAR(four.Values[j], one.Values[j], 1e-9 * one.Values[j]) << "index " << j;
  }
  const Eigen::VectorXd M = VertexAreas(sphere.Vertices, sphere.Faces);
  const Eigen::MatrixXd gram = four.Vectors.transpose() * M.asDiagonal() * four.Vectors;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(64, 64)).cwiseAbs().maxCoeff(), 1e-8);
  const SparseMatrix L = CotangentLaplacian(sphere.Vertices, sphere.Faces);
  for (int j = 0; j < 64; ++j)
  {
    const Eigen::VectorXd residual =
      L * four.Vectors.col(j) + four.Values[j] * M.cwiseProduct(four.Vectors.col(j));
    EXPECT_LT(residual.norm(), 1e-6 * std::max(1.0, four.Values[j])) << "pair " << j;
  }
  // The last full band (l = 7, 15 values from index 49) spans the same space either way.
  const Eigen::MatrixXd overlap =
    one.Vectors.middleCols(49, 15).transpose() * M.asDiagonal() * four.Vectors.middleCols(49, 15);
  const Eigen::VectorXd cosines = Eigen::JacobiSVD<Eigen::MatrixXd>(overlap).singularValues();
  EXPECT_GT(cosines.minCoeff(), 1.0 - 1e-8);

  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const EigenpairResult serial = LaplaceBeltramiEigenpairs(sphere.Vertices, sphere.Faces, options);
  omp_set_num_threads(2);
  const EigenpairResult parallel =
    LaplaceBeltramiEigenpairs(sphere.Vertices, sphere.Faces, options);
  omp_set_num_threads(threads);
  EXPECT_EQ(serial.Values, parallel.Values);
  EXPECT_EQ(serial.Vectors, parallel.Vectors);
}

TEST(LaplaceBeltrami, NonConvergenceIsAnError)
{
  const TriangleMesh sphere = test::Icosphere(4);
  EigenpairOptions options;
  options.Count = 64;
  options.Tolerance = 1e-14;
  options.MaximumIterations = 1;
  const EigenpairResult result = LaplaceBeltramiEigenpairs(sphere.Vertices, sphere.Faces, options);
  EXPECT_FALSE(result.Converged);
  EXPECT_EQ(result.Values.size(), 0);
  // The message names the count, the tolerance and the iterations reached.
  EXPECT_NE(result.Message.find("did not converge"), std::string::npos) << result.Message;
  EXPECT_NE(result.Message.find("tolerance 1e-14"), std::string::npos) << result.Message;
  EXPECT_NE(result.Message.find("of 1 iterations"), std::string::npos) << result.Message;
}

TEST(LaplaceBeltrami, ComponentsAndScaling)
{
  const TriangleMesh a = test::Icosphere(3);
  const int n = a.NumberOfVertices();
  TriangleMesh both;
  both.Vertices.resize(2 * n, 3);
  both.Vertices << a.Vertices, (a.Vertices.rowwise() + Eigen::RowVector3d(4, 0, 0));
  both.Faces.resize(2 * a.NumberOfFaces(), 3);
  both.Faces << a.Faces, (a.Faces.array() + n).matrix();
  EigenpairOptions options;
  options.Count = 5;
  const EigenpairResult two = LaplaceBeltramiEigenpairs(both.Vertices, both.Faces, options);
  ASSERT_TRUE(two.Converged);
  EXPECT_LT(std::abs(two.Values[0]), 1e-8);
  EXPECT_LT(std::abs(two.Values[1]), 1e-8); // one zero per component
  EXPECT_GT(two.Values[2], 1.0);

  const double s = 3.0;
  const EigenpairResult unit = LaplaceBeltramiEigenpairs(a.Vertices, a.Faces, options);
  const EigenpairResult scaled = LaplaceBeltramiEigenpairs(s * a.Vertices, a.Faces, options);
  for (int j = 1; j < 5; ++j)
  {
    EXPECT_NEAR(scaled.Values[j], unit.Values[j] / (s * s), 1e-8 * unit.Values[j]);
  }
}

TEST(LaplaceBeltramiEigenpairs, FilterArraysAndClamp)
{
  vtkSmartPointer<vtkPolyData> input = test::ToPolyData(test::Icosphere(2));
  vtkNew<vtkLaplaceBeltramiEigenpairs> filter;
  filter->SetInputData(input);
  filter->SetNumberOfEigenpairs(9);
  filter->Update();
  ASSERT_EQ(filter->GetErrorCode(), 0u);
  vtkDataArray* values = filter->GetOutput()->GetFieldData()->GetArray("Eigenvalues");
  vtkDataArray* vectors = filter->GetOutput()->GetPointData()->GetArray("Eigenvectors");
  ASSERT_NE(values, nullptr);
  ASSERT_NE(vectors, nullptr);
  EXPECT_EQ(values->GetNumberOfTuples(), 9);
  EXPECT_EQ(vectors->GetNumberOfComponents(), 9);
  EXPECT_NEAR(values->GetTuple1(1), 2.0, 0.1);
  // k larger than the mesh: clamped with a warning, still a result.
  filter->SetNumberOfEigenpairs(100000);
  filter->Update();
  EXPECT_EQ(filter->GetErrorCode(), 0u);
  EXPECT_EQ(filter->GetOutput()->GetFieldData()->GetArray("Eigenvalues")->GetNumberOfTuples(),
    input->GetNumberOfPoints() - 2);
  filter->SetEigenpairFraction(0.1);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetFieldData()->GetArray("Eigenvalues")->GetNumberOfTuples(),
    16); // 10% of 162 points
  std::ostringstream printed;
  filter->Print(printed);
  for (const char* name : { "NumberOfEigenpairs", "EigenpairFraction", "Shift", "Tolerance",
         "MaximumIterations", "NumberOfSlices", "MassMatrix" })
  {
    EXPECT_NE(printed.str().find(name), std::string::npos) << name;
  }
  vtkNew<vtkPolyData> empty;
  filter->SetInputData(empty);
  filter->Update();
  EXPECT_NE(filter->GetErrorCode(), 0u);
}
