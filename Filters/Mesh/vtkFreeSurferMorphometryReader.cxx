// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkFreeSurferMorphometryReader.h"

#include "selfsimFreeSurfer.h"
#include "selfsimPolyDataConversion.h"

#include <vtkErrorCode.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtksys/SystemTools.hxx>

#include <cctype>
#include <vector>

vtkStandardNewMacro(vtkFreeSurferMorphometryReader);

vtkFreeSurferMorphometryReader::vtkFreeSurferMorphometryReader() = default;

vtkFreeSurferMorphometryReader::~vtkFreeSurferMorphometryReader()
{
  this->SetFileName(nullptr);
  this->SetArrayName(nullptr);
}

std::string vtkFreeSurferMorphometryReader::DefaultArrayName(const char* fileName)
{
  std::string extension = vtksys::SystemTools::GetFilenameLastExtension(fileName ? fileName : "");
  if (extension.size() < 2)
  {
    return "Morphometry";
  }
  extension = extension.substr(1);
  extension[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(extension[0])));
  return extension;
}

int vtkFreeSurferMorphometryReader::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!input)
  {
    vtkErrorMacro(<< "No input mesh: connect the surface the file was made for.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No file name: call SetFileName() first.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 0;
  }
  std::vector<float> values;
  const std::string problem = selfsim::ReadFreeSurferMorphometry(this->FileName, values);
  if (!problem.empty())
  {
    vtkErrorMacro(<< "Cannot read the morphometry: " << problem << ".");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 0;
  }
  if (static_cast<vtkIdType>(values.size()) != input->GetNumberOfPoints())
  {
    vtkErrorMacro(<< this->FileName << " has " << values.size() << " values for a mesh of "
                  << input->GetNumberOfPoints()
                  << " points: it was made for another surface (or hemisphere).");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 0;
  }
  selfsim::PassInputToOutput(input, output);
  vtkNew<vtkFloatArray> array;
  const std::string name = this->ArrayName && *this->ArrayName ? std::string(this->ArrayName)
                                                               : DefaultArrayName(this->FileName);
  array->SetName(name.c_str());
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (size_t v = 0; v < values.size(); ++v)
  {
    array->SetValue(static_cast<vtkIdType>(v), values[v]);
  }
  output->GetPointData()->AddArray(array);
  return 1;
}

void vtkFreeSurferMorphometryReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(from the file name)")
     << "\n";
}
