// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSemanticLabelReader.h"

#include "selfsimPolyDataConversion.h"
#include "selfsimSemanticDescriptor.h"

#include <vtkCellData.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <fstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSemanticLabelReader);

vtkSemanticLabelReader::vtkSemanticLabelReader() = default;

vtkSemanticLabelReader::~vtkSemanticLabelReader()
{
  this->SetFileName(nullptr);
}

int vtkSemanticLabelReader::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No labels: set FileName to a labels file.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 0;
  }
  std::ifstream in(this->FileName);
  if (!in)
  {
    vtkErrorMacro(<< "No labels: cannot open '" << this->FileName << "'.");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return 0;
  }
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkErrorMacro(<< "No labels: the input has no cells to label.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  std::vector<std::string> names;
  std::vector<int> labels;
  const std::string problem =
    selfsim::ReadKalogerakisLabels(in, static_cast<int>(input->GetNumberOfCells()), names, labels);
  if (!problem.empty())
  {
    vtkErrorMacro(<< "No labels from '" << this->FileName << "': " << problem << " (for a mesh of "
                  << input->GetNumberOfCells() << " cells).");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 0;
  }
  selfsim::PassInputToOutput(input, output);
  vtkNew<vtkIntArray> cellLabels;
  cellLabels->SetName("SemanticLabel");
  cellLabels->SetNumberOfValues(static_cast<vtkIdType>(labels.size()));
  for (size_t c = 0; c < labels.size(); ++c)
  {
    cellLabels->SetValue(static_cast<vtkIdType>(c), labels[c]);
  }
  output->GetCellData()->AddArray(cellLabels);
  vtkNew<vtkStringArray> nameArray;
  nameArray->SetName("SemanticLabelNames");
  for (const std::string& name : names)
  {
    nameArray->InsertNextValue(name);
  }
  output->GetFieldData()->AddArray(nameArray);
  return 1;
}

void vtkSemanticLabelReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
