// SPDX-License-Identifier: GPL-3.0-or-later
// vtkCohortReduction (Algorithms.md §12.4): moments added mesh by mesh equal the moments of the
// stacked rows, whichever meshes computed them and in whatever grouping; the fitted PCA equals
// FitDescriptorTransform's on the stacked rows; the transform applies through
// vtkDescriptorReduction; and the error paths.
#include "selfsimDescriptorReduction.h"
#include "vtkCohortReduction.h"
#include "vtkDescriptorReduction.h"

#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace
{
// A point cloud "mesh" with a correlated 4-component descriptor.
vtkSmartPointer<vtkPolyData> Subject(int n, unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> descriptor;
  descriptor->SetName("Descriptor");
  descriptor->SetNumberOfComponents(4);
  for (int v = 0; v < n; ++v)
  {
    points->InsertNextPoint(v, 0, 0);
    const double a = 3.0 * normal(random), b = normal(random), c = 0.2 * normal(random);
    descriptor->InsertNextTuple4(a + b, a - b, c + 1.0, 0.5 * a + c);
  }
  mesh->SetPoints(points);
  mesh->GetPointData()->AddArray(descriptor);
  return mesh;
}

std::string Scratch(const std::string& name)
{
  return std::string(SELFSIM_SCRATCH_DIR) + "/" + name;
}
} // namespace

TEST(CohortReduction, MomentsAddUpToTheStackedRows)
{
  vtkSmartPointer<vtkPolyData> a = Subject(500, 1), b = Subject(300, 2);
  vtkNew<vtkCohortReduction> direct;
  direct->SetDescriptorArrayName("Descriptor");
  ASSERT_TRUE(direct->AddMesh(a));
  ASSERT_TRUE(direct->AddMesh(b));
  EXPECT_EQ(direct->GetNumberOfRows(), 800);
  // The same moments computed elsewhere and added later give the same file, byte for byte.
  vtkNew<vtkCohortReduction> gathered;
  gathered->SetDescriptorArrayName("Descriptor");
  for (vtkPolyData* mesh : { a.GetPointer(), b.GetPointer() })
  {
    vtkNew<vtkDoubleArray> sum, products;
    const vtkIdType rows = vtkCohortReduction::ComputeMoments(mesh, "Descriptor", sum, products);
    ASSERT_EQ(rows, mesh->GetNumberOfPoints());
    ASSERT_EQ(products->GetNumberOfValues(), 16);
    ASSERT_TRUE(gathered->AddMoments(rows, sum, products));
  }
  direct->SetNumberOfComponents(2);
  gathered->SetNumberOfComponents(2);
  ASSERT_TRUE(direct->WriteTransform(Scratch("cohort_direct.json").c_str()));
  ASSERT_TRUE(gathered->WriteTransform(Scratch("cohort_gathered.json").c_str()));
  selfsim::DescriptorTransform one, two;
  selfsim::LoadDescriptorTransform(Scratch("cohort_direct.json"), one);
  selfsim::LoadDescriptorTransform(Scratch("cohort_gathered.json"), two);
  EXPECT_EQ(one.Mean, two.Mean);
  EXPECT_EQ(one.Components, two.Components);

  // The PCA of the stacked rows (FitDescriptorTransform) has the same mean, eigenvalues and,
  // up to rounding, components.
  Eigen::MatrixXd X(800, 4);
  for (int r = 0; r < 800; ++r)
  {
    vtkPolyData* mesh = r < 500 ? a.GetPointer() : b.GetPointer();
    for (int c = 0; c < 4; ++c)
    {
      X(r, c) =
        mesh->GetPointData()->GetArray("Descriptor")->GetComponent(r < 500 ? r : r - 500, c);
    }
  }
  selfsim::ReductionOptions options;
  options.NumberOfComponents = 2;
  const selfsim::DescriptorTransform stacked =
    selfsim::FitDescriptorTransform("Descriptor", X, Eigen::VectorXd(), options);
  EXPECT_LT((stacked.Mean - one.Mean).norm(), 1e-12);
  EXPECT_LT((stacked.Eigenvalues - one.Eigenvalues).norm(), 1e-9 * stacked.Eigenvalues[0]);
  EXPECT_LT((stacked.Components - one.Components).norm(), 1e-9);
  // The first component carries the large common factor a: variance about 2·9 + 2·1 + 0.25·9.
  EXPECT_GT(one.Eigenvalues[0], 10.0 * one.Eigenvalues[2]);

  // Applied by vtkDescriptorReduction: k coordinates in [0, 1], the median near 1/2.
  vtkNew<vtkDescriptorReduction> apply;
  apply->SetInputData(a);
  apply->SetDescriptorArrayName("Descriptor");
  apply->SetModeToApply();
  apply->SetTransformFileName(Scratch("cohort_direct.json").c_str());
  apply->Update();
  vtkDataArray* reduced = apply->GetOutput()->GetPointData()->GetArray("Descriptor_Reduced");
  ASSERT_NE(reduced, nullptr);
  EXPECT_EQ(reduced->GetNumberOfComponents(), 2);
  double range[2];
  reduced->GetRange(range, 0);
  EXPECT_GE(range[0], 0.0);
  EXPECT_LE(range[1], 1.0);
  int below = 0;
  for (vtkIdType v = 0; v < reduced->GetNumberOfTuples(); ++v)
  {
    below += reduced->GetComponent(v, 0) < 0.5 ? 1 : 0;
  }
  EXPECT_NEAR(below / 500.0, 0.5, 0.08);
}

TEST(CohortReduction, Errors)
{
  vtkNew<vtkCohortReduction> reduction;
  reduction->SetDescriptorArrayName("Missing");
  vtkSmartPointer<vtkPolyData> a = Subject(10, 3);
  EXPECT_FALSE(reduction->AddMesh(a));
  EXPECT_FALSE(reduction->WriteTransform(Scratch("cohort_empty.json").c_str())); // no rows
  reduction->SetDescriptorArrayName("Descriptor");
  ASSERT_TRUE(reduction->AddMesh(a));
  // Moments of another dimension are refused and change nothing.
  vtkNew<vtkDoubleArray> sum, products;
  sum->SetNumberOfValues(3);
  products->SetNumberOfValues(9);
  EXPECT_FALSE(reduction->AddMoments(5, sum, products));
  products->SetNumberOfValues(8);
  EXPECT_FALSE(reduction->AddMoments(5, sum, products));
  EXPECT_EQ(reduction->GetNumberOfRows(), 10);
  EXPECT_EQ(vtkCohortReduction::ComputeMoments(a, "Missing", sum, products), -1);
  EXPECT_FALSE(reduction->WriteTransform(Scratch("no-such-folder/cohort.json").c_str()));
  reduction->SetNumberOfComponents(-3);
  EXPECT_EQ(reduction->GetNumberOfComponents(), 0);
  reduction->Initialize();
  EXPECT_EQ(reduction->GetNumberOfRows(), 0);
}
