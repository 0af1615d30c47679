// SPDX-License-Identifier: GPL-3.0-or-later
// Shape diameter: analytic sphere and cylinder, invariances, orientation, open meshes, threads,
// and the vtkShapeDiameterFunction filter.
#include "selfsimMeshValidation.h"
#include "selfsimRayCaster.h"
#include "selfsimShapeDiameter.h"
#include "selfsimTestMeshes.h"
#include "vtkMeshReader.h"
#include "vtkShapeDiameterFunction.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

using namespace selfsim;

namespace
{
/// What CGAL's rule gives on exact chord lengths: median/MAD filter, weighted mean.
double ExpectedRobustMean(std::vector<double> lengths, const std::vector<double>& weights)
{
  auto median = [](std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    const size_t h = v.size() / 2;
    return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
  };
  const double m = median(lengths);
  std::vector<double> deviations;
  for (double l : lengths)
  {
    deviations.push_back(std::abs(l - m));
  }
  const double mad = median(deviations);
  double total = 0.0, sum = 0.0;
  for (size_t i = 0; i < lengths.size(); ++i)
  {
    if (std::abs(lengths[i] - m) <= 1.5 * mad)
    {
      total += lengths[i] * weights[i];
      sum += weights[i];
    }
  }
  return sum > 0.0 ? total / sum : m;
}

double MaxRelativeDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
  return ((a - b).array().abs() / b.array().abs().max(1e-300)).maxCoeff();
}

TriangleMesh Ellipsoid(const TriangleMesh& sphere)
{
  TriangleMesh e = sphere;
  e.Vertices.col(0) *= 1.8;
  e.Vertices.col(2) *= 0.7;
  return e;
}
} // namespace

TEST(ShapeDiameter, SphereMatchesTwoRCosAlpha)
{
  const double R = 1.5;
  const TriangleMesh sphere = test::Icosphere(5, R);
  for (ConeSampler sampler : { ConeSampler::Biased, ConeSampler::Uniform, ConeSampler::SolidAngle })
  {
    for (bool robust : { true, false })
    {
      ShapeDiameterOptions options;
      options.Sampler = sampler;
      options.RejectOutliers = robust;
      Eigen::MatrixXd local;
      Eigen::VectorXd weights;
      ConeDirections(options, local, weights);
      // Every ray from a point of the sphere has length 2R cos α, cos α = its local z.
      std::vector<double> lengths, w;
      double plain = 0.0, weightSum = 0.0;
      for (int k = 0; k < local.rows(); ++k)
      {
        lengths.push_back(2.0 * R * local(k, 2));
        w.push_back(weights[k]);
        plain += lengths.back() * weights[k];
        weightSum += weights[k];
      }
      const double expected = robust ? ExpectedRobustMean(lengths, w) : plain / weightSum;
      const ShapeDiameterResult result =
        ShapeDiameterPerVertex(sphere.Vertices, sphere.Faces, options);
      EXPECT_EQ(result.Valid.sum(), sphere.NumberOfVertices());
      EXPECT_LT(MaxRelativeDifference(
                  result.Values, Eigen::VectorXd::Constant(sphere.NumberOfVertices(), expected)),
        0.01)
        << "sampler " << static_cast<int>(sampler) << " robust " << robust;
    }
  }
}

TEST(ShapeDiameter, CylinderGivesTwoRWithFullAzimuthalSets)
{
  // Long open cylinder; rays from the middle third; rings of 48 azimuths at 8 polar angles.
  const double R = 1.0;
  const TriangleMesh tube = test::Cylinder(256, 200, R, 40.0);
  RayCaster caster;
  ASSERT_TRUE(caster.Build(tube.Vertices, tube.Faces));
  std::vector<int> middle;
  for (int v = 0; v < tube.NumberOfVertices(); v += 97)
  {
    if (std::abs(tube.Vertices(v, 2) - 20.0) < 5.0)
    {
      middle.push_back(v);
    }
  }
  Eigen::MatrixXd origins(middle.size(), 3), axes(middle.size(), 3);
  for (size_t i = 0; i < middle.size(); ++i)
  {
    origins.row(i) = tube.Vertices.row(middle[i]);
    axes.row(i) << -tube.Vertices(middle[i], 0), -tube.Vertices(middle[i], 1), 0.0;
    axes.row(i).normalize();
  }
  for (double coneDegrees : { 30.0, 90.0, 120.0, 170.0 })
  {
    const int rings = 8, azimuths = 48;
    Eigen::MatrixXd local(rings * azimuths, 3);
    for (int r = 0; r < rings; ++r)
    {
      const double alpha = (r + 0.5) / rings * 0.5 * coneDegrees * M_PI / 180.0;
      for (int a = 0; a < azimuths; ++a)
      {
        const double beta = 2.0 * M_PI * a / azimuths;
        local.row(r * azimuths + a) << std::sin(alpha) * std::cos(beta),
          std::sin(alpha) * std::sin(beta), std::cos(alpha);
      }
    }
    const Eigen::VectorXd weights = Eigen::VectorXd::Ones(local.rows());
    const ShapeDiameterResult plain =
      ShapeDiameterAtPoints(caster, origins, axes, Eigen::MatrixXd(), local, weights, false, false);
    for (Eigen::Index i = 0; i < plain.Values.size(); ++i)
    {
      // Exactly 2R for a round cylinder; the 256-gon and a finite azimuth set cost < 0.5%.
      EXPECT_NEAR(plain.Values[i], 2.0 * R, 0.005 * 2.0 * R) << coneDegrees << "°";
    }
    const ShapeDiameterResult robust =
      ShapeDiameterAtPoints(caster, origins, axes, Eigen::MatrixXd(), local, weights, true, false);
    std::printf("cylinder, cone %5.1f°: plain mean %.4f·2R, median/MAD %.4f·2R\n", coneDegrees,
      plain.Values.mean() / (2 * R), robust.Values.mean() / (2 * R));
  }
  // The default sampler (64 rays, median/MAD): documented, not exact.
  ShapeDiameterOptions options;
  Eigen::MatrixXd local;
  Eigen::VectorXd weights;
  ConeDirections(options, local, weights);
  const ShapeDiameterResult defaults =
    ShapeDiameterAtPoints(caster, origins, axes, Eigen::MatrixXd(), local, weights, true, true);
  std::printf("cylinder, defaults (120°, 64 biased rays, median/MAD): %.4f·2R\n",
    defaults.Values.mean() / (2 * R));
  EXPECT_GT(defaults.Values.mean(), 1.5 * R);
}

TEST(ShapeDiameter, ScalesLinearlyAndIgnoresRigidMotion)
{
  const TriangleMesh mesh = Ellipsoid(test::Icosphere(4));
  const ShapeDiameterOptions options;
  const Eigen::VectorXd base = ShapeDiameterPerVertex(mesh.Vertices, mesh.Faces, options).Values;
  const Eigen::VectorXd scaled =
    ShapeDiameterPerVertex(3.0 * mesh.Vertices, mesh.Faces, options).Values;
  EXPECT_LT(MaxRelativeDifference(scaled, 3.0 * base), 1e-4);
  const Eigen::VectorXd moved =
    ShapeDiameterPerVertex(test::RigidMotion(mesh.Vertices), mesh.Faces, options).Values;
  EXPECT_LT(MaxRelativeDifference(moved, base), 1e-3);
  // Far from the origin (float geometry is kept relative to the bounding box).
  VertexMatrix far = mesh.Vertices;
  far.rowwise() += Eigen::RowVector3d(1e4, -2e4, 5e3);
  EXPECT_LT(
    MaxRelativeDifference(ShapeDiameterPerVertex(far, mesh.Faces, options).Values, base), 1e-3);
}

TEST(ShapeDiameter, InvariantToRemeshing)
{
  // The same ellipsoid from an icosphere and from a latitude–longitude sphere.
  const TriangleMesh ico = Ellipsoid(test::Icosphere(5));
  const TriangleMesh uv = Ellipsoid(test::UVSphere(160, 80));
  ASSERT_TRUE(ValidateMesh(uv.Vertices, uv.Faces).OutwardOriented);
  // Enough rays that sampling noise (the two meshes turn their ray sets differently) stays
  // well below the tolerance (measured with median/MAD: 256 rays 3.0%, 1024 rays 1.4%).
  ShapeDiameterOptions options;
  options.NumberOfRays = 1024;
  const Eigen::VectorXd a = ShapeDiameterPerVertex(ico.Vertices, ico.Faces, options).Values;
  const Eigen::VectorXd b = ShapeDiameterPerVertex(uv.Vertices, uv.Faces, options).Values;
  double worst = 0.0;
  int compared = 0;
  for (int v = 0; v < uv.NumberOfVertices(); v += 5)
  {
    Eigen::Index nearest;
    const double distance =
      (ico.Vertices.rowwise() - uv.Vertices.row(v)).rowwise().squaredNorm().minCoeff(&nearest);
    if (distance < 1e-4)
    {
      worst = std::max(worst, std::abs(b[v] - a[nearest]) / a[nearest]);
      ++compared;
    }
  }
  std::printf("remeshing: %d points compared, worst relative difference %.4f\n", compared, worst);
  EXPECT_GT(compared, 200);
  EXPECT_LT(worst, 0.03);
}

TEST(ShapeDiameter, OrientationDoesNotMatter)
{
  const TriangleMesh mesh = Ellipsoid(test::Icosphere(4));
  FaceMatrix reversed = mesh.Faces;
  reversed.col(1).swap(reversed.col(2));
  FaceMatrix scrambled = mesh.Faces;
  for (Eigen::Index f = 0; f < scrambled.rows(); f += 3)
  {
    std::swap(scrambled(f, 1), scrambled(f, 2));
  }
  const ShapeDiameterOptions options;
  const ShapeDiameterResult base = ShapeDiameterPerVertex(mesh.Vertices, mesh.Faces, options);
  const ShapeDiameterResult inward = ShapeDiameterPerVertex(mesh.Vertices, reversed, options);
  const ShapeDiameterResult mixed = ShapeDiameterPerVertex(mesh.Vertices, scrambled, options);
  EXPECT_EQ(base.Values, inward.Values);
  EXPECT_EQ(base.Values, mixed.Values);
  EXPECT_EQ(base.Valid.sum(), mesh.NumberOfVertices());
}

TEST(ShapeDiameter, OpenMeshAndMissesNeverGiveNaN)
{
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(test::DataFile("hand_lowres.obj").c_str());
  reader->Update();
  vtkNew<vtkShapeDiameterFunction> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->Update();
  vtkDataArray* values = filter->GetOutput()->GetPointData()->GetArray("ShapeDiameter");
  vtkDataArray* valid = filter->GetOutput()->GetPointData()->GetArray("ShapeDiameterValid");
  ASSERT_NE(values, nullptr);
  ASSERT_NE(valid, nullptr);
  int validCount = 0;
  for (vtkIdType p = 0; p < values->GetNumberOfTuples(); ++p)
  {
    EXPECT_TRUE(std::isfinite(values->GetTuple1(p)));
    EXPECT_GT(values->GetTuple1(p), 0.0);
    validCount += valid->GetTuple1(p) != 0.0 ? 1 : 0;
  }
  EXPECT_GT(validCount, 790);

  // A flat square (every ray misses) next to a sphere: the square takes the sphere's mean.
  TriangleMesh sphere = test::Icosphere(2);
  const TriangleMesh square = test::Grid(3);
  const int n = sphere.NumberOfVertices();
  TriangleMesh both;
  both.Vertices.resize(n + square.NumberOfVertices(), 3);
  both.Vertices << sphere.Vertices, (square.Vertices.rowwise() + Eigen::RowVector3d(5, 0, 0));
  both.Faces.resize(sphere.NumberOfFaces() + square.NumberOfFaces(), 3);
  both.Faces << sphere.Faces, (square.Faces.array() + n).matrix();
  const ShapeDiameterResult result = ShapeDiameterPerVertex(both.Vertices, both.Faces, {});
  EXPECT_EQ(result.Valid.head(n).sum(), n);
  EXPECT_EQ(result.Valid.tail(square.NumberOfVertices()).sum(), 0);
  const double sphereMean = result.Values.head(n).mean();
  for (int v = n; v < both.NumberOfVertices(); ++v)
  {
    EXPECT_NEAR(result.Values[v], sphereMean, 1e-12);
  }
}

TEST(ShapeDiameter, ThreadCountDoesNotMatter)
{
  const TriangleMesh mesh = Ellipsoid(test::Icosphere(4));
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const ShapeDiameterResult one = ShapeDiameterPerVertex(mesh.Vertices, mesh.Faces, {});
  const ShapeDiameterResult oneFace = ShapeDiameterPerFace(mesh.Vertices, mesh.Faces, {});
  omp_set_num_threads(2);
  const ShapeDiameterResult two = ShapeDiameterPerVertex(mesh.Vertices, mesh.Faces, {});
  const ShapeDiameterResult twoFace = ShapeDiameterPerFace(mesh.Vertices, mesh.Faces, {});
  omp_set_num_threads(threads);
  EXPECT_EQ(one.Values, two.Values);
  EXPECT_EQ(oneFace.Values, twoFace.Values);
}

TEST(ShapeDiameter, PerFaceOnSphere)
{
  const double R = 2.0;
  const TriangleMesh sphere = test::Icosphere(4, R);
  ShapeDiameterOptions options;
  options.RejectOutliers = false;
  Eigen::MatrixXd local;
  Eigen::VectorXd weights;
  ConeDirections(options, local, weights);
  const double expected = 2.0 * R * local.col(2).mean();
  const ShapeDiameterResult result = ShapeDiameterPerFace(sphere.Vertices, sphere.Faces, options);
  ASSERT_EQ(result.Values.size(), sphere.NumberOfFaces());
  // Centroids sit inside the sphere by about the sagitta; 2% covers it at this resolution.
  EXPECT_NEAR(result.Values.mean(), expected, 0.02 * expected);
}

TEST(ShapeDiameterFunction, FilterArraysPresetsAndCells)
{
  vtkSmartPointer<vtkPolyData> input = test::ToPolyData(Ellipsoid(test::Icosphere(3)));
  vtkNew<vtkShapeDiameterFunction> filter;
  filter->SetInputData(input);
  filter->ComputeNormalizedValuesOn();
  filter->Update();
  vtkPolyData* output = filter->GetOutput();
  vtkDataArray* normalized = output->GetPointData()->GetArray("ShapeDiameterNormalized");
  vtkDataArray* logarithmic = output->GetPointData()->GetArray("ShapeDiameterLog");
  ASSERT_NE(normalized, nullptr);
  ASSERT_NE(logarithmic, nullptr);
  EXPECT_DOUBLE_EQ(normalized->GetRange()[0], 0.0);
  EXPECT_DOUBLE_EQ(normalized->GetRange()[1], 1.0);
  EXPECT_DOUBLE_EQ(logarithmic->GetRange()[1], 1.0);
  EXPECT_EQ(filter->GetNumberOfRaysCast(), 64 * input->GetNumberOfPoints());
  EXPECT_EQ(input->GetPointData()->GetArray("ShapeDiameter"), nullptr); // input untouched

  filter->SetSampleLocationToCells();
  filter->Update();
  vtkDataArray* cells = filter->GetOutput()->GetCellData()->GetArray("ShapeDiameter");
  ASSERT_NE(cells, nullptr);
  EXPECT_EQ(cells->GetNumberOfTuples(), input->GetNumberOfCells());

  filter->SetPresetToPaper();
  EXPECT_EQ(filter->GetNumberOfRays(), 1000);
  EXPECT_EQ(filter->GetConeAngle(), 180.0);
  EXPECT_EQ(filter->GetSampler(), vtkShapeDiameterFunction::SolidAngleSampler);
  EXPECT_FALSE(filter->GetRejectOutliers());
  EXPECT_EQ(filter->GetNormalWeighting(), vtkShapeDiameterFunction::AreaWeighted);
  filter->SetSampleLocationToPoints();
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfRaysCast(), 1000 * input->GetNumberOfPoints());
  filter->SetConeAngle(500.0);
  EXPECT_EQ(filter->GetConeAngle(), 180.0);
  std::ostringstream printed;
  filter->Print(printed);
  for (const char* name :
    { "SampleLocation", "ConeAngle", "NumberOfRays", "Sampler", "RejectOutliers", "UseWeights",
      "NormalWeighting", "RelativeRayOffset", "ComputeNormalizedValues" })
  {
    EXPECT_NE(printed.str().find(name), std::string::npos) << name;
  }

  // Inward-oriented input: the same values.
  vtkSmartPointer<vtkPolyData> inward = test::ToPolyData(Ellipsoid(test::Icosphere(3)));
  inward->ReverseCell(0); // scramble one face too
  for (vtkIdType c = 1; c < inward->GetNumberOfCells(); ++c)
  {
    inward->ReverseCell(c);
  }
  vtkNew<vtkShapeDiameterFunction> a, b;
  a->SetInputData(input);
  b->SetInputData(inward);
  a->Update();
  b->Update();
  vtkDataArray* va = a->GetOutput()->GetPointData()->GetArray("ShapeDiameter");
  vtkDataArray* vb = b->GetOutput()->GetPointData()->GetArray("ShapeDiameter");
  for (vtkIdType p = 0; p < va->GetNumberOfTuples(); ++p)
  {
    // Reversed corners give the same normals up to roundoff, hence the tolerance.
    EXPECT_NEAR(va->GetTuple1(p), vb->GetTuple1(p), 1e-6 * va->GetTuple1(p));
  }
}

TEST(ShapeDiameterFunction, Errors)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkShapeDiameterFunction> filter;
  filter->SetInputData(empty);
  filter->Update();
  EXPECT_NE(filter->GetErrorCode(), 0u);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}
