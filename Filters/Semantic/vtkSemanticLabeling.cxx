// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSemanticLabeling.h"

#include "selfsimPolyDataConversion.h"
#include "vtkSemanticClassifier.h"
#include "vtkSemanticClassifierInternals.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <vtkSmartPointer.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <system_error>

vtkStandardNewMacro(vtkSemanticLabeling);
vtkCxxSetObjectMacro(vtkSemanticLabeling, Classifier, vtkSemanticClassifier);

struct vtkSemanticLabeling::FileCache
{
  vtkSmartPointer<vtkSemanticClassifier> Classifier;
  std::string Path;
  std::filesystem::file_time_type Time;
  std::uintmax_t Size = 0;
};

vtkSemanticLabeling::vtkSemanticLabeling()
  : Cache(new FileCache)
{
  this->SetSegmentArrayName("SegmentId");
}

vtkSemanticLabeling::~vtkSemanticLabeling()
{
  this->SetClassifier(nullptr);
  this->SetClassifierFileName(nullptr);
  this->SetSegmentArrayName(nullptr);
}

vtkMTimeType vtkSemanticLabeling::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Classifier)
  {
    time = std::max(time, this->Classifier->GetMTime());
  }
  return time;
}

int vtkSemanticLabeling::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message)
  {
    vtkErrorMacro(<< message);
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  };
  vtkSemanticClassifier* chosen = this->Classifier;
  if (this->ClassifierFileName && *this->ClassifierFileName)
  {
    if (this->Classifier)
    {
      return fail("No semantic labeling: both a classifier and ClassifierFileName are set; set "
                  "one of them.");
    }
    // Read again only when the file is another one or changed; the cached classifier is not part
    // of this filter's MTime (reading it would otherwise make every update run again).
    const std::string path = this->ClassifierFileName;
    std::error_code timeError, sizeError;
    const auto time = std::filesystem::last_write_time(path, timeError);
    const auto size = std::filesystem::file_size(path, sizeError);
    if (timeError || sizeError)
    {
      return fail("No semantic labeling: cannot open the classifier file '" + path + "'.");
    }
    FileCache& cache = *this->Cache;
    if (!cache.Classifier || cache.Path != path || cache.Time != time || cache.Size != size)
    {
      cache = FileCache();
      auto read = vtkSmartPointer<vtkSemanticClassifier>::New();
      if (!read->Read(path.c_str()))
      {
        return fail("No semantic labeling: the classifier file '" + path +
          "' cannot be read (the error above says why).");
      }
      cache = { read, path, time, size };
    }
    chosen = cache.Classifier;
  }
  if (!chosen || !chosen->IsReady())
  {
    return fail("No semantic labeling: no classifier, or one neither trained nor read (set "
                "ClassifierFileName, or a classifier from vtkSemanticClassifier::Train or Read).");
  }
  const char* arrayName = this->SegmentArrayName ? this->SegmentArrayName : "";
  vtkDataArray* ids = input ? input->GetCellData()->GetArray(arrayName) : nullptr;
  if (!ids || ids->GetNumberOfComponents() != 1)
  {
    return fail(std::string("No semantic labeling: the input has no one-component cell array '") +
      arrayName + "' of segment ids (set SegmentArrayName).");
  }
  selfsim::TriangleMesh mesh;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }
  std::vector<int> faceIds(static_cast<size_t>(mesh.NumberOfFaces()));
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const double value = ids->GetComponent(mesh.InputCellIds[f], 0);
    if (!(value == std::floor(value)) || value < -1.0 || value > 2147483647.0)
    {
      std::ostringstream what;
      what << "No semantic labeling: cell " << mesh.InputCellIds[f] << " has the segment id "
           << value << " (ids are -1 for none or whole numbers from 0).";
      return fail(what.str());
    }
    faceIds[static_cast<size_t>(f)] = static_cast<int>(value);
  }
  const selfsim::SemanticClassifier& classifier = *chosen->Internal->Classifier;
  this->UpdateProgress(0.05);
  selfsim::SemanticMeshProblem problem;
  selfsim::semantic::LabelingOutcome outcome;
  try // not only selfsim::Error: nothing may escape into VTK
  {
    problem = selfsim::MeasureSemanticMesh(mesh.Vertices, mesh.Faces, faceIds,
      selfsim::semantic::MeshOptions(this->Seed, !classifier.Layout().Geometric.empty()));
    this->UpdateProgress(0.5);
    if (this->GetAbortExecute())
    {
      return 0;
    }
    outcome = selfsim::semantic::Label(
      classifier, problem, static_cast<long long>(this->SearchNodeLimit), this->Exhaustive);
  }
  catch (const std::exception& error)
  {
    return fail(std::string("No semantic labeling: ") + error.what() + ".");
  }
  this->UpdateProgress(0.95);

  selfsim::PassInputToOutput(input, output);
  const vtkIdType cells = input->GetNumberOfCells();
  vtkNew<vtkIntArray> labels;
  labels->SetName("SemanticLabel");
  labels->SetNumberOfValues(cells);
  labels->Fill(-1);
  vtkNew<vtkIntArray> segments;
  segments->SetName("SemanticSegment");
  segments->SetNumberOfValues(cells);
  segments->Fill(-1);
  vtkNew<vtkDoubleArray> probability;
  probability->SetName("SemanticLabelProbability");
  probability->SetNumberOfValues(cells);
  probability->Fill(std::nan(""));
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const int segment = problem.SegmentOfFace[static_cast<size_t>(f)];
    if (segment < 0)
    {
      continue;
    }
    const int label = outcome.Result.Labels[static_cast<size_t>(segment)];
    labels->SetValue(mesh.InputCellIds[f], label);
    segments->SetValue(mesh.InputCellIds[f], segment);
    probability->SetValue(mesh.InputCellIds[f], outcome.Probabilities(segment, label));
  }
  output->GetCellData()->AddArray(labels);
  output->GetCellData()->AddArray(segments);
  output->GetCellData()->AddArray(probability);
  const std::vector<std::string>& names = classifier.Layout().Labels;
  vtkNew<vtkStringArray> nameArray;
  nameArray->SetName("SemanticLabelNames");
  vtkNew<vtkDoubleArray> segmentProbabilities;
  segmentProbabilities->SetName("SemanticSegmentProbabilities");
  segmentProbabilities->SetNumberOfComponents(static_cast<int>(names.size()));
  for (size_t l = 0; l < names.size(); ++l)
  {
    nameArray->InsertNextValue(names[l]);
    segmentProbabilities->SetComponentName(static_cast<vtkIdType>(l), names[l].c_str());
  }
  segmentProbabilities->SetNumberOfTuples(outcome.Probabilities.rows());
  for (Eigen::Index s = 0; s < outcome.Probabilities.rows(); ++s)
  {
    for (Eigen::Index l = 0; l < outcome.Probabilities.cols(); ++l)
    {
      segmentProbabilities->SetComponent(s, static_cast<int>(l), outcome.Probabilities(s, l));
    }
  }
  vtkNew<vtkDoubleArray> score;
  score->SetName("SemanticLabelingLogScore");
  score->InsertNextValue(outcome.Result.LogScore);
  vtkNew<vtkDoubleArray> nodes;
  nodes->SetName("SemanticSearchNodes");
  nodes->InsertNextValue(static_cast<double>(outcome.Result.Work));
  vtkNew<vtkIntArray> complete;
  complete->SetName("SemanticSearchComplete");
  complete->InsertNextValue(outcome.Result.Complete ? 1 : 0);
  output->GetFieldData()->AddArray(nameArray);
  output->GetFieldData()->AddArray(segmentProbabilities);
  output->GetFieldData()->AddArray(score);
  output->GetFieldData()->AddArray(nodes);
  output->GetFieldData()->AddArray(complete);
  if (!outcome.Result.Complete)
  {
    vtkWarningMacro(<< "The labeling search stopped at SearchNodeLimit (" << this->SearchNodeLimit
                    << " nodes): the labeling is the best found, not proven the best.");
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSemanticLabeling::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Classifier: " << this->Classifier << "\n";
  os << indent
     << "ClassifierFileName: " << (this->ClassifierFileName ? this->ClassifierFileName : "(none)")
     << "\n";
  os << indent
     << "SegmentArrayName: " << (this->SegmentArrayName ? this->SegmentArrayName : "(none)")
     << "\n";
  os << indent << "Exhaustive: " << this->Exhaustive << "\n";
  os << indent << "SearchNodeLimit: " << this->SearchNodeLimit << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}
