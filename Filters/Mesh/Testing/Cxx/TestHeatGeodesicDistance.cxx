// SPDX-License-Identifier: GPL-3.0-or-later
// vtkHeatGeodesicDistance: output array, cache keyed on the input's MTime, errors.
#include "vtkHeatGeodesicDistance.h"
#include "vtkMeshReader.h"

#include "selfsimTestMeshes.h"

#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>

TEST(HeatGeodesicDistance, SphereAndCache)
{
  vtkSmartPointer<vtkPolyData> sphere = selfsim::test::ToPolyData(selfsim::test::Icosphere(4, 2.0));
  vtkNew<vtkHeatGeodesicDistance> filter;
  filter->SetInputData(sphere);
  filter->AddSourcePointId(0);
  filter->Update();
  vtkDataArray* distance = filter->GetOutput()->GetPointData()->GetArray("GeodesicDistance");
  ASSERT_NE(distance, nullptr);
  EXPECT_EQ(distance->GetNumberOfTuples(), sphere->GetNumberOfPoints());
  EXPECT_NEAR(distance->GetTuple1(0), 0.0, 1e-12);
  // The farthest point is near the antipode: π R.
  EXPECT_NEAR(distance->GetRange()[1], M_PI * 2.0, 0.03 * M_PI * 2.0);
  EXPECT_EQ(filter->GetNumberOfFactorizations(), 1);

  // New sources only: the factorisation is reused.
  filter->RemoveAllSourcePointIds();
  filter->AddSourcePointId(10);
  filter->AddSourcePointId(20);
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfFactorizations(), 1);
  distance = filter->GetOutput()->GetPointData()->GetArray("GeodesicDistance");
  EXPECT_NEAR(distance->GetTuple1(10), 0.0, 0.02);
  EXPECT_NEAR(distance->GetTuple1(20), 0.0, 0.02);

  // Changing the input (its MTime) or the time factor refactorises.
  sphere->GetPoints()->Modified();
  sphere->Modified();
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfFactorizations(), 2);
  filter->SetTimeFactor(2.0);
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfFactorizations(), 3);
  // The input is untouched.
  EXPECT_EQ(sphere->GetPointData()->GetArray("GeodesicDistance"), nullptr);
}

TEST(HeatGeodesicDistance, OtherComponentsAreUnreachable)
{
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(selfsim::test::DataFile("footbones.ply").c_str());
  vtkNew<vtkHeatGeodesicDistance> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->AddSourcePointId(0);
  filter->Update();
  vtkDataArray* distance = filter->GetOutput()->GetPointData()->GetArray("GeodesicDistance");
  ASSERT_NE(distance, nullptr);
  int unreachable = 0, reachable = 0;
  for (vtkIdType p = 0; p < distance->GetNumberOfTuples(); ++p)
  {
    const double d = distance->GetTuple1(p);
    unreachable += d == -1.0 ? 1 : 0;
    reachable += d >= 0.0 ? 1 : 0;
  }
  EXPECT_GT(unreachable, 1500);
  EXPECT_GT(reachable, 10);
  EXPECT_EQ(unreachable + reachable, 2154);
}

TEST(HeatGeodesicDistance, Errors)
{
  vtkSmartPointer<vtkPolyData> grid = selfsim::test::ToPolyData(selfsim::test::Grid(4));
  vtkNew<vtkHeatGeodesicDistance> filter;
  filter->SetInputData(grid);
  filter->Update(); // no sources
  EXPECT_NE(filter->GetErrorCode(), 0u);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  filter->AddSourcePointId(1000); // out of range
  filter->Update();
  EXPECT_NE(filter->GetErrorCode(), 0u);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  vtkNew<vtkPolyData> empty;
  filter->SetInputData(empty);
  filter->RemoveAllSourcePointIds();
  filter->AddSourcePointId(0);
  filter->Update();
  EXPECT_NE(filter->GetErrorCode(), 0u);
  filter->SetTimeFactor(1e6);
  EXPECT_EQ(filter->GetTimeFactor(), 100.0);
}
