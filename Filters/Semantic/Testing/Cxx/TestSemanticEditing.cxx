// SPDX-License-Identifier: GPL-3.0-or-later
// Semantic-aware editing (Algorithms.md §11.7): the weights of a picked label, point and isoline
// on a hemisphere-labeled sphere (against their formulas, invariant under rigid motion and scale,
// the same from a normalised and an unnormalised descriptor), the weighted smoothing, noise and
// extrusion (analytic on a sphere, nothing moves where the weight is 0, independent of the thread
// count), and their errors.
#include "selfsimMeshOperators.h"
#include "selfsimTestMeshes.h"
#include "vtkSemanticDistanceMap.h"
#include "vtkSemanticSignature.h"
#include "vtkSemanticWeight.h"
#include "vtkWeightedEdit.h"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace selfsim;

namespace
{
/// The semantic descriptor of a sphere (radius scale) whose faces above z = 0.3 are "cap", the
/// others "body"; normalised by size unless told.
vtkSmartPointer<vtkPolyData> DescribedCap(const TriangleMesh& sphere, bool normalize = true)
{
  vtkSmartPointer<vtkPolyData> polydata = test::ToPolyData(sphere);
  vtkNew<vtkIntArray> labels;
  labels->SetName("SemanticLabel");
  const double top = sphere.Vertices.col(2).maxCoeff();
  for (int f = 0; f < sphere.NumberOfFaces(); ++f)
  {
    double z = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      z += sphere.Vertices(sphere.Faces(f, c), 2) / 3.0;
    }
    labels->InsertNextValue(z > 0.3 * top ? 0 : 1);
  }
  polydata->GetCellData()->AddArray(labels);
  vtkNew<vtkStringArray> names;
  names->SetName("SemanticLabelNames");
  names->InsertNextValue("cap");
  names->InsertNextValue("body");
  polydata->GetFieldData()->AddArray(names);
  vtkNew<vtkSemanticSignature> signature;
  signature->SetInputData(polydata);
  signature->SetLabelSet("cap,body,tail");
  signature->SetNormalizeBySize(normalize);
  signature->Update();
  vtkSmartPointer<vtkPolyData> out = signature->GetOutput();
  return out;
}

std::vector<double> Weights(vtkPolyData* described, int mode, const char* label, vtkIdType source,
  double isoline = 10.0, std::vector<double>* distances = nullptr)
{
  vtkNew<vtkSemanticWeight> weight;
  weight->SetInputData(described);
  weight->SetMode(mode);
  weight->SetLabelName(label);
  weight->SetSourceVertex(source);
  weight->SetIsolineValue(isoline);
  weight->Update();
  std::vector<double> values;
  if (weight->GetErrorCode() != 0)
  {
    return values;
  }
  vtkDataArray* array = weight->GetOutput()->GetPointData()->GetArray("SemanticWeight");
  vtkDataArray* x = weight->GetOutput()->GetPointData()->GetArray("SemanticEditDistance");
  for (vtkIdType q = 0; array && x && q < array->GetNumberOfTuples(); ++q)
  {
    values.push_back(array->GetComponent(q, 0));
    if (distances)
    {
      distances->push_back(x->GetComponent(q, 0));
    }
  }
  return values;
}

/// A polydata of mesh with the point array SemanticWeight = weight(x).
vtkSmartPointer<vtkPolyData> Weighted(
  const TriangleMesh& mesh, const std::function<double(const double*)>& weight)
{
  vtkSmartPointer<vtkPolyData> polydata = test::ToPolyData(mesh);
  vtkNew<vtkDoubleArray> array;
  array->SetName("SemanticWeight");
  array->SetNumberOfValues(polydata->GetNumberOfPoints());
  for (vtkIdType q = 0; q < polydata->GetNumberOfPoints(); ++q)
  {
    array->SetValue(q, weight(polydata->GetPoint(q)));
  }
  polydata->GetPointData()->AddArray(array);
  return polydata;
}

vtkSmartPointer<vtkPolyData> Edited(vtkPolyData* input, int operation)
{
  vtkNew<vtkWeightedEdit> edit;
  edit->SetInputData(input);
  edit->SetOperation(operation);
  edit->Update();
  if (edit->GetErrorCode() != 0)
  {
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> out = edit->GetOutput();
  return out;
}
} // namespace

TEST(SemanticWeight, LabelPointAndIsolineFollowTheirFormulas)
{
  const TriangleMesh sphere = test::Icosphere(4);
  vtkSmartPointer<vtkPolyData> described = DescribedCap(sphere);
  vtkDataArray* d = described->GetPointData()->GetArray("SemanticDistance");
  const vtkIdType n = described->GetNumberOfPoints();

  // A picked label: 1 where its distance is the smallest, a Gaussian (σ² = 30) of the excess in
  // percent of √area elsewhere.
  const std::vector<double> cap = Weights(described, vtkSemanticWeight::Label, "cap", 0);
  ASSERT_EQ(cap.size(), static_cast<size_t>(n));
  int inside = 0;
  for (vtkIdType q = 0; q < n; ++q)
  {
    const double own = d->GetComponent(q, 0);
    const double other = d->GetComponent(q, 1);
    const double excess = std::max(0.0, 100.0 * (own - other));
    EXPECT_NEAR(cap[static_cast<size_t>(q)], std::exp(-excess * excess / 60.0), 1e-12) << q;
    inside += own <= other;
    const double z = described->GetPoint(q)[2];
    if (z > 0.6)
    {
      EXPECT_EQ(cap[static_cast<size_t>(q)], 1.0) << q;
    }
    if (z < -0.7) // a geodesic ≥ 0.9 (≥ 25% of √area, ≥ 4.6σ) below the cap's border
    {
      EXPECT_LT(cap[static_cast<size_t>(q)], 1e-3) << q;
    }
  }
  EXPECT_GT(inside, n / 10);

  // A picked point: a Gaussian (σ² = 50) of the descriptor-space distance; 1 at the point.
  const vtkIdType source = 0;
  vtkNew<vtkSemanticDistanceMap> map;
  map->SetInputData(described);
  map->SetSourceVertex(source);
  map->Update();
  vtkDataArray* metric = map->GetOutput()->GetPointData()->GetArray("SemanticMetric");
  const std::vector<double> point = Weights(described, vtkSemanticWeight::Point, nullptr, source);
  std::vector<double> distances;
  const std::vector<double> isoline =
    Weights(described, vtkSemanticWeight::Isoline, nullptr, source, 12.0, &distances);
  ASSERT_EQ(distances.size(), static_cast<size_t>(n));
  ASSERT_EQ(point.size(), static_cast<size_t>(n));
  ASSERT_EQ(isoline.size(), static_cast<size_t>(n));
  EXPECT_EQ(point[static_cast<size_t>(source)], 1.0);
  int within = 0;
  for (vtkIdType q = 0; q < n; ++q)
  {
    const double x = 100.0 * metric->GetComponent(q, 0) / std::sqrt(2.0); // per label: 2 present
    EXPECT_NEAR(point[static_cast<size_t>(q)], std::exp(-x * x / 100.0), 1e-12) << q;
    const double beyond = std::max(0.0, x - 12.0);
    EXPECT_NEAR(isoline[static_cast<size_t>(q)], std::exp(-beyond * beyond / 100.0), 1e-12) << q;
    EXPECT_NEAR(distances[static_cast<size_t>(q)], x, 1e-12) << q;
    within += x <= 12.0;
  }
  EXPECT_GT(within, 10);
  EXPECT_LT(within, n);
}

TEST(SemanticWeight, InvariantUnderRigidMotionScaleAndNormalisation)
{
  const TriangleMesh sphere = test::Icosphere(4);
  vtkSmartPointer<vtkPolyData> described = DescribedCap(sphere);
  const TriangleMesh moved{ test::RigidMotion(sphere.Vertices, 4.0), sphere.Faces, {}, {} };
  // The labels follow the faces, not the moved heights.
  vtkSmartPointer<vtkPolyData> movedDescribed = DescribedCap(sphere);
  movedDescribed->GetPoints()->DeepCopy(test::ToPolyData(moved)->GetPoints());
  vtkNew<vtkSemanticSignature> again;
  movedDescribed->GetPointData()->RemoveArray("SemanticDistance");
  again->SetInputData(movedDescribed);
  again->SetLabelSet("cap,body,tail");
  again->NormalizeBySizeOff(); // mesh units: the weight filter normalises by itself
  again->Update();
  ASSERT_EQ(again->GetErrorCode(), 0u);
  for (int mode :
    { vtkSemanticWeight::Label, vtkSemanticWeight::Point, vtkSemanticWeight::Isoline })
  {
    const std::vector<double> a = Weights(described, mode, "body", 17);
    const std::vector<double> b = Weights(again->GetOutput(), mode, "body", 17);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_FALSE(a.empty());
    double worst = 0.0;
    for (size_t q = 0; q < a.size(); ++q)
    {
      worst = std::max(worst, std::abs(a[q] - b[q]));
    }
    EXPECT_LT(worst, 1e-7) << mode;
  }
}

TEST(SemanticWeight, ErrorsLeaveNoOutput)
{
  const TriangleMesh sphere = test::Icosphere(3);
  vtkSmartPointer<vtkPolyData> described = DescribedCap(sphere);
  auto fails = [](vtkPolyData* input, int mode, const char* label, vtkIdType source)
  {
    vtkNew<vtkSemanticWeight> weight;
    weight->SetInputData(input);
    weight->SetMode(mode);
    weight->SetLabelName(label);
    weight->SetSourceVertex(source);
    weight->Update();
    return weight->GetErrorCode() != 0 && weight->GetOutput()->GetNumberOfPoints() == 0;
  };
  EXPECT_TRUE(fails(test::ToPolyData(sphere), vtkSemanticWeight::Point, nullptr, 0));
  EXPECT_TRUE(fails(described, vtkSemanticWeight::Label, nullptr, 0));
  EXPECT_TRUE(fails(described, vtkSemanticWeight::Label, "wing", 0));
  EXPECT_TRUE(fails(described, vtkSemanticWeight::Label, "tail", 0)); // absent: NaN distances
  EXPECT_TRUE(fails(described, vtkSemanticWeight::Point, nullptr, described->GetNumberOfPoints()));
  EXPECT_FALSE(fails(described, vtkSemanticWeight::Label, "cap", 0));
}

TEST(WeightedEdit, ExtrusionMovesAlongTheNormalsByTheWeight)
{
  const TriangleMesh sphere = test::Icosphere(4);
  const double size = std::sqrt(FaceAreas(sphere.Vertices, sphere.Faces).sum());
  vtkSmartPointer<vtkPolyData> input =
    Weighted(sphere, [](const double* x) { return x[2] > 0.0 ? 1.0 : 0.25; });
  vtkSmartPointer<vtkPolyData> out = Edited(input, vtkWeightedEdit::Extrude);
  ASSERT_NE(out, nullptr);
  vtkDataArray* displacement = out->GetPointData()->GetArray("SimilarityDisplacement");
  ASSERT_NE(displacement, nullptr);
  for (vtkIdType q = 0; q < out->GetNumberOfPoints(); ++q)
  {
    const double* x = input->GetPoint(q);
    const double expected = 0.02 * size * (x[2] > 0.0 ? 1.0 : 0.25);
    const double r = std::hypot(out->GetPoint(q)[0], out->GetPoint(q)[1], out->GetPoint(q)[2]);
    EXPECT_NEAR(r, 1.0 + expected, 1e-3 * expected) << q; // outwards, radial on the sphere
  }
  // The input is not changed; the same edit of a rigidly moved copy moves by the same lengths.
  EXPECT_EQ(input->GetPoint(0)[0], sphere.Vertices(0, 0));
  const TriangleMesh moved{ test::RigidMotion(sphere.Vertices, 1.0), sphere.Faces, {}, {} };
  vtkSmartPointer<vtkPolyData> movedOut =
    Edited(Weighted(moved, [](const double*) { return 0.5; }), vtkWeightedEdit::Extrude);
  ASSERT_NE(movedOut, nullptr);
  vtkDataArray* movedDisplacement = movedOut->GetPointData()->GetArray("SimilarityDisplacement");
  for (vtkIdType q = 0; q < out->GetNumberOfPoints(); ++q)
  {
    double t[3];
    movedDisplacement->GetTuple(q, t);
    EXPECT_NEAR(std::hypot(t[0], t[1], t[2]), 0.01 * size, 1e-9) << q;
  }
}

TEST(WeightedEdit, SmoothingShrinksOnlyWhereWeightedAndIgnoresThreads)
{
  const TriangleMesh sphere = test::Icosphere(4);
  vtkSmartPointer<vtkPolyData> input =
    Weighted(sphere, [](const double* x) { return x[2] > 0.2 ? 1.0 : 0.0; });
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  vtkSmartPointer<vtkPolyData> one = Edited(input, vtkWeightedEdit::Smooth);
  omp_set_num_threads(2);
  vtkSmartPointer<vtkPolyData> two = Edited(input, vtkWeightedEdit::Smooth);
  omp_set_num_threads(threads);
  ASSERT_NE(one, nullptr);
  ASSERT_NE(two, nullptr);
  int shrunk = 0;
  for (vtkIdType q = 0; q < input->GetNumberOfPoints(); ++q)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(one->GetPoint(q)[c], two->GetPoint(q)[c]) << q;
    }
    const double* x = input->GetPoint(q);
    const double* y = one->GetPoint(q);
    const double r = std::hypot(y[0], y[1], y[2]);
    if (x[2] > 0.2)
    {
      EXPECT_LT(r, 1.0) << q; // umbrella smoothing pulls a convex surface inwards
      shrunk += r < 1.0 - 1e-4;
    }
    else
    {
      EXPECT_EQ(x[0], y[0]) << q;
      EXPECT_EQ(x[1], y[1]) << q;
      EXPECT_EQ(x[2], y[2]) << q;
    }
  }
  EXPECT_GT(shrunk, 100);

  // A rough plane gets flatter where weighted.
  TriangleMesh grid = test::TriangularGrid(2.0, 0.05);
  for (Eigen::Index v = 0; v < grid.Vertices.rows(); ++v)
  {
    grid.Vertices(v, 2) = 0.01 * ((v * 7919) % 13 - 6) / 6.0;
  }
  vtkSmartPointer<vtkPolyData> rough = Weighted(grid, [](const double*) { return 1.0; });
  vtkSmartPointer<vtkPolyData> flat = Edited(rough, vtkWeightedEdit::Smooth);
  ASSERT_NE(flat, nullptr);
  double before = 0.0;
  double after = 0.0;
  for (vtkIdType q = 0; q < rough->GetNumberOfPoints(); ++q)
  {
    before += std::abs(rough->GetPoint(q)[2]);
    after += std::abs(flat->GetPoint(q)[2]);
  }
  EXPECT_LT(after, 0.2 * before);
}

TEST(WeightedEdit, NoiseIsBoundedNormalAndDeterministic)
{
  const TriangleMesh sphere = test::Icosphere(4);
  const double size = std::sqrt(FaceAreas(sphere.Vertices, sphere.Faces).sum());
  vtkSmartPointer<vtkPolyData> input =
    Weighted(sphere, [](const double* x) { return x[0] > 0.0 ? 1.0 : 0.0; });
  vtkSmartPointer<vtkPolyData> a = Edited(input, vtkWeightedEdit::Noise);
  vtkSmartPointer<vtkPolyData> b = Edited(input, vtkWeightedEdit::Noise);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  vtkDataArray* displacement = a->GetPointData()->GetArray("SimilarityDisplacement");
  double largest = 0.0;
  for (vtkIdType q = 0; q < input->GetNumberOfPoints(); ++q)
  {
    const double* x = input->GetPoint(q);
    double t[3];
    displacement->GetTuple(q, t);
    const double length = std::hypot(t[0], t[1], t[2]);
    largest = std::max(largest, length);
    EXPECT_LE(length, 0.005 * size * 1.5) << q; // Perlin noise stays within about [−1, 1]
    if (x[0] <= 0.0)
    {
      EXPECT_EQ(length, 0.0) << q;
    }
    else if (length > 0.0) // along the (radial) normal
    {
      const double r = std::hypot(x[0], x[1], x[2]);
      const double along = (t[0] * x[0] + t[1] * x[1] + t[2] * x[2]) / r;
      EXPECT_NEAR(std::abs(along), length, 1e-3 * length) << q;
    }
    EXPECT_EQ(a->GetPoint(q)[0], b->GetPoint(q)[0]) << q;
  }
  EXPECT_GT(largest, 0.1 * 0.005 * size);
}

TEST(WeightedEdit, ErrorsLeaveNoOutput)
{
  const TriangleMesh sphere = test::Icosphere(2);
  auto fails = [](vtkPolyData* input)
  {
    vtkNew<vtkWeightedEdit> edit;
    edit->SetInputData(input);
    edit->Update();
    return edit->GetErrorCode() != 0 && edit->GetOutput()->GetNumberOfPoints() == 0;
  };
  EXPECT_TRUE(fails(test::ToPolyData(sphere))); // no weight
  vtkSmartPointer<vtkPolyData> twoComponents = test::ToPolyData(sphere);
  vtkNew<vtkDoubleArray> wide;
  wide->SetName("SemanticWeight");
  wide->SetNumberOfComponents(2);
  wide->SetNumberOfTuples(twoComponents->GetNumberOfPoints());
  wide->Fill(1.0);
  twoComponents->GetPointData()->AddArray(wide);
  EXPECT_TRUE(fails(twoComponents));
  vtkNew<vtkPolyData> empty;
  EXPECT_TRUE(fails(empty));
  vtkSmartPointer<vtkPolyData> pointsOnly = Weighted(sphere, [](const double*) { return 1.0; });
  pointsOnly->SetPolys(nullptr);
  EXPECT_TRUE(fails(pointsOnly));
}
