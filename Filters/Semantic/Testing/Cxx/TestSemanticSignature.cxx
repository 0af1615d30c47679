// SPDX-License-Identifier: GPL-3.0-or-later
// The semantic descriptor (SelfSim::Semantic): label samples (counts, determinism), heat-method
// distances against great circles on a sphere, labels files and their errors, the filter's
// arrays, invariance under rigid motion and scale, its errors, the metric from a point and the
// correspondence between two descriptions.
#include "selfsimError.h"
#include "selfsimExactGeodesics.h"
#include "selfsimHeatGeodesics.h"
#include "selfsimMeshOperators.h"
#include "selfsimSemanticDescriptor.h"
#include "selfsimTestMeshes.h"
#include "vtkSemanticLabelReader.h"
#include "vtkSemanticSignature.h"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace selfsim;

namespace
{
/// Faces of the northern hemisphere (centroid z > 0) label 0, the southern label 1.
std::vector<int> Hemispheres(const TriangleMesh& mesh)
{
  std::vector<int> labels(static_cast<size_t>(mesh.NumberOfFaces()));
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    double z = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      z += mesh.Vertices(mesh.Faces(f, c), 2);
    }
    labels[static_cast<size_t>(f)] = z > 0.0 ? 0 : 1;
  }
  return labels;
}

/// A polydata of mesh with the cell labels and their names.
vtkSmartPointer<vtkPolyData> Labelled(
  const TriangleMesh& mesh, const std::vector<int>& labels, const std::vector<std::string>& names)
{
  vtkSmartPointer<vtkPolyData> polydata = test::ToPolyData(mesh);
  vtkNew<vtkIntArray> array;
  array->SetName("SemanticLabel");
  for (int label : labels)
  {
    array->InsertNextValue(label);
  }
  polydata->GetCellData()->AddArray(array);
  vtkNew<vtkStringArray> nameArray;
  nameArray->SetName("SemanticLabelNames");
  for (const std::string& name : names)
  {
    nameArray->InsertNextValue(name);
  }
  polydata->GetFieldData()->AddArray(nameArray);
  return polydata;
}
} // namespace

TEST(SemanticDescriptor, SampleCountsAndDeterminism)
{
  EXPECT_EQ(SemanticSampleCount(0.0, 1.0), 0);
  EXPECT_EQ(SemanticSampleCount(1.0, 1.0), 110);
  EXPECT_EQ(SemanticSampleCount(0.25, 1.0), 35);
  const TriangleMesh sphere = test::Icosphere(4);
  std::vector<int> labels = Hemispheres(sphere);
  const auto samples = SampleLabels(sphere.Vertices, sphere.Faces, labels, 3, 7);
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_TRUE(samples[2].empty()); // a label with no face
  const Eigen::VectorXd area = FaceAreas(sphere.Vertices, sphere.Faces);
  double north = 0.0;
  for (size_t f = 0; f < labels.size(); ++f)
  {
    north += labels[f] == 0 ? area[static_cast<Eigen::Index>(f)] : 0.0;
  }
  EXPECT_EQ(static_cast<int>(samples[0].size()), SemanticSampleCount(north, area.sum()));
  EXPECT_NEAR(static_cast<double>(samples[0].size() + samples[1].size()), 120.0, 1.0);
  for (size_t l = 0; l < 2; ++l)
  {
    for (const SurfacePoint& point : samples[l])
    {
      EXPECT_EQ(labels[static_cast<size_t>(point.Face)], static_cast<int>(l));
      EXPECT_EQ(CheckSurfacePoint(sphere.Faces, point), "");
    }
  }
  // The same seed, the same samples; another seed, others; a label split off another leaves
  // the untouched label's samples as they were.
  const auto again = SampleLabels(sphere.Vertices, sphere.Faces, labels, 3, 7);
  const auto other = SampleLabels(sphere.Vertices, sphere.Faces, labels, 3, 8);
  ASSERT_EQ(again[0].size(), samples[0].size());
  int moved = 0;
  for (size_t i = 0; i < samples[0].size(); ++i)
  {
    EXPECT_EQ(again[0][i].Face, samples[0][i].Face);
    EXPECT_EQ(again[0][i].Barycentric, samples[0][i].Barycentric);
    moved += other[0][i].Face != samples[0][i].Face;
  }
  EXPECT_GT(moved, static_cast<int>(samples[0].size()) / 2);
  // Split label 0 (sampled first): label 1's samples must not move, which a single random stream
  // shared by the labels would not give.
  for (size_t f = 0; f < labels.size(); ++f)
  {
    if (labels[f] == 0 && sphere.Vertices(sphere.Faces(static_cast<Eigen::Index>(f), 0), 0) > 0.5)
    {
      labels[f] = 2;
    }
  }
  const auto split = SampleLabels(sphere.Vertices, sphere.Faces, labels, 3, 7);
  ASSERT_FALSE(split[2].empty());
  ASSERT_EQ(split[1].size(), samples[1].size());
  for (size_t i = 0; i < samples[1].size(); ++i)
  {
    EXPECT_EQ(split[1][i].Face, samples[1][i].Face);
    EXPECT_EQ(split[1][i].Barycentric, samples[1][i].Barycentric);
  }
  // Bad labelings.
  labels[0] = 3;
  EXPECT_THROW(SampleLabels(sphere.Vertices, sphere.Faces, labels, 3, 7), Error);
  labels.pop_back();
  EXPECT_THROW(SampleLabels(sphere.Vertices, sphere.Faces, labels, 3, 7), Error);
}

TEST(SemanticDescriptor, ExactDistancesOnAPlane)
{
  // A flat square, left and right halves: inside the square's inner part (convex, well away
  // from the grid's staggered boundary), the exact distance to a label's samples is the
  // Euclidean distance to the nearest one.
  const TriangleMesh plane = test::TriangularGrid(2.0, 0.1);
  std::vector<int> labels(static_cast<size_t>(plane.NumberOfFaces()));
  for (int f = 0; f < plane.NumberOfFaces(); ++f)
  {
    labels[static_cast<size_t>(f)] = plane.Vertices(plane.Faces(f, 0), 0) +
        plane.Vertices(plane.Faces(f, 1), 0) + plane.Vertices(plane.Faces(f, 2), 0) >
      0.0;
  }
  const auto samples = SampleLabels(plane.Vertices, plane.Faces, labels, 2, 3);
  const Eigen::MatrixXd exact = ExactSemanticDistances(plane.Vertices, plane.Faces, samples);
  HeatGeodesicSolver solver;
  ASSERT_TRUE(solver.Precompute(plane.Vertices, plane.Faces));
  const Eigen::MatrixXd heat =
    HeatSemanticDistances(solver, plane.Faces, samples, plane.NumberOfVertices());
  double worst = 0.0, heatSum = 0.0;
  int compared = 0;
  for (int v = 0; v < plane.NumberOfVertices(); ++v)
  {
    for (int l = 0; l < 2; ++l)
    {
      double nearest = 1e300;
      Eigen::Vector3d at = Eigen::Vector3d::Zero();
      const Eigen::Vector3d x = plane.Vertices.row(v).transpose();
      for (const SurfacePoint& point : samples[static_cast<size_t>(l)])
      {
        const Eigen::Vector3d s = SurfacePosition(plane.Vertices, plane.Faces, point);
        if ((s - x).norm() < nearest)
        {
          nearest = (s - x).norm();
          at = s;
        }
      }
      if (x.head<2>().cwiseAbs().maxCoeff() > 0.8 || at.head<2>().cwiseAbs().maxCoeff() > 0.8)
      {
        continue;
      }
      ++compared;
      worst = std::max(worst, std::abs(exact(v, l) - nearest));
      heatSum += std::abs(heat(v, l) - nearest);
    }
  }
  EXPECT_GT(compared, plane.NumberOfVertices() / 2);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(heatSum / compared, 0.15); // measured 0.123: the heat method's smoothing at t = h²
  std::printf(
    "plane: exact max error %.2g, heat mean error %.4f (side 2)\n", worst, heatSum / compared);
}

TEST(SemanticDescriptor, DistancesFollowGreatCircles)
{
  // The unit sphere, two hemispheres: d_ℓ(v) against the great-circle distance from v to the
  // nearest of ℓ's samples (projected onto the sphere), at two resolutions. Exact polyhedral
  // distances differ from great circles by the polyhedron's own error (second order in h); the
  // heat method adds its smoothing (first order: the heat time is h²).
  double previousHeat = 0.0, previousExact = 0.0;
  for (int level : { 4, 5 })
  {
    const TriangleMesh sphere = test::Icosphere(level);
    const std::vector<int> labels = Hemispheres(sphere);
    const auto samples = SampleLabels(sphere.Vertices, sphere.Faces, labels, 2, 1);
    HeatGeodesicSolver solver;
    ASSERT_TRUE(solver.Precompute(sphere.Vertices, sphere.Faces));
    const Eigen::MatrixXd heat =
      HeatSemanticDistances(solver, sphere.Faces, samples, sphere.NumberOfVertices());
    const Eigen::MatrixXd exact = ExactSemanticDistances(sphere.Vertices, sphere.Faces, samples);
    // The filter's default: intrinsic Delaunay operators, a quarter of h².
    HeatGeodesicSolver defaults;
    ASSERT_TRUE(defaults.Precompute(sphere.Vertices, sphere.Faces, 0.25, true));
    const Eigen::MatrixXd filterDefault =
      HeatSemanticDistances(defaults, sphere.Faces, samples, sphere.NumberOfVertices());
    double defaultSum = 0.0;
    ASSERT_EQ(heat.cols(), 2);
    double heatSum = 0.0, exactSum = 0.0, heatWorst = 0.0, exactWorst = 0.0;
    for (int v = 0; v < sphere.NumberOfVertices(); ++v)
    {
      const Eigen::Vector3d x = sphere.Vertices.row(v).transpose().normalized();
      for (int l = 0; l < 2; ++l)
      {
        double arc = 1e300;
        for (const SurfacePoint& point : samples[static_cast<size_t>(l)])
        {
          const Eigen::Vector3d s =
            SurfacePosition(sphere.Vertices, sphere.Faces, point).normalized();
          arc = std::min(arc, std::acos(std::clamp(x.dot(s), -1.0, 1.0)));
        }
        heatSum += std::abs(heat(v, l) - arc);
        exactSum += std::abs(exact(v, l) - arc);
        defaultSum += std::abs(filterDefault(v, l) - arc);
        heatWorst = std::max(heatWorst, std::abs(heat(v, l) - arc));
        exactWorst = std::max(exactWorst, std::abs(exact(v, l) - arc));
      }
    }
    const double heatMean = heatSum / (2.0 * sphere.NumberOfVertices());
    const double exactMean = exactSum / (2.0 * sphere.NumberOfVertices());
    const double defaultMean = defaultSum / (2.0 * sphere.NumberOfVertices());
    std::printf("icosphere level %d: the filter's default (intrinsic, t = h^2/4) mean %.4f\n",
      level, defaultMean);
    std::printf("icosphere level %d: |d - great circle| heat mean %.4f max %.4f, exact mean %.5f "
                "max %.5f\n",
      level, heatMean, heatWorst, exactMean, exactWorst);
    // Measured: heat 0.090 / 0.045 (mean), exact 0.00025 / 0.00006.
    EXPECT_LT(heatMean, level == 4 ? 0.10 : 0.05);
    EXPECT_LT(exactMean, level == 4 ? 0.0005 : 0.00015);
    EXPECT_LT(defaultMean, 0.6 * heatMean); // the shorter time is closer
    if (level == 5)
    {
      EXPECT_LT(heatMean, 0.6 * previousHeat);    // first order
      EXPECT_LT(exactMean, 0.35 * previousExact); // second order
    }
    previousHeat = heatMean;
    previousExact = exactMean;
  }
}

TEST(SemanticDescriptor, LabelsFilesAndTheirErrors)
{
  std::vector<std::string> names;
  std::vector<int> labels;
  std::istringstream good("head\n1 2\nbody\n3 5\n\nhead\n4\n");
  EXPECT_EQ(ReadKalogerakisLabels(good, 5, names, labels), "");
  EXPECT_EQ(names, (std::vector<std::string>{ "head", "body" }));
  EXPECT_EQ(labels, (std::vector<int>{ 0, 0, 1, 0, 1 }));
  auto problem = [&](const std::string& text, int faces)
  {
    std::istringstream in(text);
    return ReadKalogerakisLabels(in, faces, names, labels);
  };
  EXPECT_NE(problem("head\n1 2\nbody\n3\n", 4), "");   // face 4 has no label
  EXPECT_NE(problem("head\n1 2\nbody\n2 3\n", 3), ""); // face 2 twice
  EXPECT_NE(problem("head\n1 2 9\n", 3), "");          // face 9 beyond the mesh
  EXPECT_NE(problem("head\n0 1 2\n", 3), "");          // ids are 1-based
  EXPECT_NE(problem("head\n1 x 2\n", 3), "");          // not a number
  EXPECT_NE(problem("head\n1 2 3\nbody\n", 3), "");    // a name without its face line
  EXPECT_NE(problem("1 2 3\n", 3), "");                // ids where a name belongs
  EXPECT_NE(problem("", 3), "");                       // nothing
  EXPECT_EQ(problem("head\n1 2 3\n", 3), "");
}

TEST(SemanticSignature, FilterArraysInvarianceAndErrors)
{
  const TriangleMesh sphere = test::Icosphere(4);
  vtkSmartPointer<vtkPolyData> mesh = Labelled(sphere, Hemispheres(sphere), { "north", "south" });
  vtkNew<vtkSemanticSignature> signature;
  signature->SetInputData(mesh);
  signature->SetLabelSet("south, north, east");
  signature->Update();
  ASSERT_EQ(signature->GetErrorCode(), 0u);
  vtkPolyData* out = signature->GetOutput();
  vtkDataArray* d = out->GetPointData()->GetArray("SemanticDistance");
  ASSERT_NE(d, nullptr);
  ASSERT_EQ(d->GetNumberOfComponents(), 3);
  EXPECT_STREQ(d->GetComponentName(0), "south");
  EXPECT_STREQ(d->GetComponentName(2), "east");
  auto* set =
    vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("SemanticLabelSet"));
  ASSERT_NE(set, nullptr);
  EXPECT_EQ(set->GetValue(1), "north");
  EXPECT_EQ(out->GetFieldData()->GetArray("SemanticSampleCount")->GetComponent(2, 0), 0.0);
  const double normalization =
    out->GetFieldData()->GetArray("SemanticNormalization")->GetComponent(0, 0);
  EXPECT_NEAR(normalization, std::sqrt(FaceAreas(sphere.Vertices, sphere.Faces).sum()), 1e-12);
  // Far in the north, nearer the north's samples than the south's, and the other way round;
  // east (absent) NaN everywhere.
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    const double* x = mesh->GetPoint(v);
    EXPECT_TRUE(std::isnan(d->GetComponent(v, 2)));
    if (x[2] > 0.5)
    {
      EXPECT_LT(d->GetComponent(v, 1), d->GetComponent(v, 0)) << v;
    }
    if (x[2] < -0.5)
    {
      EXPECT_LT(d->GetComponent(v, 0), d->GetComponent(v, 1)) << v;
    }
  }
  // Moved rigidly and scaled by 3: the normalised descriptor stays (the same samples, the heat
  // time scales with the mesh).
  vtkSmartPointer<vtkPolyData> moved =
    Labelled({ test::RigidMotion(sphere.Vertices, 3.0), sphere.Faces, {}, {} }, Hemispheres(sphere),
      { "north", "south" });
  vtkNew<vtkSemanticSignature> again;
  again->SetInputData(moved);
  again->SetLabelSet("south, north, east");
  again->Update();
  ASSERT_EQ(again->GetErrorCode(), 0u);
  vtkDataArray* movedD = again->GetOutput()->GetPointData()->GetArray("SemanticDistance");
  double worst = 0.0;
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    for (int l = 0; l < 2; ++l)
    {
      worst = std::max(worst, std::abs(d->GetComponent(v, l) - movedD->GetComponent(v, l)));
    }
  }
  EXPECT_LT(worst, 1e-8);
  // Without normalisation, mesh units: three times the distances.
  again->NormalizeBySizeOff();
  again->Update();
  movedD = again->GetOutput()->GetPointData()->GetArray("SemanticDistance");
  EXPECT_NEAR(movedD->GetComponent(5, 0), 3.0 * normalization * d->GetComponent(5, 0), 1e-6);

  // Errors leave no output: no label array, no names, a label out of range, a repeated name,
  // a set that no face has.
  auto fails = [](vtkPolyData* input, const char* set)
  {
    vtkNew<vtkSemanticSignature> filter;
    filter->SetInputData(input);
    filter->SetLabelSet(set);
    filter->Update();
    return filter->GetErrorCode() != 0 && filter->GetOutput()->GetNumberOfPoints() == 0;
  };
  EXPECT_TRUE(fails(test::ToPolyData(sphere), ""));
  vtkSmartPointer<vtkPolyData> unnamed = Labelled(sphere, Hemispheres(sphere), {});
  unnamed->GetFieldData()->RemoveArray("SemanticLabelNames");
  EXPECT_TRUE(fails(unnamed, ""));
  std::vector<int> wrong = Hemispheres(sphere);
  wrong[3] = 2;
  EXPECT_TRUE(fails(Labelled(sphere, wrong, { "north", "south" }), ""));
  EXPECT_TRUE(fails(Labelled(sphere, Hemispheres(sphere), { "north", "north" }), ""));
  EXPECT_TRUE(fails(mesh, "north,north"));
  EXPECT_TRUE(fails(mesh, "east,west"));
  EXPECT_TRUE(fails(mesh, "north,,south"));
}

TEST(SemanticLabelReader, AttachesLabelsAndRejectsBadFiles)
{
  const TriangleMesh sphere = test::Icosphere(1); // 80 faces
  vtkSmartPointer<vtkPolyData> mesh = test::ToPolyData(sphere);
  const std::string path = std::string(SELFSIM_SCRATCH_DIR) + "/semantic_labels.txt";
  {
    std::ofstream out(path);
    out << "top\n";
    for (int f = 1; f <= 40; ++f)
    {
      out << f << (f < 40 ? " " : "\n");
    }
    out << "bottom\n";
    for (int f = 41; f <= 80; ++f)
    {
      out << f << (f < 80 ? " " : "\n");
    }
  }
  vtkNew<vtkSemanticLabelReader> reader;
  reader->SetInputData(mesh);
  reader->SetFileName(path.c_str());
  reader->Update();
  ASSERT_EQ(reader->GetErrorCode(), 0u);
  vtkDataArray* labels = reader->GetOutput()->GetCellData()->GetArray("SemanticLabel");
  ASSERT_NE(labels, nullptr);
  EXPECT_EQ(labels->GetComponent(0, 0), 0.0);
  EXPECT_EQ(labels->GetComponent(79, 0), 1.0);
  auto* names = vtkStringArray::SafeDownCast(
    reader->GetOutput()->GetFieldData()->GetAbstractArray("SemanticLabelNames"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(1), "bottom");
  // Into the descriptor directly.
  vtkNew<vtkSemanticSignature> signature;
  signature->SetInputConnection(reader->GetOutputPort());
  signature->Update();
  EXPECT_EQ(signature->GetErrorCode(), 0u);
  // A mesh with more faces than the file lists, a missing file, no file name.
  vtkSmartPointer<vtkPolyData> bigger = test::ToPolyData(test::Icosphere(2));
  reader->SetInputData(bigger);
  reader->Update();
  EXPECT_NE(reader->GetErrorCode(), 0u);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  reader->SetInputData(mesh);
  reader->SetFileName((path + ".missing").c_str());
  reader->Update();
  EXPECT_NE(reader->GetErrorCode(), 0u);
  reader->SetFileName(nullptr);
  reader->Update();
  EXPECT_NE(reader->GetErrorCode(), 0u);
}

#include "vtkSemanticCorrespondence.h"
#include "vtkSemanticDistanceMap.h"

namespace
{
/// The semantic descriptor of a hemisphere-labeled sphere (levels of refinement), with a set.
vtkSmartPointer<vtkPolyData> DescribedSphere(int level, double scale, const char* set)
{
  TriangleMesh sphere = test::Icosphere(level);
  sphere.Vertices *= scale;
  vtkNew<vtkSemanticSignature> signature;
  signature->SetInputData(Labelled(sphere, Hemispheres(sphere), { "north", "south" }));
  signature->SetLabelSet(set);
  signature->Update();
  vtkSmartPointer<vtkPolyData> out = signature->GetOutput();
  return out;
}
} // namespace

TEST(SemanticDistanceMap, MetricFromAPoint)
{
  vtkSmartPointer<vtkPolyData> mesh = DescribedSphere(3, 1.0, "north,south,east");
  vtkNew<vtkSemanticDistanceMap> map;
  map->SetInputData(mesh);
  map->SetSourceVertex(7);
  map->Update();
  ASSERT_EQ(map->GetErrorCode(), 0u);
  vtkDataArray* metric = map->GetOutput()->GetPointData()->GetArray("SemanticMetric");
  vtkDataArray* d = mesh->GetPointData()->GetArray("SemanticDistance");
  ASSERT_NE(metric, nullptr);
  EXPECT_EQ(metric->GetComponent(7, 0), 0.0);
  for (vtkIdType q = 0; q < mesh->GetNumberOfPoints(); ++q) // east (absent) left out
  {
    const double a = d->GetComponent(q, 0) - d->GetComponent(7, 0);
    const double b = d->GetComponent(q, 1) - d->GetComponent(7, 1);
    EXPECT_NEAR(metric->GetComponent(q, 0), std::hypot(a, b), 1e-12);
  }
  EXPECT_EQ(
    map->GetOutput()->GetFieldData()->GetArray("SemanticSourceVertex")->GetComponent(0, 0), 7.0);
  map->SetSourceVertex(mesh->GetNumberOfPoints());
  map->Update();
  EXPECT_NE(map->GetErrorCode(), 0u);
  vtkNew<vtkSemanticDistanceMap> bare;
  bare->SetInputData(test::ToPolyData(test::Icosphere(1)));
  bare->Update();
  EXPECT_NE(bare->GetErrorCode(), 0u);
}

TEST(SemanticCorrespondence, FollowsThePartsAcrossScaleAndTessellation)
{
  vtkSmartPointer<vtkPolyData> a = DescribedSphere(4, 1.0, "north,south");
  // The same mesh scaled: the normalised descriptors are the same, so every point finds a match
  // at distance 0 (itself, or a point with the very same descriptor).
  vtkNew<vtkSemanticCorrespondence> same;
  same->SetInputData(a);
  same->SetTargetData(DescribedSphere(4, 2.0, "north,south"));
  same->Update();
  ASSERT_EQ(same->GetErrorCode(), 0u);
  vtkDataArray* match = same->GetOutput()->GetPointData()->GetArray("SemanticMatch");
  vtkDataArray* gap = same->GetOutput()->GetPointData()->GetArray("SemanticMatchDistance");
  ASSERT_TRUE(match && gap);
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    EXPECT_LT(gap->GetComponent(p, 0), 1e-8);
  }
  // Another tessellation (and other samples): matches land near the same latitude. Two labels
  // give a 2-D descriptor, so a match is only known up to a curve (the points as far from
  // both hemispheres' samples), and each hemisphere's 60 samples lie about 0.32 rad apart, so the
  // distance to the nearest one differs between the two sample sets by up to that: measured,
  // 0.118 rad of latitude on average; nothing farther than 0.5 from the equator crosses it.
  vtkSmartPointer<vtkPolyData> b = DescribedSphere(5, 1.0, "north,south");
  vtkNew<vtkSemanticCorrespondence> other;
  other->SetInputData(a);
  other->SetTargetData(b);
  other->Update();
  ASSERT_EQ(other->GetErrorCode(), 0u);
  match = other->GetOutput()->GetPointData()->GetArray("SemanticMatch");
  double latitude = 0.0;
  int wrongSide = 0;
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    const double* x = a->GetPoint(p);
    const double* y = b->GetPoint(static_cast<vtkIdType>(match->GetComponent(p, 0)));
    latitude +=
      std::abs(std::asin(std::clamp(x[2], -1.0, 1.0)) - std::asin(std::clamp(y[2], -1.0, 1.0)));
    wrongSide += std::abs(x[2]) > 0.5 && x[2] * y[2] < 0.0;
  }
  latitude /= static_cast<double>(a->GetNumberOfPoints());
  std::printf(
    "correspondence across tessellations: mean latitude error %.4f rad, %d on the wrong side\n",
    latitude, wrongSide);
  EXPECT_EQ(wrongSide, 0);
  EXPECT_LT(latitude, 0.15);
  // Different label sets: an error, no output.
  vtkNew<vtkSemanticCorrespondence> mismatched;
  mismatched->SetInputData(a);
  mismatched->SetTargetData(DescribedSphere(4, 1.0, "south,north"));
  mismatched->Update();
  EXPECT_NE(mismatched->GetErrorCode(), 0u);
  EXPECT_EQ(mismatched->GetOutput()->GetNumberOfPoints(), 0);
}

#include "selfsimSemanticSegments.h"

TEST(SemanticSegments, SegmentsOfLabelsAreConnectedPieces)
{
  // Caps (label 0) and an equatorial band (label 1): three segments, labels 0, 1, 0.
  const TriangleMesh sphere = test::Icosphere(3);
  std::vector<int> labels(static_cast<size_t>(sphere.NumberOfFaces()));
  for (int f = 0; f < sphere.NumberOfFaces(); ++f)
  {
    const double z =
      (sphere.Vertices(sphere.Faces(f, 0), 2) + sphere.Vertices(sphere.Faces(f, 1), 2) +
        sphere.Vertices(sphere.Faces(f, 2), 2)) /
      3.0;
    labels[static_cast<size_t>(f)] = std::abs(z) < 0.3 ? 1 : 0;
  }
  labels[0] = -1; // an unlabeled face belongs to no segment
  std::vector<int> segmentLabels;
  const auto segments = SegmentsOfLabels(sphere.Faces, labels, segmentLabels);
  ASSERT_EQ(segments.size(), 3u);
  std::vector<int> sorted = segmentLabels;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<int>{ 0, 0, 1 }));
  size_t faces = 0;
  for (const auto& segment : segments)
  {
    faces += segment.size();
  }
  EXPECT_EQ(faces, labels.size() - 1);
  labels.pop_back();
  EXPECT_THROW(SegmentsOfLabels(sphere.Faces, labels, segmentLabels), Error);
}

TEST(SemanticSegments, FeaturesOfTwoHalvesOfAStrip)
{
  // A flat strip [-1, 1] × [-0.5, 0.5] cut at x = 0: from the left half's samples the distance to
  // the right half is about the distance to the cut (uniform in [0, 1]: mean 1/2, standard
  // deviation 1/√12, no skew, excess kurtosis −1.2) plus the gap to the nearest sample; to its
  // own half, about the gap between its samples.
  TriangleMesh strip = test::TriangularGrid(2.0, 0.02);
  std::vector<int> keep;
  for (int f = 0; f < strip.NumberOfFaces(); ++f)
  {
    bool inside = true;
    for (int c = 0; c < 3; ++c)
    {
      inside = inside && std::abs(strip.Vertices(strip.Faces(f, c), 1)) <= 0.5 + 1e-9;
    }
    if (inside)
    {
      keep.push_back(f);
    }
  }
  FaceMatrix faces(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t i = 0; i < keep.size(); ++i)
  {
    faces.row(static_cast<Eigen::Index>(i)) = strip.Faces.row(keep[i]);
  }
  std::vector<int> labels(keep.size());
  for (size_t f = 0; f < keep.size(); ++f)
  {
    const double x = (strip.Vertices(faces(f, 0), 0) + strip.Vertices(faces(f, 1), 0) +
                       strip.Vertices(faces(f, 2), 0)) /
      3.0;
    labels[f] = x > 0.0;
  }
  std::vector<int> segmentLabels;
  const auto segments = SegmentsOfLabels(faces, labels, segmentLabels);
  ASSERT_EQ(segments.size(), 2u);
  HeatGeodesicSolver solver;
  ASSERT_TRUE(solver.Precompute(strip.Vertices, faces, 0.25, true));
  const SegmentDistances distances =
    MeasureSegments(strip.Vertices, faces, segments, solver, 3, false);
  ASSERT_EQ(distances.NumberOfSegments(), 2);
  const int left = segmentLabels[0] == 0 ? 0 : 1;
  double features[8];
  SegmentFeatures(distances, segmentLabels, 2, left, features);
  std::printf("left half: own label mean %.3f; other label mean %.3f sd %.3f skew %.2f kurtosis "
              "%.2f\n",
    features[0], features[4], features[5], features[6], features[7]);
  EXPECT_LT(features[0], 0.12);        // to its own samples
  EXPECT_NEAR(features[4], 0.5, 0.12); // to the cut, plus a gap
  EXPECT_NEAR(features[5], 1.0 / std::sqrt(12.0), 0.08);
  EXPECT_NEAR(features[6], 0.0, 0.6);
  EXPECT_NEAR(features[7], -1.2, 0.6);
  // Both segments labeled 0: label 1 has no segment (NaN), label 0 is near everywhere.
  SegmentFeatures(distances, { 0, 0 }, 2, left, features);
  EXPECT_TRUE(std::isnan(features[4]) && std::isnan(features[7]));
  EXPECT_LT(features[0], 0.12);
  EXPECT_THROW(SegmentFeatures(distances, { 0 }, 2, left, features), Error);
}

#include "vtkMeshReader.h"

#include <vtkIdList.h>

namespace
{
/// A thin open tube along z (radius 0.15, length 3), its faces labeled by thirds of the
/// length: "bottom", "middle", "top".
TriangleMesh Tube()
{
  return test::Cylinder(32, 160, 0.15, 3.0, true);
}

std::vector<int> Thirds(const TriangleMesh& tube)
{
  std::vector<int> labels(static_cast<size_t>(tube.NumberOfFaces()));
  for (int f = 0; f < tube.NumberOfFaces(); ++f)
  {
    double z = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      z += tube.Vertices(tube.Faces(f, c), 2) / 3.0;
    }
    labels[static_cast<size_t>(f)] = std::min(2, static_cast<int>(z)); // length 3: one per unit
  }
  return labels;
}

/// The descriptor (normalised by size) of a tube with the same faces and labels.
Eigen::MatrixXd TubeDescriptor(const TriangleMesh& tube, const std::vector<int>& labels)
{
  vtkNew<vtkSemanticSignature> signature;
  signature->SetInputData(Labelled(tube, labels, { "bottom", "middle", "top" }));
  signature->Update();
  EXPECT_EQ(signature->GetErrorCode(), 0u);
  vtkDataArray* d = signature->GetOutput()->GetPointData()->GetArray("SemanticDistance");
  Eigen::MatrixXd out(d->GetNumberOfTuples(), d->GetNumberOfComponents());
  for (vtkIdType p = 0; p < d->GetNumberOfTuples(); ++p)
  {
    for (int l = 0; l < d->GetNumberOfComponents(); ++l)
    {
      out(p, l) = d->GetComponent(p, l);
    }
  }
  return out;
}

/// Whether PSB human model's mesh and labels are in the shared data.
bool HaveHuman(const std::string& model)
{
  const std::string psb = std::string(SELFSIM_SHARED_DATA_DIR) + "/psb";
  return std::ifstream(psb + "/off/" + model + ".off") &&
    std::ifstream(psb + "/labels_kalogerakis2010/Human/" + model + "_labels.txt");
}

/// A PSB human with its labels, described over the Kalogerakis human label set (the test fails
/// when any step does).
vtkSmartPointer<vtkPolyData> DescribedHuman(const std::string& model)
{
  const std::string psb = std::string(SELFSIM_SHARED_DATA_DIR) + "/psb";
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName((psb + "/off/" + model + ".off").c_str());
  vtkNew<vtkSemanticLabelReader> labelReader;
  labelReader->SetInputConnection(reader->GetOutputPort());
  labelReader->SetFileName(
    (psb + "/labels_kalogerakis2010/Human/" + model + "_labels.txt").c_str());
  vtkNew<vtkSemanticSignature> signature;
  signature->SetInputConnection(labelReader->GetOutputPort());
  signature->SetLabelSet("head,torso,upperarm,lowerarm,hand,upperleg,lowerleg,foot");
  signature->Update();
  EXPECT_EQ(labelReader->GetErrorCode(), 0u) << model;
  EXPECT_EQ(signature->GetErrorCode(), 0u) << model;
  vtkSmartPointer<vtkPolyData> out = signature->GetOutput();
  return out;
}

/// The label name of every point: that of its first cell.
std::vector<std::string> PointLabels(vtkPolyData* mesh)
{
  mesh->BuildLinks();
  vtkDataArray* labels = mesh->GetCellData()->GetArray("SemanticLabel");
  auto* names =
    vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray("SemanticLabelNames"));
  std::vector<std::string> out(static_cast<size_t>(mesh->GetNumberOfPoints()));
  vtkNew<vtkIdList> cells;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    mesh->GetPointCells(p, cells);
    out[static_cast<size_t>(p)] = cells->GetNumberOfIds() > 0
      ? names->GetValue(static_cast<vtkIdType>(labels->GetComponent(cells->GetId(0), 0)))
      : "";
  }
  return out;
}
} // namespace

TEST(SemanticSignature, NearlyInvariantUnderBendingATube)
{
  // The top half of the tube bent through one radian about an axis 1.5 away (the centre line
  // keeps its length; the surface stretches by at most r/ρ = 10% on the outer side and shrinks
  // as much on the inner one, and keeps its area). The descriptor follows the surface's
  // metric, so it changes by about that distortion of the distances through the bend, while a
  // stretch of the same half by 1.5 changes it by far more: the test can tell the two apart.
  const TriangleMesh tube = Tube();
  const std::vector<int> labels = Thirds(tube);
  const Eigen::MatrixXd straight = TubeDescriptor(tube, labels);
  const double rho = 1.5, start = 1.5;
  TriangleMesh bent = tube;
  TriangleMesh stretched = tube;
  for (Eigen::Index v = 0; v < tube.Vertices.rows(); ++v)
  {
    const double x = tube.Vertices(v, 0), y = tube.Vertices(v, 1), z = tube.Vertices(v, 2);
    if (z <= start)
    {
      continue;
    }
    const double theta = (z - start) / rho;
    // Centre line (ρ − ρ cos θ, 0, start + ρ sin θ); the section's x axis turns with it.
    bent.Vertices.row(v) << rho - rho * std::cos(theta) + x * std::cos(theta), y,
      start + rho * std::sin(theta) - x * std::sin(theta);
    stretched.Vertices(v, 2) = start + 1.5 * (z - start);
  }
  const Eigen::MatrixXd bentD = TubeDescriptor(bent, labels);
  const Eigen::MatrixXd stretchedD = TubeDescriptor(stretched, labels);
  double bentWorst = 0.0, stretchedWorst = 0.0, largest = 0.0;
  for (Eigen::Index p = 0; p < straight.rows(); ++p)
  {
    for (Eigen::Index l = 0; l < straight.cols(); ++l)
    {
      largest = std::max(largest, straight(p, l));
      bentWorst = std::max(bentWorst, std::abs(bentD(p, l) - straight(p, l)));
      stretchedWorst = std::max(stretchedWorst, std::abs(stretchedD(p, l) - straight(p, l)));
    }
  }
  std::printf("bent tube: largest change %.4f, stretched %.4f, of distances up to %.4f (÷√area)\n",
    bentWorst, stretchedWorst, largest);
  EXPECT_LT(bentWorst, 0.1 * largest);
  EXPECT_GT(stretchedWorst, 2.5 * bentWorst); // measured 3.6 times
}

TEST(SemanticSignature, TwoHumansInDifferentPosesCorrespondByParts)
{
  // PSB human 1 stands, human 14 balances on one leg with its arms spread: their descriptors
  // over the same label set still match part to part (pose changes geodesics little). A point's
  // match on the other human carries its label for 87.8% of human 1's points (measured); a map
  // that ignored the parts would agree about as often as two random labels (the sum of the
  // squared label shares, about 0.2).
  if (!HaveHuman("1") || !HaveHuman("14"))
  {
    GTEST_SKIP() << "PSB humans 1 and 14 are not in ../shared/data";
  }
  vtkSmartPointer<vtkPolyData> standing = DescribedHuman("1");
  vtkSmartPointer<vtkPolyData> balancing = DescribedHuman("14");
  ASSERT_GT(standing->GetNumberOfPoints(), 0);
  ASSERT_GT(balancing->GetNumberOfPoints(), 0);
  vtkNew<vtkSemanticCorrespondence> correspondence;
  correspondence->SetInputData(standing);
  correspondence->SetTargetData(balancing);
  correspondence->Update();
  ASSERT_EQ(correspondence->GetErrorCode(), 0u);
  vtkDataArray* match = correspondence->GetOutput()->GetPointData()->GetArray("SemanticMatch");
  const std::vector<std::string> from = PointLabels(standing);
  const std::vector<std::string> to = PointLabels(balancing);
  vtkIdType agree = 0;
  for (vtkIdType p = 0; p < standing->GetNumberOfPoints(); ++p)
  {
    const auto q = static_cast<vtkIdType>(match->GetComponent(p, 0));
    agree += q >= 0 && from[static_cast<size_t>(p)] == to[static_cast<size_t>(q)];
  }
  const double share = static_cast<double>(agree) / standing->GetNumberOfPoints();
  std::printf("humans 1 -> 14: %.3f of the points matched within their part\n", share);
  EXPECT_GT(share, 0.8);
}
