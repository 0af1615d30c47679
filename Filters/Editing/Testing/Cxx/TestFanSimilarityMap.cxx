// SPDX-License-Identifier: GPL-3.0-or-later
// vtkFanSimilarityMap: a fingertip finds the other fingertips first; α, smoothing and errors.
#include "selfsimTestMeshes.h"
#include "vtkFanSimilarityMap.h"
#include "vtkGeodesicFans.h"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <limits>
#include <vector>

namespace
{
/// Per part: its vertex farthest from the body's centre (the tip).
std::vector<vtkIdType> Tips(vtkPolyData* mesh, const std::vector<int>& part, int parts)
{
  double centre[3] = { 0, 0, 0 };
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      centre[d] += mesh->GetPoint(v)[d] / mesh->GetNumberOfPoints();
    }
  }
  std::vector<vtkIdType> tip(static_cast<size_t>(parts), -1);
  std::vector<double> far(static_cast<size_t>(parts), -1.0);
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    const int p = part[static_cast<size_t>(v)];
    const double* x = mesh->GetPoint(v);
    const double d = std::hypot(x[0] - centre[0], x[1] - centre[1], x[2] - centre[2]);
    if (p < parts && d > far[static_cast<size_t>(p)])
    {
      far[static_cast<size_t>(p)] = d;
      tip[static_cast<size_t>(p)] = v;
    }
  }
  return tip;
}

double Distance(vtkPolyData* mesh, vtkIdType a, vtkIdType b)
{
  double x[3], y[3]; // GetPoint(id) alone would return one buffer for both
  mesh->GetPoint(a, x);
  mesh->GetPoint(b, y);
  return std::hypot(x[0] - y[0], x[1] - y[1], x[2] - y[2]);
}
} // namespace

TEST(FanSimilarityMap, FingertipFindsTheOtherFingertips)
{
  static const selfsim::test::Creature creature = selfsim::test::MakeCreature();
  vtkNew<vtkGeodesicFans> fans;
  fans->SetInputData(creature.Mesh);
  fans->SetExtent(0.04);
  vtkNew<vtkFanSimilarityMap> map;
  map->SetInputConnection(fans->GetOutputPort());
  const std::vector<vtkIdType> tips = Tips(creature.Mesh, creature.Part, 5);
  map->SetSourceVertex(tips[1]);
  map->Update();
  ASSERT_EQ(map->GetErrorCode(), 0u);
  vtkPolyData* out = map->GetOutput();
  vtkDataArray* distance = out->GetPointData()->GetArray("FanDistance");
  ASSERT_NE(distance, nullptr);
  EXPECT_EQ(distance->GetComponent(tips[1], 0), 0.0);
  // Near each tip (within the fan's extent): the best vertex there; elsewhere: the best of all.
  const double extent = out->GetFieldData()->GetArray("FanExtent")->GetComponent(0, 0);
  std::vector<double> bestNearTip(5, std::numeric_limits<double>::infinity());
  double bestElsewhere = std::numeric_limits<double>::infinity();
  for (vtkIdType q = 0; q < out->GetNumberOfPoints(); ++q)
  {
    int near = -1;
    for (int f = 1; f <= 4; ++f)
    {
      if (Distance(out, q, tips[static_cast<size_t>(f)]) < extent)
      {
        near = f;
      }
    }
    const double d = distance->GetComponent(q, 0);
    if (near > 0)
    {
      bestNearTip[static_cast<size_t>(near)] = std::min(bestNearTip[static_cast<size_t>(near)], d);
    }
    else
    {
      bestElsewhere = std::min(bestElsewhere, d);
    }
  }
  for (int f = 2; f <= 4; ++f)
  {
    EXPECT_LT(bestNearTip[static_cast<size_t>(f)], bestElsewhere) << "finger " << f;
  }
  std::printf("fingertip: best D near the other tips %.4g %.4g %.4g, elsewhere %.4g\n",
    bestNearTip[2], bestNearTip[3], bestNearTip[4], bestElsewhere);

  // α: automatic from SimilarFraction; similarity 1 at the source, in [0, 1] everywhere.
  vtkDataArray* similarity = out->GetPointData()->GetArray("FanSimilarity");
  ASSERT_NE(similarity, nullptr);
  EXPECT_EQ(similarity->GetComponent(tips[1], 0), 1.0);
  EXPECT_GE(similarity->GetRange()[0], 0.0);
  EXPECT_LE(similarity->GetRange()[1], 1.0);
  const double alpha = out->GetFieldData()->GetArray("FanAlpha")->GetComponent(0, 0);
  EXPECT_GT(alpha, 0.0);
  vtkIdType similar = 0;
  for (vtkIdType q = 0; q < out->GetNumberOfPoints(); ++q)
  {
    similar += distance->GetComponent(q, 0) < alpha;
  }
  EXPECT_NEAR(static_cast<double>(similar) / out->GetNumberOfPoints(), 0.05, 0.01);
  // Quantised spokes: the other fingertips still come first.
  map->SetNumberOfCodewords(1024);
  map->Update();
  ASSERT_EQ(map->GetErrorCode(), 0u);
  {
    vtkDataArray* quantised = map->GetOutput()->GetPointData()->GetArray("FanDistance");
    std::vector<double> nearTip(5, std::numeric_limits<double>::infinity());
    double elsewhere = std::numeric_limits<double>::infinity();
    for (vtkIdType q = 0; q < out->GetNumberOfPoints(); ++q)
    {
      int near = -1;
      for (int f = 1; f <= 4; ++f)
      {
        near = Distance(out, q, tips[static_cast<size_t>(f)]) < extent ? f : near;
      }
      double& best = near > 0 ? nearTip[static_cast<size_t>(near)] : elsewhere;
      best = std::min(best, quantised->GetComponent(q, 0));
    }
    for (int f = 2; f <= 4; ++f)
    {
      EXPECT_LT(nearTip[static_cast<size_t>(f)], elsewhere) << "finger " << f;
    }
  }
  map->SetNumberOfCodewords(0);
  map->Update();
  out = map->GetOutput();
  distance = out->GetPointData()->GetArray("FanDistance");
  // An explicit α is used as given; smoothing keeps the values in [0, 1].
  map->SetAlpha(2.0 * alpha);
  map->Update();
  std::vector<double> unsmoothed;
  vtkDataArray* plain = map->GetOutput()->GetPointData()->GetArray("FanSimilarity");
  for (vtkIdType q = 0; q < plain->GetNumberOfTuples(); ++q)
  {
    unsmoothed.push_back(plain->GetComponent(q, 0));
  }
  map->SetSmoothingIterations(3);
  map->Update();
  EXPECT_EQ(map->GetOutput()->GetFieldData()->GetArray("FanAlpha")->GetComponent(0, 0), 2 * alpha);
  vtkDataArray* smoothed = map->GetOutput()->GetPointData()->GetArray("FanSimilarity");
  EXPECT_EQ(smoothed->GetComponent(tips[1], 0), 1.0); // the source stays itself
  double changed = 0.0;
  for (vtkIdType q = 0; q < smoothed->GetNumberOfTuples(); ++q)
  {
    changed = std::max(
      changed, std::abs(smoothed->GetComponent(q, 0) - unsmoothed[static_cast<size_t>(q)]));
  }
  EXPECT_GT(changed, 0.01); // the smoothing did something
}

TEST(FanSimilarityMap, Errors)
{
  vtkSmartPointer<vtkPolyData> plane =
    selfsim::test::ToPolyData(selfsim::test::TriangularGrid(1.0, 0.1));
  vtkNew<vtkFanSimilarityMap> map;
  map->SetInputData(plane); // no fans
  map->Update();
  EXPECT_NE(map->GetErrorCode(), 0u);
  EXPECT_EQ(map->GetOutput()->GetNumberOfPoints(), 0);
  vtkNew<vtkGeodesicFans> fans;
  fans->SetInputData(plane);
  map->SetInputConnection(fans->GetOutputPort());
  map->SetSourceVertex(plane->GetNumberOfPoints());
  map->Update();
  EXPECT_NE(map->GetErrorCode(), 0u);
  map->SetSourceVertex(3);
  map->Update();
  EXPECT_EQ(map->GetErrorCode(), 0u);
}
