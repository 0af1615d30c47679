// SPDX-License-Identifier: GPL-3.0-or-later
// What vtkSemanticClassifier keeps and shares with vtkSemanticLabeling (not installed).
#ifndef vtkSemanticClassifierInternals_h
#define vtkSemanticClassifierInternals_h

#include "selfsimSemanticClassifier.h"
#include "selfsimSemanticLabeling.h"
#include "selfsimSemanticMeshProblem.h"
#include "vtkSemanticClassifier.h"

#include <memory>
#include <string>
#include <vector>

/// A training mesh, measured once.
struct TrainingMesh
{
  std::string Name;
  selfsim::SemanticMeshProblem Problem;
  /// The mesh's own label names and every face's index into them (−1: none).
  std::vector<std::string> OwnNames;
  std::vector<int> FaceTruth;
  Eigen::VectorXd FaceAreas;
  double MeasureSeconds = 0.0;
  bool Geometric = false;
};

struct LeaveOneOutResult
{
  double FaceAccuracy = 0.0, AreaAccuracy = 0.0, Seconds = 0.0, TrainingSeconds = 0.0;
  int Segments = 0;
  long long Nodes = 0;
  bool Complete = true;
  int ExhaustiveAgrees = -1;
};

struct vtkSemanticClassifier::Internals
{
  std::vector<TrainingMesh> Meshes;
  std::unique_ptr<selfsim::SemanticClassifier> Classifier;
  std::vector<LeaveOneOutResult> LeaveOneOut;
  static selfsim::SemanticClassifierOptions OptionsOf(vtkSemanticClassifier* self);
};

namespace selfsim
{
namespace semantic
{
/// How training and labeling measure a mesh (one place for both).
SemanticMeshOptions MeshOptions(unsigned int seed, bool geometric);

struct LabelingOutcome
{
  LabelingResult Result;
  /// #segments × labels: each segment's probabilities under the result.
  Eigen::MatrixXd Probabilities;
};

/// Labels a measured mesh: branch and bound, or exhaustive enumeration; nodeLimit ≤ 0 for
/// none. Throws selfsim::Error.
LabelingOutcome Label(const SemanticClassifier& classifier, const SemanticMeshProblem& mesh,
  long long nodeLimit, bool exhaustive);
} // namespace semantic
} // namespace selfsim

#endif
