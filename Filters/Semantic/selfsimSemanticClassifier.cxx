// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimSemanticClassifier.h"

#include "selfsimError.h"

#include <nlohmann/json.hpp>
#include <xgboost/c_api.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <set>

namespace selfsim
{
namespace
{
using Json = nlohmann::json;

const char* const FormatTag = "selfsim-semantic-classifier";

float AsFloat(double x)
{
  return static_cast<float>(x);
}

// ------------------------------------------------------------------------------------------
// XGBoost's C API: every call checked, handles freed on every path.
void Check(int status, const char* what)
{
  if (status != 0)
  {
    throw Error(std::string("XGBoost failed to ") + what + ": " + XGBGetLastError());
  }
}

struct MatrixHandle
{
  DMatrixHandle Handle = nullptr;
  ~MatrixHandle()
  {
    if (this->Handle)
    {
      XGDMatrixFree(this->Handle);
    }
  }
};

struct BoosterHandleOwner
{
  BoosterHandle Handle = nullptr;
  ~BoosterHandleOwner()
  {
    if (this->Handle)
    {
      XGBoosterFree(this->Handle);
    }
  }
};

void SetParameter(BoosterHandle booster, const char* name, const std::string& value)
{
  Check(XGBoosterSetParam(booster, name, value.c_str()), "set a training parameter");
}

std::string Number(double x)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.17g", x);
  return text;
}

// ------------------------------------------------------------------------------------------
// Reading XGBoost's JSON numbers: XGBoost writes some parameters as strings ("5E-1").
double NumberOf(const Json& value, const char* what)
{
  if (value.is_number())
  {
    return value.get<double>();
  }
  if (value.is_string())
  {
    try
    {
      size_t used = 0;
      const std::string text = value.get<std::string>();
      const double x = std::stod(text, &used);
      if (used == text.size())
      {
        return x;
      }
    }
    catch (const std::exception&)
    {
    }
  }
  throw Error(std::string("the tree model's ") + what + " is not a number");
}

// A whole number in [-1, 2^31): what every count and index of the tree model must be, checked
// before it becomes an int.
int IntegerOf(const Json& value, const char* what)
{
  const double x = NumberOf(value, what);
  if (!(x == std::floor(x)) || x < -1.0 || x > 2147483647.0)
  {
    throw Error(std::string("the tree model's ") + what + " is not a whole number in range");
  }
  return static_cast<int>(x);
}

const Json& Member(const Json& object, const char* key, const char* where)
{
  if (!object.is_object() || !object.contains(key))
  {
    throw Error(std::string("the tree model has no ") + key + " in " + where);
  }
  return object.at(key);
}

std::uint64_t Fnv1a(const std::string& text)
{
  std::uint64_t hash = 1469598103934665603ULL;
  for (unsigned char c : text)
  {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  return hash;
}

std::string Hex(std::uint64_t x)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(x));
  return text;
}

const char* ModeName(SemanticClassifierOptions::ModeType mode)
{
  return mode == SemanticClassifierOptions::Boosted ? "Boosted" : "RandomForest";
}
} // namespace

// ------------------------------------------------------------------------------------------
void TreeEnsemble::Margins(const double* features, double* margins) const
{
  std::fill(margins, margins + this->Classes, 0.0);
  for (size_t t = 0; t < this->Roots.size(); ++t)
  {
    int n = this->Roots[t];
    while (this->Nodes[static_cast<size_t>(n)].Feature >= 0)
    {
      const Node& node = this->Nodes[static_cast<size_t>(n)];
      const double x = features[node.Feature];
      if (std::isnan(x))
      {
        n = node.DefaultLeft ? node.Left : node.Right;
      }
      else
      {
        n = AsFloat(x) < node.Threshold ? node.Left : node.Right;
      }
    }
    margins[this->TreeClass[t]] += this->Nodes[static_cast<size_t>(n)].Threshold;
  }
}

void TreeEnsemble::Probabilities(const double* features, double* probabilities) const
{
  this->Margins(features, probabilities);
  const double top = *std::max_element(probabilities, probabilities + this->Classes);
  double sum = 0.0;
  for (int c = 0; c < this->Classes; ++c)
  {
    probabilities[c] = std::exp(probabilities[c] - top);
    sum += probabilities[c];
  }
  for (int c = 0; c < this->Classes; ++c)
  {
    probabilities[c] /= sum;
  }
}

void TreeEnsemble::BoundTree(int n, const FeatureBox* boxes, double& low, double& high) const
{
  const Node& node = this->Nodes[static_cast<size_t>(n)];
  if (node.Feature < 0)
  {
    low = std::min(low, static_cast<double>(node.Threshold));
    high = std::max(high, static_cast<double>(node.Threshold));
    return;
  }
  const FeatureBox& box = boxes[node.Feature];
  bool left = false, right = false;
  if (box.Presence != FeatureBox::Present)
  {
    (node.DefaultLeft ? left : right) = true;
  }
  if (box.Presence != FeatureBox::Missing)
  {
    // float rounding is monotone, so float(Low) <= float(x) <= float(High) for x in the box.
    left = left || AsFloat(box.Low) < node.Threshold;
    right = right || !(AsFloat(box.High) < node.Threshold);
  }
  if (left)
  {
    this->BoundTree(node.Left, boxes, low, high);
  }
  if (right)
  {
    this->BoundTree(node.Right, boxes, low, high);
  }
}

void TreeEnsemble::MarginBounds(const FeatureBox* boxes, double* low, double* high) const
{
  std::fill(low, low + this->Classes, 0.0);
  std::fill(high, high + this->Classes, 0.0);
  for (size_t t = 0; t < this->Roots.size(); ++t)
  {
    double treeLow = std::numeric_limits<double>::infinity();
    double treeHigh = -treeLow;
    this->BoundTree(this->Roots[t], boxes, treeLow, treeHigh);
    low[this->TreeClass[t]] += treeLow;
    high[this->TreeClass[t]] += treeHigh;
  }
}

TreeEnsemble TreeEnsemble::FromXGBoostJson(const std::string& text)
{
  Json model;
  try
  {
    model = Json::parse(text);
  }
  catch (const Json::exception& e)
  {
    throw Error(std::string("the tree model is not JSON (") + e.what() + ")");
  }
  const Json& learner = Member(model, "learner", "the model");
  const Json& parameters = Member(learner, "learner_model_param", "the learner");
  TreeEnsemble ensemble;
  ensemble.Classes = IntegerOf(Member(parameters, "num_class", "the learner"), "num_class");
  ensemble.Features = IntegerOf(Member(parameters, "num_feature", "the learner"), "num_feature");
  // One scalar base score (softmax cancels it); a per-class intercept would change the
  // probabilities, and SelfSim's trees have one value per leaf.
  if (parameters.contains("base_score") && !parameters.at("base_score").is_string() &&
    !parameters.at("base_score").is_number())
  {
    throw Error("the tree model has a base score per class, which SelfSim does not read");
  }
  const Json& objective = Member(learner, "objective", "the learner");
  if (Member(objective, "name", "the objective") != "multi:softprob")
  {
    throw Error("the tree model's objective is not multi:softprob");
  }
  if (ensemble.Classes < 1 || ensemble.Features < 1)
  {
    throw Error("the tree model has no class or no feature");
  }
  const Json& booster = Member(learner, "gradient_booster", "the learner");
  if (Member(booster, "name", "the booster") != "gbtree")
  {
    throw Error("the tree model is not a gbtree model");
  }
  const Json& trees = Member(Member(booster, "model", "the booster"), "trees", "the booster");
  const Json& treeInfo =
    Member(Member(booster, "model", "the booster"), "tree_info", "the booster");
  if (!trees.is_array() || !treeInfo.is_array() || trees.size() != treeInfo.size() || trees.empty())
  {
    throw Error("the tree model's trees and their classes do not match");
  }
  for (size_t t = 0; t < trees.size(); ++t)
  {
    const Json& tree = trees[t];
    const int treeClass = IntegerOf(treeInfo[t], "tree class");
    if (treeClass < 0 || treeClass >= ensemble.Classes)
    {
      throw Error("a tree of the model belongs to no class");
    }
    const Json& left = Member(tree, "left_children", "a tree");
    const Json& right = Member(tree, "right_children", "a tree");
    const Json& conditions = Member(tree, "split_conditions", "a tree");
    const Json& indices = Member(tree, "split_indices", "a tree");
    const Json& defaults = Member(tree, "default_left", "a tree");
    const size_t nodes = left.size();
    if (nodes == 0 || right.size() != nodes || conditions.size() != nodes ||
      indices.size() != nodes || defaults.size() != nodes)
    {
      throw Error("a tree of the model has arrays of different lengths");
    }
    if (tree.contains("tree_param") && tree.at("tree_param").contains("size_leaf_vector") &&
      NumberOf(tree.at("tree_param").at("size_leaf_vector"), "leaf vector size") > 1)
    {
      throw Error("the tree model has vector leaves, which SelfSim does not read");
    }
    if (tree.contains("split_type"))
    {
      for (const Json& type : tree.at("split_type"))
      {
        if (NumberOf(type, "split type") != 0)
        {
          throw Error("the tree model has categorical splits, which SelfSim does not train");
        }
      }
    }
    const int offset = static_cast<int>(ensemble.Nodes.size());
    for (size_t k = 0; k < nodes; ++k)
    {
      Node node;
      const int l = IntegerOf(left[k], "child");
      const int r = IntegerOf(right[k], "child");
      node.Threshold = static_cast<float>(NumberOf(conditions[k], "split condition"));
      if (l == -1)
      {
        if (r != -1)
        {
          throw Error("a node of the model's trees has one child");
        }
      }
      else
      {
        // XGBoost numbers children after their parents; requiring it rules out cycles.
        if (l <= static_cast<int>(k) || r <= static_cast<int>(k) || l >= static_cast<int>(nodes) ||
          r >= static_cast<int>(nodes))
        {
          throw Error("a node of the model's trees has a child out of range");
        }
        node.Feature = IntegerOf(indices[k], "split feature");
        if (node.Feature < 0 || node.Feature >= ensemble.Features)
        {
          throw Error("a split of the model's trees reads a feature out of range");
        }
        node.Left = offset + l;
        node.Right = offset + r;
        const Json& d = defaults[k];
        node.DefaultLeft = d.is_boolean() ? d.get<bool>() : NumberOf(d, "default") != 0;
      }
      if (!std::isfinite(node.Threshold))
      {
        throw Error("the model's trees hold a value that is not finite");
      }
      ensemble.Nodes.push_back(node);
    }
    ensemble.Roots.push_back(offset);
    ensemble.TreeClass.push_back(treeClass);
  }
  return ensemble;
}

// ------------------------------------------------------------------------------------------
SemanticClassifier SemanticClassifier::Train(const Eigen::MatrixXd& rows,
  const std::vector<int>& classes, const SemanticFeatureLayout& layout,
  const SemanticClassifierOptions& options)
{
  const int labelCount = static_cast<int>(layout.Labels.size());
  if (labelCount < 1)
  {
    throw Error("a classifier needs at least one label");
  }
  if (rows.rows() == 0 || static_cast<Eigen::Index>(classes.size()) != rows.rows())
  {
    throw Error("no segment to train on");
  }
  if (rows.cols() != layout.Count())
  {
    throw Error("the training rows have " + std::to_string(rows.cols()) + " features, the layout " +
      std::to_string(layout.Count()));
  }
  for (int c : classes)
  {
    if (c < 0 || c >= labelCount)
    {
      throw Error("a training segment's label is out of range");
    }
  }
  if (std::all_of(classes.begin(), classes.end(), [&](int c) { return c == classes.front(); }))
  {
    // One label leaves nothing to choose: every labeling would be that label, with
    // probability 1, whatever the mesh.
    throw Error("every training segment has the label '" +
      layout.Labels[static_cast<size_t>(classes.front())] +
      "'; a classifier needs segments of at least two labels to choose between");
  }
  if (options.NumberOfTrees < 1 || options.MaximumDepth < 1 || !(options.RowFraction > 0.0) ||
    options.RowFraction > 1.0 || options.FeatureFraction > 1.0 || !(options.LearningRate > 0.0))
  {
    throw Error("the classifier's options are out of range");
  }
  Check(XGBSetGlobalConfig("{\"verbosity\": 0}"), "configure itself");

  // Row-major floats, NaN for missing, as XGBoost reads them.
  std::vector<float> data(static_cast<size_t>(rows.size()));
  for (Eigen::Index r = 0; r < rows.rows(); ++r)
  {
    for (Eigen::Index c = 0; c < rows.cols(); ++c)
    {
      data[static_cast<size_t>(r * rows.cols() + c)] = static_cast<float>(rows(r, c));
    }
  }
  std::vector<float> targets(classes.begin(), classes.end());
  MatrixHandle matrix;
  Check(
    XGDMatrixCreateFromMat(data.data(), static_cast<bst_ulong>(rows.rows()),
      static_cast<bst_ulong>(rows.cols()), std::numeric_limits<float>::quiet_NaN(), &matrix.Handle),
    "take the training rows");
  Check(XGDMatrixSetFloatInfo(
          matrix.Handle, "label", targets.data(), static_cast<bst_ulong>(targets.size())),
    "take the training labels");
  BoosterHandleOwner booster;
  Check(XGBoosterCreate(&matrix.Handle, 1, &booster.Handle), "create a booster");
  const double featureFraction = options.FeatureFraction > 0.0
    ? options.FeatureFraction
    : std::min(1.0, std::sqrt(static_cast<double>(rows.cols())) / static_cast<double>(rows.cols()));
  SetParameter(booster.Handle, "objective", "multi:softprob");
  SetParameter(booster.Handle, "num_class", std::to_string(labelCount));
  SetParameter(booster.Handle, "tree_method", "exact");
  SetParameter(booster.Handle, "nthread", "1");
  SetParameter(booster.Handle, "seed", std::to_string(options.Seed % 2147483647ULL));
  SetParameter(booster.Handle, "max_depth", std::to_string(options.MaximumDepth));
  SetParameter(booster.Handle, "subsample", Number(options.RowFraction));
  SetParameter(booster.Handle, "colsample_bynode", Number(featureFraction));
  int rounds = options.NumberOfTrees;
  if (options.Mode == SemanticClassifierOptions::RandomForest)
  {
    // XGBoost's random forest: one round of parallel trees fitted to the same gradient, leaves
    // not shrunk, every leaf allowed (a forest grows its trees out).
    SetParameter(booster.Handle, "num_parallel_tree", std::to_string(options.NumberOfTrees));
    SetParameter(booster.Handle, "learning_rate", "1");
    SetParameter(booster.Handle, "min_child_weight", "0");
    rounds = 1;
  }
  else
  {
    SetParameter(booster.Handle, "learning_rate", Number(options.LearningRate));
  }
  for (int round = 0; round < rounds; ++round)
  {
    Check(XGBoosterUpdateOneIter(booster.Handle, round, matrix.Handle), "train");
  }
  bst_ulong length = 0;
  const char* buffer = nullptr;
  Check(XGBoosterSaveModelToBuffer(booster.Handle, "{\"format\": \"json\"}", &length, &buffer),
    "write its model");

  SemanticClassifier classifier;
  classifier.FeatureLayout = layout;
  classifier.TrainingOptions = options;
  classifier.TrainingOptions.FeatureFraction = featureFraction;
  classifier.TrainingRows = static_cast<int>(rows.rows());
  classifier.BoosterJson.assign(buffer, static_cast<size_t>(length));
  classifier.Ensemble = TreeEnsemble::FromXGBoostJson(classifier.BoosterJson);
  if (classifier.Ensemble.NumberOfClasses() != labelCount ||
    classifier.Ensemble.NumberOfFeatures() != layout.Count())
  {
    throw Error("XGBoost's model does not have the classes and features it was trained with");
  }
  return classifier;
}

std::string SemanticClassifier::ToJson() const
{
  Json file;
  file["format"] = FormatTag;
  file["version"] = FormatVersion;
  file["labels"] = this->FeatureLayout.Labels;
  file["includeOwnSegment"] = this->FeatureLayout.IncludeOwnSegment;
  file["geometricFeatures"] = this->FeatureLayout.Geometric;
  file["featureCount"] = this->FeatureLayout.Count();
  file["trainingSegments"] = this->TrainingRows;
  Json training;
  training["mode"] = ModeName(this->TrainingOptions.Mode);
  training["trees"] = this->TrainingOptions.NumberOfTrees;
  training["maximumDepth"] = this->TrainingOptions.MaximumDepth;
  training["rowFraction"] = this->TrainingOptions.RowFraction;
  training["featureFraction"] = this->TrainingOptions.FeatureFraction;
  training["learningRate"] = this->TrainingOptions.LearningRate;
  training["seed"] = this->TrainingOptions.Seed;
  file["training"] = training;
  file["xgboost"] = Json::parse(this->BoosterJson);
  file["checksum"] = Hex(Fnv1a(file.dump()));
  return file.dump(1) + "\n";
}

SemanticClassifier SemanticClassifier::FromJson(const std::string& text, const std::string& origin)
{
  const std::string prefix = origin + ": ";
  Json file;
  try
  {
    file = Json::parse(text);
  }
  catch (const Json::exception&)
  {
    throw Error(prefix + "not a SelfSim classifier (not JSON, or cut short)");
  }
  if (!file.is_object() || !file.contains("format") || file.at("format") != FormatTag)
  {
    throw Error(prefix + "not a SelfSim classifier (no \"format\": \"" + FormatTag + "\")");
  }
  SemanticClassifier classifier;
  try
  {
    if (!file.at("version").is_number_integer())
    {
      throw Error(prefix + "the classifier's format version is not a whole number");
    }
    const int version = file.at("version").get<int>();
    if (version > FormatVersion)
    {
      throw Error(prefix + "a classifier of format version " + std::to_string(version) +
        ", newer than this SelfSim reads (" + std::to_string(FormatVersion) + ")");
    }
    if (version < 1)
    {
      throw Error(prefix + "a classifier of unknown format version " + std::to_string(version));
    }
    const std::string checksum = file.at("checksum").get<std::string>();
    Json body = file;
    body.erase("checksum");
    if (Hex(Fnv1a(body.dump())) != checksum)
    {
      throw Error(prefix +
        "the classifier's checksum does not match: the file was changed or "
        "damaged");
    }
    SemanticFeatureLayout& layout = classifier.FeatureLayout;
    layout.Labels = file.at("labels").get<std::vector<std::string>>();
    layout.IncludeOwnSegment = file.at("includeOwnSegment").get<bool>();
    layout.Geometric = file.at("geometricFeatures").get<std::vector<std::string>>();
    const std::set<std::string> unique(layout.Labels.begin(), layout.Labels.end());
    if (layout.Labels.empty() || unique.size() != layout.Labels.size())
    {
      throw Error(prefix + "the classifier's labels are empty or repeated");
    }
    if (file.at("featureCount").get<int>() != layout.Count())
    {
      throw Error(prefix + "the classifier's feature count does not match its labels");
    }
    classifier.TrainingRows = file.at("trainingSegments").get<int>();
    const Json& training = file.at("training");
    const std::string mode = training.at("mode").get<std::string>();
    if (mode != "RandomForest" && mode != "Boosted")
    {
      throw Error(prefix + "unknown classifier mode '" + mode + "'");
    }
    SemanticClassifierOptions& options = classifier.TrainingOptions;
    options.Mode = mode == "Boosted" ? SemanticClassifierOptions::Boosted
                                     : SemanticClassifierOptions::RandomForest;
    options.NumberOfTrees = training.at("trees").get<int>();
    options.MaximumDepth = training.at("maximumDepth").get<int>();
    options.RowFraction = training.at("rowFraction").get<double>();
    options.FeatureFraction = training.at("featureFraction").get<double>();
    options.LearningRate = training.at("learningRate").get<double>();
    options.Seed = training.at("seed").get<std::uint64_t>();
    classifier.BoosterJson = file.at("xgboost").dump();
    classifier.Ensemble = TreeEnsemble::FromXGBoostJson(classifier.BoosterJson);
  }
  catch (const Json::exception& e)
  {
    throw Error(
      prefix + "the classifier misses a field or has one of the wrong type (" + e.what() + ")");
  }
  catch (const Error& e)
  {
    const std::string message = e.what();
    throw Error(message.rfind(prefix, 0) == 0 ? message : prefix + message);
  }
  if (classifier.Ensemble.NumberOfClasses() !=
      static_cast<int>(classifier.Layout().Labels.size()) ||
    classifier.Ensemble.NumberOfFeatures() != classifier.Layout().Count())
  {
    throw Error(prefix + "the classifier's trees do not have its labels and features");
  }
  return classifier;
}
} // namespace selfsim
