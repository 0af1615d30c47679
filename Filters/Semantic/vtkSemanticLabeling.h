// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkSemanticLabeling
 * @brief   Labels the segments of a mesh with a trained vtkSemanticClassifier: the labeling
 * the classifier finds most probable, found exactly (Documentation/Algorithms.md §11.6).
 *
 * Léon, Bonneel, Lavoué and Vandeborre, "Continuous semantic description of 3D meshes" (C&G
 * 2016), §4.1.2: the segments are the connected pieces of faces with equal values of the cell
 * array SegmentArrayName (a ground-truth labeling, vtkMinCutSegmentation's SegmentId, or any
 * id array; −1 for faces in no segment). A labeling h gives each segment a label; its score is
 * Σ log P(h(i) | features of segment i under h), the features being the semantic descriptor's
 * moments under h (and the geometric features, if the classifier has them). The paper
 * enumerates all |L|^m labelings; this filter runs a branch and bound that returns the same
 * maximum (Exhaustive on: the enumeration itself).
 *
 * Output arrays (the input's are passed through; these replace arrays of the same name):
 * - cell `SemanticLabel` (int, 1): the label, an index into SemanticLabelNames; −1 for faces
 *   in no segment.
 * - cell `SemanticSegment` (int, 1): the segment (connected piece), −1 for none.
 * - cell `SemanticLabelProbability` (double, 1): the classifier's probability of the face's
 *   label for its segment, under the labeling found.
 * - field `SemanticLabelNames` (string): the classifier's labels.
 * - field `SemanticSegmentProbabilities` (double, one component per label, named; a tuple per
 *   segment): every label's probability for each segment under the labeling found.
 * - field `SemanticLabelingLogScore` (double, 1): the labeling's score.
 * - field `SemanticSearchNodes` (double, 1): search nodes (or labelings) visited.
 * - field `SemanticSearchComplete` (int, 1): 1 when the search ran to the end, 0 when
 *   SearchNodeLimit stopped it (the labeling is then the best found, not proven best).
 *
 * @warning Needs a classifier that is trained or read (SetClassifier), or a classifier file
 * (ClassifierFileName), and a triangle mesh with the segment array; a mesh with an edge of
 * more than two faces (non-manifold) is refused.
 *
 * @sa vtkSemanticClassifier vtkSemanticSignature vtkMinCutSegmentation
 */
#ifndef vtkSemanticLabeling_h
#define vtkSemanticLabeling_h

#include "SelfSimSemanticModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory> // for std::unique_ptr

class vtkSemanticClassifier;

class SELFSIMSEMANTIC_EXPORT vtkSemanticLabeling : public vtkPolyDataAlgorithm
{
public:
  static vtkSemanticLabeling* New();
  vtkTypeMacro(vtkSemanticLabeling, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The trained classifier (this or ClassifierFileName is required).
  void SetClassifier(vtkSemanticClassifier* classifier);
  vtkGetObjectMacro(Classifier, vtkSemanticClassifier);
  ///@}

  ///@{
  /// A classifier file (JSON, as vtkSemanticClassifier::Write and `selfsim label train` write
  /// it), read instead of SetClassifier where an object cannot be passed (ParaView, scripts
  /// that keep only file names). Default none. Setting both is an error. The file is read when
  /// the filter runs and kept; it is read again when the name, the file's modification time or
  /// its size changed since (a file rewritten in place is picked up at the next update of this
  /// filter, e.g. after Modified()).
  vtkSetStringMacro(ClassifierFileName);
  vtkGetStringMacro(ClassifierFileName);
  ///@}

  ///@{
  /// The cell array of segment ids. Default "SegmentId".
  vtkSetStringMacro(SegmentArrayName);
  vtkGetStringMacro(SegmentArrayName);
  ///@}

  ///@{
  /// Enumerate every labeling instead of the branch and bound (same result, for checks and
  /// small meshes). Default off.
  vtkSetMacro(Exhaustive, bool);
  vtkGetMacro(Exhaustive, bool);
  vtkBooleanMacro(Exhaustive, bool);
  ///@}

  ///@{
  /// Stop after this many search nodes (or labelings); 0 (default) for no limit. Range
  /// 0–1e15. The search's incumbent (greedy descents and, when |L|^m > 10⁵, |L| more descents
  /// and 4m kicks of a local search, Algorithms.md §11.6) is found first and not counted: it is
  /// a fixed amount of work, and the result when the limit stops the search.
  vtkSetClampMacro(SearchNodeLimit, double, 0.0, 1e15);
  vtkGetMacro(SearchNodeLimit, double);
  ///@}

  ///@{
  /// Seed of the segment samples. Default 0.
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkSemanticLabeling();
  ~vtkSemanticLabeling() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkSemanticClassifier* Classifier = nullptr;
  char* ClassifierFileName = nullptr;
  char* SegmentArrayName = nullptr;
  bool Exhaustive = false;
  double SearchNodeLimit = 0.0;
  unsigned int Seed = 0;

private:
  vtkSemanticLabeling(const vtkSemanticLabeling&) = delete;
  // The classifier read from ClassifierFileName and what it was read from.
  struct FileCache;
  std::unique_ptr<FileCache> Cache;

  void operator=(const vtkSemanticLabeling&) = delete;
};

#endif
