// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkFreeSurferSurfaceWriter.h"

#include "selfsimFreeSurfer.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <string>
#include <vector>

vtkStandardNewMacro(vtkFreeSurferSurfaceWriter);

vtkFreeSurferSurfaceWriter::vtkFreeSurferSurfaceWriter() = default;

vtkFreeSurferSurfaceWriter::~vtkFreeSurferSurfaceWriter()
{
  this->SetFileName(nullptr);
  this->SetMorphometryArrayName(nullptr);
  this->SetMorphometryFileName(nullptr);
}

vtkPolyData* vtkFreeSurferSurfaceWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

int vtkFreeSurferSurfaceWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkFreeSurferSurfaceWriter::WriteData()
{
  vtkPolyData* input = this->GetInput();
  auto fail = [this](const std::string& message, unsigned long code)
  {
    vtkErrorMacro(<< "No FreeSurfer surface written: " << message << ".");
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
  if (input->GetNumberOfStrips() > 0 || input->GetNumberOfLines() > 0 ||
    input->GetNumberOfVerts() > 0)
  {
    return fail("FreeSurfer surfaces hold triangles only, and this mesh has strips, lines or "
                "vertices (run vtkTriangleFilter first)",
      vtkErrorCode::UserError);
  }
  selfsim::FreeSurferSurface surface;
  const vtkIdType n = input->GetNumberOfPoints();
  surface.Vertices.resize(n, 3);
  // Points read with ApplyCenterRAS go back to tkregister coordinates, as the footer says.
  double offset[3] = { 0.0, 0.0, 0.0 };
  vtkFieldData* field = input->GetFieldData();
  vtkDataArray* applied = field->GetArray("FreeSurferCenterRASApplied");
  vtkDataArray* centre = field->GetArray("FreeSurferCenterRAS");
  if (applied && applied->GetNumberOfTuples() > 0 && applied->GetComponent(0, 0) == 1.0 && centre &&
    centre->GetNumberOfComponents() == 3 && centre->GetNumberOfTuples() > 0)
  {
    centre->GetTuple(0, offset);
  }
  for (vtkIdType v = 0; v < n; ++v)
  {
    double x[3];
    input->GetPoint(v, x);
    for (int c = 0; c < 3; ++c)
    {
      surface.Vertices(v, c) = static_cast<float>(x[c] - offset[c]);
    }
  }
  vtkCellArray* polys = input->GetPolys();
  surface.Faces.resize(polys->GetNumberOfCells(), 3);
  vtkIdType count;
  const vtkIdType* ids;
  Eigen::Index f = 0;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids); ++f)
  {
    if (count != 3)
    {
      return fail("cell " + std::to_string(f) + " has " + std::to_string(count) +
          " corners; FreeSurfer surfaces hold triangles only (run vtkTriangleFilter first)",
        vtkErrorCode::UserError);
    }
    for (int c = 0; c < 3; ++c)
    {
      surface.Faces(f, c) = static_cast<int>(ids[c]);
    }
  }
  if (auto* createdBy =
        vtkStringArray::SafeDownCast(field->GetAbstractArray("FreeSurferCreatedBy")))
  {
    if (createdBy->GetNumberOfValues() > 0)
    {
      surface.CreatedBy = createdBy->GetValue(0);
    }
  }
  if (auto* lines = vtkStringArray::SafeDownCast(field->GetAbstractArray("FreeSurferVolumeInfo")))
  {
    surface.VolumeInfo.Present = true;
    for (vtkIdType l = 0; l < lines->GetNumberOfValues(); ++l)
    {
      surface.VolumeInfo.Lines.push_back(lines->GetValue(l));
    }
  }
  std::vector<float> values;
  const bool morphometry = this->MorphometryArrayName && *this->MorphometryArrayName;
  if (morphometry)
  {
    vtkDataArray* array = input->GetPointData()->GetArray(this->MorphometryArrayName);
    if (!array || array->GetNumberOfComponents() != 1)
    {
      return fail(std::string("no one-component point array '") + this->MorphometryArrayName +
          "' to write as morphometry",
        vtkErrorCode::UserError);
    }
    if (!this->MorphometryFileName || !*this->MorphometryFileName)
    {
      return fail(
        "MorphometryArrayName is set but not MorphometryFileName", vtkErrorCode::NoFileNameError);
    }
    for (vtkIdType v = 0; v < n; ++v)
    {
      values.push_back(static_cast<float>(array->GetComponent(v, 0)));
    }
  }
  std::string problem = selfsim::WriteFreeSurferSurface(surface, this->FileName);
  if (problem.empty() && morphometry)
  {
    problem = selfsim::WriteFreeSurferMorphometry(
      values, static_cast<int>(surface.Faces.rows()), this->MorphometryFileName);
  }
  if (!problem.empty())
  {
    fail(problem, vtkErrorCode::CannotOpenFileError);
  }
}

void vtkFreeSurferSurfaceWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "MorphometryArrayName: "
     << (this->MorphometryArrayName ? this->MorphometryArrayName : "(none)") << "\n";
  os << indent << "MorphometryFileName: "
     << (this->MorphometryFileName ? this->MorphometryFileName : "(none)") << "\n";
}
