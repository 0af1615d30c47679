// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkSemanticClassifier
 * @brief   The segment classifier of the semantic labeling: trained on labeled meshes, saved
 * and read as a file, evaluated by leave-one-out (Documentation/Algorithms.md §11.5).
 *
 * Léon, Bonneel, Lavoué and Vandeborre, "Continuous semantic description of 3D meshes" (C&G
 * 2016), §4.1: every segment of a labeled mesh (a connected piece of faces with one label) is a
 * training row, its features the mean, standard deviation, skewness and kurtosis over its
 * samples of the distances to every label (the semantic descriptor under the ground truth),
 * optionally followed by geometric features (the segment's area fraction and the moments of the
 * shape diameter and shape index over it; GeometricFeatures). The trees are XGBoost's: a random
 * forest (one round of NumberOfTrees trees per label, rows and features subsampled) or boosted
 * trees (NumberOfTrees rounds).
 *
 * Each AddTrainingMesh measures its mesh once (segments, sample distances, geometric features),
 * so Train and EvaluateLeaveOneOut reuse the measurements. The label set is the union of the
 * training meshes' SemanticLabelNames, in order of first appearance.
 *
 * The file (Write, Read) is JSON: format tag, version, labels, feature layout, training options,
 * XGBoost's model and a checksum, written atomically. Read checks all of it; on any error the
 * classifier is left as it was.
 *
 * @warning A training mesh needs a cell label array (LabelArrayName) of indices into a field
 * string array SemanticLabelNames (vtkSemanticLabelReader makes both), -1 for unlabeled faces,
 * and no edge of more than two faces (non-manifold meshes are refused). Training needs segments
 * of at least two labels.
 *
 * @sa vtkSemanticLabeling vtkSemanticLabelReader vtkSemanticSignature
 */
#ifndef vtkSemanticClassifier_h
#define vtkSemanticClassifier_h

#include "SelfSimSemanticModule.h"

#include <vtkObject.h>

#include <memory>

class vtkPolyData;

class SELFSIMSEMANTIC_EXPORT vtkSemanticClassifier : public vtkObject
{
public:
  static vtkSemanticClassifier* New();
  vtkTypeMacro(vtkSemanticClassifier, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ModeType
  {
    RandomForest = 0,
    Boosted = 1
  };
  ///@{
  /// RandomForest (default) or Boosted.
  vtkSetClampMacro(Mode, int, RandomForest, Boosted);
  vtkGetMacro(Mode, int);
  void SetModeToRandomForest() { this->SetMode(RandomForest); }
  void SetModeToBoosted() { this->SetMode(Boosted); }
  ///@}

  ///@{
  /// Trees per label (random forest) or boosting rounds. Default 100, range 1–10000.
  vtkSetClampMacro(NumberOfTrees, int, 1, 10000);
  vtkGetMacro(NumberOfTrees, int);
  ///@}

  ///@{
  /// Depth limit of each tree. Default 8, range 1–30.
  vtkSetClampMacro(MaximumDepth, int, 1, 30);
  vtkGetMacro(MaximumDepth, int);
  ///@}

  ///@{
  /// Fraction of the training rows each tree sees. Default 0.632 (a bootstrap's share), range
  /// 0.05–1.
  vtkSetClampMacro(RowFraction, double, 0.05, 1.0);
  vtkGetMacro(RowFraction, double);
  ///@}

  ///@{
  /// Fraction of the features each split considers; 0 (default) for √features / features.
  /// Range 0–1.
  vtkSetClampMacro(FeatureFraction, double, 0.0, 1.0);
  vtkGetMacro(FeatureFraction, double);
  ///@}

  ///@{
  /// Boosted mode's learning rate. Default 0.3, range 0.001–1.
  vtkSetClampMacro(LearningRate, double, 0.001, 1.0);
  vtkGetMacro(LearningRate, double);
  ///@}

  ///@{
  /// Seed of the segment samples and of the trees' subsampling. Default 0.
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /// Whether a segment's distances to its own label count its own samples (Léon et al.; default
  /// on) or only the other segments of that label. Read by AddTrainingMesh.
  vtkSetMacro(IncludeOwnSegment, bool);
  vtkGetMacro(IncludeOwnSegment, bool);
  vtkBooleanMacro(IncludeOwnSegment, bool);
  ///@}

  ///@{
  /// Also the geometric features (area fraction, shape diameter and shape index moments).
  /// Default off. Read by AddTrainingMesh: every training mesh must be added with one setting.
  vtkSetMacro(GeometricFeatures, bool);
  vtkGetMacro(GeometricFeatures, bool);
  vtkBooleanMacro(GeometricFeatures, bool);
  ///@}

  ///@{
  /// The training meshes' cell label array. Default "SemanticLabel".
  vtkSetStringMacro(LabelArrayName);
  vtkGetStringMacro(LabelArrayName);
  ///@}

  /// Measures a labeled mesh and keeps it for training (name: for reports, may be null).
  /// Returns 1, or 0 with an error (and nothing added).
  int AddTrainingMesh(vtkPolyData* mesh, const char* name = nullptr);
  void RemoveAllTrainingMeshes();
  int GetNumberOfTrainingMeshes();
  const char* GetTrainingMeshName(int mesh);

  /// Trains on every training mesh. Returns 1, or 0 with an error (the previous classifier
  /// stays): no training mesh, or segments of one label only.
  int Train();
  /// True when trained or read.
  bool IsReady();
  /// The classifier's labels (after Train or Read).
  int GetNumberOfLabels();
  const char* GetLabelName(int label);
  /// The training rows (segments) of the classifier.
  int GetNumberOfTrainingSegments();

  /// Writes the classifier atomically. Returns 1, or 0 with an error.
  int Write(const char* fileName);
  /// Reads a classifier file. Returns 1, or 0 with an error (the classifier is unchanged).
  int Read(const char* fileName);

  /**
   * Leave-one-out over the training meshes: for each, a classifier trained on the others
   * (these options) labels its ground-truth segments (vtkSemanticLabeling's search). Returns 1,
   * or 0 with an error. Results per mesh: GetLeaveOneOut*. When exhaustiveLimit > 0, meshes
   * with |L|^m ≤ exhaustiveLimit are also labeled by exhaustive enumeration and its score
   * compared (GetLeaveOneOutExhaustiveAgrees: 1 same maximum, 0 not, -1 not run). nodeLimit > 0
   * stops each search after that many nodes (GetLeaveOneOutSearchComplete then says 0).
   */
  int EvaluateLeaveOneOut(double exhaustiveLimit = 0.0, double nodeLimit = 0.0);
  /// Percentage of faces labeled as the ground truth says.
  double GetLeaveOneOutFaceAccuracy(int mesh);
  /// Percentage of the area labeled as the ground truth says.
  double GetLeaveOneOutAreaAccuracy(int mesh);
  /// Seconds to label the mesh: measuring it plus the search.
  double GetLeaveOneOutSeconds(int mesh);
  /// Seconds to train the classifier that labeled it.
  double GetLeaveOneOutTrainingSeconds(int mesh);
  int GetLeaveOneOutSegments(int mesh);
  long long GetLeaveOneOutSearchNodes(int mesh);
  int GetLeaveOneOutSearchComplete(int mesh);
  int GetLeaveOneOutExhaustiveAgrees(int mesh);

protected:
  vtkSemanticClassifier();
  ~vtkSemanticClassifier() override;

  int Mode = RandomForest;
  int NumberOfTrees = 100;
  int MaximumDepth = 8;
  double RowFraction = 0.632;
  double FeatureFraction = 0.0;
  double LearningRate = 0.3;
  unsigned int Seed = 0;
  bool IncludeOwnSegment = true;
  bool GeometricFeatures = false;
  char* LabelArrayName = nullptr;

private:
  vtkSemanticClassifier(const vtkSemanticClassifier&) = delete;
  void operator=(const vtkSemanticClassifier&) = delete;

  friend class vtkSemanticLabeling;
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
