// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkGIfTIDataReader.h"

#include "selfsimGiftiPolyData.h"
#include "selfsimPolyDataConversion.h"

#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkGIfTIDataReader);

vtkGIfTIDataReader::vtkGIfTIDataReader() = default;

vtkGIfTIDataReader::~vtkGIfTIDataReader()
{
  this->SetFileName(nullptr);
  this->SetArrayName(nullptr);
}

int vtkGIfTIDataReader::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message, unsigned long code)
  {
    vtkErrorMacro(<< "Cannot read the GIfTI data: " << message << ".");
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
  selfsim::GiftiImage image;
  const std::string problem = selfsim::ReadGifti(this->FileName, image);
  if (!problem.empty())
  {
    return fail(problem, vtkErrorCode::FileFormatError);
  }
  const std::string file = this->FileName;
  int dataArrays = 0;
  for (const selfsim::GiftiDataArray& array : image.Arrays)
  {
    if (!selfsim::IsGiftiVertexData(array))
    {
      continue;
    }
    ++dataArrays;
    if (array.Rows != input->GetNumberOfPoints())
    {
      return fail(file + " has a " + selfsim::GiftiIntentName(array.Intent) + " array of " +
          std::to_string(array.Rows) + " values for a mesh of " +
          std::to_string(input->GetNumberOfPoints()) +
          " points: it was made for another surface (or hemisphere)",
        vtkErrorCode::FileFormatError);
    }
  }
  if (dataArrays == 0)
  {
    return fail(file + " has no per-vertex data arrays", vtkErrorCode::FileFormatError);
  }
  selfsim::PassInputToOutput(input, output);
  for (const selfsim::GiftiDataArray& array : image.Arrays)
  {
    if (selfsim::IsGiftiVertexData(array))
    {
      const std::string name = dataArrays == 1 && this->ArrayName && *this->ArrayName
        ? std::string(this->ArrayName)
        : selfsim::GiftiPointArrayName(array, output->GetPointData());
      output->GetPointData()->AddArray(selfsim::ToVtkArray(array, name));
    }
  }
  selfsim::AddGiftiLabelTable(image, output->GetFieldData());
  return 1;
}

void vtkGIfTIDataReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(from the file)") << "\n";
}
