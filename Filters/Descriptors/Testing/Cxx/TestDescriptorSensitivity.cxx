// SPDX-License-Identifier: GPL-3.0-or-later
// vtkDescriptorSensitivity and the spread/rank measures (Algorithms.md §8.10).
#include "selfsimDescriptorStudy.h"
#include "selfsimTestMeshes.h"
#include "vtkDescriptorSensitivity.h"

#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkVariant.h>

#include <gtest/gtest.h>

#include <map>
#include <random>

// Worked by hand: tight, separated sets give rank 0; interleaved sets count the points of the
// other set that come before the own set's nearest.
TEST(SensitivityMeasures, HandWorkedCases)
{
  Eigen::MatrixXd tight(4, 1);
  tight << 0.0, 0.1, 1.0, 1.2;
  selfsim::SensitivityScores a = selfsim::SensitivityMeasures(tight, { 0, 0, 1, 1 });
  EXPECT_NEAR(a.Spread, 0.05 + 0.1, 1e-15);
  EXPECT_EQ(a.Rank, 0.0);
  EXPECT_EQ(a.Sets, 2);
  EXPECT_EQ(a.RankedPoints, 4);
  Eigen::MatrixXd mixed(5, 1);
  mixed << 0.0, 2.0, 1.0, 3.0, 7.0;
  selfsim::SensitivityScores b = selfsim::SensitivityMeasures(mixed, { 0, 0, 1, 1, 2 });
  EXPECT_NEAR(b.Spread, 1.0 + 1.0 + 0.0, 1e-15);
  EXPECT_NEAR(b.Rank, (1 + 2 + 2 + 1) / 4.0, 1e-15); // the lone point of set 2 is not ranked
  EXPECT_EQ(b.Sets, 3);
  EXPECT_EQ(b.RankedPoints, 4);
}

namespace
{
int Nearest(vtkPolyData* mesh, const Eigen::Vector3d& target)
{
  int best = 0;
  double bestDistance = 1e300;
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    double x[3];
    mesh->GetPoint(v, x);
    const double d = (Eigen::Vector3d(x[0], x[1], x[2]) - target).squaredNorm();
    if (d < bestDistance)
    {
      bestDistance = d;
      best = static_cast<int>(v);
    }
  }
  return best;
}
} // namespace

namespace
{
struct JackStudy
{
  std::vector<vtkSmartPointer<vtkPolyData>> Copies;
  vtkSmartPointer<vtkTable> Points;
};

// Two copies of the six-protrusion jack, each turned, scaled by 1 and 1.5 and noised by
// ±noise per coordinate; the sets are the same three vertices in every copy: the tip of the +x
// protrusion, a point on its side, and the body between protrusions. (Different but symmetric
// protrusions are not congruent to the last digit: marching cubes triangulates cells
// differently in different directions, and the percentile normalisation stretches such
// differences where many vertices have similar values, as on the body.)
JackStudy MakeJackStudy(double noise)
{
  static const selfsim::test::Creature jack = selfsim::test::MakeJack();
  JackStudy study;
  vtkNew<vtkIntArray> meshColumn, vertexColumn, setColumn;
  meshColumn->SetName("Mesh");
  vertexColumn->SetName("Vertex");
  setColumn->SetName("Set");
  const Eigen::Vector3d axes[3] = { Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
    Eigen::Vector3d::UnitZ() };
  for (int copy = 0; copy < 2; ++copy)
  {
    const Eigen::Vector3d axis = axes[0], side = axes[1];
    const Eigen::Vector3d octant = Eigen::Vector3d(1, -1, 1).normalized();
    const int picks[3] = { Nearest(jack.Mesh, 1.43 * axis),
      Nearest(jack.Mesh, 0.95 * axis + 0.13 * side), Nearest(jack.Mesh, 0.6 * octant) };
    for (int set = 0; set < 3; ++set)
    {
      meshColumn->InsertNextValue(copy);
      vertexColumn->InsertNextValue(picks[set]);
      setColumn->InsertNextValue(set);
    }
    vtkNew<vtkPolyData> noisy;
    noisy->DeepCopy(jack.Mesh);
    std::mt19937 random(static_cast<unsigned int>(copy + 1));
    std::uniform_real_distribution<double> jitter(-noise, noise);
    for (vtkIdType v = 0; noise > 0.0 && v < noisy->GetNumberOfPoints(); ++v)
    {
      double x[3];
      noisy->GetPoint(v, x);
      noisy->GetPoints()->SetPoint(
        v, x[0] + jitter(random), x[1] + jitter(random), x[2] + jitter(random));
    }
    vtkNew<vtkTransform> motion;
    motion->Translate(copy, -copy, 2.0);
    motion->RotateWXYZ(25.0 * copy, 1, 2, 3);
    motion->Scale(1.0 + 0.5 * copy, 1.0 + 0.5 * copy, 1.0 + 0.5 * copy);
    vtkNew<vtkTransformPolyDataFilter> moved;
    moved->SetTransform(motion);
    moved->SetInputData(noisy);
    moved->Update();
    study.Copies.push_back(moved->GetOutput());
  }
  study.Points = vtkSmartPointer<vtkTable>::New();
  study.Points->AddColumn(meshColumn);
  study.Points->AddColumn(vertexColumn);
  study.Points->AddColumn(setColumn);
  return study;
}

/// Descriptor → (spread, rank).
std::map<std::string, std::pair<double, double>> RunStudy(const JackStudy& input, bool normalize)
{
  vtkNew<vtkDescriptorSensitivity> study;
  study->SetDescriptors("ND-HIST,Mean-HIST");
  study->SetNormalizeScale(normalize);
  for (const auto& copy : input.Copies)
  {
    study->AddInputDataObject(0, copy);
  }
  study->SetPointsData(input.Points);
  study->Update();
  EXPECT_EQ(study->GetErrorCode(), 0u);
  std::map<std::string, std::pair<double, double>> scores;
  vtkTable* result = study->GetOutput();
  double relative = 0.0;
  for (vtkIdType row = 0; row < result->GetNumberOfRows(); ++row)
  {
    const std::string name = result->GetValueByName(row, "Descriptor").ToString();
    scores[name] = { result->GetValueByName(row, "Spread").ToDouble(),
      result->GetValueByName(row, "Rank").ToDouble() };
    relative += result->GetValueByName(row, "RankRelative").ToDouble() +
      result->GetValueByName(row, "SpreadRelative").ToDouble();
    std::printf(
      "  %-10s spread %.5f rank %.3f\n", name.c_str(), scores[name].first, scores[name].second);
  }
  EXPECT_EQ(scores.size(), 2u);
  EXPECT_NEAR(
    relative, scores["ND-HIST"].second + scores["Mean-HIST"].second > 0 ? 4.0 : 2.0, 1e-9);
  return scores;
}
} // namespace

// Exact copies (moved, turned, scaled): spread ≈ 0 and rank 0 for both descriptors; without
// the scale normalisation the curvature descriptor sees the three sizes. Noised copies (±0.002
// on edges of 0.03): ND spreads less than Mean (the survey: normals are more robust than
// curvature) and its points still find their own set first almost always.
TEST(DescriptorSensitivity, CongruentPointsOnCopies)
{
  const JackStudy exact = MakeJackStudy(0.0);
  auto scores = RunStudy(exact, true);
  for (const auto& [name, score] : scores)
  {
    EXPECT_LT(score.first, 1e-3) << name;
    EXPECT_EQ(score.second, 0.0) << name;
  }
  EXPECT_GT(RunStudy(exact, false)["Mean-HIST"].first, 0.1);
  const JackStudy noisy = MakeJackStudy(0.002);
  scores = RunStudy(noisy, true);
  EXPECT_LT(scores["ND-HIST"].second, 0.5); // measured 0 (with three copies 0.11)
  EXPECT_LT(scores["ND-HIST"].first, scores["Mean-HIST"].first); // measured 0.21 vs 0.33
  const std::vector<vtkSmartPointer<vtkPolyData>>& copies = exact.Copies;

  // Errors: a mesh index, a vertex id out of range, no set with two points, a missing column.
  auto fails = [&](int mesh, int vertex, bool singletons, bool dropColumn)
  {
    vtkNew<vtkTable> table;
    vtkNew<vtkIntArray> m, v, s;
    m->SetName("Mesh");
    v->SetName(dropColumn ? "Vert" : "Vertex");
    s->SetName("Set");
    m->InsertNextValue(0);
    v->InsertNextValue(0);
    s->InsertNextValue(0);
    m->InsertNextValue(mesh);
    v->InsertNextValue(vertex);
    s->InsertNextValue(singletons ? 1 : 0);
    table->AddColumn(m);
    table->AddColumn(v);
    table->AddColumn(s);
    vtkNew<vtkDescriptorSensitivity> bad;
    bad->SetDescriptors("ND-HIST");
    bad->AddInputDataObject(0, copies[0]);
    bad->SetPointsData(table);
    bad->Update();
    return bad->GetErrorCode() != 0 && bad->GetOutput()->GetNumberOfRows() == 0;
  };
  EXPECT_TRUE(fails(1, 0, false, false));
  EXPECT_TRUE(fails(0, 100000000, false, false));
  EXPECT_TRUE(fails(0, 5, true, false));
  EXPECT_TRUE(fails(0, 5, false, true));
  EXPECT_FALSE(fails(0, 5, false, false));
}
