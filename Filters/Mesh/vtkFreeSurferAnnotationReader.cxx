// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkFreeSurferAnnotationReader.h"

#include "selfsimFreeSurfer.h"
#include "selfsimPolyDataConversion.h"

#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <string>

vtkStandardNewMacro(vtkFreeSurferAnnotationReader);

vtkFreeSurferAnnotationReader::vtkFreeSurferAnnotationReader()
{
  this->SetArrayName("Annotation");
}

vtkFreeSurferAnnotationReader::~vtkFreeSurferAnnotationReader()
{
  this->SetFileName(nullptr);
  this->SetArrayName(nullptr);
}

int vtkFreeSurferAnnotationReader::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message, unsigned long code)
  {
    vtkErrorMacro(<< "No annotation: " << message << ".");
    this->SetErrorCode(code);
    return 0;
  };
  if (!input)
  {
    return fail(
      "no input mesh (connect the surface the file was made for)", vtkErrorCode::UserError);
  }
  if (!this->FileName || !*this->FileName)
  {
    return fail("no file name (call SetFileName() first)", vtkErrorCode::NoFileNameError);
  }
  const std::string name = this->ArrayName && *this->ArrayName ? this->ArrayName : "Annotation";
  selfsim::FreeSurferAnnotation annotation;
  const std::string problem = selfsim::ReadFreeSurferAnnotation(this->FileName, annotation);
  if (!problem.empty())
  {
    return fail(problem, vtkErrorCode::FileFormatError);
  }
  if (static_cast<vtkIdType>(annotation.Labels.size()) != input->GetNumberOfPoints())
  {
    return fail(std::string(this->FileName) + " labels " +
        std::to_string(annotation.Labels.size()) + " vertices, the mesh has " +
        std::to_string(input->GetNumberOfPoints()) +
        " points (it was made for another surface or hemisphere)",
      vtkErrorCode::FileFormatError);
  }
  selfsim::PassInputToOutput(input, output);
  vtkNew<vtkIntArray> labels;
  labels->SetName(name.c_str());
  labels->SetNumberOfValues(static_cast<vtkIdType>(annotation.Labels.size()));
  for (size_t v = 0; v < annotation.Labels.size(); ++v)
  {
    labels->SetValue(static_cast<vtkIdType>(v), annotation.Labels[v]);
  }
  output->GetPointData()->AddArray(labels);
  vtkNew<vtkStringArray> names;
  names->SetName((name + "Names").c_str());
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName((name + "Colours").c_str());
  colours->SetNumberOfComponents(4);
  for (size_t row = 0; row < annotation.Names.size(); ++row)
  {
    names->InsertNextValue(annotation.Names[row]);
    colours->InsertNextTypedTuple(annotation.Colours[row].data());
  }
  output->GetFieldData()->AddArray(names);
  output->GetFieldData()->AddArray(colours);
  return 1;
}

void vtkFreeSurferAnnotationReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(none)") << "\n";
}
