// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSimilaritySession.h"

#include "selfsimLabelHistory.h"
#include "selfsimLabels.h"
#include "selfsimMultiScaleArrays.h"
#include "vtkCurvePropagation.h"
#include "vtkMeshWriter.h"
#include "vtkMinCutSegmentation.h"
#include "vtkSimilarityMap.h"
#include "vtkSimilarityModel.h"
#include "vtkSurfaceCurveWriter.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSimilaritySession);

namespace
{
/// Sets cell c's label, recording its old one in the open step of history when it changes.
void SetLabel(selfsim::LabelHistory& history, vtkDataArray* labels, vtkIdType c, int label)
{
  const double before = labels->GetComponent(c, 0);
  if (before != label)
  {
    history.Record(c, before);
    labels->SetComponent(c, 0, label);
  }
}
} // namespace

struct vtkSimilaritySession::Internals
{
  vtkSmartPointer<vtkPolyData> Mesh;
  vtkNew<vtkSimilarityMap> Map;
  vtkNew<vtkMinCutSegmentation> Segmentation;
  vtkNew<vtkCurvePropagation> Propagation;
  vtkSmartPointer<vtkPolyData> Curve;
  selfsim::LabelHistory History;
  /// What is current: the map of the labels, the segments of the map, the suggestions.
  bool HaveMap = false, HaveSegments = false, HaveSuggestions = false;
  std::vector<int> Decisions;
  /// The decision an undo step takes back, by the step's history tag; Round tells the
  /// suggestions of which Suggest it was about.
  struct DecisionChange
  {
    int Round, Suggestion, Before;
  };
  std::map<std::int64_t, DecisionChange> DecisionSteps;
  std::int64_t NextTag = 0;
  int Round = 0;

  void ClearHistory()
  {
    this->History.Clear();
    this->DecisionSteps.clear();
  }
};

vtkSimilaritySession::vtkSimilaritySession()
  : Internal(new Internals)
{
  Internals& internal = *this->Internal;
  internal.Map->SetLabelArrayName(selfsim::DefaultLabelArrayName);
  internal.Segmentation->SetInputConnection(internal.Map->GetOutputPort());
  internal.Propagation->SetAvoidLabelArrayName(selfsim::DefaultLabelArrayName);
}

vtkSimilaritySession::~vtkSimilaritySession() = default;

void vtkSimilaritySession::SetMesh(vtkPolyData* mesh)
{
  Internals& internal = *this->Internal;
  if (mesh == internal.Mesh)
  {
    return;
  }
  internal.Mesh = mesh;
  internal.Map->SetInputData(mesh);
  internal.ClearHistory();
  internal.HaveMap = internal.HaveSegments = internal.HaveSuggestions = false;
  internal.Decisions.clear();
  this->Modified();
}

vtkPolyData* vtkSimilaritySession::GetMesh()
{
  return this->Internal->Mesh;
}

void vtkSimilaritySession::SetSignatureArrayName(const char* name)
{
  this->Internal->Map->SetSignatureArrayName(name);
  this->Internal->HaveMap = this->Internal->HaveSegments = false;
  this->Modified();
}

const char* vtkSimilaritySession::GetSignatureArrayName()
{
  return this->Internal->Map->GetSignatureArrayName();
}

vtkSimilarityMap* vtkSimilaritySession::GetMap()
{
  return this->Internal->Map;
}

vtkSimilarityModel* vtkSimilaritySession::GetModel()
{
  return this->Internal->Map->GetModel();
}

vtkMinCutSegmentation* vtkSimilaritySession::GetSegmentation()
{
  return this->Internal->Segmentation;
}

vtkCurvePropagation* vtkSimilaritySession::GetPropagation()
{
  return this->Internal->Propagation;
}

vtkDataArray* vtkSimilaritySession::Labels(bool create)
{
  vtkPolyData* mesh = this->Internal->Mesh;
  if (!mesh)
  {
    return nullptr;
  }
  vtkDataArray* labels = mesh->GetCellData()->GetArray(selfsim::DefaultLabelArrayName);
  if (!labels && create)
  {
    vtkNew<vtkIntArray> created;
    created->SetName(selfsim::DefaultLabelArrayName);
    created->SetNumberOfValues(mesh->GetNumberOfCells());
    created->Fill(selfsim::Unlabeled);
    mesh->GetCellData()->AddArray(created);
    labels = created;
  }
  return labels;
}

void vtkSimilaritySession::LabelsChanged()
{
  Internals& internal = *this->Internal;
  if (vtkDataArray* labels = this->Labels(false))
  {
    labels->Modified();
  }
  internal.HaveMap = internal.HaveSegments = false;
  this->Modified();
}

int vtkSimilaritySession::Label(vtkIdList* cells, int label)
{
  if (selfsim::LabelFromValue(label) < 0)
  {
    vtkErrorMacro(<< "A label is 0 (none), 1 (similar) or 2 (dissimilar), not " << label << ".");
    return -1;
  }
  vtkDataArray* labels = this->Labels(true);
  if (!labels)
  {
    vtkErrorMacro(<< "No mesh: call SetMesh first.");
    return -1;
  }
  const vtkIdType count = labels->GetNumberOfTuples();
  for (vtkIdType i = 0; cells && i < cells->GetNumberOfIds(); ++i)
  {
    if (cells->GetId(i) < 0 || cells->GetId(i) >= count)
    {
      vtkErrorMacro(<< "Cell " << cells->GetId(i) << " is not a cell of the mesh (it has " << count
                    << ").");
      return -1;
    }
  }
  selfsim::LabelHistory& history = this->Internal->History;
  history.Begin();
  for (vtkIdType i = 0; cells && i < cells->GetNumberOfIds(); ++i)
  {
    SetLabel(history, labels, cells->GetId(i), label);
  }
  const int changed = static_cast<int>(history.End());
  if (changed > 0)
  {
    this->LabelsChanged();
  }
  return changed;
}

int vtkSimilaritySession::ClearLabels()
{
  vtkDataArray* labels = this->Labels(false);
  if (!labels)
  {
    return 0;
  }
  vtkNew<vtkIdList> all;
  for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
  {
    if (labels->GetComponent(c, 0) != selfsim::Unlabeled)
    {
      all->InsertNextId(c);
    }
  }
  return std::max(0, this->Label(all, selfsim::Unlabeled));
}

void vtkSimilaritySession::AdoptLabelChange(vtkIdList* cells, vtkDataArray* before)
{
  if (!cells || !before || before->GetNumberOfTuples() != cells->GetNumberOfIds())
  {
    vtkErrorMacro(<< "AdoptLabelChange needs the changed cells and one label before each.");
    return;
  }
  vtkDataArray* labels = this->Labels(false);
  const vtkIdType count = labels ? labels->GetNumberOfTuples() : 0;
  for (vtkIdType i = 0; i < cells->GetNumberOfIds(); ++i)
  {
    if (cells->GetId(i) < 0 || cells->GetId(i) >= count)
    {
      vtkErrorMacro(<< "AdoptLabelChange: cell " << cells->GetId(i)
                    << " is not a labeled cell of the mesh (its Label array has " << count
                    << " cells).");
      return;
    }
  }
  selfsim::LabelHistory& history = this->Internal->History;
  history.Begin();
  for (vtkIdType i = 0; i < cells->GetNumberOfIds(); ++i)
  {
    history.Record(cells->GetId(i), before->GetComponent(i, 0));
  }
  if (history.End() > 0)
  {
    this->LabelsChanged();
  }
}

int vtkSimilaritySession::Undo()
{
  Internals& internal = *this->Internal;
  vtkDataArray* labels = this->Labels(false);
  if (!labels || internal.History.NumberOfSteps() == 0)
  {
    return 0;
  }
  std::int64_t tag = -1;
  for (const auto& [cell, before] : internal.History.Undo(&tag))
  {
    labels->SetComponent(static_cast<vtkIdType>(cell), 0, before);
  }
  // An accept or reject is taken back with its labels (while its suggestions are current).
  const auto decision = internal.DecisionSteps.find(tag);
  if (decision != internal.DecisionSteps.end())
  {
    const Internals::DecisionChange change = decision->second;
    internal.DecisionSteps.erase(decision);
    if (change.Round == internal.Round && internal.HaveSuggestions &&
      change.Suggestion < static_cast<int>(internal.Decisions.size()))
    {
      internal.Decisions[static_cast<size_t>(change.Suggestion)] = change.Before;
    }
  }
  this->LabelsChanged();
  return 1;
}

int vtkSimilaritySession::GetNumberOfUndoSteps()
{
  return this->Internal->History.NumberOfSteps();
}

vtkIdType vtkSimilaritySession::GetNumberOfLabeledCells(int label)
{
  vtkDataArray* labels = this->Labels(false);
  vtkIdType count = 0;
  for (vtkIdType c = 0; labels && c < labels->GetNumberOfTuples(); ++c)
  {
    count += labels->GetComponent(c, 0) == label;
  }
  return count;
}

int vtkSimilaritySession::Query()
{
  Internals& internal = *this->Internal;
  internal.HaveMap = internal.HaveSegments = false;
  vtkDataArray* labels = this->Labels(false);
  vtkIdType first = 0; // the first similar cell, if any (the search stops there)
  while (labels && first < labels->GetNumberOfTuples() &&
    labels->GetComponent(first, 0) != selfsim::SimilarLabel)
  {
    ++first;
  }
  if (!internal.Mesh || !labels || first == labels->GetNumberOfTuples())
  {
    return 0;
  }
  internal.Map->Update();
  internal.HaveMap = internal.Map->GetErrorCode() == vtkErrorCode::NoError;
  return internal.HaveMap ? 1 : 0;
}

vtkPolyData* vtkSimilaritySession::GetSimilarityMap()
{
  return this->Internal->HaveMap ? this->Internal->Map->GetOutput() : nullptr;
}

vtkIdType vtkSimilaritySession::GetNumberOfSimilarPoints()
{
  vtkPolyData* map = this->GetSimilarityMap();
  vtkDataArray* similar = map ? map->GetPointData()->GetArray("Similar") : nullptr;
  vtkIdType count = 0;
  for (vtkIdType v = 0; similar && v < similar->GetNumberOfTuples(); ++v)
  {
    count += similar->GetComponent(v, 0) > 0.5;
  }
  return count;
}

int vtkSimilaritySession::Commit()
{
  Internals& internal = *this->Internal;
  if (!internal.HaveMap)
  {
    vtkErrorMacro(<< "Nothing to commit: query a similarity map first (label similar faces).");
    return 0;
  }
  if (!this->GetModel()->Commit())
  {
    return 0;
  }
  // The next relation set starts from no labels (scenario B); what was labeled is in the set.
  vtkDataArray* labels = this->Labels(false);
  if (labels && !this->KeepLabelsOnCommit)
  {
    labels->Fill(selfsim::Unlabeled);
  }
  internal.ClearHistory();
  this->LabelsChanged();
  return 1;
}

int vtkSimilaritySession::GetNumberOfCommittedSets()
{
  return this->GetModel()->GetNumberOfCommittedSets();
}

int vtkSimilaritySession::SaveModel(const char* fileName)
{
  return this->GetModel()->Save(fileName);
}

int vtkSimilaritySession::LoadModel(const char* fileName)
{
  Internals& internal = *this->Internal;
  if (!internal.Mesh)
  {
    vtkErrorMacro(<< "LoadModel needs a mesh: call SetMesh first.");
    return 0;
  }
  vtkSimilarityModel* model = this->GetModel();
  if (!model->Load(fileName, internal.Mesh, internal.Map->GetSignatureArrayName()))
  {
    return 0;
  }
  // The file's labels come back as the model's regions: move them into the label array, where
  // the session keeps labels, as one undoable step.
  vtkDataArray* labels = this->Labels(true);
  std::vector<int> loaded(static_cast<size_t>(labels->GetNumberOfTuples()), selfsim::Unlabeled);
  vtkNew<vtkIdList> cells;
  for (int label : { int(selfsim::SimilarLabel), int(selfsim::DissimilarLabel) })
  {
    model->GetRegionCells(label, cells);
    for (vtkIdType c : *cells)
    {
      if (c >= 0 && c < labels->GetNumberOfTuples())
      {
        loaded[static_cast<size_t>(c)] = label;
      }
    }
  }
  model->ClearRegions();
  selfsim::LabelHistory& history = internal.History;
  history.Begin();
  for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
  {
    SetLabel(history, labels, c, loaded[static_cast<size_t>(c)]);
  }
  history.End();
  this->LabelsChanged();
  return 1;
}

int vtkSimilaritySession::Segment()
{
  Internals& internal = *this->Internal;
  internal.HaveSegments = false;
  if (!internal.HaveMap)
  {
    vtkErrorMacro(<< "Segmenting needs a similarity map: label similar faces and query first.");
    return 0;
  }
  internal.Segmentation->Update();
  internal.HaveSegments = internal.Segmentation->GetErrorCode() == vtkErrorCode::NoError;
  return internal.HaveSegments ? 1 : 0;
}

vtkPolyData* vtkSimilaritySession::GetSegments()
{
  return this->Internal->HaveSegments ? this->Internal->Segmentation->GetOutput() : nullptr;
}

int vtkSimilaritySession::GetNumberOfSegments()
{
  vtkPolyData* segments = this->GetSegments();
  vtkDataArray* count = segments ? segments->GetFieldData()->GetArray("SegmentCount") : nullptr;
  return count ? static_cast<int>(count->GetComponent(0, 0)) : 0;
}

void vtkSimilaritySession::SetCurve(vtkPolyData* curve)
{
  this->Internal->Curve = curve;
  this->Internal->HaveSuggestions = false;
  this->Internal->Decisions.clear();
  ++this->Internal->Round;
  this->Modified();
}

vtkPolyData* vtkSimilaritySession::GetCurve()
{
  return this->Internal->Curve;
}

int vtkSimilaritySession::Suggest()
{
  Internals& internal = *this->Internal;
  internal.HaveSuggestions = false;
  internal.Decisions.clear();
  ++internal.Round;
  if (!internal.Mesh || !internal.Curve)
  {
    vtkErrorMacro(<< "Suggest needs a mesh and a curve: call SetMesh and SetCurve first.");
    return -1;
  }
  vtkCurvePropagation* propagation = internal.Propagation;
  // The signature compared along curves is the one queried.
  const char* name = internal.Map->GetSignatureArrayName();
  vtkDataArray* signature = selfsim::FindMultiScaleArray(internal.Mesh, name ? name : "");
  propagation->SetSignatureArrayName(signature ? signature->GetName() : name);
  if (internal.HaveMap)
  {
    propagation->SetInputConnection(0, internal.Map->GetOutputPort());
  }
  else
  {
    propagation->SetInputData(0, internal.Mesh);
  }
  propagation->SetCurveData(internal.Curve);
  propagation->Update();
  if (propagation->GetErrorCode() != vtkErrorCode::NoError)
  {
    return -1;
  }
  internal.HaveSuggestions = true;
  const int found = static_cast<int>(propagation->GetOutput(0)->GetNumberOfLines());
  internal.Decisions.assign(static_cast<size_t>(found), Undecided);
  return found;
}

int vtkSimilaritySession::GetNumberOfSuggestions()
{
  return static_cast<int>(this->Internal->Decisions.size());
}

vtkPolyData* vtkSimilaritySession::GetSuggestions()
{
  return this->Internal->HaveSuggestions ? this->Internal->Propagation->GetOutput(0) : nullptr;
}

vtkPolyData* vtkSimilaritySession::GetSourceCurve()
{
  return this->Internal->HaveSuggestions ? this->Internal->Propagation->GetOutput(1) : nullptr;
}

int vtkSimilaritySession::GetDecision(int i)
{
  const std::vector<int>& decisions = this->Internal->Decisions;
  return i >= 0 && i < static_cast<int>(decisions.size()) ? decisions[static_cast<size_t>(i)]
                                                          : Undecided;
}

int vtkSimilaritySession::Accept(int i)
{
  return this->Decide(i, Accepted);
}

int vtkSimilaritySession::Reject(int i)
{
  return this->Decide(i, Rejected);
}

int vtkSimilaritySession::Decide(int i, int decision)
{
  Internals& internal = *this->Internal;
  if (!internal.HaveSuggestions || i < 0 || i >= static_cast<int>(internal.Decisions.size()))
  {
    vtkErrorMacro(<< "No suggestion " << i << ": there are " << internal.Decisions.size()
                  << " (call Suggest first).");
    return 0;
  }
  vtkPolyData* covers = internal.Propagation->GetOutput(2);
  vtkNew<vtkIdList> source, cover;
  vtkCurvePropagation::CoverFaces(covers, -1, source);
  vtkCurvePropagation::CoverFaces(covers, i, cover);
  vtkDataArray* labels = this->Labels(true);
  // One step: the source's faces similar, the suggestion's similar or dissimilar.
  selfsim::LabelHistory& history = internal.History;
  history.Begin();
  const int label = decision == Accepted ? selfsim::SimilarLabel : selfsim::DissimilarLabel;
  for (const auto& [cells, value] : { std::make_pair(source.Get(), int(selfsim::SimilarLabel)),
         std::make_pair(cover.Get(), label) })
  {
    for (vtkIdType c : *cells)
    {
      SetLabel(history, labels, c, value);
    }
  }
  const std::int64_t tag = internal.NextTag++;
  internal.DecisionSteps[tag] = { internal.Round, i, internal.Decisions[static_cast<size_t>(i)] };
  history.End(tag);
  internal.Decisions[static_cast<size_t>(i)] = decision;
  this->LabelsChanged();
  return 1;
}

int vtkSimilaritySession::GetAcceptedCurves(vtkPolyData* out)
{
  vtkNew<vtkIdList> ranks;
  for (size_t i = 0; i < this->Internal->Decisions.size(); ++i)
  {
    if (this->Internal->Decisions[i] == Accepted)
    {
      ranks->InsertNextId(static_cast<vtkIdType>(i));
    }
  }
  return out && ranks->GetNumberOfIds() > 0 &&
    this->Internal->Propagation->GetSuggestions(ranks, out);
}

int vtkSimilaritySession::Export(const char* base, vtkStringArray* written)
{
  Internals& internal = *this->Internal;
  if (!base || !*base || !internal.Mesh)
  {
    vtkErrorMacro(<< "Export needs a mesh and a base path.");
    return -1;
  }
  if (written)
  {
    written->Reset();
  }
  int count = 0;
  auto record = [&](const std::string& path)
  {
    ++count;
    if (written)
    {
      written->InsertNextValue(path);
    }
  };
  auto writeMesh = [&](vtkPolyData* data, const std::string& path)
  {
    vtkNew<vtkMeshWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(data);
    if (!writer->Write() || writer->GetErrorCode() != vtkErrorCode::NoError)
    {
      vtkErrorMacro(<< "Could not write " << path << ".");
      return false;
    }
    record(path);
    return true;
  };
  const std::string prefix = base;
  vtkPolyData* map = this->GetSimilarityMap();
  if (!writeMesh(map ? map : internal.Mesh.Get(), prefix + "_labelled.vtp"))
  {
    return -1;
  }
  if (vtkPolyData* segments = this->GetSegments())
  {
    if (!writeMesh(segments, prefix + "_segments.vtp"))
    {
      return -1;
    }
  }
  vtkNew<vtkPolyData> accepted;
  if (this->GetAcceptedCurves(accepted))
  {
    vtkNew<vtkSurfaceCurveWriter> writer;
    const std::string path = prefix + "_accepted_curves.json";
    writer->SetFileName(path.c_str());
    writer->SetInputData(accepted);
    if (!writer->Write())
    {
      vtkErrorMacro(<< "Could not write " << path << ".");
      return -1;
    }
    record(path);
  }
  return count;
}

void vtkSimilaritySession::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const Internals& internal = *this->Internal;
  os << indent << "Mesh: " << internal.Mesh.Get() << "\n";
  os << indent << "SignatureArrayName: "
     << (internal.Map->GetSignatureArrayName() ? internal.Map->GetSignatureArrayName()
                                               : "(first multi-scale array)")
     << "\n";
  os << indent << "KeepLabelsOnCommit: " << this->KeepLabelsOnCommit << "\n";
  os << indent << "NumberOfUndoSteps: " << internal.History.NumberOfSteps() << "\n";
  os << indent << "Map: " << (internal.HaveMap ? "current" : "none") << "\n";
  os << indent << "Segments: " << (internal.HaveSegments ? "current" : "none") << "\n";
  os << indent << "NumberOfSuggestions: " << internal.Decisions.size() << "\n";
  os << indent << "Curve: " << internal.Curve.Get() << "\n";
}
