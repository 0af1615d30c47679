// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkFreeSurferSurfaceReader.h"

#include "selfsimFreeSurfer.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

vtkStandardNewMacro(vtkFreeSurferSurfaceReader);

vtkFreeSurferSurfaceReader::vtkFreeSurferSurfaceReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkFreeSurferSurfaceReader::~vtkFreeSurferSurfaceReader()
{
  this->SetFileName(nullptr);
}

bool vtkFreeSurferSurfaceReader::CanReadFile(const char* fileName)
{
  return fileName && selfsim::IsFreeSurferSurface(fileName);
}

int vtkFreeSurferSurfaceReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No file name: call SetFileName() first.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 0;
  }
  selfsim::FreeSurferSurface surface;
  const std::string problem = selfsim::ReadFreeSurferSurface(this->FileName, surface);
  if (!problem.empty())
  {
    vtkErrorMacro(<< "Cannot read the FreeSurfer surface: " << problem << ".");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 0;
  }
  if (this->ApplyCenterRAS && !(surface.VolumeInfo.Present && surface.VolumeInfo.Valid))
  {
    vtkErrorMacro(<< "Cannot apply c_ras: " << this->FileName
                  << " has no valid volume-geometry footer (turn ApplyCenterRAS off).");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 0;
  }
  const vtkIdType n = static_cast<vtkIdType>(surface.Vertices.rows());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  auto* coordinates = vtkFloatArray::SafeDownCast(points->GetData());
  for (vtkIdType v = 0; v < n; ++v)
  {
    float x[3] = { surface.Vertices(v, 0), surface.Vertices(v, 1), surface.Vertices(v, 2) };
    if (this->ApplyCenterRAS)
    {
      for (int c = 0; c < 3; ++c)
      {
        x[c] = static_cast<float>(x[c] + surface.VolumeInfo.CenterRAS[static_cast<size_t>(c)]);
      }
    }
    coordinates->SetTypedTuple(v, x);
  }
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(surface.Faces.rows(), 3 * surface.Faces.rows());
  for (Eigen::Index f = 0; f < surface.Faces.rows(); ++f)
  {
    const vtkIdType ids[3] = { surface.Faces(f, 0), surface.Faces(f, 1), surface.Faces(f, 2) };
    triangles->InsertNextCell(3, ids);
  }
  output->SetPoints(points);
  output->SetPolys(triangles);
  vtkNew<vtkStringArray> createdBy;
  createdBy->SetName("FreeSurferCreatedBy");
  createdBy->InsertNextValue(surface.CreatedBy);
  output->GetFieldData()->AddArray(createdBy);
  if (surface.VolumeInfo.Present)
  {
    vtkNew<vtkDoubleArray> centre;
    centre->SetName("FreeSurferCenterRAS");
    centre->SetNumberOfComponents(3);
    centre->InsertNextTuple(surface.VolumeInfo.CenterRAS.data());
    output->GetFieldData()->AddArray(centre);
    vtkNew<vtkStringArray> lines;
    lines->SetName("FreeSurferVolumeInfo");
    for (const std::string& line : surface.VolumeInfo.Lines)
    {
      lines->InsertNextValue(line);
    }
    output->GetFieldData()->AddArray(lines);
  }
  vtkNew<vtkIntArray> applied;
  applied->SetName("FreeSurferCenterRASApplied");
  applied->InsertNextValue(this->ApplyCenterRAS ? 1 : 0);
  output->GetFieldData()->AddArray(applied);
  return 1;
}

void vtkFreeSurferSurfaceReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ApplyCenterRAS: " << this->ApplyCenterRAS << "\n";
}
