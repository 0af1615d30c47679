// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMeshValidator.h"

#include "selfsimMeshValidation.h"
#include "selfsimPolyDataConversion.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

vtkStandardNewMacro(vtkMeshValidator);

namespace
{
void AddCount(vtkFieldData* fieldData, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fieldData->AddArray(array);
}

void AddFlag(vtkFieldData* fieldData, const char* name, bool value)
{
  vtkNew<vtkIntArray> array;
  array->SetName(name);
  array->InsertNextValue(value ? 1 : 0);
  fieldData->AddArray(array);
}

vtkSmartPointer<vtkIdTypeArray> IdArray(const char* name, const std::vector<vtkIdType>& ids)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(ids.size()));
  for (size_t i = 0; i < ids.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), ids[i]);
  }
  return array;
}
} // namespace

vtkMeshValidator::vtkMeshValidator() = default;
vtkMeshValidator::~vtkMeshValidator() = default;

void vtkMeshValidator::SetRepair(bool repair)
{
  this->SetRemoveUnreferencedPoints(repair);
  this->SetMergeDuplicatePoints(repair);
  this->SetRemoveDegenerateFaces(repair);
  this->SetMakeOrientationConsistent(repair);
}

bool vtkMeshValidator::AnyRepair() const
{
  return this->RemoveUnreferencedPoints || this->MergeDuplicatePoints ||
    this->RemoveDegenerateFaces || this->MakeOrientationConsistent || this->KeepLargestComponent;
}

int vtkMeshValidator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->ReportText.clear();
  this->SetErrorCode(vtkErrorCode::NoError);

  selfsim::TriangleMesh mesh;
  const selfsim::ConversionResult conversion =
    selfsim::PolyDataToTriangleMesh(input, this->RemoveDegenerateFaces, mesh);
  if (!conversion.Ok())
  {
    vtkErrorMacro(<< conversion.Message);
    this->SetErrorCode(selfsim::ErrorCodeFor(conversion.Status));
    return 0;
  }
  for (const std::string& warning : conversion.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  this->UpdateProgress(0.1);

  selfsim::ValidationOptions options;
  options.DegenerateAreaTolerance = this->DegenerateAreaTolerance;
  options.DuplicateTolerance = this->DuplicateTolerance;
  const selfsim::ValidationReport report =
    selfsim::ValidateMesh(mesh.Vertices, mesh.Faces, options);
  const vtkIdType repeatedIdCells = static_cast<vtkIdType>(conversion.CellsWithRepeatedIds.size());
  this->UpdateProgress(0.6);
  if (this->GetAbortExecute())
  {
    return 1;
  }

  std::vector<vtkIdType> pointSource, cellSource;
  selfsim::RepairResult repair;
  if (this->AnyRepair())
  {
    selfsim::RepairOptions repairOptions;
    repairOptions.RemoveUnreferencedVertices = this->RemoveUnreferencedPoints;
    repairOptions.MergeDuplicateVertices = this->MergeDuplicatePoints;
    repairOptions.DuplicateTolerance = this->DuplicateTolerance;
    repairOptions.RemoveDegenerateFaces = this->RemoveDegenerateFaces;
    repairOptions.DegenerateAreaTolerance = this->DegenerateAreaTolerance;
    repairOptions.MakeOrientationConsistent = this->MakeOrientationConsistent;
    repairOptions.KeepLargestComponent = this->KeepLargestComponent;
    selfsim::VertexMatrix repairedV;
    selfsim::FaceMatrix repairedF;
    repair = selfsim::RepairMesh(mesh.Vertices, mesh.Faces, repairOptions, repairedV, repairedF);
    repair.NumberOfRemovedFaces += static_cast<int>(repeatedIdCells);

    vtkSmartPointer<vtkPolyData> repaired = selfsim::TriangleMeshToPolyData(repairedV, repairedF);
    for (int v : repair.VertexSource)
    {
      pointSource.push_back(mesh.InputPointIds[v]);
    }
    for (int f : repair.FaceSource)
    {
      cellSource.push_back(mesh.InputCellIds[f]);
    }
    output->CopyStructure(repaired);
    selfsim::CopyAttributes(input, output, pointSource, cellSource);
  }
  else
  {
    selfsim::PassInputToOutput(input, output);
    if (this->PassInputIds)
    {
      for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
      {
        pointSource.push_back(p);
      }
      for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
      {
        cellSource.push_back(c);
      }
    }
  }
  if (this->PassInputIds)
  {
    output->GetPointData()->AddArray(IdArray("InputPointIds", pointSource));
    output->GetCellData()->AddArray(IdArray("InputCellIds", cellSource));
  }

  vtkFieldData* fieldData = output->GetFieldData();
  AddCount(fieldData, "NumberOfVertices", report.NumberOfVertices);
  AddCount(fieldData, "NumberOfFaces", report.NumberOfFaces);
  AddCount(fieldData, "NumberOfEdges", report.NumberOfEdges);
  AddCount(fieldData, "NumberOfComponents", report.NumberOfComponents);
  AddCount(fieldData, "NumberOfBoundaryLoops", report.NumberOfBoundaryLoops);
  AddCount(fieldData, "NumberOfBoundaryEdges", report.NumberOfBoundaryEdges);
  AddCount(fieldData, "NumberOfNonManifoldEdges", report.NumberOfNonManifoldEdges);
  AddCount(fieldData, "NumberOfNonManifoldVertices", report.NumberOfNonManifoldVertices);
  AddCount(fieldData, "NumberOfDegenerateFaces", report.NumberOfDegenerateFaces + repeatedIdCells);
  AddCount(fieldData, "NumberOfDuplicateVertices", report.NumberOfDuplicateVertices);
  AddCount(fieldData, "NumberOfNearDuplicateVertices", report.NumberOfNearDuplicateVertices);
  AddCount(fieldData, "NumberOfUnreferencedVertices", report.NumberOfUnreferencedVertices);
  AddCount(fieldData, "NumberOfInconsistentEdges", report.NumberOfInconsistentEdges);
  AddCount(fieldData, "NumberOfNonOrientablePatches", report.NumberOfNonOrientablePatches);
  AddCount(fieldData, "EulerCharacteristic", report.EulerCharacteristic);
  AddCount(fieldData, "Genus", report.Genus);
  AddFlag(fieldData, "OrientationConsistent", report.OrientationConsistent);
  AddFlag(fieldData, "OutwardOriented", report.OutwardOriented);
  vtkNew<vtkDoubleArray> diagonal;
  diagonal->SetName("BoundingBoxDiagonal");
  diagonal->InsertNextValue(report.BoundingBoxDiagonal);
  fieldData->AddArray(diagonal);

  selfsim::ValidationReport shown = report;
  shown.NumberOfDegenerateFaces += static_cast<int>(repeatedIdCells);
  this->ReportText = selfsim::FormatReport(shown);
  if (this->AnyRepair())
  {
    AddCount(fieldData, "NumberOfMergedVertices", repair.NumberOfMergedVertices);
    AddCount(fieldData, "NumberOfRemovedVertices", repair.NumberOfRemovedVertices);
    AddCount(fieldData, "NumberOfRemovedFaces", repair.NumberOfRemovedFaces);
    AddCount(fieldData, "NumberOfFlippedFaces", repair.NumberOfFlippedFaces);
    AddCount(fieldData, "NumberOfRemovedComponents", repair.NumberOfRemovedComponents);
    this->ReportText += "Repair\n  merged vertices             " +
      std::to_string(repair.NumberOfMergedVertices) + "\n  removed vertices            " +
      std::to_string(repair.NumberOfRemovedVertices) + "\n  removed faces               " +
      std::to_string(repair.NumberOfRemovedFaces) + "\n  flipped faces               " +
      std::to_string(repair.NumberOfFlippedFaces) + "\n  removed components          " +
      std::to_string(repair.NumberOfRemovedComponents) + "\n";
  }
  vtkNew<vtkStringArray> text;
  text->SetName("ValidationReport");
  text->InsertNextValue(this->ReportText);
  fieldData->AddArray(text);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMeshValidator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DegenerateAreaTolerance: " << this->DegenerateAreaTolerance << "\n";
  os << indent << "DuplicateTolerance: " << this->DuplicateTolerance << "\n";
  os << indent << "RemoveUnreferencedPoints: " << this->RemoveUnreferencedPoints << "\n";
  os << indent << "MergeDuplicatePoints: " << this->MergeDuplicatePoints << "\n";
  os << indent << "RemoveDegenerateFaces: " << this->RemoveDegenerateFaces << "\n";
  os << indent << "MakeOrientationConsistent: " << this->MakeOrientationConsistent << "\n";
  os << indent << "KeepLargestComponent: " << this->KeepLargestComponent << "\n";
  os << indent << "PassInputIds: " << this->PassInputIds << "\n";
}
