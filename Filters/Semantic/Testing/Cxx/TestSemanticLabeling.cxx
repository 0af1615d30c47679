// SPDX-License-Identifier: GPL-3.0-or-later
// The semantic labeling's classifier (its trees against XGBoost's own predictions, the file round
// trip and its errors, margin bounds over boxes) and the exact search (branch and bound against
// exhaustive enumeration under arbitrary classifiers).
#include "selfsimError.h"
#include "selfsimHeatGeodesics.h"
#include "selfsimSemanticClassifier.h"
#include "selfsimSemanticLabeling.h"
#include "selfsimSemanticSegments.h"
#include "selfsimTestMeshes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <xgboost/c_api.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace selfsim;

namespace
{
// Rows of three noisy classes in four features (the last often missing), padded with zero
// columns to `columns` (a classifier's layout: 4 per label, then the geometric ones).
Eigen::MatrixXd ThreeClasses(int rows, unsigned seed, int columns, std::vector<int>& y)
{
  Eigen::MatrixXd X;
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 0.6);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  X.resize(rows, 4);
  y.resize(static_cast<size_t>(rows));
  for (int r = 0; r < rows; ++r)
  {
    const int c = r % 3;
    y[static_cast<size_t>(r)] = c;
    X(r, 0) = c + noise(random);
    X(r, 1) = (c == 2 ? 1.0 : -1.0) + noise(random);
    X(r, 2) = noise(random);
    X(r, 3) = uniform(random) < 0.3 ? std::nan("") : c * 0.5 + noise(random);
  }
  Eigen::MatrixXd padded = Eigen::MatrixXd::Zero(rows, columns);
  padded.leftCols(4) = X;
  return padded;
}

SemanticFeatureLayout LayoutOf(int labels, int geometric, bool includeOwn)
{
  SemanticFeatureLayout layout;
  for (int l = 0; l < labels; ++l)
  {
    layout.Labels.push_back("part" + std::to_string(l));
  }
  for (int g = 0; g < geometric; ++g)
  {
    layout.Geometric.push_back("signal" + std::to_string(g));
  }
  layout.IncludeOwnSegment = includeOwn;
  return layout;
}

// XGBoost's own probabilities for rows, from the model the classifier file holds.
std::vector<float> XGBoostProbabilities(const std::string& file, const Eigen::MatrixXd& X)
{
  const std::string model = nlohmann::json::parse(file).at("xgboost").dump();
  BoosterHandle booster = nullptr;
  EXPECT_EQ(XGBoosterCreate(nullptr, 0, &booster), 0);
  EXPECT_EQ(XGBoosterLoadModelFromBuffer(booster, model.data(), model.size()), 0);
  std::vector<float> data(static_cast<size_t>(X.size()));
  for (Eigen::Index r = 0; r < X.rows(); ++r)
  {
    for (Eigen::Index c = 0; c < X.cols(); ++c)
    {
      data[static_cast<size_t>(r * X.cols() + c)] = static_cast<float>(X(r, c));
    }
  }
  DMatrixHandle matrix = nullptr;
  EXPECT_EQ(XGDMatrixCreateFromMat(data.data(), X.rows(), X.cols(), std::nanf(""), &matrix), 0);
  bst_ulong length = 0;
  const float* out = nullptr;
  EXPECT_EQ(XGBoosterPredict(booster, matrix, 0, 0, 0, &length, &out), 0);
  std::vector<float> result(out, out + length);
  XGDMatrixFree(matrix);
  XGBoosterFree(booster);
  return result;
}
} // namespace

TEST(SemanticClassifier, TreesPredictAsXGBoostInBothModes)
{
  // Three labels: 12 features, the informative ones first, and one a multiple of another.
  std::vector<int> y;
  Eigen::MatrixXd rows = ThreeClasses(150, 1, 12, y);
  rows.col(5) = rows.col(0) * 2.0;
  for (auto mode : { SemanticClassifierOptions::RandomForest, SemanticClassifierOptions::Boosted })
  {
    SemanticClassifierOptions options;
    options.Mode = mode;
    options.NumberOfTrees = mode == SemanticClassifierOptions::Boosted ? 30 : 60;
    const SemanticFeatureLayout layout = LayoutOf(3, 0, true);
    const SemanticClassifier classifier = SemanticClassifier::Train(rows, y, layout, options);
    EXPECT_EQ(classifier.Trees().NumberOfClasses(), 3);
    EXPECT_EQ(classifier.Trees().NumberOfFeatures(), 12);
    EXPECT_EQ(classifier.Trees().NumberOfTrees(), 3 * options.NumberOfTrees);
    const std::vector<float> expected = XGBoostProbabilities(classifier.ToJson(), rows);
    ASSERT_EQ(expected.size(), static_cast<size_t>(rows.rows() * 3));
    int correct = 0;
    double worst = 0.0;
    for (Eigen::Index r = 0; r < rows.rows(); ++r)
    {
      const Eigen::RowVectorXd row = rows.row(r);
      double p[3];
      classifier.Trees().Probabilities(row.data(), p);
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(worst, std::abs(p[c] - expected[static_cast<size_t>(3 * r + c)]));
      }
      correct += std::max_element(p, p + 3) - p == y[static_cast<size_t>(r)];
    }
    EXPECT_LT(worst, 2e-6) << "our trees against XGBoost's prediction";
    EXPECT_GT(correct, 120) << "training accuracy of separable classes";
    // Deterministic: the same data and seed give the same file.
    EXPECT_EQ(SemanticClassifier::Train(rows, y, layout, options).ToJson(), classifier.ToJson());
  }
}

TEST(SemanticClassifier, FileRoundTripAndItsErrors)
{
  std::vector<int> y;
  const Eigen::MatrixXd rows = ThreeClasses(90, 2, 13, y);
  SemanticClassifierOptions options;
  options.NumberOfTrees = 20;
  const SemanticClassifier classifier =
    SemanticClassifier::Train(rows, y, LayoutOf(3, 1, false), options);
  const std::string text = classifier.ToJson();
  const SemanticClassifier loaded = SemanticClassifier::FromJson(text, "model.json");
  EXPECT_EQ(loaded.ToJson(), text);
  EXPECT_TRUE(loaded.Layout() == classifier.Layout());
  EXPECT_FALSE(loaded.Layout().IncludeOwnSegment);
  for (Eigen::Index r = 0; r < rows.rows(); ++r)
  {
    const Eigen::RowVectorXd row = rows.row(r);
    double a[3], b[3];
    classifier.Trees().Probabilities(row.data(), a);
    loaded.Trees().Probabilities(row.data(), b);
    EXPECT_EQ(std::vector<double>(a, a + 3), std::vector<double>(b, b + 3));
  }
  auto message = [](const std::string& file)
  {
    try
    {
      SemanticClassifier::FromJson(file, "bad.json");
    }
    catch (const Error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(text.substr(0, text.size() / 2)).find("cut short"), std::string::npos);
  EXPECT_NE(message("{\"format\": \"something else\"}").find("not a SelfSim classifier"),
    std::string::npos);
  EXPECT_NE(message("[1, 2]").find("not a SelfSim classifier"), std::string::npos);
  nlohmann::json file = nlohmann::json::parse(text);
  file["labels"][0] = "renamed";
  EXPECT_NE(message(file.dump()).find("checksum"), std::string::npos);
  file = nlohmann::json::parse(text);
  file["version"] = 99;
  EXPECT_NE(message(file.dump()).find("newer"), std::string::npos);
  file = nlohmann::json::parse(text);
  file.erase("training");
  EXPECT_NE(message(file.dump()).find("bad.json"), std::string::npos);
  // A damaged tree with a recomputed checksum is still refused by the tree checks.
  const std::string damaged = [&]
  {
    nlohmann::json f = nlohmann::json::parse(text);
    f["xgboost"]["learner"]["gradient_booster"]["model"]["trees"][0]["split_indices"][0] = 500;
    f["xgboost"]["learner"]["gradient_booster"]["model"]["trees"][0]["left_children"][0] = 0;
    return f.dump();
  }();
  EXPECT_NE(message(damaged).find("bad.json"), std::string::npos);
  // Training errors.
  EXPECT_THROW(SemanticClassifier::Train(rows, y, LayoutOf(2, 0, true), options), Error);
  std::vector<int> outOfRange = y;
  outOfRange[0] = 3;
  EXPECT_THROW(SemanticClassifier::Train(rows, outOfRange, LayoutOf(3, 1, true), options), Error);
  EXPECT_THROW(
    SemanticClassifier::Train(Eigen::MatrixXd(0, 13), {}, LayoutOf(3, 1, true), options), Error);
}

TEST(SemanticClassifier, MarginBoundsHoldEveryPointOfTheBox)
{
  std::vector<int> y;
  const Eigen::MatrixXd rows = ThreeClasses(120, 3, 12, y);
  SemanticClassifierOptions options;
  options.NumberOfTrees = 40;
  const SemanticClassifier classifier =
    SemanticClassifier::Train(rows, y, LayoutOf(3, 0, true), options);
  const TreeEnsemble& trees = classifier.Trees();
  std::mt19937 random(4);
  std::uniform_real_distribution<double> uniform(-2.0, 3.0);
  using Box = TreeEnsemble::FeatureBox;
  for (int trial = 0; trial < 200; ++trial)
  {
    std::vector<Box> boxes(12);
    for (int f = 0; f < 12; ++f)
    {
      double a = uniform(random), b = uniform(random);
      if (a > b)
      {
        std::swap(a, b);
      }
      const int kind = static_cast<int>(random() % 4);
      boxes[static_cast<size_t>(f)] = kind == 0 ? Box{ a, a, Box::Present }
        : kind == 1                             ? Box{ a, b, Box::Present }
        : kind == 2                             ? Box{ a, b, Box::MaybeMissing }
                                                : Box{ 0.0, 0.0, Box::Missing };
    }
    double low[3], high[3];
    trees.MarginBounds(boxes.data(), low, high);
    for (int point = 0; point < 20; ++point)
    {
      std::vector<double> x(12);
      for (int f = 0; f < 12; ++f)
      {
        const Box& box = boxes[static_cast<size_t>(f)];
        const bool missing =
          box.Presence == Box::Missing || (box.Presence == Box::MaybeMissing && random() % 2 == 0);
        x[static_cast<size_t>(f)] = missing ? std::nan("")
          : point == 0                      ? box.Low
          : point == 1                      ? box.High
                       : box.Low + (box.High - box.Low) * (random() % 1000) / 999.0;
      }
      double margins[3];
      trees.Margins(x.data(), margins);
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_GE(margins[c], low[c] - 1e-12);
        ASSERT_LE(margins[c], high[c] + 1e-12);
      }
    }
  }
}

namespace
{
// An icosphere cut into segments by the octant of the face centroid (up to 8) or by bands.
std::vector<std::vector<int>> Pieces(const TriangleMesh& sphere, int count)
{
  std::vector<std::vector<int>> pieces(static_cast<size_t>(count));
  for (int f = 0; f < sphere.NumberOfFaces(); ++f)
  {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      c += sphere.Vertices.row(sphere.Faces(f, k)).transpose();
    }
    const double angle = std::atan2(c.y(), c.x()) + M_PI;
    const int sector = std::min(count - 2, static_cast<int>(angle / (2.0 * M_PI) * (count - 1)));
    pieces[static_cast<size_t>(c.z() > 0.55 * c.norm() ? count - 1 : sector)].push_back(f);
  }
  return pieces;
}
} // namespace

TEST(SemanticLabeling, BranchAndBoundFindsTheExhaustiveMaximum)
{
  const TriangleMesh sphere = test::Icosphere(3);
  HeatGeodesicSolver solver;
  ASSERT_TRUE(solver.Precompute(sphere.Vertices, sphere.Faces, 0.25, true));
  std::mt19937 random(5);
  int problems = 0;
  long long exhaustiveWork = 0, searchWork = 0;
  for (int pieces : { 5, 7 })
  {
    const SegmentDistances distances =
      MeasureSegments(sphere.Vertices, sphere.Faces, Pieces(sphere, pieces), solver, 11, true);
    ASSERT_EQ(distances.NumberOfSegments(), pieces);
    for (int labels : { 2, 3, 4 })
    {
      if (std::pow(labels, pieces) > 5000)
      {
        continue;
      }
      for (bool includeOwn : { true, false })
      {
        for (int geometric : { 0, 2 })
        {
          // A classifier trained on the features of random labelings with random classes: no
          // structure the search could lean on.
          LabelingProblem problem;
          problem.Distances = &distances;
          problem.Labels = labels;
          problem.IncludeOwnSegment = includeOwn;
          problem.Geometric = Eigen::MatrixXd::Random(pieces, geometric);
          const SemanticFeatureLayout layout = LayoutOf(labels, geometric, includeOwn);
          Eigen::MatrixXd rows(40 * pieces, layout.Count());
          std::vector<int> classes;
          for (int r = 0; r < 40; ++r)
          {
            std::vector<int> labeling(static_cast<size_t>(pieces));
            for (int& l : labeling)
            {
              l = static_cast<int>(random() % labels);
            }
            for (int i = 0; i < pieces; ++i)
            {
              Eigen::RowVectorXd row(layout.Count());
              LabelingFeatures(problem, labeling, i, row.data());
              rows.row(r * pieces + i) = row;
              // Half the classifiers learn the labels as given (strong, structured: the search
              // cuts much and reuses bounds), half with a third of the classes scrambled.
              const bool scramble = problems % 4 < 2 && random() % 3 == 0;
              classes.push_back(
                scramble ? static_cast<int>(random() % labels) : labeling[static_cast<size_t>(i)]);
            }
          }
          SemanticClassifierOptions options;
          options.NumberOfTrees = 30;
          options.Seed = static_cast<std::uint64_t>(problems);
          options.Mode = problems % 2 ? SemanticClassifierOptions::Boosted
                                      : SemanticClassifierOptions::RandomForest;
          const SemanticClassifier classifier =
            SemanticClassifier::Train(rows, classes, layout, options);
          problem.Trees = &classifier.Trees();
          const LabelingResult exhaustive = ExhaustiveLabeling(problem);
          const LabelingResult search = SearchLabeling(problem);
          // With the incumbent's descents and kicks (which run only on large problems in use):
          // the same maximum, whatever incumbent the search starts from.
          const LabelingResult kicked = SearchLabeling(problem, 0, 0.0);
          ASSERT_TRUE(exhaustive.Complete && search.Complete && kicked.Complete);
          EXPECT_NEAR(kicked.LogScore, exhaustive.LogScore, 1e-9)
            << pieces << " segments, " << labels << " labels, with the local search";
          EXPECT_NEAR(LabelingLogScore(problem, kicked.Labels), kicked.LogScore, 1e-9);
          EXPECT_EQ(exhaustive.Work, static_cast<long long>(std::pow(labels, pieces) + 0.5));
          EXPECT_NEAR(search.LogScore, exhaustive.LogScore, 1e-9)
            << pieces << " segments, " << labels << " labels";
          EXPECT_NEAR(LabelingLogScore(problem, search.Labels), search.LogScore, 1e-9);
          exhaustiveWork += exhaustive.Work;
          searchWork += search.Work;
          ++problems;
        }
      }
    }
  }
  std::printf("%d problems: exhaustive %lld labelings, branch and bound %lld nodes\n", problems,
    exhaustiveWork, searchWork);
  EXPECT_GE(problems, 12);
}

TEST(SemanticLabeling, ProblemsThatDoNotFit)
{
  const TriangleMesh sphere = test::Icosphere(2);
  HeatGeodesicSolver solver;
  ASSERT_TRUE(solver.Precompute(sphere.Vertices, sphere.Faces, 0.25, true));
  const SegmentDistances distances =
    MeasureSegments(sphere.Vertices, sphere.Faces, Pieces(sphere, 4), solver, 1, true);
  std::vector<int> y;
  const Eigen::MatrixXd rows = ThreeClasses(60, 6, 12, y);
  SemanticClassifierOptions options;
  options.NumberOfTrees = 5;
  const SemanticClassifier classifier =
    SemanticClassifier::Train(rows, y, LayoutOf(3, 0, true), options);
  LabelingProblem problem;
  problem.Distances = &distances;
  problem.Trees = &classifier.Trees();
  problem.Labels = 2; // the classifier has 3
  EXPECT_THROW(SearchLabeling(problem), Error);
  problem.Labels = 3;
  problem.Geometric = Eigen::MatrixXd::Zero(4, 1); // one feature too many
  EXPECT_THROW(ExhaustiveLabeling(problem), Error);
  problem.Geometric.resize(0, 0);
  const LabelingResult limited = SearchLabeling(problem, 3);
  EXPECT_FALSE(limited.Complete);
  // Stopped at once after the local search: its labeling is the result, with its exact score
  // (the local search's cached scores are LabelingLogScore's, bit for bit).
  const LabelingResult incumbent = SearchLabeling(problem, 1, 0.0);
  EXPECT_EQ(LabelingLogScore(problem, incumbent.Labels), incumbent.LogScore);
  EXPECT_EQ(ExhaustiveLabeling(problem, 5).Work, 5);
}

#include "vtkMeshReader.h"
#include "vtkSemanticClassifier.h"
#include "vtkSemanticLabeling.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkDataArray.h>
#include <vtkSmartPointer.h>

#include <fstream>
#include <sstream>

namespace
{
/// An icosphere (level) with the cell labels "cap" (|z| of the centroid > 0.5) and "band", or
/// with every face "cap" when oneLabel.
vtkSmartPointer<vtkPolyData> Banded(int level, bool oneLabel = false)
{
  const TriangleMesh sphere = test::Icosphere(level);
  vtkSmartPointer<vtkPolyData> mesh = test::ToPolyData(sphere);
  vtkNew<vtkIntArray> labels;
  labels->SetName("SemanticLabel");
  for (int f = 0; f < sphere.NumberOfFaces(); ++f)
  {
    double z = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      z += sphere.Vertices(sphere.Faces(f, c), 2) / 3.0;
    }
    labels->InsertNextValue(oneLabel || std::abs(z) > 0.5 ? 0 : 1);
  }
  mesh->GetCellData()->AddArray(labels);
  vtkNew<vtkStringArray> names;
  names->SetName("SemanticLabelNames");
  names->InsertNextValue("cap");
  names->InsertNextValue("band");
  mesh->GetFieldData()->AddArray(names);
  return mesh;
}
} // namespace

TEST(SemanticLabeling, FiltersRefuseBadInputAndLeaveNoOutput)
{
  // Training: a mesh without labels is refused; with nothing added, or with segments of one
  // label only, there is no classifier.
  vtkNew<vtkSemanticClassifier> empty;
  EXPECT_FALSE(empty->AddTrainingMesh(test::ToPolyData(test::Icosphere(2)), "bare"));
  EXPECT_FALSE(empty->Train());
  EXPECT_FALSE(empty->IsReady());
  vtkNew<vtkSemanticClassifier> single;
  single->SetNumberOfTrees(5);
  ASSERT_TRUE(single->AddTrainingMesh(Banded(2, true), "a"));
  ASSERT_TRUE(single->AddTrainingMesh(Banded(3, true), "b"));
  EXPECT_FALSE(single->Train());
  EXPECT_FALSE(single->IsReady());

  vtkNew<vtkSemanticClassifier> classifier;
  classifier->SetNumberOfTrees(5);
  ASSERT_TRUE(classifier->AddTrainingMesh(Banded(2), "a"));
  ASSERT_TRUE(classifier->AddTrainingMesh(Banded(3), "b"));
  ASSERT_TRUE(classifier->Train());
  auto fails = [&](vtkPolyData* input, vtkSemanticClassifier* with, const char* segments)
  {
    vtkNew<vtkSemanticLabeling> labeling;
    labeling->SetInputData(input);
    labeling->SetClassifier(with);
    labeling->SetSegmentArrayName(segments);
    labeling->Update();
    return labeling->GetErrorCode() != 0 && labeling->GetOutput()->GetNumberOfPoints() == 0;
  };
  EXPECT_FALSE(fails(Banded(2), classifier, "SemanticLabel"));
  EXPECT_TRUE(fails(Banded(2), nullptr, "SemanticLabel")); // no classifier
  EXPECT_TRUE(fails(Banded(2), empty, "SemanticLabel"));   // not trained
  EXPECT_TRUE(fails(Banded(2), classifier, "SegmentId"));  // no such segment array
  // A non-manifold mesh: an edge of three faces has no geodesics across it.
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(SELFSIM_DATA_DIR "/nonmanifold_tetrahedra.off");
  reader->Update();
  vtkSmartPointer<vtkPolyData> nonManifold = reader->GetOutput();
  vtkNew<vtkIntArray> ids;
  ids->SetName("SegmentId");
  for (vtkIdType c = 0; c < nonManifold->GetNumberOfCells(); ++c)
  {
    ids->InsertNextValue(static_cast<int>(c / 4));
  }
  nonManifold->GetCellData()->AddArray(ids);
  EXPECT_TRUE(fails(nonManifold, classifier, "SegmentId"));
  vtkNew<vtkSemanticClassifier> fromNonManifold;
  vtkNew<vtkIntArray> labels;
  labels->SetName("SemanticLabel");
  for (vtkIdType c = 0; c < nonManifold->GetNumberOfCells(); ++c)
  {
    labels->InsertNextValue(static_cast<int>(c % 2));
  }
  nonManifold->GetCellData()->AddArray(labels);
  vtkNew<vtkStringArray> names;
  names->SetName("SemanticLabelNames");
  names->InsertNextValue("cap");
  names->InsertNextValue("band");
  nonManifold->GetFieldData()->AddArray(names);
  EXPECT_FALSE(fromNonManifold->AddTrainingMesh(nonManifold, "nonmanifold"));
}

// ClassifierFileName: the file's classifier labels as the object does; it is read again when the
// file changes; a missing or bad file, or a classifier set as well, is an error.
TEST(SemanticLabeling, ClassifierFromItsFile)
{
  auto trained = [](int trees)
  {
    auto classifier = vtkSmartPointer<vtkSemanticClassifier>::New();
    classifier->SetNumberOfTrees(trees);
    EXPECT_TRUE(classifier->AddTrainingMesh(Banded(2), "a"));
    EXPECT_TRUE(classifier->AddTrainingMesh(Banded(3), "b"));
    EXPECT_TRUE(classifier->Train());
    return classifier;
  };
  // The probabilities of the labeling of a banded sphere, by object or by file.
  auto probabilities = [](vtkSemanticLabeling* labeling)
  {
    labeling->Update();
    std::vector<double> values;
    vtkDataArray* array = labeling->GetErrorCode() == 0
      ? labeling->GetOutput()->GetCellData()->GetArray("SemanticLabelProbability")
      : nullptr;
    for (vtkIdType c = 0; array && c < array->GetNumberOfTuples(); ++c)
    {
      values.push_back(array->GetTuple1(c));
    }
    return values;
  };
  vtkSmartPointer<vtkSemanticClassifier> five = trained(5), two = trained(2);
  const std::string path = test::ScratchFile("labeling_classifier.json");
  ASSERT_TRUE(five->Write(path.c_str()));

  vtkNew<vtkSemanticLabeling> byObject;
  byObject->SetInputData(Banded(2));
  byObject->SetSegmentArrayName("SemanticLabel");
  byObject->SetClassifier(five);
  const std::vector<double> expected = probabilities(byObject);
  ASSERT_FALSE(expected.empty());
  vtkNew<vtkSemanticLabeling> byFile;
  byFile->SetInputData(Banded(2));
  byFile->SetSegmentArrayName("SemanticLabel");
  byFile->SetClassifierFileName(path.c_str());
  EXPECT_EQ(probabilities(byFile), expected);

  // Rewritten in place (another classifier): read again at the next update.
  ASSERT_TRUE(two->Write(path.c_str()));
  byObject->SetClassifier(two);
  const std::vector<double> other = probabilities(byObject);
  ASSERT_NE(other, expected);
  byFile->Modified();
  EXPECT_EQ(probabilities(byFile), other);

  // Errors: both set, a missing file, a file that is not a classifier; no output then.
  vtkObject::GlobalWarningDisplayOff();
  byFile->SetClassifier(five);
  EXPECT_TRUE(probabilities(byFile).empty());
  EXPECT_EQ(byFile->GetOutput()->GetNumberOfPoints(), 0);
  byFile->SetClassifier(nullptr);
  byFile->SetClassifierFileName(test::ScratchFile("no_such_classifier.json").c_str());
  EXPECT_TRUE(probabilities(byFile).empty());
  const std::string bad = test::ScratchFile("not_a_classifier.json");
  std::ofstream(bad) << "[1, 2]";
  byFile->SetClassifierFileName(bad.c_str());
  EXPECT_TRUE(probabilities(byFile).empty());
  vtkObject::GlobalWarningDisplayOn();
  byFile->SetClassifierFileName(path.c_str());
  EXPECT_EQ(probabilities(byFile), other);
  std::ostringstream printed;
  byFile->Print(printed);
  EXPECT_NE(printed.str().find("ClassifierFileName: " + path), std::string::npos);
}
