// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkFreeSurferAnnotationWriter.h"

#include "selfsimFreeSurfer.h"

#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <array>
#include <cmath>
#include <set>
#include <string>

vtkStandardNewMacro(vtkFreeSurferAnnotationWriter);

vtkFreeSurferAnnotationWriter::vtkFreeSurferAnnotationWriter()
{
  this->SetArrayName("Annotation");
}

vtkFreeSurferAnnotationWriter::~vtkFreeSurferAnnotationWriter()
{
  this->SetFileName(nullptr);
  this->SetArrayName(nullptr);
}

vtkPolyData* vtkFreeSurferAnnotationWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

int vtkFreeSurferAnnotationWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkFreeSurferAnnotationWriter::WriteData()
{
  vtkPolyData* input = this->GetInput();
  auto fail = [this](const std::string& message, unsigned long code)
  {
    vtkErrorMacro(<< "No annotation written: " << message << ".");
    this->SetErrorCode(code);
  };
  if (!input)
  {
    return;
  }
  if (!this->FileName || !*this->FileName)
  {
    return fail("no file name (call SetFileName() first)", vtkErrorCode::NoFileNameError);
  }
  const std::string name = this->ArrayName && *this->ArrayName ? this->ArrayName : "Annotation";
  vtkDataArray* labels = input->GetPointData()->GetArray(name.c_str());
  if (!labels || labels->GetNumberOfComponents() != 1)
  {
    return fail("the mesh has no one-component point array " + name, vtkErrorCode::UserError);
  }
  selfsim::FreeSurferAnnotation annotation;
  int largest = -1;
  for (vtkIdType v = 0; v < labels->GetNumberOfTuples(); ++v)
  {
    const double value = labels->GetTuple1(v);
    if (!(value >= -1.0) || value != std::floor(value) || value > 1e6)
    {
      return fail("the label of vertex " + std::to_string(v) + " is not an integer from -1",
        vtkErrorCode::UserError);
    }
    annotation.Labels.push_back(static_cast<int>(value));
    largest = std::max(largest, annotation.Labels.back());
  }
  auto* names =
    vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray((name + "Names").c_str()));
  auto* colours =
    vtkUnsignedCharArray::SafeDownCast(input->GetFieldData()->GetArray((name + "Colours").c_str()));
  if (names && colours && colours->GetNumberOfComponents() == 4 &&
    colours->GetNumberOfTuples() == names->GetNumberOfValues())
  {
    for (vtkIdType row = 0; row < names->GetNumberOfValues(); ++row)
    {
      annotation.Names.push_back(names->GetValue(row));
      std::array<unsigned char, 4> rgba;
      colours->GetTypedTuple(row, rgba.data());
      annotation.Colours.push_back(rgba);
    }
  }
  else
  {
    // Row i: a distinct colour (never 0, the colour of unlabeled vertices).
    std::set<unsigned> used;
    unsigned hashed = 0;
    for (int row = 0; row <= largest; ++row)
    {
      annotation.Names.push_back("label" + std::to_string(row));
      std::array<unsigned char, 4> rgba;
      do
      {
        hashed += 2654435761u;
        rgba = { { static_cast<unsigned char>(40 + (hashed >> 8) % 200),
          static_cast<unsigned char>(40 + (hashed >> 16) % 200),
          static_cast<unsigned char>(40 + (hashed >> 24) % 200), 255 } };
      } while (!used.insert(rgba[0] + 256u * rgba[1] + 65536u * rgba[2]).second);
      annotation.Colours.push_back(rgba);
    }
  }
  const std::string problem = selfsim::WriteFreeSurferAnnotation(annotation, this->FileName);
  if (!problem.empty())
  {
    return fail(problem, vtkErrorCode::UserError);
  }
}

void vtkFreeSurferAnnotationWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(none)") << "\n";
}
