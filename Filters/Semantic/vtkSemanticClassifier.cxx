// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSemanticClassifier.h"

#include "selfsimError.h"
#include "selfsimFiles.h"
#include "selfsimMeshOperators.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimSemanticClassifier.h"
#include "selfsimSemanticLabeling.h"
#include "selfsimSemanticMeshProblem.h"
#include "vtkSemanticClassifierInternals.h"

#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

vtkStandardNewMacro(vtkSemanticClassifier);

namespace
{
double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

namespace selfsim
{
namespace semantic
{
SemanticMeshOptions MeshOptions(unsigned int seed, bool geometric)
{
  SemanticMeshOptions options;
  options.Seed = seed;
  options.Geometric = geometric;
  return options;
}

LabelingOutcome Label(const SemanticClassifier& classifier, const SemanticMeshProblem& mesh,
  long long nodeLimit, bool exhaustive)
{
  const LabelingProblem problem = MakeLabelingProblem(mesh, classifier);
  LabelingOutcome outcome;
  outcome.Result =
    exhaustive ? ExhaustiveLabeling(problem, nodeLimit) : SearchLabeling(problem, nodeLimit);
  outcome.Probabilities = LabelingProbabilities(problem, outcome.Result.Labels);
  return outcome;
}
} // namespace semantic
} // namespace selfsim

vtkSemanticClassifier::vtkSemanticClassifier()
  : Internal(new Internals)
{
  this->SetLabelArrayName("SemanticLabel");
}

vtkSemanticClassifier::~vtkSemanticClassifier()
{
  this->SetLabelArrayName(nullptr);
}

int vtkSemanticClassifier::AddTrainingMesh(vtkPolyData* mesh, const char* name)
{
  const std::string label = name ? name : "mesh " + std::to_string(this->Internal->Meshes.size());
  auto fail = [&](const std::string& message)
  {
    vtkErrorMacro(<< label << ": " << message);
    return 0;
  };
  if (!mesh)
  {
    return fail("no mesh.");
  }
  const char* arrayName = this->LabelArrayName ? this->LabelArrayName : "";
  vtkDataArray* labels = mesh->GetCellData()->GetArray(arrayName);
  auto* names =
    vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray("SemanticLabelNames"));
  if (!labels || labels->GetNumberOfComponents() != 1)
  {
    return fail(std::string("no one-component cell array '") + arrayName +
      "' of labels to train on (vtkSemanticLabelReader makes one from a labels file).");
  }
  if (!names || names->GetNumberOfValues() == 0)
  {
    return fail("no field string array SemanticLabelNames naming the labels.");
  }
  selfsim::TriangleMesh triangles;
  if (selfsim::ConvertFilterInput(this, mesh, false, triangles))
  {
    return 0;
  }
  TrainingMesh entry;
  entry.Name = label;
  for (vtkIdType n = 0; n < names->GetNumberOfValues(); ++n)
  {
    entry.OwnNames.push_back(names->GetValue(n));
  }
  std::vector<int> faceLabels(static_cast<size_t>(triangles.NumberOfFaces()));
  for (int f = 0; f < triangles.NumberOfFaces(); ++f)
  {
    const double value = labels->GetComponent(triangles.InputCellIds[f], 0);
    if (!(value == std::floor(value)) || value < -1.0 ||
      value >= static_cast<double>(entry.OwnNames.size()))
    {
      std::ostringstream what;
      what << "cell " << triangles.InputCellIds[f] << " has the label " << value
           << " (labels are -1 for none or 0.." << entry.OwnNames.size() - 1
           << ", the indices of SemanticLabelNames).";
      return fail(what.str());
    }
    faceLabels[static_cast<size_t>(f)] = static_cast<int>(value);
  }
  const auto start = std::chrono::steady_clock::now();
  try
  {
    entry.Problem = selfsim::MeasureSemanticMesh(triangles.Vertices, triangles.Faces, faceLabels,
      selfsim::semantic::MeshOptions(this->Seed, this->GeometricFeatures));
  }
  catch (const std::exception& error)
  {
    return fail(error.what() + std::string("."));
  }
  entry.MeasureSeconds = SecondsSince(start);
  entry.Geometric = this->GeometricFeatures;
  entry.FaceTruth = faceLabels;
  entry.FaceAreas = selfsim::FaceAreas(triangles.Vertices, triangles.Faces);
  this->Internal->Meshes.push_back(std::move(entry));
  this->Modified();
  return 1;
}

void vtkSemanticClassifier::RemoveAllTrainingMeshes()
{
  this->Internal->Meshes.clear();
  this->Internal->LeaveOneOut.clear();
  this->Modified();
}

int vtkSemanticClassifier::GetNumberOfTrainingMeshes()
{
  return static_cast<int>(this->Internal->Meshes.size());
}

const char* vtkSemanticClassifier::GetTrainingMeshName(int mesh)
{
  if (mesh < 0 || mesh >= this->GetNumberOfTrainingMeshes())
  {
    return nullptr;
  }
  return this->Internal->Meshes[static_cast<size_t>(mesh)].Name.c_str();
}

namespace
{
// Trains on every mesh but `skip` (−1: none). Throws selfsim::Error.
selfsim::SemanticClassifier TrainOn(const std::vector<TrainingMesh>& meshes, int skip,
  const selfsim::SemanticClassifierOptions& options, bool includeOwn)
{
  selfsim::SemanticFeatureLayout layout;
  layout.IncludeOwnSegment = includeOwn;
  int geometric = -1;
  for (size_t m = 0; m < meshes.size(); ++m)
  {
    if (static_cast<int>(m) == skip)
    {
      continue;
    }
    const int own = meshes[m].Geometric ? 1 : 0;
    if (geometric >= 0 && own != geometric)
    {
      throw selfsim::Error("the training meshes were added with and without geometric features; "
                           "set GeometricFeatures once, before adding them");
    }
    geometric = own;
    for (int id : meshes[m].Problem.SegmentIds)
    {
      const std::string& name = meshes[m].OwnNames[static_cast<size_t>(id)];
      if (std::find(layout.Labels.begin(), layout.Labels.end(), name) == layout.Labels.end())
      {
        layout.Labels.push_back(name);
      }
    }
  }
  if (geometric < 0)
  {
    throw selfsim::Error("no training mesh");
  }
  if (geometric)
  {
    layout.Geometric = selfsim::GeometricFeatureNames();
  }
  const int labels = static_cast<int>(layout.Labels.size());
  std::vector<Eigen::RowVectorXd> rowList;
  std::vector<int> classes;
  for (size_t m = 0; m < meshes.size(); ++m)
  {
    if (static_cast<int>(m) == skip)
    {
      continue;
    }
    const selfsim::SemanticMeshProblem& mesh = meshes[m].Problem;
    std::vector<int> labeling;
    for (int id : mesh.SegmentIds)
    {
      const std::string& name = meshes[m].OwnNames[static_cast<size_t>(id)];
      labeling.push_back(static_cast<int>(
        std::find(layout.Labels.begin(), layout.Labels.end(), name) - layout.Labels.begin()));
    }
    selfsim::LabelingProblem problem;
    problem.Distances = &mesh.Distances;
    problem.Labels = labels;
    problem.IncludeOwnSegment = includeOwn;
    problem.Geometric = mesh.Geometric;
    for (int i = 0; i < mesh.Distances.NumberOfSegments(); ++i)
    {
      Eigen::RowVectorXd row(layout.Count());
      selfsim::LabelingFeatures(problem, labeling, i, row.data());
      rowList.push_back(row);
      classes.push_back(labeling[static_cast<size_t>(i)]);
    }
  }
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(rowList.size()), layout.Count());
  for (size_t r = 0; r < rowList.size(); ++r)
  {
    rows.row(static_cast<Eigen::Index>(r)) = rowList[r];
  }
  return selfsim::SemanticClassifier::Train(rows, classes, layout, options);
}
} // namespace

selfsim::SemanticClassifierOptions vtkSemanticClassifier::Internals::OptionsOf(
  vtkSemanticClassifier* self)
{
  selfsim::SemanticClassifierOptions options;
  options.Mode = self->Mode == Boosted ? selfsim::SemanticClassifierOptions::Boosted
                                       : selfsim::SemanticClassifierOptions::RandomForest;
  options.NumberOfTrees = self->NumberOfTrees;
  options.MaximumDepth = self->MaximumDepth;
  options.RowFraction = self->RowFraction;
  options.FeatureFraction = self->FeatureFraction;
  options.LearningRate = self->LearningRate;
  options.Seed = self->Seed;
  return options;
}

int vtkSemanticClassifier::Train()
{
  try
  {
    auto trained = std::make_unique<selfsim::SemanticClassifier>(
      TrainOn(this->Internal->Meshes, -1, Internals::OptionsOf(this), this->IncludeOwnSegment));
    this->Internal->Classifier = std::move(trained);
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro(<< "No classifier trained: " << error.what() << ".");
    return 0;
  }
  this->Modified();
  return 1;
}

bool vtkSemanticClassifier::IsReady()
{
  return this->Internal->Classifier != nullptr;
}

int vtkSemanticClassifier::GetNumberOfLabels()
{
  return this->Internal->Classifier
    ? static_cast<int>(this->Internal->Classifier->Layout().Labels.size())
    : 0;
}

const char* vtkSemanticClassifier::GetLabelName(int label)
{
  if (label < 0 || label >= this->GetNumberOfLabels())
  {
    return nullptr;
  }
  return this->Internal->Classifier->Layout().Labels[static_cast<size_t>(label)].c_str();
}

int vtkSemanticClassifier::GetNumberOfTrainingSegments()
{
  return this->Internal->Classifier ? this->Internal->Classifier->NumberOfTrainingRows() : 0;
}

int vtkSemanticClassifier::Write(const char* fileName)
{
  if (!this->Internal->Classifier)
  {
    vtkErrorMacro(<< "No classifier to write: train it or read one first.");
    return 0;
  }
  if (!fileName || !*fileName)
  {
    vtkErrorMacro(<< "No file name to write the classifier to.");
    return 0;
  }
  try
  {
    selfsim::WriteTextAtomically(fileName, this->Internal->Classifier->ToJson());
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro(<< error.what());
    return 0;
  }
  return 1;
}

int vtkSemanticClassifier::Read(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    vtkErrorMacro(<< "No classifier file name.");
    return 0;
  }
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    vtkErrorMacro(<< fileName << ": cannot open the classifier file.");
    return 0;
  }
  std::ostringstream text;
  text << in.rdbuf();
  try
  {
    auto read = std::make_unique<selfsim::SemanticClassifier>(
      selfsim::SemanticClassifier::FromJson(text.str(), fileName));
    this->Internal->Classifier = std::move(read);
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro(<< error.what());
    return 0;
  }
  this->Modified();
  return 1;
}

int vtkSemanticClassifier::EvaluateLeaveOneOut(double exhaustiveLimit, double nodeLimit)
{
  const std::vector<TrainingMesh>& meshes = this->Internal->Meshes;
  if (meshes.size() < 2)
  {
    vtkErrorMacro(<< "Leave-one-out needs at least two training meshes (it has " << meshes.size()
                  << ").");
    return 0;
  }
  std::vector<LeaveOneOutResult> results;
  try
  {
    for (size_t m = 0; m < meshes.size(); ++m)
    {
      double progress = static_cast<double>(m) / static_cast<double>(meshes.size());
      this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
      LeaveOneOutResult result;
      auto start = std::chrono::steady_clock::now();
      const selfsim::SemanticClassifier classifier =
        TrainOn(meshes, static_cast<int>(m), Internals::OptionsOf(this), this->IncludeOwnSegment);
      result.TrainingSeconds = SecondsSince(start);
      const TrainingMesh& mesh = meshes[m];
      start = std::chrono::steady_clock::now();
      const selfsim::semantic::LabelingOutcome outcome = selfsim::semantic::Label(
        classifier, mesh.Problem, static_cast<long long>(std::max(0.0, nodeLimit)), false);
      result.Seconds = mesh.MeasureSeconds + SecondsSince(start);
      result.Segments = mesh.Problem.Distances.NumberOfSegments();
      result.Nodes = outcome.Result.Work;
      result.Complete = outcome.Result.Complete;
      const std::vector<std::string>& labels = classifier.Layout().Labels;
      double correctFaces = 0.0, faces = 0.0, correctArea = 0.0, area = 0.0;
      for (size_t f = 0; f < mesh.FaceTruth.size(); ++f)
      {
        if (mesh.FaceTruth[f] < 0)
        {
          continue;
        }
        const int segment = mesh.Problem.SegmentOfFace[f];
        const bool right = segment >= 0 &&
          labels[static_cast<size_t>(outcome.Result.Labels[static_cast<size_t>(segment)])] ==
            mesh.OwnNames[static_cast<size_t>(mesh.FaceTruth[f])];
        faces += 1.0;
        area += mesh.FaceAreas[static_cast<Eigen::Index>(f)];
        correctFaces += right ? 1.0 : 0.0;
        correctArea += right ? mesh.FaceAreas[static_cast<Eigen::Index>(f)] : 0.0;
      }
      result.FaceAccuracy = faces > 0.0 ? 100.0 * correctFaces / faces : 0.0;
      result.AreaAccuracy = area > 0.0 ? 100.0 * correctArea / area : 0.0;
      if (exhaustiveLimit > 0.0 &&
        std::pow(static_cast<double>(labels.size()), result.Segments) <= exhaustiveLimit)
      {
        const selfsim::semantic::LabelingOutcome exhaustive =
          selfsim::semantic::Label(classifier, mesh.Problem, 0, true);
        result.ExhaustiveAgrees = std::abs(exhaustive.Result.LogScore - outcome.Result.LogScore) <=
            1e-9 * std::max(1.0, std::abs(exhaustive.Result.LogScore))
          ? 1
          : 0;
      }
      results.push_back(result);
    }
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro(<< "Leave-one-out failed: " << error.what() << ".");
    return 0;
  }
  double done = 1.0;
  this->InvokeEvent(vtkCommand::ProgressEvent, &done);
  this->Internal->LeaveOneOut = std::move(results);
  return 1;
}

namespace
{
const LeaveOneOutResult* ResultOf(const std::vector<LeaveOneOutResult>& results, int mesh)
{
  if (mesh < 0 || mesh >= static_cast<int>(results.size()))
  {
    return nullptr;
  }
  return &results[static_cast<size_t>(mesh)];
}
} // namespace

double vtkSemanticClassifier::GetLeaveOneOutFaceAccuracy(int mesh)
{
  const LeaveOneOutResult* r = ResultOf(this->Internal->LeaveOneOut, mesh);
  return r ? r->FaceAccuracy : std::nan("");
}

double vtkSemanticClassifier::GetLeaveOneOutAreaAccuracy(int mesh)
{
  const LeaveOneOutResult* r = ResultOf(this->Internal->LeaveOneOut, mesh);
  return r ? r->AreaAccuracy : std::nan("");
}

double vtkSemanticClassifier::GetLeaveOneOutSeconds(int mesh)
{
  const LeaveOneOutResult* r = ResultOf(this->Internal->LeaveOneOut, mesh);
  return r ? r->Seconds : std::nan("");
}

double vtkSemanticClassifier::GetLeaveOneOutTrainingSeconds(int mesh)
{
  const LeaveOneOutResult* r = ResultOf(this->Internal->LeaveOneOut, mesh);
  return r ? r->TrainingSeconds : std::nan("");
}

int vtkSemanticClassifier::GetLeaveOneOutSegments(int mesh)
{
  const LeaveOneOutResult* r = ResultOf(this->Internal->LeaveOneOut, mesh);
  return r ? r->Segments : 0;
}

long long vtkSemanticClassifier::GetLeaveOneOutSearchNodes(int mesh)
{
  const LeaveOneOutResult* r = ResultOf(this->Internal->LeaveOneOut, mesh);
  return r ? r->Nodes : 0;
}

int vtkSemanticClassifier::GetLeaveOneOutSearchComplete(int mesh)
{
  const LeaveOneOutResult* r = ResultOf(this->Internal->LeaveOneOut, mesh);
  return r ? (r->Complete ? 1 : 0) : 0;
}

int vtkSemanticClassifier::GetLeaveOneOutExhaustiveAgrees(int mesh)
{
  const LeaveOneOutResult* r = ResultOf(this->Internal->LeaveOneOut, mesh);
  return r ? r->ExhaustiveAgrees : -1;
}

void vtkSemanticClassifier::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == Boosted ? "Boosted" : "RandomForest") << "\n";
  os << indent << "NumberOfTrees: " << this->NumberOfTrees << "\n";
  os << indent << "MaximumDepth: " << this->MaximumDepth << "\n";
  os << indent << "RowFraction: " << this->RowFraction << "\n";
  os << indent << "FeatureFraction: " << this->FeatureFraction << "\n";
  os << indent << "LearningRate: " << this->LearningRate << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "IncludeOwnSegment: " << this->IncludeOwnSegment << "\n";
  os << indent << "GeometricFeatures: " << this->GeometricFeatures << "\n";
  os << indent << "LabelArrayName: " << (this->LabelArrayName ? this->LabelArrayName : "(none)")
     << "\n";
  os << indent << "TrainingMeshes: " << this->Internal->Meshes.size() << "\n";
  os << indent << "Ready: " << (this->Internal->Classifier ? "yes" : "no") << "\n";
}
