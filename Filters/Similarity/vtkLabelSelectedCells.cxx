// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkLabelSelectedCells.h"

#include "selfsimLabels.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkErrorCode.h>
#include <vtkExtractSelection.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSelection.h>
#include <vtkSelectionNode.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkLabelSelectedCells);

vtkLabelSelectedCells::vtkLabelSelectedCells()
{
  this->SetNumberOfInputPorts(2);
  this->SetLabelArrayName(selfsim::DefaultLabelArrayName);
}

vtkLabelSelectedCells::~vtkLabelSelectedCells()
{
  this->SetLabelArrayName(nullptr);
}

void vtkLabelSelectedCells::SetSelectionData(vtkSelection* selection)
{
  this->SetInputDataInternal(1, selection);
}

int vtkLabelSelectedCells::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkSelection");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

namespace
{
// What a selection node selects, as vtkExtractSelection sees it: cells, points, or other
// elements (rows, graph vertices...). A point node with CONTAINING_CELLS selects cells.
int SelectedKind(vtkSelectionNode* node)
{
  switch (node->GetFieldType())
  {
    case vtkSelectionNode::CELL:
      return vtkSelectionNode::CELL;
    case vtkSelectionNode::POINT:
    {
      vtkInformation* properties = node->GetProperties();
      return properties->Has(vtkSelectionNode::CONTAINING_CELLS()) &&
          properties->Get(vtkSelectionNode::CONTAINING_CELLS()) != 0
        ? vtkSelectionNode::CELL
        : vtkSelectionNode::POINT;
    }
    default:
      return -1;
  }
}

// The faces of `mesh` that `selection` (nodes of one kind) selects: the extraction's original
// cell ids for a cell selection; for a point selection, the faces all of whose points are among
// its original point ids. One flag per face; false when the extraction failed.
bool SelectedFaces(vtkPolyData* mesh, vtkSelection* selection, int kind, int piece, int pieces,
  std::vector<char>& selected)
{
  selected.assign(static_cast<size_t>(mesh->GetNumberOfCells()), 0);
  vtkNew<vtkPolyData> copy; // the extraction adds arrays to what it is given
  copy->ShallowCopy(mesh);
  vtkNew<vtkSelection> nodes; // and may drop nodes of other processes from its selection
  nodes->ShallowCopy(selection);
  vtkNew<vtkExtractSelection> extract;
  extract->SetInputData(0, copy);
  extract->SetInputData(1, nodes);
  extract->PreserveTopologyOff();
  if (!extract->UpdatePiece(piece, pieces, 0) || extract->GetErrorCode() != 0)
  {
    return false;
  }
  auto* extracted = vtkDataSet::SafeDownCast(extract->GetOutputDataObject(0));
  if (!extracted)
  {
    return true; // nothing selected
  }
  if (kind == vtkSelectionNode::CELL)
  {
    vtkDataArray* cells = extracted->GetCellData()->GetArray("vtkOriginalCellIds");
    for (vtkIdType k = 0; cells && k < cells->GetNumberOfTuples(); ++k)
    {
      const auto c = static_cast<vtkIdType>(cells->GetTuple1(k));
      if (c >= 0 && c < mesh->GetNumberOfCells())
      {
        selected[static_cast<size_t>(c)] = 1;
      }
    }
    return true;
  }
  std::vector<char> chosen(static_cast<size_t>(mesh->GetNumberOfPoints()), 0);
  vtkDataArray* ids = extracted->GetPointData()->GetArray("vtkOriginalPointIds");
  for (vtkIdType k = 0; ids && k < ids->GetNumberOfTuples(); ++k)
  {
    const auto p = static_cast<vtkIdType>(ids->GetTuple1(k));
    if (p >= 0 && p < mesh->GetNumberOfPoints())
    {
      chosen[static_cast<size_t>(p)] = 1;
    }
  }
  vtkNew<vtkIdList> face;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, face);
    bool all = face->GetNumberOfIds() > 0;
    for (vtkIdType k = 0; all && k < face->GetNumberOfIds(); ++k)
    {
      all = chosen[static_cast<size_t>(face->GetId(k))] != 0;
    }
    selected[static_cast<size_t>(c)] = all ? 1 : 0;
  }
  return true;
}
} // namespace

int vtkLabelSelectedCells::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkSelection* selection = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkSelection::GetData(inputVector[1], 0)
    : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!input || !output)
  {
    vtkErrorMacro(<< "The input must be a vtkPolyData.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  if (!this->LabelArrayName || !*this->LabelArrayName)
  {
    vtkErrorMacro(<< "LabelArrayName is empty: name the cell array to write (e.g. Label).");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  vtkDataArray* previous = input->GetCellData()->GetArray(this->LabelArrayName);
  if (previous && previous->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(<< "The cell array '" << this->LabelArrayName << "' has "
                  << previous->GetNumberOfComponents()
                  << " components; labels have one. Choose another LabelArrayName.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }

  // The selection's kind, checked before anything is written.
  const bool empty = !selection || selection->GetNumberOfNodes() == 0;
  const int kind = empty ? -1 : SelectedKind(selection->GetNode(0));
  for (unsigned int n = 1; !empty && n < selection->GetNumberOfNodes(); ++n)
  {
    if (SelectedKind(selection->GetNode(n)) != kind)
    {
      vtkErrorMacro(<< "The selection mixes points and cells (or other elements): select faces "
                       "or points, not both.");
      this->SetErrorCode(vtkErrorCode::UserError);
      return 0;
    }
  }
  if (!empty && kind != vtkSelectionNode::CELL && kind != vtkSelectionNode::POINT)
  {
    vtkErrorMacro(<< "The selection selects neither faces nor points of the mesh: select faces "
                     "or points.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }

  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData());

  const vtkIdType cells = input->GetNumberOfCells();
  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetName(this->LabelArrayName);
  labels->SetNumberOfTuples(cells);
  for (vtkIdType c = 0; c < cells; ++c)
  {
    const double value = previous ? previous->GetTuple1(c) : 0.0;
    labels->SetValue(c,
      static_cast<unsigned char>(
        std::isfinite(value) ? std::clamp(std::round(value), 0.0, 255.0) : 0.0));
  }
  this->UpdateProgress(0.2);

  vtkIdType labeled = 0;
  if (empty)
  {
    vtkWarningMacro(<< "No selection on input 1: the labels pass unchanged. Select faces (or "
                       "points) and connect the selection.");
  }
  else
  {
    vtkInformation* request = outputVector->GetInformationObject(0);
    const int piece = request->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
      ? request->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
      : 0;
    const int pieces = request->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
      ? request->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
      : 1;
    std::vector<char> selected;
    if (!SelectedFaces(input, selection, kind, piece, pieces, selected))
    {
      output->Initialize();
      vtkErrorMacro(<< "The selection cannot be applied to this mesh (see the error above).");
      this->SetErrorCode(vtkErrorCode::UserError);
      return 0;
    }
    for (vtkIdType c = 0; c < cells; ++c)
    {
      if (selected[static_cast<size_t>(c)])
      {
        labels->SetValue(c, static_cast<unsigned char>(this->LabelValue));
        ++labeled;
      }
    }
    if (labeled == 0)
    {
      vtkWarningMacro(<< "The selection holds no face of the mesh: no label written.");
    }
  }
  output->GetCellData()->RemoveArray(this->LabelArrayName);
  output->GetCellData()->AddArray(labels);
  vtkNew<vtkIdTypeArray> count;
  count->SetName("LabeledCellCount");
  count->InsertNextValue(labeled);
  output->GetFieldData()->RemoveArray("LabeledCellCount");
  output->GetFieldData()->AddArray(count);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkLabelSelectedCells::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LabelArrayName: " << (this->LabelArrayName ? this->LabelArrayName : "(none)")
     << "\n";
  os << indent << "LabelValue: " << this->LabelValue << "\n";
}
