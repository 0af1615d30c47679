// SPDX-License-Identifier: GPL-3.0-or-later
// Curvatures (sphere, cylinder, torus; boundaries against vtkCurvatures), intersecting-sphere
// rings (circles on a plane and a sphere, partial rings), vtkRingDescriptors (catalogue,
// arrays, rigid-motion invariance) and the error paths.
#include "selfsimCurvature.h"
#include "selfsimMeshOperators.h"
#include "selfsimRingDescriptors.h"
#include "selfsimRings.h"
#include "selfsimTestMeshes.h"
#include "vtkRingDescriptors.h"

#include <vtkCurvatures.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <cstdio>
#include <sstream>

namespace
{
selfsim::Curvatures CurvaturesOf(const selfsim::TriangleMesh& mesh)
{
  return selfsim::EstimateCurvatures(
    mesh.Vertices, mesh.Faces, selfsim::VertexNormals(mesh.Vertices, mesh.Faces));
}
} // namespace

// Unit sphere (10242 vertices): H = 1, K = 1 within 2% everywhere.
TEST(Curvature, Sphere)
{
  const selfsim::TriangleMesh mesh = selfsim::test::Icosphere(5, 2.0);
  const selfsim::Curvatures c = CurvaturesOf(mesh);
  double worstH = 0.0, worstK = 0.0;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    worstH = std::max(worstH, std::abs(c.Mean[v] - 0.5) / 0.5);
    worstK = std::max(worstK, std::abs(c.Gaussian[v] - 0.25) / 0.25);
    EXPECT_NEAR(selfsim::ShapeIndex(c.Maximum[v], c.Minimum[v]), 1.0, 0.05);
  }
  std::printf("sphere: worst relative error H %.4f, K %.4f\n", worstH, worstK);
  EXPECT_LT(worstH, 0.02);
  EXPECT_LT(worstK, 0.02);
}

// Open cylinder R = 1 (about 10k vertices): H = 1/2, K = 0 away from the rims; at the rims
// the quadric fit stays close while vtkCurvatures' Gaussian (angle defect) does not.
TEST(Curvature, CylinderAndBoundary)
{
  const selfsim::TriangleMesh mesh = selfsim::test::Cylinder(100, 100, 1.0, 6.0);
  const selfsim::Curvatures c = CurvaturesOf(mesh);
  vtkNew<vtkCurvatures> vtk;
  vtk->SetInputData(selfsim::test::ToPolyData(mesh));
  vtk->SetCurvatureTypeToGaussian();
  vtk->Update();
  vtkDataArray* vtkGauss = vtk->GetOutput()->GetPointData()->GetArray("Gauss_Curvature");
  vtkNew<vtkCurvatures> vtkMeanFilter;
  vtkMeanFilter->SetInputData(selfsim::test::ToPolyData(mesh));
  vtkMeanFilter->SetCurvatureTypeToMean();
  vtkMeanFilter->Update();
  vtkDataArray* vtkMean = vtkMeanFilter->GetOutput()->GetPointData()->GetArray("Mean_Curvature");
  double worstH = 0.0, worstK = 0.0, rimH = 0.0, rimK = 0.0, vtkRimH = 0.0, vtkRimK = 0.0;
  int rim = 0;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    const double z = mesh.Vertices(v, 2);
    if (z < 1e-9 || z > 6.0 - 1e-9)
    {
      ++rim;
      rimH += std::abs(c.Mean[v] - 0.5);
      rimK += std::abs(c.Gaussian[v]);
      vtkRimH += std::abs(std::abs(vtkMean->GetComponent(v, 0)) - 0.5);
      vtkRimK += std::abs(vtkGauss->GetComponent(v, 0));
    }
    else if (z > 0.5 && z < 5.5)
    {
      worstH = std::max(worstH, std::abs(c.Mean[v] - 0.5) / 0.5);
      worstK = std::max(worstK, std::abs(c.Gaussian[v]) / 0.25); // relative to H²
    }
  }
  std::printf("cylinder: interior worst H %.4f, |K|/H² %.4f; rims (mean abs error) ours H "
              "%.4f K %.4f, vtkCurvatures H %.4f K %.4f\n",
    worstH, worstK, rimH / rim, rimK / rim, vtkRimH / rim, vtkRimK / rim);
  EXPECT_LT(worstH, 0.02);
  EXPECT_LT(worstK, 0.02);
  EXPECT_LT(rimH / rim, vtkRimH / rim);
  EXPECT_LT(rimK / rim, vtkRimK / rim);
}

// Torus R = 2, r = 0.7 (about 10k vertices): K = cos φ / (r(R + r cos φ)),
// H = (R + 2r cos φ) / (2r(R + r cos φ)), within 2% of their largest magnitude.
TEST(Curvature, Torus)
{
  const double R = 2.0, r = 0.7;
  const selfsim::TriangleMesh mesh = selfsim::test::Torus(160, 64, R, r);
  const selfsim::Curvatures c = CurvaturesOf(mesh);
  double worstH = 0.0, worstK = 0.0;
  const double maxK = 1.0 / (r * (R - r)), maxH = (R - 2 * r) / (2 * r * (R - r));
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    const Eigen::RowVector3d x = mesh.Vertices.row(v);
    const double rho = std::hypot(x[0], x[1]);
    const double cosPhi = (rho - R) / r;
    const double K = cosPhi / (r * (R + r * cosPhi));
    const double H = (R + 2 * r * cosPhi) / (2 * r * (R + r * cosPhi));
    worstH = std::max(worstH, std::abs(c.Mean[v] - H) / std::max(std::abs(maxH), 1.0 / r));
    worstK = std::max(worstK, std::abs(c.Gaussian[v] - K) / maxK);
  }
  std::printf("torus: worst error H %.4f, K %.4f (relative to the largest)\n", worstH, worstK);
  EXPECT_LT(worstH, 0.02);
  EXPECT_LT(worstK, 0.02);
}

TEST(Curvature, ShapeIndexAndCurvedness)
{
  EXPECT_DOUBLE_EQ(selfsim::ShapeIndex(1.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(selfsim::ShapeIndex(-1.0, -1.0), -1.0);
  EXPECT_NEAR(selfsim::ShapeIndex(1.0, -1.0), 0.0, 1e-15);
  EXPECT_NEAR(selfsim::ShapeIndex(1.0, 0.0), 0.5, 1e-15); // a cylinder
  EXPECT_NEAR(selfsim::ShapeIndex(0.0, 1.0), 0.5, 1e-15); // order does not matter
  EXPECT_NEAR(selfsim::Curvedness(1.0, 1.0, 1e-9), 0.0, 1e-15);
  EXPECT_NEAR(selfsim::Curvedness(std::exp(1.0), std::exp(1.0), 1e-9), 2.0 / M_PI, 1e-15);
  EXPECT_NEAR(selfsim::Curvedness(0.0, 0.0, 1e-3), 2.0 / M_PI * std::log(1e-3), 1e-15);
}

// On a plane every ring is a circle: length 2πρ within 1%, area πρ², one closed loop, evenly
// sampled; near the border the ring is partial.
TEST(Rings, PlaneCircles)
{
  const selfsim::TriangleMesh mesh = selfsim::test::TriangularGrid(2.0, 0.01);
  const selfsim::SurfaceRings sampler(mesh.Vertices, mesh.Faces);
  selfsim::SurfaceRings::Scratch scratch = sampler.MakeScratch();
  // The vertex nearest the centre.
  int center = 0;
  (mesh.Vertices.rowwise().squaredNorm()).minCoeff(&center);
  const double spacing = 0.05, step = 2 * M_PI * spacing / 20;
  std::vector<selfsim::Ring> rings;
  sampler.Compute(center, 5, spacing, step, scratch, rings);
  ASSERT_EQ(rings.size(), 5u);
  for (int k = 0; k < 5; ++k)
  {
    const selfsim::Ring& ring = rings[static_cast<size_t>(k)];
    const double rho = (k + 1) * spacing;
    EXPECT_NEAR(ring.Length / (2 * M_PI * rho), 1.0, 0.01) << k;
    EXPECT_NEAR(ring.Area / (M_PI * rho * rho), 1.0, 0.01) << k;
    EXPECT_FALSE(ring.Partial);
    ASSERT_EQ(ring.LoopStart.size(), 2u);
    EXPECT_TRUE(ring.LoopClosed[0]);
    EXPECT_EQ(static_cast<int>(ring.Samples.size()), 20 * (k + 1));
    for (const selfsim::RingSample& s : ring.Samples)
    {
      EXPECT_NEAR((s.Point - mesh.Vertices.row(center).transpose()).norm(), rho, 0.005 * rho);
      // The barycentric coordinates reproduce the point.
      Eigen::Vector3d x = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c)
      {
        x += s.Barycentric[c] * mesh.Vertices.row(mesh.Faces(s.Face, c)).transpose();
      }
      EXPECT_NEAR((x - s.Point).norm(), 0.0, 1e-12);
    }
  }
  // A vertex 0.12 from the border: rings of radius > 0.12 are cut open.
  int edge = 0;
  (mesh.Vertices.rowwise() - Eigen::RowVector3d(mesh.Vertices.col(0).minCoeff() + 0.12, 0, 0))
    .rowwise()
    .squaredNorm()
    .minCoeff(&edge);
  sampler.Compute(edge, 5, spacing, step, scratch, rings);
  EXPECT_FALSE(rings[0].Partial);
  EXPECT_FALSE(rings[1].Partial);
  EXPECT_TRUE(rings[2].Partial);
  EXPECT_FALSE(rings[2].LoopClosed[0]);
  EXPECT_LT(rings[2].Length, 2 * M_PI * 0.15 * 0.99);
}

// A sphere of radius 1: ring radius ρ is a circle of radius ρ√(1 − ρ²/4); on a thin cylinder a
// large sphere cuts two loops.
TEST(Rings, SphereAndTwoLoops)
{
  const selfsim::TriangleMesh sphere = selfsim::test::Icosphere(5);
  const selfsim::SurfaceRings sampler(sphere.Vertices, sphere.Faces);
  selfsim::SurfaceRings::Scratch scratch = sampler.MakeScratch();
  std::vector<selfsim::Ring> rings;
  sampler.Compute(7, 3, 0.2, 0.01, scratch, rings);
  for (int k = 0; k < 3; ++k)
  {
    const double rho = 0.2 * (k + 1);
    const double circle = 2 * M_PI * rho * std::sqrt(1 - rho * rho / 4);
    EXPECT_NEAR(rings[static_cast<size_t>(k)].Length / circle, 1.0, 0.01) << k;
    EXPECT_NEAR(rings[static_cast<size_t>(k)].Area / (M_PI * rho * rho), 1.0, 0.01)
      << k; // cap area
  }
  const selfsim::TriangleMesh tube = selfsim::test::Cylinder(60, 200, 0.2, 10.0);
  const selfsim::SurfaceRings tubeSampler(tube.Vertices, tube.Faces);
  selfsim::SurfaceRings::Scratch tubeScratch = tubeSampler.MakeScratch();
  const int middle = 100 * 60;
  tubeSampler.Compute(middle, 2, 0.5, 0.05, tubeScratch, rings);
  for (const selfsim::Ring& ring : rings)
  {
    ASSERT_EQ(ring.LoopStart.size(), 3u); // two closed loops, one each side
    EXPECT_TRUE(ring.LoopClosed[0] && ring.LoopClosed[1]);
    EXPECT_GT(ring.Length, 2 * 2 * M_PI * 0.2); // each at least the tube's circumference
    EXPECT_FALSE(ring.Partial);
  }
  // A sphere bigger than a small closed mesh holds it: empty rings.
  const selfsim::TriangleMesh small = selfsim::test::Icosphere(2, 0.1);
  const selfsim::SurfaceRings smallSampler(small.Vertices, small.Faces);
  selfsim::SurfaceRings::Scratch smallScratch = smallSampler.MakeScratch();
  smallSampler.Compute(0, 2, 0.3, 0.05, smallScratch, rings);
  EXPECT_TRUE(rings[0].Empty());
  EXPECT_NEAR(rings[0].Area, selfsim::FaceAreas(small.Vertices, small.Faces).sum(), 1e-12);
}

// Geodesic disks and exponential maps: exact on a flat mesh (circles of length 2πρ, area πρ²,
// samples at distance ρ), and on the unit sphere the geodesic circle of radius ρ: length
// 2π·sin ρ, cap area 2π(1 − cos ρ). Near the plane's border the rings are partial.
TEST(Rings, GeodesicAndExponentialMap)
{
  const selfsim::TriangleMesh plane = selfsim::test::TriangularGrid(2.0, 0.01);
  int center = 0;
  (plane.Vertices.rowwise().squaredNorm()).minCoeff(&center);
  const selfsim::TriangleMesh sphere = selfsim::test::Icosphere(5);
  for (selfsim::RingSampler kind :
    { selfsim::RingSampler::Geodesic, selfsim::RingSampler::ExponentialMap })
  {
    const char* name = kind == selfsim::RingSampler::Geodesic ? "geodesic" : "exponential map";
    const selfsim::SurfaceRings sampler(plane.Vertices, plane.Faces, kind);
    EXPECT_EQ(sampler.Sampler(), kind);
    selfsim::SurfaceRings::Scratch scratch = sampler.MakeScratch();
    const double spacing = 0.05, step = 2 * M_PI * spacing / 20;
    std::vector<selfsim::Ring> rings;
    sampler.Compute(center, 5, spacing, step, scratch, rings);
    for (int k = 0; k < 5; ++k)
    {
      const selfsim::Ring& ring = rings[static_cast<size_t>(k)];
      const double rho = (k + 1) * spacing;
      EXPECT_NEAR(ring.Length / (2 * M_PI * rho), 1.0, 0.01) << name << k;
      EXPECT_NEAR(ring.Area / (M_PI * rho * rho), 1.0, 0.01) << name << k;
      ASSERT_EQ(ring.LoopStart.size(), 2u) << name;
      EXPECT_TRUE(ring.LoopClosed[0]);
      EXPECT_FALSE(ring.Partial);
      for (const selfsim::RingSample& s : ring.Samples)
      {
        EXPECT_NEAR((s.Point - plane.Vertices.row(center).transpose()).norm(), rho, 0.005 * rho)
          << name;
      }
    }
    std::vector<std::pair<int, double>> near;
    sampler.Neighbourhood(center, 0.1, scratch, near);
    ASSERT_GT(near.size(), 50u);
    for (const auto& [vertex, distance] : near)
    {
      EXPECT_LT(distance, 0.1);
      EXPECT_NEAR(distance, (plane.Vertices.row(vertex) - plane.Vertices.row(center)).norm(), 1e-9)
        << name;
    }
    int border = 0;
    (plane.Vertices.rowwise() - Eigen::RowVector3d(plane.Vertices.col(0).minCoeff() + 0.12, 0, 0))
      .rowwise()
      .squaredNorm()
      .minCoeff(&border);
    sampler.Compute(border, 5, spacing, step, scratch, rings);
    EXPECT_FALSE(rings[1].Partial) << name;
    EXPECT_TRUE(rings[2].Partial) << name;

    const selfsim::SurfaceRings round(sphere.Vertices, sphere.Faces, kind);
    selfsim::SurfaceRings::Scratch roundScratch = round.MakeScratch();
    round.Compute(7, 3, 0.3, 0.01, roundScratch, rings);
    for (int k = 0; k < 3; ++k)
    {
      const double rho = 0.3 * (k + 1);
      const selfsim::Ring& ring = rings[static_cast<size_t>(k)];
      EXPECT_NEAR(ring.Length / (2 * M_PI * std::sin(rho)), 1.0, 0.01) << name << k;
      EXPECT_NEAR(ring.Area / (2 * M_PI * (1 - std::cos(rho))), 1.0, 0.01) << name << k;
    }
  }
}

namespace
{
vtkSmartPointer<vtkPolyData> Describe(vtkPolyData* mesh, const char* descriptors,
  double spacing = 0.0, int sampler = vtkRingDescriptors::SphereSampler)
{
  vtkNew<vtkRingDescriptors> filter;
  filter->SetRingSampler(sampler);
  filter->SetInputData(mesh);
  filter->SetDescriptors(descriptors);
  filter->SetRingSpacing(spacing);
  filter->Update();
  EXPECT_EQ(filter->GetErrorCode(), 0u);
  vtkSmartPointer<vtkPolyData> out = filter->GetOutput();
  return out;
}
} // namespace

// On a sphere of radius 2 (ring spacing 0.2): ND's first angle is the angle between the normals at
// chord ρ, 2·asin(ρ/4), the second the angle between consecutive samples' normals (positive), DP is
// 0 (rings are planar circles), LEN is 2π√(1 − ρ²/16), Mean is 1/2 on every ring.
TEST(RingDescriptors, SphereValues)
{
  vtkSmartPointer<vtkPolyData> sphere = selfsim::test::ToPolyData(selfsim::test::Icosphere(5, 2.0));
  vtkSmartPointer<vtkPolyData> out =
    Describe(sphere, "ND-AVG,DP-MAX,LEN,Mean-AVG,SI-VERT,MOV", 0.2);
  // Smoothing shrinks the sphere: every vertex moves, more after five rings' iterations than
  // after one.
  vtkDataArray* mov = out->GetPointData()->GetArray("MOV");
  ASSERT_NE(mov, nullptr);
  for (vtkIdType v = 0; v < mov->GetNumberOfTuples(); ++v)
  {
    EXPECT_GT(mov->GetComponent(v, 0), 0.0);
    EXPECT_GT(mov->GetComponent(v, 4), mov->GetComponent(v, 0)) << v;
  }
  vtkDataArray* nd = out->GetPointData()->GetArray("ND_AVG");
  vtkDataArray* dp = out->GetPointData()->GetArray("DP_MAX");
  vtkDataArray* len = out->GetPointData()->GetArray("LEN");
  vtkDataArray* mean = out->GetPointData()->GetArray("Mean_AVG");
  vtkDataArray* si = out->GetPointData()->GetArray("SI_VERT");
  ASSERT_TRUE(nd && dp && len && mean && si);
  ASSERT_EQ(nd->GetNumberOfComponents(), 10);
  EXPECT_STREQ(nd->GetComponentName(0), "ND1_R1_Avg");
  EXPECT_STREQ(nd->GetComponentName(1), "ND2_R1_Avg");
  EXPECT_STREQ(len->GetComponentName(4), "R5");
  for (vtkIdType v = 0; v < out->GetNumberOfPoints(); v += 97)
  {
    for (int k = 0; k < 5; ++k)
    {
      const double rho = 0.2 * (k + 1), angle = 2 * std::asin(rho / 4);
      EXPECT_NEAR(nd->GetComponent(v, 2 * k), angle, 0.02 * angle);
      EXPECT_GT(nd->GetComponent(v, 2 * k + 1), 0.0);
      EXPECT_NEAR(dp->GetComponent(v, k), 0.0, 2e-3 * rho); // samples lie on chords
      const double length = 2 * M_PI * std::sqrt(1 - rho * rho / 16);
      EXPECT_NEAR(len->GetComponent(v, k), length, 0.01 * length);
      EXPECT_NEAR(mean->GetComponent(v, k), 0.5, 0.01);
    }
    EXPECT_NEAR(si->GetComponent(v, 0), 1.0, 0.05);
  }
  EXPECT_EQ(out->GetFieldData()->GetArray("PartialRings")->GetComponent(0, 0), 0.0);
  EXPECT_NEAR(out->GetFieldData()->GetArray("RingSpacing")->GetComponent(0, 0), 0.2, 0.0);
}

// FIT and ANCE: at the apex of the paraboloid z = −(x² + y²)/4 a quadratic (and a cubic) fits
// exactly, so every ring gives H = 1/2, K = 1/4. On a sphere of radius 2 (spacing 0.2) the
// quartic term biases a quadratic fit over a wide ring (ρ = 1: +13% in H), and samples on the
// flat faces lie inside the sphere (ρ = 0.2: +3.5%): the two small rings are within 5%, all within
// 15%. SAL of a constant field is 0. Geodesic and exponential-map rings on the sphere: LEN =
// 2π·sin(ρ/2)·2/ρ (geodesic radius ρ) and ND's first angle ρ/2.
TEST(RingDescriptors, FitsSaliencyAndSamplers)
{
  selfsim::TriangleMesh bowl = selfsim::test::TriangularGrid(0.8, 0.01);
  for (Eigen::Index v = 0; v < bowl.Vertices.rows(); ++v)
  {
    bowl.Vertices(v, 2) = -bowl.Vertices.row(v).head<2>().squaredNorm() / 4;
  }
  int apex = 0;
  bowl.Vertices.rowwise().squaredNorm().minCoeff(&apex);
  vtkSmartPointer<vtkPolyData> bowlOut =
    Describe(selfsim::test::ToPolyData(bowl), "FIT,ANCE", 0.06);
  for (const char* name : { "FIT", "ANCE" })
  {
    vtkDataArray* a = bowlOut->GetPointData()->GetArray(name);
    ASSERT_NE(a, nullptr);
    for (int k = 0; k < 5; ++k)
    {
      EXPECT_NEAR(a->GetComponent(apex, 2 * k), 0.5, 0.005) << name << k;
      EXPECT_NEAR(a->GetComponent(apex, 2 * k + 1), 0.25, 0.005) << name << k;
    }
  }
  vtkSmartPointer<vtkPolyData> sphere = selfsim::test::ToPolyData(selfsim::test::Icosphere(5, 2.0));
  vtkSmartPointer<vtkPolyData> out = Describe(sphere, "FIT,ANCE", 0.2);
  vtkSmartPointer<vtkPolyData> salOut = Describe(sphere, "Mean-SAL", 0.05);
  vtkDataArray* fit = out->GetPointData()->GetArray("FIT");
  vtkDataArray* ance = out->GetPointData()->GetArray("ANCE");
  vtkDataArray* sal = salOut->GetPointData()->GetArray("Mean_SAL");
  ASSERT_TRUE(fit && ance && sal);
  ASSERT_EQ(fit->GetNumberOfComponents(), 10);
  EXPECT_STREQ(fit->GetComponentName(0), "R1_Mean");
  EXPECT_STREQ(ance->GetComponentName(9), "R5_Gauss");
  EXPECT_STREQ(sal->GetComponentName(2), "R3_Saliency");
  for (vtkIdType v = 0; v < out->GetNumberOfPoints(); v += 101)
  {
    for (int k = 0; k < 5; ++k)
    {
      const double tolerance = k < 2 ? 0.05 : 0.15;
      for (vtkDataArray* a : { fit, ance })
      {
        EXPECT_NEAR(a->GetComponent(v, 2 * k), 0.5, tolerance * 0.5) << v << " " << k;
        EXPECT_NEAR(a->GetComponent(v, 2 * k + 1), 0.25, 2 * tolerance * 0.25) << v << " " << k;
      }
      EXPECT_NEAR(sal->GetComponent(v, k), 0.0, 0.005);
    }
  }
  for (int sampler :
    { vtkRingDescriptors::GeodesicSampler, vtkRingDescriptors::ExponentialMapSampler })
  {
    vtkSmartPointer<vtkPolyData> rings = Describe(sphere, "LEN,ND-AVG", 0.12, sampler);
    vtkDataArray* len = rings->GetPointData()->GetArray("LEN");
    vtkDataArray* nd = rings->GetPointData()->GetArray("ND_AVG");
    for (vtkIdType v = 0; v < rings->GetNumberOfPoints(); v += 97)
    {
      for (int k = 1; k < 5; ++k) // ρ ≥ 0.24, three edge lengths (ρ = 0.12: 1.5% short)
      {
        const double rho = 0.12 * (k + 1);
        const double length = 2 * M_PI * std::sin(rho / 2) * 2 / rho;
        EXPECT_NEAR(len->GetComponent(v, k), length, 0.01 * length) << sampler << " " << k;
        EXPECT_NEAR(nd->GetComponent(v, 2 * k), rho / 2, 0.02 * rho / 2); // normals turn by ρ/2
      }
    }
  }
}

// Saliency marks where the curvature changes: on a plane with a smooth bump it is largest
// around the bump and 0 far away.
TEST(RingDescriptors, SaliencyOfABump)
{
  selfsim::TriangleMesh plane = selfsim::test::TriangularGrid(2.0, 0.02);
  for (Eigen::Index v = 0; v < plane.Vertices.rows(); ++v)
  {
    const double r2 = plane.Vertices.row(v).head<2>().squaredNorm();
    plane.Vertices(v, 2) = 0.1 * std::exp(-r2 / (2 * 0.1 * 0.1));
  }
  vtkSmartPointer<vtkPolyData> out = Describe(selfsim::test::ToPolyData(plane), "Mean-SAL", 0.03);
  vtkDataArray* sal = out->GetPointData()->GetArray("Mean_SAL");
  double nearMax = 0.0, farMax = 0.0;
  for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
  {
    const double r = Eigen::Vector2d(plane.Vertices(v, 0), plane.Vertices(v, 1)).norm();
    if (r < 0.3)
    {
      nearMax = std::max(nearMax, sal->GetComponent(v, 0));
    }
    else if (r > 0.7 && r < 0.8)
    {
      farMax = std::max(farMax, sal->GetComponent(v, 0));
    }
  }
  EXPECT_GT(nearMax, 1.0);
  EXPECT_LT(farMax, 0.01 * nearMax);
}

// The same mesh rotated and moved: the same descriptors (for a given spacing), and the same
// default spacing (B in the principal axes; checked on a mesh whose axes are distinct).
TEST(RingDescriptors, RigidMotionInvariance)
{
  // Jittered: on the regular torus distances tie exactly, and rounding decides the order in which
  // fast marching and the exponential map accept vertices (a discretisation-sized change).
  selfsim::TriangleMesh torus = selfsim::test::Torus(80, 32, 2.0, 0.7);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.005, 0.005);
  for (Eigen::Index v = 0; v < torus.Vertices.rows(); ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      torus.Vertices(v, c) += jitter(random);
    }
  }
  vtkSmartPointer<vtkPolyData> mesh = selfsim::test::ToPolyData(torus);
  const char* names =
    "ND-HIST,Mean-DIST,Gauss-MMA,SI-AS,CI-MIN,DP-HIST,LEN,AREA,MOV,FIT,ANCE,Mean-SAL";
  vtkNew<vtkTransform> motion;
  motion->Translate(1, -2, 3);
  motion->RotateWXYZ(33, 1, 2, 2);
  auto moved = [&](vtkPolyData* input)
  {
    vtkNew<vtkTransformPolyDataFilter> filter;
    filter->SetTransform(motion);
    filter->SetInputData(input);
    filter->Update();
    vtkSmartPointer<vtkPolyData> out = filter->GetOutput();
    return out;
  };
  for (int sampler : { vtkRingDescriptors::SphereSampler, vtkRingDescriptors::GeodesicSampler,
         vtkRingDescriptors::ExponentialMapSampler })
  {
    vtkSmartPointer<vtkPolyData> reference = Describe(mesh, names, 0.12, sampler);
    vtkSmartPointer<vtkPolyData> out = Describe(moved(mesh), names, 0.12, sampler);
    for (const char* array : { "ND_HIST", "Mean_DIST", "Gauss_MMA", "SI_AS", "CI_MIN", "DP_HIST",
           "LEN", "AREA", "MOV", "FIT", "ANCE", "Mean_SAL" })
    {
      vtkDataArray* a = reference->GetPointData()->GetArray(array);
      vtkDataArray* b = out->GetPointData()->GetArray(array);
      ASSERT_TRUE(a && b) << array;
      ASSERT_EQ(a->GetNumberOfComponents(), b->GetNumberOfComponents());
      double worst = 0.0, scale = 0.0;
      for (vtkIdType v = 0; v < a->GetNumberOfTuples(); ++v)
      {
        for (int c = 0; c < a->GetNumberOfComponents(); ++c)
        {
          worst = std::max(worst, std::abs(a->GetComponent(v, c) - b->GetComponent(v, c)));
          scale = std::max(scale, std::abs(a->GetComponent(v, c)));
        }
      }
      EXPECT_LE(worst, 1e-6 * std::max(scale, 1.0)) << array << " sampler " << sampler;
    }
  }
  selfsim::TriangleMesh man;
  ASSERT_TRUE(selfsim::test::LoadCleanMesh(selfsim::test::DataFile("human_man.obj"), man));
  vtkSmartPointer<vtkPolyData> manPoly = selfsim::test::ToPolyData(man);
  const double spacing =
    Describe(manPoly, "LEN")->GetFieldData()->GetArray("RingSpacing")->GetComponent(0, 0);
  const double movedSpacing =
    Describe(moved(manPoly), "LEN")->GetFieldData()->GetArray("RingSpacing")->GetComponent(0, 0);
  EXPECT_NEAR(movedSpacing / spacing, 1.0, 1e-9);
}

TEST(RingDescriptors, CatalogueAndErrors)
{
  const int count = vtkRingDescriptors::GetNumberOfCatalogueEntries();
  EXPECT_EQ(count, 2 * 7 + 5 * 9 + 5);
  EXPECT_STREQ(vtkRingDescriptors::GetCatalogueEntry(0), "DP-MIN");
  EXPECT_STREQ(vtkRingDescriptors::GetCatalogueEntry(count - 1), "MOV");
  EXPECT_EQ(vtkRingDescriptors::GetCatalogueEntry(count), nullptr);
  vtkSmartPointer<vtkPolyData> mesh = selfsim::test::ToPolyData(selfsim::test::Icosphere(2));
  auto fails = [&](const char* descriptors, double spacing, int rings = 5)
  {
    vtkNew<vtkRingDescriptors> filter;
    filter->SetInputData(mesh);
    filter->SetDescriptors(descriptors);
    filter->SetRingSpacing(spacing);
    filter->SetNumberOfRings(rings);
    filter->Update();
    return filter->GetErrorCode() != 0 && filter->GetOutput()->GetNumberOfPoints() == 0;
  };
  EXPECT_TRUE(fails("ND-FOO", 0.0));   // unknown
  EXPECT_TRUE(fails("", 0.0));         // none
  EXPECT_TRUE(fails("SDF-HIST", 0.0)); // no ShapeDiameter array
  EXPECT_TRUE(fails("ND-HIST", 1.0));  // 5 rings of 1 on a unit sphere: larger than the mesh
  EXPECT_FALSE(fails("ND-HIST", 0.0));
  // Too few vertices.
  vtkSmartPointer<vtkPolyData> triangle = selfsim::test::ToPolyData(selfsim::test::Grid(1));
  vtkNew<vtkRingDescriptors> tiny;
  tiny->SetInputData(triangle);
  tiny->Update();
  EXPECT_EQ(tiny->GetErrorCode(), 0u) << "a 2×2 grid has 4 vertices and 2 triangles";
  vtkNew<vtkPolyData> empty;
  tiny->SetInputData(empty);
  tiny->Update();
  EXPECT_NE(tiny->GetErrorCode(), 0u);
  // SDF from an array.
  vtkNew<vtkDoubleArray> sdf;
  sdf->SetName("ShapeDiameter");
  sdf->SetNumberOfValues(mesh->GetNumberOfPoints());
  sdf->Fill(1.5);
  mesh->GetPointData()->AddArray(sdf);
  vtkSmartPointer<vtkPolyData> out = Describe(mesh, "SDF-HIST, SDF-VERT");
  EXPECT_NEAR(
    out->GetPointData()->GetArray("SDF_HIST")->GetRange(-1)[0], 1.5 * std::sqrt(7 * 5), 1e-9);
  EXPECT_EQ(out->GetPointData()->GetArray("SDF_VERT")->GetComponent(3, 0), 1.5);
  std::ostringstream printed;
  vtkNew<vtkRingDescriptors> filter;
  filter->Print(printed);
  for (const char* name : { "Descriptors", "NumberOfRings", "RingSpacing", "SamplesPerRing",
         "CurvatureRings", "ShapeDiameterArrayName" })
  {
    EXPECT_NE(printed.str().find(name), std::string::npos) << name;
  }
}
