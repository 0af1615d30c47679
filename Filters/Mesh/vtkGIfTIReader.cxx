// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkGIfTIReader.h"

#include "selfsimGiftiPolyData.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

vtkStandardNewMacro(vtkGIfTIReader);

vtkGIfTIReader::vtkGIfTIReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkGIfTIReader::~vtkGIfTIReader()
{
  this->SetFileName(nullptr);
}

bool vtkGIfTIReader::CanReadFileName(const char* fileName)
{
  return fileName && selfsim::IsGiftiFileName(fileName);
}

int vtkGIfTIReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message, unsigned long code)
  {
    vtkErrorMacro(<< "Cannot read the GIfTI surface: " << message << ".");
    this->SetErrorCode(code);
    return 0;
  };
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
  const selfsim::GiftiDataArray* pointSet = nullptr;
  const selfsim::GiftiDataArray* triangles = nullptr;
  for (const selfsim::GiftiDataArray& array : image.Arrays)
  {
    if (array.Intent == selfsim::GiftiIntentPointSet && !pointSet)
    {
      pointSet = &array;
    }
    else if (array.Intent == selfsim::GiftiIntentTriangle && !triangles)
    {
      triangles = &array;
    }
  }
  const std::string file = this->FileName;
  if (!pointSet)
  {
    return fail(file +
        " has no NIFTI_INTENT_POINTSET array: it holds data only (read it onto its surface "
        "with vtkGIfTIDataReader)",
      vtkErrorCode::FileFormatError);
  }
  if (pointSet->Type != selfsim::GiftiType::Float32 || pointSet->Columns != 3)
  {
    return fail(file + ": the point set is not 3 float32 columns", vtkErrorCode::FileFormatError);
  }
  if (!triangles)
  {
    return fail(
      file + " has vertices but no NIFTI_INTENT_TRIANGLE array", vtkErrorCode::FileFormatError);
  }
  if (triangles->Type != selfsim::GiftiType::Int32 || triangles->Columns != 3)
  {
    return fail(
      file + ": the triangle array is not 3 int32 columns", vtkErrorCode::FileFormatError);
  }
  const vtkIdType n = static_cast<vtkIdType>(pointSet->Rows);
  for (size_t i = 0; i < triangles->Values.size(); ++i)
  {
    const double index = triangles->Values[i];
    if (index < 0 || index >= static_cast<double>(n))
    {
      return fail(file + ": triangle " + std::to_string(i / 3) + " refers to vertex " +
          std::to_string(static_cast<long long>(index)) + " of " + std::to_string(n),
        vtkErrorCode::FileFormatError);
    }
  }
  for (const selfsim::GiftiDataArray& array : image.Arrays)
  {
    if (selfsim::IsGiftiVertexData(array) && array.Rows != n)
    {
      return fail(file + ": a " + selfsim::GiftiIntentName(array.Intent) + " array has " +
          std::to_string(array.Rows) + " rows for " + std::to_string(n) + " vertices",
        vtkErrorCode::FileFormatError);
    }
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  auto* coordinates = vtkFloatArray::SafeDownCast(points->GetData());
  for (vtkIdType v = 0; v < n; ++v)
  {
    const float x[3] = { static_cast<float>(pointSet->Values[static_cast<size_t>(3 * v)]),
      static_cast<float>(pointSet->Values[static_cast<size_t>(3 * v + 1)]),
      static_cast<float>(pointSet->Values[static_cast<size_t>(3 * v + 2)]) };
    coordinates->SetTypedTuple(v, x);
  }
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(triangles->Rows, 3 * triangles->Rows);
  for (long long f = 0; f < triangles->Rows; ++f)
  {
    const vtkIdType ids[3] = { static_cast<vtkIdType>(
                                 triangles->Values[static_cast<size_t>(3 * f)]),
      static_cast<vtkIdType>(triangles->Values[static_cast<size_t>(3 * f + 1)]),
      static_cast<vtkIdType>(triangles->Values[static_cast<size_t>(3 * f + 2)]) };
    cells->InsertNextCell(3, ids);
  }
  output->SetPoints(points);
  output->SetPolys(cells);
  for (const selfsim::GiftiDataArray& array : image.Arrays)
  {
    if (selfsim::IsGiftiVertexData(array))
    {
      output->GetPointData()->AddArray(
        selfsim::ToVtkArray(array, selfsim::GiftiPointArrayName(array, output->GetPointData())));
    }
  }
  if (!pointSet->CoordinateSystems.empty())
  {
    const selfsim::GiftiCoordinateSystem& system = pointSet->CoordinateSystems.front();
    vtkNew<vtkStringArray> dataSpace;
    dataSpace->SetName("GIfTIDataSpace");
    dataSpace->InsertNextValue(system.DataSpace);
    vtkNew<vtkStringArray> transformedSpace;
    transformedSpace->SetName("GIfTITransformedSpace");
    transformedSpace->InsertNextValue(system.TransformedSpace);
    vtkNew<vtkDoubleArray> transform;
    transform->SetName("GIfTITransform");
    transform->SetNumberOfComponents(16);
    transform->InsertNextTuple(system.Transform.data());
    output->GetFieldData()->AddArray(dataSpace);
    output->GetFieldData()->AddArray(transformedSpace);
    output->GetFieldData()->AddArray(transform);
  }
  selfsim::AddGiftiLabelTable(image, output->GetFieldData());
  return 1;
}

void vtkGIfTIReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
