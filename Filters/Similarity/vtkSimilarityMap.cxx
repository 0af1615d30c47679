// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSimilarityMap.h"

#include "selfsimLabels.h"
#include "selfsimMultiScaleArrays.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimSimilarityModel.h"

#include <vtkAbstractArray.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSimilarityMap);

struct vtkSimilarityMap::Internals
{
  struct Region
  {
    int Id;
    int Label;
    std::vector<vtkIdType> Cells;
  };

  selfsim::SimilarityModel Model;
  // What the model's signature was read from.
  vtkAbstractArray* SourceArray = nullptr;
  vtkMTimeType SourceTime = 0;
  vtkIdType SourcePoints = -1;

  std::vector<Region> Regions;
  int NextRegionId = 0;

  bool HaveResult = false;
  selfsim::SimilarityResult Result;
  std::vector<int> CellLabels; // per input cell, as used by the last update
};

vtkSimilarityMap::vtkSimilarityMap()
  : Internal(new Internals)
{
  this->SetLabelArrayName(selfsim::DefaultLabelArrayName);
}

vtkSimilarityMap::~vtkSimilarityMap()
{
  this->SetSignatureArrayName(nullptr);
  this->SetLabelArrayName(nullptr);
}

std::string vtkSimilarityMap::PrepareSignature(vtkPolyData* input, bool& droppedCommitted)
{
  const char* requested = this->SignatureArrayName;
  Internals& internal = *this->Internal;
  droppedCommitted = false;
  vtkDataArray* array = selfsim::FindMultiScaleArray(input, requested ? requested : "");
  if (!array)
  {
    return requested && *requested
      ? "the input has no point array '" + std::string(requested) +
        "' (compute a signature first, e.g. with vtkSmoothShapeDiameterSignature)"
      : std::string("the input has no multi-scale signature (a point array <Name> with a field "
                    "array <Name>Scales); compute one first, e.g. with "
                    "vtkSmoothShapeDiameterSignature or vtkHeatKernelSignature");
  }
  const std::string name = array->GetName();
  selfsim::MultiScaleArrays arrays;
  const std::string problem = selfsim::GetMultiScaleArrays(input, name, true, arrays);
  if (!problem.empty())
  {
    return problem;
  }
  const vtkMTimeType time = arrays.Time;
  if (internal.Model.HasSignature() && internal.SourceArray == array &&
    internal.SourceTime == time && internal.SourcePoints == input->GetNumberOfPoints() &&
    internal.Model.Signature().Name() == name)
  {
    return {};
  }
  const selfsim::ScaleKind kind = arrays.Kind;
  const vtkIdType n = input->GetNumberOfPoints();
  const Eigen::MatrixXd values = selfsim::MultiScaleValues(arrays);
  const Eigen::VectorXd scaleValues = selfsim::MultiScaleScales(arrays);
  const selfsim::MultiScaleSignature& current = internal.Model.Signature();
  const bool same = internal.Model.HasSignature() && current.Name() == name &&
    current.NumberOfVertices() == n && current.Checksum() == selfsim::SignatureChecksum(values) &&
    current.Scales() == scaleValues && current.Kind() == kind;
  if (!same)
  {
    droppedCommitted = !internal.Model.Committed().empty();
    const std::string error = internal.Model.SetSignature(name, values, scaleValues, kind);
    if (!error.empty())
    {
      return error;
    }
  }
  internal.SourceArray = array;
  internal.SourceTime = time;
  internal.SourcePoints = n;
  return {};
}

int vtkSimilarityMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  Internals& internal = *this->Internal;
  internal.HaveResult = false;
  selfsim::TriangleMesh mesh;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }
  bool dropped = false;
  const std::string signatureError = this->PrepareSignature(input, dropped);
  if (!signatureError.empty())
  {
    vtkErrorMacro(<< "No similarity map: " << signatureError << ".");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  if (dropped)
  {
    vtkWarningMacro(<< "The signature changed: the committed relation sets were forgotten.");
  }
  this->UpdateProgress(0.2);

  // Labels per input cell: the label array, then the regions in the order they were added.
  const vtkIdType cells = input->GetNumberOfCells();
  std::vector<int> cellLabels(static_cast<size_t>(cells), 0);
  vtkDataArray* labelArray =
    this->LabelArrayName ? input->GetCellData()->GetArray(this->LabelArrayName) : nullptr;
  if (labelArray)
  {
    for (vtkIdType c = 0; c < cells; ++c)
    {
      const double label = labelArray->GetComponent(c, 0);
      if (selfsim::LabelFromValue(label) < 0)
      {
        vtkErrorMacro(<< "Cell " << c << " of the label array '" << this->LabelArrayName << "' is "
                      << label << "; labels are 0 (none), 1 (similar), 2 (dissimilar).");
        this->SetErrorCode(vtkErrorCode::UserError);
        return 0;
      }
      cellLabels[static_cast<size_t>(c)] = static_cast<int>(label);
    }
  }
  for (const Internals::Region& region : internal.Regions)
  {
    for (vtkIdType c : region.Cells)
    {
      if (c < 0 || c >= cells)
      {
        vtkErrorMacro(<< "Region " << region.Id << " names cell " << c << " but the input has "
                      << cells << " cells.");
        this->SetErrorCode(vtkErrorCode::UserError);
        return 0;
      }
      cellLabels[static_cast<size_t>(c)] = region.Label;
    }
  }
  std::vector<int> faceLabels(static_cast<size_t>(mesh.NumberOfFaces()));
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    faceLabels[static_cast<size_t>(f)] = cellLabels[static_cast<size_t>(mesh.InputCellIds[f])];
  }
  std::vector<signed char> vertexLabels;
  int conflicts = 0;
  const bool multiScale = this->Method == MultiScaleMethod;
  std::string error = selfsim::SimilarityModel::VertexLabels(
    mesh.Faces, mesh.NumberOfVertices(), faceLabels, vertexLabels, conflicts, multiScale);
  selfsim::SimilarityOptions options;
  options.Rule = this->NoDissimilarRule == DiscriminativeRule
    ? selfsim::NoDissimilarRule::Discriminative
    : selfsim::NoDissimilarRule::Paper;
  options.Refine = this->RefineScale;
  options.Method = multiScale ? selfsim::ClassificationMethod::MultiScale
                              : selfsim::ClassificationMethod::Paper;
  options.ScaleFraction = this->ScaleFraction;
  options.IntervalMargin = this->IntervalMargin;
  options.IntervalQuantile = this->IntervalQuantile;
  options.DissimilarReach = this->DissimilarReach;
  selfsim::SimilarityResult result;
  if (error.empty())
  {
    error = internal.Model.Evaluate(vertexLabels, options, result);
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< "No similarity map: " << error << ".");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  this->UpdateProgress(0.8);

  selfsim::PassInputToOutput(input, output);
  const vtkIdType n = input->GetNumberOfPoints();
  vtkNew<vtkUnsignedCharArray> similar;
  similar->SetName("Similar");
  similar->SetNumberOfValues(n);
  vtkNew<vtkDoubleArray> score;
  score->SetName("SimilarityScore");
  score->SetNumberOfValues(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    similar->SetValue(v, result.Similar[static_cast<size_t>(v)]);
    score->SetValue(v, result.Score[v]);
  }
  output->GetPointData()->AddArray(similar);
  output->GetPointData()->AddArray(score);
  {
    // S'(x, t_s) with the committed sets' and this labeling's exceptions, in signature units:
    // what curve propagation compares along curves.
    const selfsim::MultiScaleSignature& signature = internal.Model.Signature();
    Eigen::VectorXd column;
    signature.Column(result.Set.GridScale, column);
    for (const selfsim::Bump& bump : result.Set.Bumps)
    {
      column[bump.Vertex] +=
        bump.Offset * selfsim::Falloff(std::abs(result.Set.GridScale - bump.Center) / bump.Width);
    }
    vtkNew<vtkDoubleArray> atScale;
    atScale->SetName((signature.Name() + "AtSimilarityScale").c_str());
    atScale->SetNumberOfValues(n);
    for (vtkIdType v = 0; v < n; ++v)
    {
      atScale->SetValue(v, column[v] * signature.Unit());
    }
    output->GetPointData()->AddArray(atScale);
  }
  vtkNew<vtkUnsignedCharArray> similarCells;
  similarCells->SetName("Similar");
  similarCells->SetNumberOfValues(cells);
  vtkNew<vtkIdList> points;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    const int label = cellLabels[static_cast<size_t>(c)];
    if (label != 0)
    {
      similarCells->SetValue(c, label == selfsim::SimilarLabel ? 1 : 0);
      continue;
    }
    input->GetCellPoints(c, points);
    bool all = true, any = false;
    for (vtkIdType i = 0; i < points->GetNumberOfIds() && all; ++i)
    {
      const size_t v = static_cast<size_t>(points->GetId(i));
      const bool isSimilar = result.Similar[v] != 0;
      any = any || isSimilar;
      all = isSimilar || vertexLabels[v] == selfsim::DissimilarLabel;
    }
    similarCells->SetValue(c, all && any ? 1 : 0);
  }
  output->GetCellData()->AddArray(similarCells);
  // The labels as used (array and regions), so that later steps (segmentation) see them.
  vtkNew<vtkUnsignedCharArray> usedLabels;
  usedLabels->SetName("SimilarityLabel");
  usedLabels->SetNumberOfValues(cells);
  for (vtkIdType c = 0; c < cells; ++c)
  {
    usedLabels->SetValue(c, static_cast<unsigned char>(cellLabels[static_cast<size_t>(c)]));
  }
  output->GetCellData()->AddArray(usedLabels);

  const double unit = internal.Model.Signature().Unit();
  vtkNew<vtkDoubleArray> scale;
  scale->SetName("SimilarityScale");
  scale->InsertNextValue(result.Set.Scale);
  vtkNew<vtkDoubleArray> interval;
  interval->SetName("SimilarityInterval");
  interval->InsertNextValue(result.Set.IntervalMin * unit);
  interval->InsertNextValue(result.Set.IntervalMax * unit);
  vtkNew<vtkDoubleArray> objective;
  objective->SetName("ScaleObjective");
  for (Eigen::Index j = 0; j < result.Objective.size(); ++j)
  {
    objective->InsertNextValue(result.Objective[j]);
  }
  vtkNew<vtkIntArray> conflictCount;
  conflictCount->SetName("SimilarityConflicts");
  conflictCount->InsertNextValue(conflicts);
  vtkNew<vtkIntArray> exceptions;
  exceptions->SetName("SimilarityExceptions");
  exceptions->InsertNextValue(result.PushedDissimilar);
  exceptions->InsertNextValue(result.PushedUnlabeled);
  for (vtkAbstractArray* array :
    { static_cast<vtkAbstractArray*>(scale.Get()), static_cast<vtkAbstractArray*>(interval.Get()),
      static_cast<vtkAbstractArray*>(objective.Get()),
      static_cast<vtkAbstractArray*>(conflictCount.Get()),
      static_cast<vtkAbstractArray*>(exceptions.Get()) })
  {
    output->GetFieldData()->AddArray(array);
  }
  internal.Result = std::move(result);
  internal.CellLabels = std::move(cellLabels);
  internal.HaveResult = true;
  this->UpdateProgress(1.0);
  return 1;
}

int vtkSimilarityMap::AddRegion(vtkIdList* cells, int label)
{
  if (label != 1 && label != 2)
  {
    vtkErrorMacro(<< "A region's label is 1 (similar) or 2 (dissimilar), not " << label << ".");
    return -1;
  }
  Internals::Region region{ this->Internal->NextRegionId++, label, {} };
  if (cells)
  {
    region.Cells.assign(cells->begin(), cells->end());
  }
  this->Internal->Regions.push_back(std::move(region));
  this->Modified();
  return this->Internal->Regions.back().Id;
}

bool vtkSimilarityMap::RemoveRegion(int id)
{
  auto& regions = this->Internal->Regions;
  for (auto it = regions.begin(); it != regions.end(); ++it)
  {
    if (it->Id == id)
    {
      regions.erase(it);
      this->Modified();
      return true;
    }
  }
  return false;
}

void vtkSimilarityMap::ClearRegions()
{
  if (!this->Internal->Regions.empty())
  {
    this->Internal->Regions.clear();
    this->Modified();
  }
}

int vtkSimilarityMap::GetNumberOfRegions()
{
  return static_cast<int>(this->Internal->Regions.size());
}

int vtkSimilarityMap::Commit()
{
  this->Update();
  if (!this->Internal->HaveResult)
  {
    vtkErrorMacro(<< "Nothing to commit: the last update failed (see its error).");
    return 0;
  }
  this->Internal->Model.Commit(this->Internal->Result.Set);
  this->Internal->Regions.clear();
  this->Modified();
  return 1;
}

void vtkSimilarityMap::ClearCommitted()
{
  if (!this->Internal->Model.Committed().empty())
  {
    this->Internal->Model.ClearCommitted();
    this->Modified();
  }
}

int vtkSimilarityMap::GetNumberOfCommittedSets()
{
  return static_cast<int>(this->Internal->Model.Committed().size());
}

int vtkSimilarityMap::SaveModel(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    vtkErrorMacro(<< "SaveModel needs a file name.");
    return 0;
  }
  if (!this->Internal->HaveResult)
  {
    vtkErrorMacro(<< "SaveModel needs a successful update first.");
    return 0;
  }
  const std::string error = this->Internal->Model.Save(fileName, this->Internal->CellLabels);
  if (!error.empty())
  {
    vtkErrorMacro(<< "The model was not saved: " << error << ".");
    return 0;
  }
  return 1;
}

int vtkSimilarityMap::LoadModel(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    vtkErrorMacro(<< "LoadModel needs a file name.");
    return 0;
  }
  if (this->GetNumberOfInputConnections(0) > 0)
  {
    this->GetInputAlgorithm()->Update();
  }
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0));
  if (!input)
  {
    vtkErrorMacro(<< "LoadModel needs the input mesh (with its signature) connected first.");
    return 0;
  }
  bool dropped = false;
  const std::string signatureError = this->PrepareSignature(input, dropped);
  if (!signatureError.empty())
  {
    vtkErrorMacro(<< "The model was not loaded: " << signatureError << ".");
    return 0;
  }
  std::vector<int> labels;
  const std::string error =
    this->Internal->Model.Load(fileName, static_cast<int>(input->GetNumberOfCells()), labels);
  if (!error.empty())
  {
    vtkErrorMacro(<< error << ".");
    return 0;
  }
  this->Internal->Regions.clear();
  for (int label = 1; label <= 2; ++label)
  {
    Internals::Region region{ this->Internal->NextRegionId++, label, {} };
    for (size_t c = 0; c < labels.size(); ++c)
    {
      if (labels[c] == label)
      {
        region.Cells.push_back(static_cast<vtkIdType>(c));
      }
    }
    if (!region.Cells.empty())
    {
      this->Internal->Regions.push_back(std::move(region));
    }
  }
  this->Modified();
  return 1;
}

void vtkSimilarityMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SignatureArrayName: "
     << (this->SignatureArrayName ? this->SignatureArrayName : "(first multi-scale array)") << "\n";
  os << indent << "LabelArrayName: " << (this->LabelArrayName ? this->LabelArrayName : "(none)")
     << "\n";
  os << indent << "NoDissimilarRule: "
     << (this->NoDissimilarRule == DiscriminativeRule ? "Discriminative" : "Paper") << "\n";
  os << indent << "Method: " << (this->Method == MultiScaleMethod ? "MultiScale" : "Paper")
     << "\n";
  os << indent << "ScaleFraction: " << this->ScaleFraction << "\n";
  os << indent << "IntervalMargin: " << this->IntervalMargin << "\n";
  os << indent << "IntervalQuantile: " << this->IntervalQuantile << "\n";
  os << indent << "DissimilarReach: " << this->DissimilarReach << "\n";
  os << indent << "RefineScale: " << (this->RefineScale ? "On" : "Off") << "\n";
  os << indent << "NumberOfRegions: " << this->Internal->Regions.size() << "\n";
  os << indent << "NumberOfCommittedSets: " << this->Internal->Model.Committed().size() << "\n";
}
