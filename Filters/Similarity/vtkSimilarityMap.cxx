// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSimilarityMap.h"

#include "selfsimLabels.h"
#include "selfsimError.h"
#include "selfsimMultiScaleArrays.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimSimilarityModel.h"
#include "selfsimSimilarityModelInternals.h"
#include "vtkSimilarityModel.h"

#include <vtkAbstractArray.h>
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
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSimilarityMap);

vtkSimilarityMap::vtkSimilarityMap()
  : Model(vtkSmartPointer<vtkSimilarityModel>::New())
{
  this->SetLabelArrayName(selfsim::DefaultLabelArrayName);
}

vtkSimilarityMap::~vtkSimilarityMap()
{
  this->SetSignatureArrayName(nullptr);
  this->SetLabelArrayName(nullptr);
}

void vtkSimilarityMap::SetModel(vtkSimilarityModel* model)
{
  if (model && model == this->Model.Get())
  {
    return;
  }
  this->Model =
    model ? vtkSmartPointer<vtkSimilarityModel>(model) : vtkSmartPointer<vtkSimilarityModel>::New();
  this->Modified();
}

vtkSimilarityModel* vtkSimilarityMap::GetModel()
{
  return this->Model;
}

vtkMTimeType vtkSimilarityMap::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Model->GetMTime());
}

int vtkSimilarityMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  vtkSimilarityModel::Internals& internal = *this->Model->Internal;
  internal.HaveRelationSet = false;
  internal.LatestCellLabels.clear(); // a failed update leaves nothing to save
  selfsim::TriangleMesh mesh;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }
  bool dropped = false;
  const std::string signatureError = internal.PrepareSignature(
    input, this->SignatureArrayName ? this->SignatureArrayName : "", dropped);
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
  for (const vtkSimilarityModel::Internals::Region& region : internal.Regions)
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
  selfsim::SimilarityOptions options;
  options.Rule = this->NoDissimilarRule == DiscriminativeRule
    ? selfsim::NoDissimilarRule::Discriminative
    : selfsim::NoDissimilarRule::Paper;
  options.Refine = this->RefineScale;
  options.Method =
    multiScale ? selfsim::ClassificationMethod::MultiScale : selfsim::ClassificationMethod::Paper;
  options.ScaleFraction = this->ScaleFraction;
  options.IntervalMargin = this->IntervalMargin;
  options.IntervalQuantile = this->IntervalQuantile;
  options.DissimilarReach = this->DissimilarReach;
  selfsim::SimilarityResult result;
  try
  {
    selfsim::SimilarityModel::VertexLabels(
      mesh.Faces, mesh.NumberOfVertices(), faceLabels, vertexLabels, conflicts, multiScale);
    internal.Kernel.Evaluate(vertexLabels, options, result);
  }
  catch (const std::exception& error) // not only selfsim::Error
  {
    vtkErrorMacro(<< "No similarity map: " << error.what() << ".");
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
    const selfsim::MultiScaleSignature& signature = internal.Kernel.Signature();
    vtkNew<vtkDoubleArray> atScale;
    atScale->SetName(selfsim::AtSimilarityScaleArrayName(signature.Name()).c_str());
    atScale->SetNumberOfValues(n);
    for (vtkIdType v = 0; v < n; ++v)
    {
      atScale->SetValue(v, result.AtScale[v] * signature.Unit());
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

  const double unit = internal.Kernel.Signature().Unit();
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
  vtkNew<vtkIntArray> committed;
  committed->SetName("SimilarityCommittedSets");
  committed->InsertNextValue(static_cast<int>(internal.Kernel.Committed().size()));
  for (vtkAbstractArray* array :
    { static_cast<vtkAbstractArray*>(scale.Get()), static_cast<vtkAbstractArray*>(interval.Get()),
      static_cast<vtkAbstractArray*>(objective.Get()),
      static_cast<vtkAbstractArray*>(conflictCount.Get()),
      static_cast<vtkAbstractArray*>(exceptions.Get()),
      static_cast<vtkAbstractArray*>(committed.Get()) })
  {
    output->GetFieldData()->AddArray(array);
  }
  // The relation set goes to the model (without modifying it: this update stays current), which
  // commits or saves it on request.
  internal.Latest = std::move(result.Set);
  internal.LatestCellLabels = std::move(cellLabels);
  internal.HaveRelationSet = true;
  this->UpdateProgress(1.0);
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
  os << indent << "Method: " << (this->Method == MultiScaleMethod ? "MultiScale" : "Paper") << "\n";
  os << indent << "ScaleFraction: " << this->ScaleFraction << "\n";
  os << indent << "IntervalMargin: " << this->IntervalMargin << "\n";
  os << indent << "IntervalQuantile: " << this->IntervalQuantile << "\n";
  os << indent << "DissimilarReach: " << this->DissimilarReach << "\n";
  os << indent << "RefineScale: " << (this->RefineScale ? "On" : "Off") << "\n";
  os << indent << "Model: " << this->Model.Get() << "\n";
}
