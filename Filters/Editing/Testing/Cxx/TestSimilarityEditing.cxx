// SPDX-License-Identifier: GPL-3.0-or-later
// Similarity-based editing: paint, deform and filter every similar place at once (analytic
// cases on a plane and a warped cylinder, rigid invariance, errors).
#include "selfsimTestMeshes.h"
#include "vtkFanSimilarityMap.h"
#include "vtkGeodesicFans.h"
#include "vtkSimilarityDeform.h"
#include "vtkSimilarityFilter.h"
#include "vtkSimilarityPaint.h"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

namespace
{
/// A cylinder of 24 around and 30 rings whose ring spacing grows with the height, so that every
/// ring differs from the others while all vertices of one ring are alike.
selfsim::TriangleMesh WarpedCylinder()
{
  selfsim::TriangleMesh mesh = selfsim::test::Cylinder(24, 30, 1.0, 3.0, false);
  for (Eigen::Index v = 0; v < mesh.Vertices.rows(); ++v)
  {
    const double z = mesh.Vertices(v, 2);
    mesh.Vertices(v, 2) = z + 0.15 * z * z;
  }
  return mesh;
}

/// A surface of revolution whose radius 1 + 0.25 sin(1.3 z) changes with the height: the
/// vertices of one ring are alike, rings at other heights are not (fans see the surface, not its
/// triangulation: on a plain cylinder every ring looks the same).
selfsim::TriangleMesh Vase()
{
  selfsim::TriangleMesh mesh = selfsim::test::Cylinder(24, 30, 1.0, 3.0, false);
  for (Eigen::Index v = 0; v < mesh.Vertices.rows(); ++v)
  {
    const double scale = 1.0 + 0.25 * std::sin(1.3 * mesh.Vertices(v, 2));
    mesh.Vertices(v, 0) *= scale;
    mesh.Vertices(v, 1) *= scale;
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> WithSimilarity(
  const selfsim::TriangleMesh& mesh, const std::function<double(const double*)>& similarity)
{
  vtkSmartPointer<vtkPolyData> polydata = selfsim::test::ToPolyData(mesh);
  vtkNew<vtkDoubleArray> array;
  array->SetName("FanSimilarity");
  array->SetNumberOfTuples(polydata->GetNumberOfPoints());
  for (vtkIdType v = 0; v < polydata->GetNumberOfPoints(); ++v)
  {
    array->SetValue(v, similarity(polydata->GetPoint(v)));
  }
  polydata->GetPointData()->AddArray(array);
  return polydata;
}

/// The vertex of mesh nearest to (x, y, z).
vtkIdType Nearest(vtkPolyData* mesh, double x, double y, double z)
{
  vtkIdType best = 0;
  double bestDistance = 1e300;
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    double p[3];
    mesh->GetPoint(v, p);
    const double d = std::hypot(p[0] - x, p[1] - y, p[2] - z);
    if (d < bestDistance)
    {
      bestDistance = d;
      best = v;
    }
  }
  return best;
}
} // namespace

TEST(SimilarityPaint, BlendsBySimilarity)
{
  vtkSmartPointer<vtkPolyData> plane = WithSimilarity(selfsim::test::TriangularGrid(2.0, 0.1),
    [](const double* x) { return std::clamp(x[0] + 0.5, 0.0, 1.0); });
  vtkNew<vtkSimilarityPaint> paint;
  paint->SetInputData(plane);
  paint->SetPaintColour(1.0, 0.0, 0.0);
  paint->SetBaseColour(0.0, 0.0, 1.0);
  paint->Update();
  ASSERT_EQ(paint->GetErrorCode(), 0u);
  auto* colours =
    vtkUnsignedCharArray::SafeDownCast(paint->GetOutput()->GetPointData()->GetArray("Colour"));
  ASSERT_NE(colours, nullptr);
  vtkDataArray* s = plane->GetPointData()->GetArray("FanSimilarity");
  for (vtkIdType v = 0; v < plane->GetNumberOfPoints(); ++v)
  {
    const double a = s->GetComponent(v, 0);
    EXPECT_NEAR(colours->GetComponent(v, 0), 255 * a, 0.5001) << v;
    EXPECT_EQ(colours->GetComponent(v, 1), 0.0);
    EXPECT_NEAR(colours->GetComponent(v, 2), 255 * (1 - a), 0.5001) << v;
  }
  // Over an existing float colour array (0–1), inverted, at half opacity.
  vtkNew<vtkFloatArray> grey;
  grey->SetName("Colour");
  grey->SetNumberOfComponents(3);
  grey->SetNumberOfTuples(plane->GetNumberOfPoints());
  grey->Fill(0.5);
  plane->GetPointData()->AddArray(grey);
  paint->InvertSimilarityOn();
  paint->SetOpacity(0.5);
  paint->Update();
  colours =
    vtkUnsignedCharArray::SafeDownCast(paint->GetOutput()->GetPointData()->GetArray("Colour"));
  for (vtkIdType v = 0; v < plane->GetNumberOfPoints(); ++v)
  {
    const double a = 0.5 * (1.0 - s->GetComponent(v, 0));
    EXPECT_NEAR(colours->GetComponent(v, 0), 255 * ((1 - a) * 0.5 + a), 0.5001) << v;
    EXPECT_NEAR(colours->GetComponent(v, 1), 255 * (1 - a) * 0.5, 0.5001) << v;
  }
  // The input is not changed.
  EXPECT_EQ(plane->GetPointData()->GetArray("Colour"), grey.Get());
  // Errors: no similarity array; colours of two components.
  paint->SetSimilarityArrayName("NoSuchArray");
  paint->Update();
  EXPECT_NE(paint->GetErrorCode(), 0u);
  paint->SetSimilarityArrayName("FanSimilarity");
  grey->SetNumberOfComponents(2);
  grey->SetNumberOfTuples(plane->GetNumberOfPoints());
  paint->Update();
  EXPECT_NE(paint->GetErrorCode(), 0u);
}

TEST(SimilarityDeform, BumpCopiedAlongTheSimilarRing)
{
  // Fans on the vase: the vertices of the source's ring are alike (rotational symmetry) and
  // every other ring differs; a normal push at the source pushes that whole ring.
  const selfsim::TriangleMesh vase = Vase();
  vtkSmartPointer<vtkPolyData> mesh = selfsim::test::ToPolyData(vase);
  vtkNew<vtkGeodesicFans> fans;
  fans->SetInputData(mesh);
  fans->SetExtent(0.05);
  vtkNew<vtkFanSimilarityMap> map;
  map->SetInputConnection(fans->GetOutputPort());
  // The ring at z = 1.2, where the profile is nearly vertical (its slope is 0 at z = π/2.6);
  // not at the seam (i = 0), whose faces are listed last and so whose polar base differs.
  const vtkIdType source = 12 * 24 + 5;
  map->SetSourceVertex(source);
  map->Update();
  ASSERT_EQ(map->GetErrorCode(), 0u);
  // The ring's other vertices (but the seam's) against every other ring: far apart.
  vtkDataArray* distance = map->GetOutput()->GetPointData()->GetArray("FanDistance");
  const double ringHeight = mesh->GetPoint(source)[2];
  auto inRing = [&](vtkIdType v)
  { return std::abs(mesh->GetPoint(v)[2] - ringHeight) < 1e-9 && v % 24 != 0; };
  double sameRing = 0.0, otherRings = 1e300;
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    const double d = distance->GetComponent(v, 0);
    if (inRing(v))
    {
      sameRing = std::max(sameRing, d);
    }
    else if (std::abs(mesh->GetPoint(v)[2] - ringHeight) > 1e-9)
    {
      otherRings = std::min(otherRings, d);
    }
  }
  std::printf(
    "vase: D within the ring at most %.3g, to other rings at least %.3g\n", sameRing, otherRings);
  EXPECT_LT(sameRing, 1e-3 * otherRings);
  map->SetAlpha(std::sqrt(std::max(sameRing, 1e-30) * otherRings));
  map->Update();
  vtkDataArray* similarity = map->GetOutput()->GetPointData()->GetArray("FanSimilarity");
  int ring = 0;
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    if (inRing(v))
    {
      EXPECT_GT(similarity->GetComponent(v, 0), 0.95) << v;
      ++ring;
    }
    else if (std::abs(mesh->GetPoint(v)[2] - ringHeight) > 1e-9)
    {
      EXPECT_EQ(similarity->GetComponent(v, 0), 0.0) << v;
    }
  }
  EXPECT_EQ(ring, 23);
  vtkNew<vtkSimilarityDeform> deform;
  deform->SetInputConnection(map->GetOutputPort());
  const double h = 0.2;
  const double sourceAngle = 2 * M_PI * 5 / 24; // its outward normal, nearly horizontal
  deform->SetDisplacement(h * std::cos(sourceAngle), h * std::sin(sourceAngle), 0.0);
  deform->Update();
  ASSERT_EQ(deform->GetErrorCode(), 0u);
  vtkPolyData* out = deform->GetOutput();
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    double before[3], after[3];
    mesh->GetPoint(v, before);
    out->GetPoint(v, after);
    const double s = similarity->GetComponent(v, 0);
    EXPECT_NEAR(std::hypot(after[0], after[1]), std::hypot(before[0], before[1]) + s * h, 1e-3 * h)
      << v;
    EXPECT_NEAR(after[2], before[2], 0.01 * h) << v;
  }
  EXPECT_NE(out->GetPointData()->GetArray("SimilarityDisplacement"), nullptr);
  double sourceAfter[3], sourceBefore[3];
  out->GetPoint(source, sourceAfter);
  mesh->GetPoint(source, sourceBefore);
  EXPECT_GT(
    std::hypot(sourceAfter[0], sourceAfter[1]) - std::hypot(sourceBefore[0], sourceBefore[1]),
    0.99 * h); // the output moved, not the input

  // Along the matched frames: a push along the ring's tangent at the source turns with each
  // similar vertex (its matched direction is the source's direction turned with the ring).
  deform->NormalOnlyOff();
  deform->SetDisplacement(-h * std::sin(sourceAngle), h * std::cos(sourceAngle), 0.0);
  deform->Update();
  ASSERT_EQ(deform->GetErrorCode(), 0u);
  vtkDataArray* moved = deform->GetOutput()->GetPointData()->GetArray("SimilarityDisplacement");
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    const double s = similarity->GetComponent(v, 0);
    if (s == 0.0)
    {
      continue;
    }
    double x[3];
    mesh->GetPoint(v, x);
    const double angle = std::atan2(x[1], x[0]);
    // The source's tangent turned about the axis from the source to the vertex.
    EXPECT_NEAR(moved->GetComponent(v, 0), -s * h * std::sin(angle), 2e-3 * h) << v;
    EXPECT_NEAR(moved->GetComponent(v, 1), s * h * std::cos(angle), 2e-3 * h) << v;
    EXPECT_NEAR(moved->GetComponent(v, 2), 0.0, 2e-3 * h) << v;
  }
}

TEST(SimilarityDeform, RigidMotionMovesTheResult)
{
  const selfsim::TriangleMesh cylinder = WarpedCylinder();
  selfsim::TriangleMesh moved = cylinder;
  moved.Vertices = selfsim::test::RigidMotion(cylinder.Vertices);
  // The motion's linear part, from the images of the origin and the unit vectors.
  Eigen::MatrixXd probe = Eigen::MatrixXd::Zero(4, 3);
  probe.bottomRows(3) = Eigen::Matrix3d::Identity();
  const Eigen::MatrixXd images = selfsim::test::RigidMotion(probe);
  Eigen::Matrix3d rotation;
  for (int c = 0; c < 3; ++c)
  {
    rotation.col(c) = (images.row(1 + c) - images.row(0)).transpose();
  }
  const Eigen::Vector3d delta(0.1, 0.05, -0.02);
  Eigen::MatrixXd results[2];
  for (int copy = 0; copy < 2; ++copy)
  {
    vtkSmartPointer<vtkPolyData> mesh = selfsim::test::ToPolyData(copy ? moved : cylinder);
    vtkNew<vtkGeodesicFans> fans;
    fans->SetInputData(mesh);
    fans->SetExtent(0.05);
    vtkNew<vtkFanSimilarityMap> map;
    map->SetInputConnection(fans->GetOutputPort());
    map->SetSourceVertex(40);
    vtkNew<vtkSimilarityDeform> deform;
    deform->SetInputConnection(map->GetOutputPort());
    deform->NormalOnlyOff();
    const Eigen::Vector3d d = copy ? Eigen::Vector3d(rotation * delta) : delta;
    deform->SetDisplacement(d.data());
    deform->Update();
    ASSERT_EQ(deform->GetErrorCode(), 0u);
    vtkDataArray* displacement =
      deform->GetOutput()->GetPointData()->GetArray("SimilarityDisplacement");
    results[copy].resize(displacement->GetNumberOfTuples(), 3);
    for (vtkIdType v = 0; v < displacement->GetNumberOfTuples(); ++v)
    {
      for (int c = 0; c < 3; ++c)
      {
        results[copy](v, c) = displacement->GetComponent(v, c);
      }
    }
  }
  const Eigen::MatrixXd turned = results[0] * rotation.transpose();
  EXPECT_LT((turned - results[1]).cwiseAbs().maxCoeff(), 1e-6 * delta.norm());
  EXPECT_GT(results[0].rowwise().norm().maxCoeff(), 0.5 * delta.norm());
}

TEST(SimilarityFilter, SmoothsAndSharpensWhereSimilar)
{
  // On a plane, a smoothing kernel of symmetric fans leaves inner vertices where they are.
  vtkSmartPointer<vtkPolyData> plane =
    WithSimilarity(selfsim::test::TriangularGrid(2.0, 0.05), [](const double*) { return 1.0; });
  vtkNew<vtkSimilarityFilter> filter;
  filter->SetInputData(plane);
  filter->SetExtent(0.05);
  filter->Update();
  ASSERT_EQ(filter->GetErrorCode(), 0u);
  vtkDataArray* moved = filter->GetOutput()->GetPointData()->GetArray("SimilarityDisplacement");
  for (vtkIdType v = 0; v < plane->GetNumberOfPoints(); ++v)
  {
    double x[3];
    plane->GetPoint(v, x);
    EXPECT_NEAR(moved->GetComponent(v, 2), 0.0, 1e-12);
    if (std::abs(x[0]) < 0.8 && std::abs(x[1]) < 0.8)
    {
      EXPECT_LT(std::hypot(moved->GetComponent(v, 0), moved->GetComponent(v, 1)), 1e-9) << v;
    }
  }
  // On the cylinder, where similar (the upper half): smoothing pulls towards the axis,
  // sharpening pushes away; the lower half does not move.
  vtkSmartPointer<vtkPolyData> cylinder =
    WithSimilarity(WarpedCylinder(), [](const double* x) { return x[2] > 2.0 ? 1.0 : 0.0; });
  filter->SetInputData(cylinder);
  for (const double strength : { 0.5, -0.5 })
  {
    filter->SetStrength(strength);
    filter->Update();
    ASSERT_EQ(filter->GetErrorCode(), 0u);
    vtkPolyData* out = filter->GetOutput();
    for (vtkIdType v = 0; v < cylinder->GetNumberOfPoints(); ++v)
    {
      double before[3], after[3];
      cylinder->GetPoint(v, before);
      out->GetPoint(v, after);
      const double change = std::hypot(after[0], after[1]) - std::hypot(before[0], before[1]);
      if (before[2] <= 2.0)
      {
        EXPECT_EQ(change, 0.0) << v;
      }
      else if (before[2] > 2.5 && before[2] < 3.8)
      {
        EXPECT_LT(strength * change, 0.0) << v; // inward when smoothing, outward when sharpening
      }
    }
  }
  // Errors: no similarity.
  filter->SetSimilarityArrayName("NoSuchArray");
  filter->Update();
  EXPECT_NE(filter->GetErrorCode(), 0u);
}

TEST(SimilarityDeform, Errors)
{
  vtkSmartPointer<vtkPolyData> plane =
    WithSimilarity(selfsim::test::TriangularGrid(1.0, 0.1), [](const double*) { return 1.0; });
  vtkNew<vtkSimilarityDeform> deform;
  deform->SetInputData(plane);
  deform->Update(); // no source vertex
  EXPECT_NE(deform->GetErrorCode(), 0u);
  EXPECT_EQ(deform->GetOutput()->GetNumberOfPoints(), 0);
  deform->SetSourceVertex(3);
  deform->Update(); // normal only: fine without fans
  EXPECT_EQ(deform->GetErrorCode(), 0u);
  deform->NormalOnlyOff();
  deform->Update(); // the matched frames need the fans
  EXPECT_NE(deform->GetErrorCode(), 0u);
  deform->NormalOnlyOn();
  deform->SetSimilarityArrayName("NoSuchArray");
  deform->Update();
  EXPECT_NE(deform->GetErrorCode(), 0u);
}
