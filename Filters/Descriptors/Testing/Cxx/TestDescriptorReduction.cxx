// SPDX-License-Identifier: GPL-3.0-or-later
// The percentile normalisation, PCA with its sign rule and keep rule, vtkDescriptorReduction's
// fit / save / apply round trip, the stability study, and the error paths.
#include "selfsimCurvature.h"
#include "selfsimDescriptorReduction.h"
#include "selfsimTestMeshes.h"
#include "vtkDescriptorReduction.h"
#include "vtkDescriptorStability.h"
#include "vtkRingDescriptors.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <fstream>
#include <random>
#include <sstream>

// Skewed (exponential) values come out in [0, 1], monotone and about uniform.
TEST(PercentileMap, SkewedValuesBecomeUniform)
{
  std::mt19937 random(7);
  std::exponential_distribution<double> exponential(1.0);
  std::vector<double> values(20000);
  for (double& x : values)
  {
    x = std::exp(2.0 * exponential(random));
  }
  const selfsim::PercentileMap map = selfsim::FitPercentileMap(values);
  std::vector<double> mapped;
  for (double x : values)
  {
    mapped.push_back(map.Apply(x));
  }
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  double previous = -1.0;
  for (double x : sorted)
  {
    const double y = map.Apply(x);
    EXPECT_GE(y, previous - 1e-12);
    EXPECT_GE(y, 0.0);
    EXPECT_LE(y, 1.0);
    previous = y;
  }
  for (int decile = 1; decile < 10; ++decile)
  {
    const double fraction = static_cast<double>(std::count_if(mapped.begin(), mapped.end(),
                              [&](double y) { return y < 0.1 * decile; })) /
      static_cast<double>(mapped.size());
    EXPECT_NEAR(fraction, 0.1 * decile, 0.03) << decile;
  }
  // The bin bounds land on the percentile bounds.
  for (size_t i = 1; i < 5; ++i)
  {
    EXPECT_NEAR(map.Apply(map.Edges[i]), selfsim::PercentileBounds[i], 1e-12);
  }
  EXPECT_EQ(map.Apply(-1e300), 0.0);
  EXPECT_EQ(map.Apply(1e300), 1.0);
}

// Anisotropic data along rotated axes: the first component is the long axis, signed to follow
// the orientation field; 10% of the first eigenvalue keeps two of three components.
TEST(DescriptorTransform, PrincipalAxesSignAndKeepRule)
{
  std::mt19937 random(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Matrix3d axes =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const int n = 5000;
  Eigen::MatrixXd X(n, 3);
  Eigen::VectorXd orientation(n);
  for (int i = 0; i < n; ++i)
  {
    const double a = normal(random), b = normal(random), c = normal(random);
    X.row(i) = (axes * Eigen::Vector3d(3.0 * a, 1.0 * b, 0.1 * c)).transpose() +
      Eigen::RowVector3d(5, -1, 2);
    orientation[i] = -a; // the first component must point along −axis 0
  }
  const selfsim::DescriptorTransform transform =
    selfsim::FitDescriptorTransform("X", X, orientation, selfsim::ReductionOptions());
  ASSERT_EQ(transform.Components.cols(), 2);
  EXPECT_GT(-transform.Components.col(0).dot(axes.col(0)), 0.99);
  EXPECT_GT(std::abs(transform.Components.col(1).dot(axes.col(1))), 0.99);
  EXPECT_NEAR(transform.Eigenvalues[0] / transform.Eigenvalues[1], 9.0, 1.0);
  selfsim::ReductionOptions three;
  three.NumberOfComponents = 3;
  EXPECT_EQ(selfsim::FitDescriptorTransform("X", X, orientation, three).Components.cols(), 3);
  const Eigen::MatrixXd reduced = transform.Apply(X);
  EXPECT_GE(reduced.minCoeff(), 0.0);
  EXPECT_LE(reduced.maxCoeff(), 1.0);
}

namespace
{
vtkSmartPointer<vtkPolyData> TorusDescriptors(const char* names)
{
  vtkNew<vtkRingDescriptors> rings;
  rings->SetInputData(selfsim::test::ToPolyData(selfsim::test::Torus(80, 32, 2.0, 0.7)));
  rings->SetDescriptors(names);
  rings->Update();
  vtkSmartPointer<vtkPolyData> out = rings->GetOutput();
  return out;
}
} // namespace

// Fit, save, apply from the file: the same values bit for bit; in [0, 1]; the first
// coordinate follows mean curvature on the torus (outer side convex, inner side saddle).
TEST(DescriptorReduction, FitSaveApply)
{
  vtkSmartPointer<vtkPolyData> mesh = TorusDescriptors("Mean-DIST,ND-HIST,SI-AS");
  const std::string file = selfsim::test::ScratchFile("torus_mean_dist.json");
  std::remove(file.c_str());
  vtkNew<vtkDescriptorReduction> fit;
  fit->SetInputData(mesh);
  fit->SetDescriptorArrayName("Mean_DIST");
  fit->SetTransformFileName(file.c_str());
  fit->Update();
  ASSERT_EQ(fit->GetErrorCode(), 0u);
  vtkDataArray* reduced = fit->GetOutput()->GetPointData()->GetArray("Mean_DIST_Reduced");
  ASSERT_NE(reduced, nullptr);
  EXPECT_GE(reduced->GetNumberOfComponents(), 1);
  EXPECT_STREQ(reduced->GetComponentName(0), "C1");
  EXPECT_EQ(
    fit->GetOutput()->GetFieldData()->GetArray("Mean_DIST_Eigenvalues")->GetNumberOfTuples(), 25);
  const Eigen::MatrixXd reference = [&]
  {
    Eigen::MatrixXd values(reduced->GetNumberOfTuples(), reduced->GetNumberOfComponents());
    for (vtkIdType v = 0; v < reduced->GetNumberOfTuples(); ++v)
    {
      for (int c = 0; c < reduced->GetNumberOfComponents(); ++c)
      {
        values(v, c) = reduced->GetComponent(v, c);
      }
    }
    return values;
  }();
  EXPECT_GE(reference.minCoeff(), 0.0);
  EXPECT_LE(reference.maxCoeff(), 1.0);
  // Positive correlation of C1 with the mean curvature (outer equator 1/(2.7)+…, inner saddle).
  vtkDataArray* mean = mesh->GetPointData()->GetArray("Mean_DIST");
  double correlation = 0.0, meanC = reference.col(0).mean(), meanH = 0.0;
  for (vtkIdType v = 0; v < mean->GetNumberOfTuples(); ++v)
  {
    meanH += mean->GetComponent(v, 2) / mean->GetNumberOfTuples(); // ring 1, median
  }
  for (vtkIdType v = 0; v < mean->GetNumberOfTuples(); ++v)
  {
    correlation += (reference(v, 0) - meanC) * (mean->GetComponent(v, 2) - meanH);
  }
  EXPECT_GT(correlation, 0.0);

  vtkNew<vtkDescriptorReduction> apply;
  apply->SetInputData(mesh);
  apply->SetDescriptorArrayName("Mean_DIST");
  apply->SetMode(vtkDescriptorReduction::Apply);
  apply->SetTransformFileName(file.c_str());
  apply->Update();
  ASSERT_EQ(apply->GetErrorCode(), 0u);
  vtkDataArray* again = apply->GetOutput()->GetPointData()->GetArray("Mean_DIST_Reduced");
  ASSERT_EQ(again->GetNumberOfComponents(), reduced->GetNumberOfComponents());
  for (vtkIdType v = 0; v < again->GetNumberOfTuples(); ++v)
  {
    for (int c = 0; c < again->GetNumberOfComponents(); ++c)
    {
      ASSERT_EQ(again->GetComponent(v, c), reference(v, c)) << v << " " << c;
    }
  }

  // Errors: the wrong descriptor for the file, no file, a corrupt file, AS, no array.
  auto fails = [&](const char* array, int mode, const std::string& path)
  {
    vtkNew<vtkDescriptorReduction> filter;
    filter->SetInputData(mesh);
    filter->SetDescriptorArrayName(array);
    filter->SetMode(mode);
    filter->SetTransformFileName(path.empty() ? nullptr : path.c_str());
    filter->Update();
    return filter->GetErrorCode() != 0 && filter->GetOutput()->GetNumberOfPoints() == 0;
  };
  EXPECT_TRUE(fails("ND_HIST", vtkDescriptorReduction::Apply, file));
  EXPECT_TRUE(fails("Mean_DIST", vtkDescriptorReduction::Apply, ""));
  const std::string corrupt = selfsim::test::ScratchFile("corrupt_transform.json");
  {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    std::ofstream out(corrupt);
    out << text.str().substr(0, text.str().size() / 2);
  }
  EXPECT_TRUE(fails("Mean_DIST", vtkDescriptorReduction::Apply, corrupt));
  EXPECT_TRUE(fails("NoSuchArray", vtkDescriptorReduction::Fit, ""));
  EXPECT_FALSE(fails("ND_HIST", vtkDescriptorReduction::Fit, ""));
  std::ostringstream printed;
  vtkNew<vtkDescriptorReduction> filter;
  filter->Print(printed);
  for (const char* name :
    { "DescriptorArrayName", "Mode", "TransformFileName", "KeepFraction", "NumberOfComponents" })
  {
    EXPECT_NE(printed.str().find(name), std::string::npos) << name;
  }
}

// KL + MDS: with equal deviations the divergence is a squared Euclidean distance of the means
// over the variance, so MDS recovers a one-dimensional configuration exactly (up to sign and
// shift), with one non-zero eigenvalue; the variance floor keeps zero deviations finite.
TEST(DescriptorReduction, DivergenceMDSRecoversALine)
{
  const int n = 400;
  Eigen::MatrixXd X(n, 4);
  Eigen::VectorXd orientation(n);
  for (int v = 0; v < n; ++v)
  {
    const double t = std::pow(static_cast<double>(v) / n, 2.0);
    X.row(v) << t, 0.5, 3.0 * t, 1.5; // two pairs, both moving with t
    orientation[v] = -t;
  }
  selfsim::ReductionOptions options;
  const selfsim::DescriptorTransform transform =
    selfsim::FitDivergenceTransform("X_AS", X, orientation, 10, options);
  EXPECT_EQ(transform.Method, selfsim::ReductionMethod::KLMDS);
  ASSERT_EQ(transform.Landmarks.rows(), 10);
  ASSERT_EQ(transform.Projection.rows(), 1); // the second eigenvalue is ≈ 0
  EXPECT_LT(transform.Eigenvalues[1], 1e-9 * transform.Eigenvalues[0]);
  // Raw coordinates: exactly affine in t, and decreasing (oriented by −t).
  const Eigen::MatrixXd raw =
    (transform.Divergences(X).rowwise() - transform.LandmarkMean.transpose()) *
    transform.Projection.transpose();
  const Eigen::VectorXd t = X.col(0);
  const double ct =
    (t.array() - t.mean()).matrix().dot((raw.col(0).array() - raw.col(0).mean()).matrix());
  const double r = ct /
    ((t.array() - t.mean()).matrix().norm() *
      (raw.col(0).array() - raw.col(0).mean()).matrix().norm());
  EXPECT_LT(r, -1.0 + 1e-9);
  // Landmark MDS reproduces the landmarks' classical MDS distances: |y_a − y_b|² = KL(a, b).
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = X;
  for (int a = 0; a < n; a += 37)
  {
    for (int b = a + 1; b < n; b += 53)
    {
      const double kl = selfsim::SymmetricDivergence(
        rows.row(a).data(), rows.row(b).data(), transform.VarianceFloors);
      EXPECT_NEAR(std::pow(raw(a, 0) - raw(b, 0), 2), kl, 1e-9 * std::max(1.0, kl));
    }
  }
  // Normalised output in [0, 1]; save, load, apply: identical.
  const Eigen::MatrixXd reduced = transform.Apply(X);
  EXPECT_GE(reduced.minCoeff(), 0.0);
  EXPECT_LE(reduced.maxCoeff(), 1.0);
  const std::string file = selfsim::test::ScratchFile("line_as.json");
  ASSERT_NO_THROW(selfsim::SaveDescriptorTransform(file, transform));
  selfsim::DescriptorTransform loaded;
  ASSERT_NO_THROW(selfsim::LoadDescriptorTransform(file, loaded));
  EXPECT_EQ(loaded.Method, selfsim::ReductionMethod::KLMDS);
  EXPECT_EQ(loaded.Apply(X), reduced);
  // Zero deviations: finite thanks to the floor.
  Eigen::MatrixXd flat = X;
  flat.col(1).setZero();
  flat.col(3).setZero();
  EXPECT_TRUE(selfsim::FitDivergenceTransform("X_AS", flat, orientation, 10, options)
                .Apply(flat)
                .allFinite());
}

// AS through the filter: 5R landmarks, eigenvalues of the landmark matrix, fit/save/apply equal,
// C1 following mean curvature; an odd component count is refused.
TEST(DescriptorReduction, ASThroughTheFilter)
{
  vtkSmartPointer<vtkPolyData> mesh = TorusDescriptors("Mean-AS");
  const std::string file = selfsim::test::ScratchFile("torus_mean_as.json");
  vtkNew<vtkDescriptorReduction> fit;
  fit->SetInputData(mesh);
  fit->SetDescriptorArrayName("Mean_AS");
  fit->SetTransformFileName(file.c_str());
  fit->Update();
  ASSERT_EQ(fit->GetErrorCode(), 0u);
  vtkDataArray* reduced = fit->GetOutput()->GetPointData()->GetArray("Mean_AS_Reduced");
  ASSERT_NE(reduced, nullptr);
  EXPECT_EQ(
    fit->GetOutput()->GetFieldData()->GetArray("Mean_AS_Eigenvalues")->GetNumberOfTuples(), 25);
  vtkDataArray* mean = mesh->GetPointData()->GetArray("Mean_AS");
  double sx = 0, sy = 0, sxy = 0;
  const vtkIdType n = mean->GetNumberOfTuples();
  for (vtkIdType v = 0; v < n; ++v)
  {
    sx += reduced->GetComponent(v, 0);
    sy += mean->GetComponent(v, 0);
  }
  for (vtkIdType v = 0; v < n; ++v)
  {
    sxy += (reduced->GetComponent(v, 0) - sx / n) * (mean->GetComponent(v, 0) - sy / n);
  }
  EXPECT_GT(sxy, 0.0);
  vtkNew<vtkDescriptorReduction> apply;
  apply->SetInputData(mesh);
  apply->SetDescriptorArrayName("Mean_AS");
  apply->SetMode(vtkDescriptorReduction::Apply);
  apply->SetTransformFileName(file.c_str());
  apply->Update();
  ASSERT_EQ(apply->GetErrorCode(), 0u);
  vtkDataArray* again = apply->GetOutput()->GetPointData()->GetArray("Mean_AS_Reduced");
  for (vtkIdType v = 0; v < n; ++v)
  {
    ASSERT_EQ(again->GetComponent(v, 0), reduced->GetComponent(v, 0));
  }
  vtkNew<vtkDoubleArray> odd;
  odd->SetName("Odd_AS");
  odd->SetNumberOfComponents(3);
  odd->SetNumberOfTuples(mesh->GetNumberOfPoints());
  odd->Fill(1.0);
  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(mesh);
  copy->GetPointData()->AddArray(odd);
  vtkNew<vtkDescriptorReduction> bad;
  bad->SetInputData(copy);
  bad->SetDescriptorArrayName("Odd_AS");
  bad->Update();
  EXPECT_NE(bad->GetErrorCode(), 0u);
  EXPECT_EQ(bad->GetOutput()->GetNumberOfPoints(), 0);
}

namespace
{
/// Mean difference per (descriptor, variant) from a stability run.
std::map<std::string, double> Stability(
  vtkPolyData* mesh, const char* descriptors, const char* variants, bool expectSuccess = true)
{
  vtkNew<vtkDescriptorStability> study;
  study->SetInputData(mesh);
  study->SetDescriptors(descriptors);
  study->SetVariants(variants);
  study->Update();
  std::map<std::string, double> result;
  EXPECT_EQ(study->GetErrorCode() == 0, expectSuccess);
  vtkTable* table = study->GetOutput();
  for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
  {
    const std::string key =
      table->GetValue(row, 0).ToString() + " " + table->GetValue(row, 1).ToString();
    result[key] = table->GetValue(row, 2).ToDouble();
    std::printf(
      "  %-24s mean %.5f max %.4f\n", key.c_str(), result[key], table->GetValue(row, 3).ToDouble());
  }
  return result;
}
} // namespace

// The study's plumbing: a negligible change gives a negligible difference, more noise a larger
// one; bad variants and SDF descriptors are refused; AS descriptors work.
TEST(DescriptorStability, NoiseLevelsAndErrors)
{
  vtkSmartPointer<vtkPolyData> torus =
    selfsim::test::ToPolyData(selfsim::test::Torus(80, 32, 2.0, 0.7));
  std::map<std::string, double> r =
    Stability(torus, "ND-HIST,Mean-HIST", "noise0.0000001,noise0.0005,noise0.005");
  EXPECT_LT(r["ND-HIST noise0.0000001"], 1e-3);
  EXPECT_LT(r["Mean-HIST noise0.0000001"], 1e-3);
  EXPECT_LT(r["ND-HIST noise0.0005"], r["ND-HIST noise0.005"]);
  EXPECT_LT(r["Mean-HIST noise0.0005"], r["Mean-HIST noise0.005"]);
  EXPECT_TRUE(Stability(torus, "ND-HIST", "blur3", false).empty());
  EXPECT_TRUE(Stability(torus, "ND-HIST", "decimate100", false).empty());
  EXPECT_TRUE(Stability(torus, "SDF-HIST", "noise0.001", false).empty());
  // AS goes through KL + MDS.
  const std::map<std::string, double> as = Stability(torus, "SI-AS", "noise0.0000001,noise0.005");
  EXPECT_LT(as.at("SI-AS noise0.0000001"), 1e-3);
  EXPECT_LT(as.at("SI-AS noise0.0000001"), as.at("SI-AS noise0.005"));
}

// The survey's findings on the Cyberware horse (when the shared data is present), 80%
// decimation, 0.001·B noise and 3 smoothing steps: DP and ND are the two most stable, and
// Gaussian curvature is the least stable curvature, sampled on rings or at the vertex. (Ring
// sampling being 10× more stable than VERT is not reproduced: see Documentation/Performance.md.)
TEST(DescriptorStability, SurveyFindingsOnTheHorse)
{
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "20 s in release, minutes under AddressSanitizer: run by the release suite";
#endif
  selfsim::TriangleMesh mesh;
  const std::string path = std::string(SELFSIM_SHARED_DATA_DIR) + "/vtk-data/horse.ply";
  if (!selfsim::test::LoadCleanMesh(path, mesh))
  {
    GTEST_SKIP() << path << " is not present";
  }
  std::map<std::string, double> r = Stability(selfsim::test::ToPolyData(mesh),
    "ND-HIST,DP-HIST,Mean-HIST,Gauss-HIST,SI-HIST,CI-HIST,Mean-VERT,Gauss-VERT",
    "decimate80,noise0.001,smooth3");
  for (const char* variant : { "decimate80", "noise0.001", "smooth3" })
  {
    const std::string v = std::string(" ") + variant;
    for (const char* other : { "Mean-HIST", "Gauss-HIST", "SI-HIST", "CI-HIST" })
    {
      EXPECT_LT(r["DP-HIST" + v], r[other + v]) << variant << " " << other;
      EXPECT_LT(r["ND-HIST" + v], r[other + v]) << variant << " " << other;
    }
    EXPECT_GT(r["Gauss-HIST" + v], r["Mean-HIST" + v]) << variant;
    EXPECT_GT(r["Gauss-VERT" + v], r["Mean-VERT" + v]) << variant;
  }
}

// The same study on fandisk (CGAL's copy of Hoppe's 6475-vertex CAD part, when the shared data
// is present). What holds there: ND is the most stable of the HIST metrics (averaged over the
// three changes), DP is more stable than Gauss, SI and CI, and Gaussian curvature is less
// stable than mean curvature for every change. What does not: SI and CI are less stable than
// Gauss on fandisk's flat faces (the shape index of a flat point is 0/0), and DP is not ahead
// of Mean under noise; see Documentation/Performance.md.
TEST(DescriptorStability, SurveyFindingsOnFandisk)
{
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "seconds in release, minutes under AddressSanitizer: run by the release suite";
#endif
  selfsim::TriangleMesh mesh;
  const std::string path = std::string(SELFSIM_SHARED_DATA_DIR) + "/cgal-5.5.1-data/fandisk.off";
  if (!selfsim::test::LoadCleanMesh(path, mesh))
  {
    GTEST_SKIP() << path << " is not present";
  }
  const std::vector<std::string> variants = { "decimate80", "noise0.001", "smooth3" };
  std::map<std::string, double> r = Stability(selfsim::test::ToPolyData(mesh),
    "ND-HIST,DP-HIST,Mean-HIST,Gauss-HIST,SI-HIST,CI-HIST,Mean-VERT,Gauss-VERT",
    "decimate80,noise0.001,smooth3");
  auto average = [&](const std::string& descriptor)
  {
    double sum = 0.0;
    for (const std::string& variant : variants)
    {
      sum += r[descriptor + " " + variant] / static_cast<double>(variants.size());
    }
    return sum;
  };
  for (const char* other : { "DP-HIST", "Mean-HIST", "Gauss-HIST", "SI-HIST", "CI-HIST" })
  {
    EXPECT_LT(average("ND-HIST"), average(other)) << other;
  }
  for (const char* other : { "Gauss-HIST", "SI-HIST", "CI-HIST" })
  {
    EXPECT_LT(average("DP-HIST"), average(other)) << other;
  }
  for (const std::string& variant : variants)
  {
    EXPECT_GT(r["Gauss-HIST " + variant], r["Mean-HIST " + variant]) << variant;
    EXPECT_GT(r["Gauss-VERT " + variant], r["Mean-VERT " + variant]) << variant;
  }
}
