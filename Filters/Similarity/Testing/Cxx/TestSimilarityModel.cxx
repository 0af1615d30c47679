// SPDX-License-Identifier: GPL-3.0-or-later
// The similarity model's kernel on hand-made signatures: the objective against brute force,
// the refinement, the falloff, the interval and exception rules (Figure 5), unit invariance,
// persistence and the error paths.
#include "selfsimError.h"
#include "selfsimSimilarityModel.h"
#include "selfsimTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

using namespace selfsim;

namespace
{
/// The message of the selfsim::Error that call throws ("" when it throws none).
template <typename Call>
std::string ErrorOf(Call call)
{
  try
  {
    call();
  }
  catch (const selfsim::Error& error)
  {
    return error.what();
  }
  return {};
}

/// E_scale by the O(k²) definition on MAD-unit values.
double BruteForce(
  const Eigen::VectorXd& column, const std::vector<int>& P, const std::vector<int>& N)
{
  auto within = [&column](const std::vector<int>& set)
  {
    double sum = 0.0;
    for (size_t i = 0; i < set.size(); ++i)
    {
      for (size_t j = i + 1; j < set.size(); ++j)
      {
        sum += std::abs(column[set[i]] - column[set[j]]);
      }
    }
    return sum;
  };
  double cross = 0.0;
  for (int x : P)
  {
    for (int y : N)
    {
      cross += std::abs(column[x] - column[y]);
    }
  }
  return (1.0 + within(P) + within(N)) / (1.0 + cross);
}

/// A model whose signature does not change with scale (two samples), values as given.
SimilarityModel Flat(const std::vector<double>& values)
{
  Eigen::MatrixXd S(static_cast<Eigen::Index>(values.size()), 2);
  for (size_t i = 0; i < values.size(); ++i)
  {
    S.row(static_cast<Eigen::Index>(i)).setConstant(values[i]);
  }
  SimilarityModel model;
  EXPECT_NO_THROW(model.SetSignature("S", S, Eigen::Vector2d(0.0, 1.0), ScaleKind::Linear));
  return model;
}
} // namespace

TEST(SimilarityModel, ObjectiveEqualsBruteForceAndRefinementNeverWorse)
{
  std::mt19937 random(7);
  std::normal_distribution<double> normal;
  const int n = 300, a = 12;
  Eigen::MatrixXd S(n, a);
  for (int v = 0; v < n; ++v)
  {
    const double base = normal(random);
    for (int j = 0; j < a; ++j)
    {
      S(v, j) = base * (1.0 + 0.2 * j) + 0.3 * normal(random) + (v < 40 ? 0.1 * j : 0.0);
    }
  }
  Eigen::VectorXd scales = Eigen::VectorXd::LinSpaced(a, 0.01, 10.0);
  SimilarityModel model;
  ASSERT_NO_THROW(model.SetSignature("S", S, scales, ScaleKind::Log));
  std::vector<signed char> labels(n, Unlabeled);
  std::vector<int> P, N;
  for (int v = 0; v < 40; ++v)
  {
    labels[v] = SimilarLabel;
    P.push_back(v);
  }
  for (int v = 40; v < 75; ++v)
  {
    labels[v] = DissimilarLabel;
    N.push_back(v);
  }
  SimilarityResult result;
  ASSERT_NO_THROW(model.Evaluate(labels, {}, result));
  ASSERT_EQ(result.Objective.size(), a);
  for (int j = 0; j < a; ++j)
  {
    const double expected = BruteForce(model.Signature().Values().col(j), P, N);
    EXPECT_NEAR(result.Objective[j], expected, 1e-10 * expected) << "scale " << j;
  }
  EXPECT_LE(result.ChosenObjective, result.CoarseObjective);
  EXPECT_EQ(result.CoarseObjective, result.Objective.minCoeff());
  // The chosen objective is the objective at the chosen scale.
  Eigen::VectorXd column;
  model.Signature().Column(result.Set.GridScale, column);
  EXPECT_NEAR(result.ChosenObjective, BruteForce(column, P, N), 1e-10 * result.ChosenObjective);
  EXPECT_NEAR(result.Set.Scale, std::exp(result.Set.GridScale), 1e-12 * result.Set.Scale);
  // Without refinement the best sample is kept.
  SimilarityOptions coarse;
  coarse.Refine = false;
  SimilarityResult unrefined;
  ASSERT_NO_THROW(model.Evaluate(labels, coarse, unrefined));
  EXPECT_EQ(unrefined.ChosenObjective, unrefined.CoarseObjective);
}

TEST(SimilarityModel, Falloff)
{
  EXPECT_DOUBLE_EQ(Falloff(0.0), 1.0);
  EXPECT_NEAR(Falloff(1.0 / 3.0 - 1e-12), 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(Falloff(1.0 / 3.0), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(Falloff(1.0 - 1e-12), 0.0, 1e-9);
  EXPECT_EQ(Falloff(1.0), 0.0);
  EXPECT_EQ(Falloff(2.0), 0.0);
  EXPECT_DOUBLE_EQ(FalloffDerivative(0.0), 0.0);
  EXPECT_NEAR(FalloffDerivative(1.0 / 3.0 - 1e-12), -2.0, 1e-9); // C¹ at 1/3
  EXPECT_NEAR(FalloffDerivative(1.0 / 3.0), -2.0, 1e-12);
  EXPECT_NEAR(FalloffDerivative(1.0 - 1e-12), 0.0, 1e-9); // and at 1
  // The derivative is the derivative.
  for (double p : { 0.1, 0.3, 0.5, 0.9 })
  {
    EXPECT_NEAR((Falloff(p + 1e-7) - Falloff(p - 1e-7)) / 2e-7, FalloffDerivative(p), 1e-6);
  }
}

// Figure 5 on hand-made 1-D values: similar 1 and 2, dissimilar 1.4 (inside) and 3 (outside),
// unlabeled 1.1 (nearest: similar 1), 1.35 and 1.5 (nearest: dissimilar 1.4), 2.5 (outside).
TEST(SimilarityModel, ExceptionRules)
{
  const std::vector<double> values = { 1.0, 2.0, 1.4, 3.0, 1.1, 1.35, 1.5, 2.5 };
  SimilarityModel model = Flat(values);
  const double unit = model.Signature().Unit();
  const std::vector<signed char> labels = { SimilarLabel, SimilarLabel, DissimilarLabel,
    DissimilarLabel, Unlabeled, Unlabeled, Unlabeled, Unlabeled };
  SimilarityResult result;
  ASSERT_NO_THROW(model.Evaluate(labels, {}, result));
  EXPECT_NEAR(result.Set.IntervalMin * unit, 1.0, 1e-12);
  EXPECT_NEAR(result.Set.IntervalMax * unit, 2.0, 1e-12);
  EXPECT_EQ(result.PushedDissimilar, 1);
  EXPECT_EQ(result.PushedUnlabeled, 2);
  ASSERT_EQ(result.Set.Bumps.size(), 3u);
  // o = −(d + w/2 + ε): d = 0.4 to the lower end, w = 0.4 to the nearest similar value.
  const double offset = -(0.4 / unit + 0.2 / unit + 1e-7);
  std::vector<int> pushed;
  for (const Bump& bump : result.Set.Bumps)
  {
    pushed.push_back(bump.Vertex);
    EXPECT_NEAR(bump.Offset, offset, 1e-12);
    EXPECT_NEAR(bump.Width, 1.0, 1e-12); // the other scale bound (t_s is at the first)
  }
  std::sort(pushed.begin(), pushed.end());
  EXPECT_EQ(pushed, (std::vector<int>{ 2, 5, 6 })); // none pushed twice
  // The dissimilar vertex lands exactly w/2 + ε below the interval.
  EXPECT_NEAR(result.Score[2], -(0.2 / unit + 1e-7), 1e-12);
  // 1.35 and 1.5 leave with their dissimilar value (to 0.75 and 0.9 − ε); 1.1 stays.
  const std::vector<unsigned char> expected = { 1, 1, 0, 0, 1, 0, 0, 0 };
  EXPECT_EQ(result.Similar, expected);
}

TEST(SimilarityModel, SingleSimilarVertexInterval)
{
  // s0 = 2 with dissimilar 1 below and 5 above: [1.5, 3.5]; without the one above, the mesh's
  // maximum (6) stands in: [1.5, 4].
  SimilarityModel model = Flat({ 2.0, 1.0, 5.0, 6.0, 3.0, 0.0 });
  const double unit = model.Signature().Unit();
  SimilarityResult result;
  std::vector<signed char> labels = { SimilarLabel, DissimilarLabel, DissimilarLabel, Unlabeled,
    Unlabeled, Unlabeled };
  ASSERT_NO_THROW(model.Evaluate(labels, {}, result));
  EXPECT_NEAR(result.Set.IntervalMin * unit, 1.5, 1e-12);
  EXPECT_NEAR(result.Set.IntervalMax * unit, 3.5, 1e-12);
  EXPECT_EQ(result.Similar, (std::vector<unsigned char>{ 1, 0, 0, 0, 1, 0 }));
  labels[2] = Unlabeled;
  ASSERT_NO_THROW(model.Evaluate(labels, {}, result));
  EXPECT_NEAR(result.Set.IntervalMin * unit, 1.5, 1e-12);
  EXPECT_NEAR(result.Set.IntervalMax * unit, 4.0, 1e-12);
}

TEST(SimilarityModel, CommittedBumpsAndTheirWidth)
{
  const int a = 11;
  Eigen::MatrixXd S(5, a);
  for (int j = 0; j < a; ++j)
  {
    const double u = 0.1 * j;
    S.col(j) << 1.0, 2.0, 1.5 + 2.0 * std::abs(u - 0.3), 4.0, 1.6;
  }
  SimilarityModel model;
  ASSERT_NO_THROW(
    model.SetSignature("S", S, Eigen::VectorXd::LinSpaced(a, 0.0, 1.0), ScaleKind::Linear));
  const double unit = model.Signature().Unit();
  // A set committed at u = 0.3 with one bump on vertex 4 (width 0.3: the nearer bound, 0).
  RelationSet set;
  set.GridScale = 0.3;
  set.Scale = 0.3;
  set.IntervalMin = 1.0 / unit;
  set.IntervalMax = 2.0 / unit;
  set.Bumps.push_back({ 4, 0.3, 5.0, 0.3 });
  model.Commit(set);
  Eigen::VectorXd column;
  for (double u : { 0.3, 0.35, 0.4, 0.5, 0.6, 0.9, 0.1, 0.0 })
  {
    model.Signature().Column(u, column);
    const double p = std::abs(u - 0.3) / 0.3;
    EXPECT_NEAR(column[4], 1.6 / unit + 5.0 * Falloff(p), 1e-12) << u;
  }
  // A later set's bumps: width = distance to the closest of the earlier scale and the bounds.
  const std::vector<signed char> labels = { SimilarLabel, SimilarLabel, DissimilarLabel, Unlabeled,
    Unlabeled };
  SimilarityResult later;
  ASSERT_NO_THROW(model.Evaluate(labels, {}, later));
  const double us = later.Set.GridScale;
  const double expectedWidth = std::min({ us - 0.0, 1.0 - us, std::abs(us - 0.3) });
  for (const Bump& bump : later.Set.Bumps)
  {
    EXPECT_NEAR(bump.Width, expectedWidth, 1e-12);
    EXPECT_EQ(bump.Center, us);
  }
  // The objective sees the committed bump: at u = 0.3 vertex 4 is far from every label.
  model.ClearCommitted();
  model.Signature().Column(0.3, column);
  EXPECT_NEAR(column[4], 1.6 / unit, 1e-12);
}

TEST(SimilarityModel, UnitsDoNotMatter)
{
  std::mt19937 random(3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::MatrixXd S(200, 8);
  for (int v = 0; v < 200; ++v)
  {
    for (int j = 0; j < 8; ++j)
    {
      S(v, j) = std::sin(0.05 * v * (j + 1)) + 0.1 * uniform(random);
    }
  }
  std::vector<signed char> labels(200, Unlabeled);
  for (int v = 0; v < 10; ++v)
  {
    labels[v] = SimilarLabel;
    labels[100 + v] = DissimilarLabel;
  }
  const Eigen::VectorXd scales = Eigen::VectorXd::LinSpaced(8, 1.0, 8.0);
  SimilarityModel metres, millimetres;
  ASSERT_NO_THROW(metres.SetSignature("S", S, scales, ScaleKind::Log));
  ASSERT_NO_THROW(millimetres.SetSignature("S", 1000.0 * S, scales, ScaleKind::Log));
  SimilarityResult a, b;
  ASSERT_NO_THROW(metres.Evaluate(labels, {}, a));
  ASSERT_NO_THROW(millimetres.Evaluate(labels, {}, b));
  EXPECT_NEAR(a.Set.Scale, b.Set.Scale, 1e-9 * a.Set.Scale);
  EXPECT_EQ(a.Similar, b.Similar);
  EXPECT_NEAR(a.Set.IntervalMin * metres.Signature().Unit() * 1000.0,
    b.Set.IntervalMin * millimetres.Signature().Unit(), 1e-9);
}

TEST(SimilarityModel, PersistenceRoundTripAndErrors)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int n = 120;
  Eigen::MatrixXd S(n, 6);
  for (int v = 0; v < n; ++v)
  {
    for (int j = 0; j < 6; ++j)
    {
      S(v, j) = std::cos(0.1 * v + 0.3 * j) + 0.05 * uniform(random);
    }
  }
  const Eigen::VectorXd scales = Eigen::VectorXd::LinSpaced(6, 0.1, 0.6);
  SimilarityModel model;
  ASSERT_NO_THROW(model.SetSignature("SSDS", S, scales, ScaleKind::LogLength));
  std::vector<signed char> labels(n, Unlabeled);
  for (int v = 0; v < 8; ++v)
  {
    labels[v] = SimilarLabel;
    labels[60 + v] = DissimilarLabel;
  }
  SimilarityResult first;
  ASSERT_NO_THROW(model.Evaluate(labels, {}, first));
  model.Commit(first.Set);
  std::vector<signed char> next(n, Unlabeled);
  next[30] = next[31] = SimilarLabel;
  SimilarityResult before;
  ASSERT_NO_THROW(model.Evaluate(next, {}, before));

  const int faces = 50;
  std::vector<int> faceLabels(faces, 0);
  faceLabels[3] = 1;
  faceLabels[7] = 2;
  const std::string path = test::ScratchFile("model.json");
  ASSERT_NO_THROW(model.Save(path, faceLabels));
  SimilarityModel loaded;
  ASSERT_NO_THROW(loaded.SetSignature("SSDS", S, scales, ScaleKind::LogLength));
  std::vector<int> loadedLabels;
  ASSERT_NO_THROW(loaded.Load(path, faces, loadedLabels));
  EXPECT_EQ(loadedLabels, faceLabels);
  ASSERT_EQ(loaded.Committed().size(), 1u);
  SimilarityResult after;
  ASSERT_NO_THROW(loaded.Evaluate(next, {}, after));
  EXPECT_EQ(after.Similar, before.Similar); // bit for bit
  EXPECT_EQ(after.Score, before.Score);
  EXPECT_EQ(after.Set.GridScale, before.Set.GridScale);

  // Another mesh, another signature, wrong face count, truncated or corrupt files: errors, and
  // the model is unchanged.
  auto unchanged = [&](SimilarityModel& target, const std::string& file, int faceCount)
  {
    std::vector<int> out = { 42 };
    const std::string error = ErrorOf([&] { target.Load(file, faceCount, out); });
    EXPECT_FALSE(error.empty());
    EXPECT_EQ(out, std::vector<int>{ 42 });
    return error;
  };
  SimilarityModel other;
  ASSERT_NO_THROW(other.SetSignature("SSDS", S.topRows(100), scales, ScaleKind::LogLength));
  EXPECT_NE(unchanged(other, path, faces).find("120 vertices"), std::string::npos);
  EXPECT_TRUE(other.Committed().empty());
  SimilarityModel changed;
  ASSERT_NO_THROW(changed.SetSignature("SSDS", 1.01 * S, scales, ScaleKind::LogLength));
  EXPECT_NE(unchanged(changed, path, faces).find("checksum"), std::string::npos);
  EXPECT_NE(unchanged(loaded, path, faces + 1).find("faces"), std::string::npos);
  EXPECT_EQ(loaded.Committed().size(), 1u);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string truncated = test::ScratchFile("model_truncated.json");
  std::ofstream(truncated) << text.substr(0, text.size() / 2);
  unchanged(loaded, truncated, faces);
  const std::string corrupt = test::ScratchFile("model_corrupt.json");
  std::string bad = text;
  const size_t at = bad.find("\"version\": 1");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, 12, "\"version\": 9");
  std::ofstream(corrupt) << bad;
  EXPECT_NE(unchanged(loaded, corrupt, faces).find("version"), std::string::npos);
  unchanged(loaded, test::ScratchFile("does_not_exist.json"), faces);
  EXPECT_EQ(loaded.Committed().size(), 1u);
  SimilarityResult still;
  ASSERT_NO_THROW(loaded.Evaluate(next, {}, still));
  EXPECT_EQ(still.Similar, before.Similar);
}

TEST(SimilarityModel, BadInput)
{
  SimilarityModel model;
  SimilarityResult result;
  EXPECT_NE(ErrorOf(
              [&] {
                model.Evaluate({ SimilarLabel, Unlabeled }, {}, result);
              })
              .find("no signature"),
    std::string::npos);
  EXPECT_NE(ErrorOf(
              [&]
              {
                model.SetSignature(
                  "S", Eigen::MatrixXd::Ones(4, 1), Eigen::VectorXd::Ones(1), ScaleKind::Linear);
              })
              .find("at least 2"),
    std::string::npos);
  EXPECT_NE(ErrorOf(
              [&] {
                model.SetSignature(
                  "S", Eigen::MatrixXd::Ones(4, 2), Eigen::Vector2d(1, 2), ScaleKind::Linear);
              })
              .find("constant"),
    std::string::npos);
  EXPECT_NE(ErrorOf(
              [&]
              {
                model.SetSignature(
                  "S", Eigen::MatrixXd::Random(4, 2), Eigen::Vector2d(2, 1), ScaleKind::Linear);
              })
              .find("increase"),
    std::string::npos);
  EXPECT_FALSE(model.HasSignature());
  model = Flat({ 1, 2, 3, 4 });
  EXPECT_NE(ErrorOf(
              [&] {
                model.Evaluate({ Unlabeled, Unlabeled, DissimilarLabel, Unlabeled }, {}, result);
              })
              .find("no similar"),
    std::string::npos);
  EXPECT_NE(ErrorOf(
              [&] {
                model.Evaluate(
                  { SimilarLabel, SimilarLabel, DissimilarLabel, DissimilarLabel }, {}, result);
              })
              .find("every vertex"),
    std::string::npos);
  EXPECT_NE(ErrorOf(
              [&] {
                model.Evaluate({ SimilarLabel, Unlabeled }, {}, result);
              })
              .find("vertex labels"),
    std::string::npos);

  // Face labels to vertex labels: adjacent strokes leave the shared vertices unlabeled.
  FaceMatrix F(2, 3);
  F << 0, 1, 2, 1, 3, 2;
  std::vector<signed char> vertexLabels;
  int conflicts = -1;
  EXPECT_NO_THROW(SimilarityModel::VertexLabels(F, 4, { 1, 2 }, vertexLabels, conflicts));
  EXPECT_EQ(conflicts, 2);
  EXPECT_EQ(vertexLabels, (std::vector<signed char>{ 1, 0, 0, 2 }));
  EXPECT_NE(ErrorOf(
              [&] {
                SimilarityModel::VertexLabels(F, 4, { 1, 3 }, vertexLabels, conflicts);
              })
              .find("label 3"),
    std::string::npos);
  EXPECT_THROW(SimilarityModel::VertexLabels(F, 4, { 1 }, vertexLabels, conflicts), selfsim::Error);
}

// The multi-scale classification on a hand-made signature (10 samples): inside at half the
// samples is enough, the margin and the quantile act on each sample's interval, a dissimilar
// curve removes only the curves much nearer to it, and dissimilar labels never add vertices.
TEST(SimilarityModel, MultiScaleClassification)
{
  const int a = 10, background = 100;
  const int n = 18 + background;
  Eigen::MatrixXd S(n, a);
  for (int v = 0; v < 10; ++v)
  {
    S.row(v).setConstant(1.0 + 0.01 * v); // P: [1.00, 1.09] at every sample
  }
  S.row(10).setConstant(1.05); // inside everywhere
  S.row(11).setConstant(1.05);
  S.row(11).tail(5).setConstant(3.0); // inside at 5 of 10
  S.row(12).setConstant(1.05);
  S.row(12).tail(6).setConstant(3.0); // inside at 4 of 10
  S.row(13).setConstant(1.095);       // inside by the margin only
  S.row(14).setConstant(1.5);         // an outlying similar vertex
  S.row(15).setConstant(1.3);         // inside only because of 14
  S.row(16).setConstant(1.41);        // dissimilar
  S.row(17).setConstant(1.4);         // a copy of 16
  for (int i = 0; i < background; ++i)
  {
    S.row(18 + i).setConstant(5.0 + 0.1 * i);
  }
  SimilarityModel model;
  ASSERT_NO_THROW(
    model.SetSignature("S", S, Eigen::VectorXd::LinSpaced(a, 0.0, 1.0), ScaleKind::Linear));
  std::vector<signed char> labels(static_cast<size_t>(n), Unlabeled);
  for (int v = 0; v < 10; ++v)
  {
    labels[static_cast<size_t>(v)] = SimilarLabel;
  }
  SimilarityOptions options;
  options.Method = ClassificationMethod::MultiScale;
  SimilarityResult result;
  auto similar = [&](int v) { return result.Similar[static_cast<size_t>(v)] != 0; };
  auto consistent = [&]()
  {
    for (int v = 0; v < n; ++v)
    {
      EXPECT_EQ(similar(v), result.Score[v] >= 0.0) << v; // labeled vertices too
    }
  };
  ASSERT_NO_THROW(model.Evaluate(labels, options, result));
  consistent();
  EXPECT_TRUE(similar(10));
  EXPECT_TRUE(similar(11));
  EXPECT_FALSE(similar(12));
  EXPECT_TRUE(similar(13));
  EXPECT_FALSE(similar(15));
  EXPECT_FALSE(similar(20));
  options.IntervalMargin = 0.0;
  ASSERT_NO_THROW(model.Evaluate(labels, options, result));
  EXPECT_FALSE(similar(13));
  EXPECT_TRUE(similar(10));

  // The outlier widens every interval to 1.5; the quantile takes it out again.
  options = SimilarityOptions();
  options.Method = ClassificationMethod::MultiScale;
  labels[14] = SimilarLabel;
  ASSERT_NO_THROW(model.Evaluate(labels, options, result));
  EXPECT_TRUE(similar(15));
  EXPECT_TRUE(similar(17));
  options.IntervalQuantile = 0.1;
  ASSERT_NO_THROW(model.Evaluate(labels, options, result));
  consistent(); // 14, labeled similar, lies outside its own trimmed intervals
  EXPECT_FALSE(similar(15));
  EXPECT_TRUE(similar(10));
  options.IntervalQuantile = 0.0;

  // 16 dissimilar: its copy 17 goes (0.01 from 16, 0.1 from the nearest similar curve), the
  // similar set's own copies stay; without reach only 16 itself goes.
  ASSERT_NO_THROW(model.Evaluate(labels, options, result));
  const std::vector<unsigned char> before = result.Similar;
  labels[16] = DissimilarLabel;
  ASSERT_NO_THROW(model.Evaluate(labels, options, result));
  consistent();
  EXPECT_FALSE(similar(16));
  EXPECT_FALSE(similar(17));
  EXPECT_TRUE(similar(10));
  EXPECT_TRUE(similar(15));
  for (int v = 0; v < n; ++v)
  {
    EXPECT_LE(result.Similar[static_cast<size_t>(v)], before[static_cast<size_t>(v)]) << v;
  }
  options.DissimilarReach = 0.0;
  ASSERT_NO_THROW(model.Evaluate(labels, options, result));
  EXPECT_FALSE(similar(16));
  EXPECT_TRUE(similar(17));

  // Options out of range are refused; one similar vertex still has copies.
  SimilarityOptions bad = options;
  bad.IntervalQuantile = 0.5;
  EXPECT_THROW(model.Evaluate(labels, bad, result), selfsim::Error);
  bad = options;
  bad.ScaleFraction = std::nan("");
  EXPECT_THROW(model.Evaluate(labels, bad, result), selfsim::Error);
  {
    std::vector<signed char> one(static_cast<size_t>(n), Unlabeled);
    one[10] = SimilarLabel;
    ASSERT_NO_THROW(model.Evaluate(one, options, result));
    EXPECT_TRUE(similar(5)); // 1.05 against 1.05: the same curve
    EXPECT_TRUE(similar(0)); // 1.00: within a tenth of a MAD unit
    EXPECT_FALSE(similar(20));
  }

  // Committed: 16's relation is remembered, so 17 stays out of a later query without labels
  // on 16.
  options.DissimilarReach = 0.25;
  ASSERT_NO_THROW(model.Evaluate(labels, options, result));
  model.Commit(result.Set);
  labels[16] = Unlabeled;
  ASSERT_NO_THROW(model.Evaluate(labels, options, result));
  EXPECT_FALSE(similar(17));
  EXPECT_FALSE(similar(16));
}

// A vertex of a similar and a dissimilar face: unlabeled by default, similar with similarWins.
TEST(SimilarityModel, ConflictsSimilarWins)
{
  FaceMatrix F(2, 3);
  F << 0, 1, 2, 1, 3, 2;
  std::vector<signed char> labels;
  int conflicts = 0;
  ASSERT_NO_THROW(SimilarityModel::VertexLabels(F, 4, { 1, 2 }, labels, conflicts));
  EXPECT_EQ(conflicts, 2);
  EXPECT_EQ(
    labels, (std::vector<signed char>{ SimilarLabel, Unlabeled, Unlabeled, DissimilarLabel }));
  ASSERT_NO_THROW(SimilarityModel::VertexLabels(F, 4, { 1, 2 }, labels, conflicts, true));
  EXPECT_EQ(conflicts, 2);
  EXPECT_EQ(labels,
    (std::vector<signed char>{ SimilarLabel, SimilarLabel, SimilarLabel, DissimilarLabel }));
}
