// SPDX-License-Identifier: GPL-3.0-or-later
// Heat and wave kernel signatures: invariances, the scaling identities, remeshing, the
// small-time curvature property, WKS normalisation, and the filters.
#include "selfsimLaplaceBeltrami.h"
#include "selfsimMeshOperators.h"
#include "selfsimSpectralSignatures.h"
#include "selfsimTestMeshes.h"
#include "vtkHeatKernelSignature.h"
#include "vtkLaplaceBeltramiEigenpairs.h"
#include "vtkWaveKernelSignature.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

using namespace selfsim;

namespace
{
TriangleMesh Ellipsoid(const TriangleMesh& sphere)
{
  TriangleMesh e = sphere;
  e.Vertices.col(0) *= 1.6;
  e.Vertices.col(2) *= 0.6;
  return e;
}

EigenpairResult Pairs(const VertexMatrix& V, const FaceMatrix& F, int k = 60)
{
  EigenpairOptions options;
  options.Count = k;
  EigenpairResult result = LaplaceBeltramiEigenpairs(V, F, options);
  EXPECT_TRUE(result.Converged) << result.Message;
  return result;
}

double RelativeMax(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}
} // namespace

TEST(SpectralSignatures, RigidMotionAndScaling)
{
  const TriangleMesh mesh = Ellipsoid(test::Icosphere(3));
  const EigenpairResult base = Pairs(mesh.Vertices, mesh.Faces);
  const Eigen::VectorXd times = HeatKernelTimes(base.Values, 20);
  const Eigen::MatrixXd hks = HeatKernelSignature(base.Values, base.Vectors, times);
  // Rigid motion.
  const EigenpairResult moved = Pairs(test::RigidMotion(mesh.Vertices), mesh.Faces);
  EXPECT_LT(RelativeMax(HeatKernelSignature(moved.Values, moved.Vectors, times), hks), 1e-6);
  // Scaling by s: HKS_s(x, s²t) = s⁻² HKS(x, t); with heat-trace scaling invariant.
  const double s = 2.5;
  const EigenpairResult scaled = Pairs(s * mesh.Vertices, mesh.Faces);
  const Eigen::VectorXd scaledTimes = (s * s) * times;
  EXPECT_LT((HeatKernelTimes(scaled.Values, 20) - scaledTimes).cwiseAbs().maxCoeff(),
    1e-6 * scaledTimes.maxCoeff());
  EXPECT_LT(
    RelativeMax(HeatKernelSignature(scaled.Values, scaled.Vectors, scaledTimes), hks / (s * s)),
    1e-6);
  const double area = FaceAreas(mesh.Vertices, mesh.Faces).sum();
  EXPECT_LT(
    RelativeMax(HeatKernelSignature(scaled.Values, scaled.Vectors, scaledTimes, true, s * s * area),
      HeatKernelSignature(base.Values, base.Vectors, times, true, area)),
    1e-6);
  // WKS: energies shift by −2 log s and the values scale by s⁻².
  double sigma = 0.0, scaledSigma = 0.0;
  const Eigen::VectorXd energies =
    WaveKernelEnergies(base.Values, 20, WaveKernelVariant::Aubry, sigma);
  const Eigen::MatrixXd wks = WaveKernelSignature(base.Values, base.Vectors, energies, sigma);
  WaveKernelEnergies(scaled.Values, 20, WaveKernelVariant::Aubry, scaledSigma);
  const Eigen::VectorXd shifted = (energies.array() - 2.0 * std::log(s)).matrix();
  EXPECT_LT(
    RelativeMax(WaveKernelSignature(scaled.Values, scaled.Vectors, shifted, sigma), wks / (s * s)),
    1e-6);
}

TEST(SpectralSignatures, WaveKernelIsAWeightedMean)
{
  const TriangleMesh mesh = Ellipsoid(test::Icosphere(3));
  const EigenpairResult pairs = Pairs(mesh.Vertices, mesh.Faces);
  const Eigen::VectorXd M = VertexAreas(mesh.Vertices, mesh.Faces);
  for (WaveKernelVariant variant : { WaveKernelVariant::Aubry, WaveKernelVariant::PyFM })
  {
    double sigma = 0.0;
    const Eigen::VectorXd energies = WaveKernelEnergies(pairs.Values, 50, variant, sigma);
    const Eigen::MatrixXd wks = WaveKernelSignature(pairs.Values, pairs.Vectors, energies, sigma);
    EXPECT_TRUE(wks.allFinite());
    for (Eigen::Index j = 0; j < energies.size(); ++j)
    {
      EXPECT_NEAR(M.dot(wks.col(j)), 1.0, 1e-8);
    }
  }
}

TEST(SpectralSignatures, SmallTimeFollowsGaussianCurvature)
{
  // HKS(x, t) ≈ (4πt)⁻¹(1 + K(x) t/3): at a small time, more curved points have larger HKS.
  const TriangleMesh mesh = Ellipsoid(test::Icosphere(4));
  const EigenpairResult pairs = Pairs(mesh.Vertices, mesh.Faces, 200);
  const Eigen::VectorXd times = HeatKernelTimes(pairs.Values, 10);
  const Eigen::VectorXd hks = HeatKernelSignature(pairs.Values, pairs.Vectors, times).col(2);
  const Eigen::VectorXd K =
    AngleDefects(mesh.Vertices, mesh.Faces).cwiseQuotient(VertexAreas(mesh.Vertices, mesh.Faces));
  const double mh = hks.mean(), mk = K.mean();
  const double r = ((hks.array() - mh) * (K.array() - mk)).sum() /
    std::sqrt((hks.array() - mh).square().sum() * (K.array() - mk).square().sum());
  std::printf("small-time HKS vs Gaussian curvature: Pearson r = %.3f\n", r);
  EXPECT_GT(r, 0.8);
}

TEST(SpectralSignatures, RobustToRemeshing)
{
  const TriangleMesh ico = Ellipsoid(test::Icosphere(4));
  const TriangleMesh uv = Ellipsoid(test::UVSphere(80, 40));
  const EigenpairResult a = Pairs(ico.Vertices, ico.Faces, 30);
  const EigenpairResult b = Pairs(uv.Vertices, uv.Faces, 30);
  const Eigen::VectorXd times = HeatKernelTimes(a.Values, 10);
  const Eigen::MatrixXd ha = HeatKernelSignature(a.Values, a.Vectors, times);
  const Eigen::MatrixXd hb = HeatKernelSignature(b.Values, b.Vectors, times);
  double worst = 0.0;
  for (int v = 0; v < uv.NumberOfVertices(); v += 7)
  {
    Eigen::Index nearest;
    const double d2 =
      (ico.Vertices.rowwise() - uv.Vertices.row(v)).rowwise().squaredNorm().minCoeff(&nearest);
    if (d2 < 1e-3)
    {
      for (int j = 3; j < 10; ++j) // middle and large times
      {
        worst = std::max(worst, std::abs(hb(v, j) - ha(nearest, j)) / ha(nearest, j));
      }
    }
  }
  std::printf("HKS remeshing: worst relative difference %.4f\n", worst);
  EXPECT_LT(worst, 0.05);
}

namespace
{
/// The tube bent by `angle` over its axial span [begin, end] (a circular arc of the centre
/// line, straight beyond it): lengths along the centre line are kept, so the deformation is
/// isometric away from the bend and near-isometric on it (axial stretch 1 ± R/ρ).
TriangleMesh BendTube(const TriangleMesh& tube, double begin, double end, double angle)
{
  TriangleMesh bent = tube;
  const double rho = (end - begin) / angle;
  for (Eigen::Index v = 0; v < tube.Vertices.rows(); ++v)
  {
    const double x = tube.Vertices(v, 0), y = tube.Vertices(v, 1), z = tube.Vertices(v, 2);
    const double theta = std::clamp(z - begin, 0.0, end - begin) / rho;
    const double beyond = std::max(0.0, z - end), before = std::min(0.0, z - begin);
    const Eigen::Vector3d tangent(std::sin(theta), 0.0, std::cos(theta));
    const Eigen::Vector3d normal(std::cos(theta), 0.0, -std::sin(theta));
    const Eigen::Vector3d centre = Eigen::Vector3d(0.0, 0.0, begin + before) +
      rho * Eigen::Vector3d(1.0 - std::cos(theta), 0.0, std::sin(theta)) + beyond * tangent;
    bent.Vertices.row(v) = (centre + x * normal + Eigen::Vector3d(0.0, y, 0.0)).transpose();
  }
  return bent;
}
} // namespace

TEST(SpectralSignatures, NearIsometricBendKeepsHKSAwayFromTheBend)
{
  const double R = 0.3, H = 8.0, begin = 3.0, end = 5.0;
  const TriangleMesh straight = test::Cylinder(40, 160, R, H); // 6440 vertices
  const TriangleMesh bent = BendTube(straight, begin, end, M_PI / 3.0);
  // Lengths along the axis are kept: the straight parts are rigidly moved.
  EXPECT_NEAR(FaceAreas(bent.Vertices, bent.Faces).sum(),
    FaceAreas(straight.Vertices, straight.Faces).sum(), 1e-3);
  const EigenpairResult a = Pairs(straight.Vertices, straight.Faces, 100);
  const EigenpairResult b = Pairs(bent.Vertices, bent.Faces, 100);
  const Eigen::VectorXd times = HeatKernelTimes(a.Values, 10);
  const Eigen::MatrixXd ha = HeatKernelSignature(a.Values, a.Vectors, times);
  const Eigen::MatrixXd hb = HeatKernelSignature(b.Values, b.Vectors, times);
  double far = 0.0, near = 0.0;
  for (Eigen::Index v = 0; v < straight.Vertices.rows(); ++v)
  {
    const double z = straight.Vertices(v, 2);
    const double distance = std::max(begin - z, z - end);
    for (int j = 0; j < 6; ++j) // the smaller six of ten times (up to about half the length²/16)
    {
      const double difference = std::abs(hb(v, j) - ha(v, j)) / ha(v, j);
      if (distance > 1.5)
      {
        far = std::max(far, difference);
      }
      else if (distance < 0.0 && j < 3)
      {
        near = std::max(near, difference);
      }
    }
  }
  std::printf("HKS straight vs bent tube (t ≤ %.2f): worst relative difference %.4f beyond 1.5 "
              "from the bend, %.4f on it\n",
    times[5], far, near);
  EXPECT_LT(far, 0.03);
  EXPECT_GT(near, 2.0 * far); // the comparison does see the bend
}

TEST(SpectralSignatureFilters, OutputsAndReuse)
{
  vtkSmartPointer<vtkPolyData> input = test::ToPolyData(Ellipsoid(test::Icosphere(3)));
  vtkNew<vtkLaplaceBeltramiEigenpairs> eigen;
  eigen->SetInputData(input);
  eigen->SetNumberOfEigenpairs(40);
  vtkNew<vtkHeatKernelSignature> hks;
  hks->SetInputConnection(eigen->GetOutputPort());
  hks->SetNumberOfScales(12);
  hks->Update();
  ASSERT_EQ(hks->GetErrorCode(), 0u);
  vtkPolyData* out = hks->GetOutput();
  ASSERT_NE(out->GetPointData()->GetArray("HKS"), nullptr);
  EXPECT_EQ(out->GetPointData()->GetArray("HKS")->GetNumberOfComponents(), 12);
  EXPECT_EQ(out->GetFieldData()->GetArray("HKSScales")->GetNumberOfTuples(), 12);
  EXPECT_EQ(vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("HKSScaleKind"))
              ->GetValue(0),
    "log");
  EXPECT_EQ(out->GetFieldData()->GetArray("Eigenvalues")->GetNumberOfTuples(), 40);

  vtkNew<vtkWaveKernelSignature> wks;
  wks->SetInputData(input); // computes its own eigenpairs
  wks->GetEigenpairs()->SetNumberOfEigenpairs(40);
  wks->SetNumberOfScales(15);
  wks->SetVariant(vtkWaveKernelSignature::PyFMVariant);
  wks->Update();
  ASSERT_EQ(wks->GetErrorCode(), 0u);
  out = wks->GetOutput();
  EXPECT_EQ(out->GetPointData()->GetArray("WKS")->GetNumberOfComponents(), 15);
  EXPECT_EQ(vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("WKSScaleKind"))
              ->GetValue(0),
    "linear");
  EXPECT_NE(out->GetPointData()->GetArray("Eigenvectors"), nullptr);
  EXPECT_GT(out->GetFieldData()->GetArray("WKSSigma")->GetTuple1(0), 0.0);

  vtkNew<vtkDoubleArray> times;
  times->InsertNextValue(0.01);
  times->InsertNextValue(0.1);
  hks->SetScales(times);
  hks->HeatTraceScalingOn();
  hks->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  hks->Update();
  EXPECT_EQ(hks->GetOutput()->GetPointData()->GetArray("HKS")->GetNumberOfComponents(), 2);
  std::ostringstream printed;
  hks->Print(printed);
  wks->Print(printed);
  for (const char* name :
    { "NumberOfScales", "HeatTraceScaling", "OutputPrecision", "Variant", "Eigenpairs" })
  {
    EXPECT_NE(printed.str().find(name), std::string::npos) << name;
  }
  vtkNew<vtkPolyData> empty;
  hks->SetInputData(empty);
  hks->Update();
  EXPECT_NE(hks->GetErrorCode(), 0u);
}
