// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSemanticClassifier.h
 * @brief The segment classifier of the semantic labeling (Documentation/Algorithms.md §11.5):
 * trees trained with XGBoost (a random forest or boosted trees), kept as SelfSim's own tree
 * ensemble so that the labeling search can evaluate it fast and bound it over boxes of features.
 *
 * No VTK inside. Training calls XGBoost's C API (libxgboost, one thread, so the model does not
 * depend on the machine); the trained model is read back from XGBoost's JSON into a
 * TreeEnsemble. The classifier file is JSON: a format tag, a version, the label names, the
 * feature layout, the training options, XGBoost's own model (so XGBoost can read it too) and a
 * checksum; a file that is not such a file, is newer than this code or fails any check is an
 * error, never a half-loaded classifier.
 */
#ifndef selfsimSemanticClassifier_h
#define selfsimSemanticClassifier_h

#include "SelfSimSemanticModule.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace selfsim
{
/**
 * Decision trees with XGBoost's semantics: at a split, feature < threshold (both as float) goes
 * to the left child, a missing (NaN) feature to the default child; a class's margin is the sum
 * of its trees' leaves; probabilities are the softmax of the margins.
 */
class SELFSIMSEMANTIC_EXPORT TreeEnsemble
{
public:
  /// A feature's possible values for MarginBounds: an interval, and whether it may be missing
  /// (or is surely missing).
  struct FeatureBox
  {
    double Low = 0.0, High = 0.0;
    enum State : std::uint8_t
    {
      Present,
      MaybeMissing,
      Missing
    } Presence = Present;
  };

  int NumberOfClasses() const { return this->Classes; }
  int NumberOfFeatures() const { return this->Features; }
  int NumberOfTrees() const { return static_cast<int>(this->Roots.size()); }

  /// Per class the margin of features (NumberOfFeatures values, NaN = missing) into margins.
  void Margins(const double* features, double* margins) const;
  /// Per class the probability (softmax of the margins).
  void Probabilities(const double* features, double* probabilities) const;
  /**
   * For every feature vector inside boxes (NumberOfFeatures entries), each class's margin lies
   * in [low, high]: every tree's smallest and largest leaf that such a vector can reach.
   */
  void MarginBounds(const FeatureBox* boxes, double* low, double* high) const;

  /**
   * Reads XGBoost's JSON model (the "learner" object of XGBoosterSaveModelToBuffer with format
   * json, multi:softprob). Throws selfsim::Error when it is not one, or when a tree's nodes,
   * features or classes are out of range.
   */
  static TreeEnsemble FromXGBoostJson(const std::string& json);

private:
  struct Node
  {
    float Threshold = 0.0f; // the leaf value at a leaf
    int Feature = -1;       // -1 at a leaf
    int Left = -1, Right = -1;
    bool DefaultLeft = true;
  };
  void BoundTree(int node, const FeatureBox* boxes, double& low, double& high) const;

  int Classes = 0, Features = 0;
  std::vector<Node> Nodes;
  std::vector<int> Roots;     // the first node of each tree in Nodes
  std::vector<int> TreeClass; // the class of each tree
};

struct SemanticClassifierOptions
{
  enum ModeType
  {
    RandomForest, ///< one round of NumberOfTrees trees per class, rows and features subsampled
    Boosted       ///< NumberOfTrees rounds of gradient boosting
  };
  ModeType Mode = RandomForest;
  int NumberOfTrees = 100;
  int MaximumDepth = 8;
  /// Fraction of the rows each tree sees (random forest: bagging without replacement).
  double RowFraction = 0.632;
  /// Fraction of the features each split considers (≤ 0: √features / features).
  double FeatureFraction = 0.0;
  /// Boosted mode's learning rate.
  double LearningRate = 0.3;
  std::uint64_t Seed = 0;
};

/// What the classifier's features are, in order: the descriptor's 4 moments per label, then the
/// segment's geometric features (names, label-independent), if any.
struct SemanticFeatureLayout
{
  std::vector<std::string> Labels;
  /// Whether a segment's distances to its own label include its own samples (Léon et al.) or
  /// only the other segments of that label.
  bool IncludeOwnSegment = true;
  std::vector<std::string> Geometric;

  int Count() const
  {
    return 4 * static_cast<int>(this->Labels.size()) + static_cast<int>(this->Geometric.size());
  }
  bool operator==(const SemanticFeatureLayout& other) const
  {
    return this->Labels == other.Labels && this->IncludeOwnSegment == other.IncludeOwnSegment &&
      this->Geometric == other.Geometric;
  }
};

class SELFSIMSEMANTIC_EXPORT SemanticClassifier
{
public:
  /// The format version ToJson writes (and the newest FromJson reads).
  static constexpr int FormatVersion = 1;

  /**
   * Trains on rows (one per segment: features × layout.Count(), NaN = missing) with classes in
   * [0, |labels|). Throws selfsim::Error for no rows, a class out of range or XGBoost's own
   * errors.
   */
  static SemanticClassifier Train(const Eigen::MatrixXd& rows, const std::vector<int>& classes,
    const SemanticFeatureLayout& layout, const SemanticClassifierOptions& options);

  /// The file's text (see the file comment).
  std::string ToJson() const;
  /// Reads a file's text; throws selfsim::Error with what is wrong, the source named by origin.
  static SemanticClassifier FromJson(const std::string& text, const std::string& origin);

  const SemanticFeatureLayout& Layout() const { return this->FeatureLayout; }
  const SemanticClassifierOptions& Options() const { return this->TrainingOptions; }
  const TreeEnsemble& Trees() const { return this->Ensemble; }
  int NumberOfTrainingRows() const { return this->TrainingRows; }

private:
  SemanticFeatureLayout FeatureLayout;
  SemanticClassifierOptions TrainingOptions;
  int TrainingRows = 0;
  std::string BoosterJson; // XGBoost's model as it wrote it
  TreeEnsemble Ensemble;
};
} // namespace selfsim

#endif
