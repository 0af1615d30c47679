// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkGIfTIWriter.h"

#include "selfsimGiftiPolyData.h"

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

#include <cmath>
#include <limits>
#include <set>
#include <string>

vtkStandardNewMacro(vtkGIfTIWriter);

namespace
{
// Distinct hues for generated label tables (golden-ratio steps around the colour wheel).
std::array<float, 4> LabelColour(size_t index)
{
  const double hue = std::fmod(0.61803398875 * static_cast<double>(index), 1.0) * 6.0;
  const int sector = static_cast<int>(hue);
  const double f = hue - sector;
  const double v = 0.9;
  const double p = 0.3;
  const double q = v - (v - p) * f;
  const double t = p + (v - p) * f;
  const double rgb[6][3] = { { v, t, p }, { q, v, p }, { p, v, t }, { p, q, v }, { t, p, v },
    { v, p, q } };
  const double* c = rgb[sector % 6];
  return { { static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]), 1.f } };
}
} // namespace

vtkGIfTIWriter::vtkGIfTIWriter() = default;

vtkGIfTIWriter::~vtkGIfTIWriter()
{
  this->SetFileName(nullptr);
}

vtkPolyData* vtkGIfTIWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

int vtkGIfTIWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkGIfTIWriter::WriteData()
{
  vtkPolyData* input = this->GetInput();
  auto fail = [this](const std::string& message, unsigned long code)
  {
    vtkErrorMacro(<< "No GIfTI file written: " << message << ".");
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
  selfsim::GiftiImage image;
  const vtkIdType n = input->GetNumberOfPoints();
  if (this->WriteSurface)
  {
    if (input->GetNumberOfStrips() > 0 || input->GetNumberOfLines() > 0 ||
      input->GetNumberOfVerts() > 0)
    {
      return fail("the mesh has strips, lines or vertices (GIfTI stores triangles: run "
                  "vtkTriangleFilter first)",
        vtkErrorCode::UserError);
    }
    selfsim::GiftiDataArray points;
    points.Intent = selfsim::GiftiIntentPointSet;
    points.Type = selfsim::GiftiType::Float32;
    points.Rows = n;
    points.Columns = 3;
    points.Values.resize(static_cast<size_t>(3 * n));
    for (vtkIdType v = 0; v < n; ++v)
    {
      double x[3];
      input->GetPoint(v, x);
      for (int c = 0; c < 3; ++c)
      {
        // Through float so that a double input is stored as float32 would round it.
        points.Values[static_cast<size_t>(3 * v + c)] = static_cast<float>(x[c]);
      }
    }
    selfsim::GiftiCoordinateSystem system;
    system.DataSpace = "NIFTI_XFORM_UNKNOWN";
    system.TransformedSpace = "NIFTI_XFORM_UNKNOWN";
    vtkFieldData* field = input->GetFieldData();
    auto* dataSpace = vtkStringArray::SafeDownCast(field->GetAbstractArray("GIfTIDataSpace"));
    auto* transformedSpace =
      vtkStringArray::SafeDownCast(field->GetAbstractArray("GIfTITransformedSpace"));
    vtkDataArray* transform = field->GetArray("GIfTITransform");
    if (dataSpace && transformedSpace && transform && dataSpace->GetNumberOfValues() == 1 &&
      transformedSpace->GetNumberOfValues() == 1 && transform->GetNumberOfComponents() == 16 &&
      transform->GetNumberOfTuples() == 1)
    {
      system.DataSpace = dataSpace->GetValue(0);
      system.TransformedSpace = transformedSpace->GetValue(0);
      transform->GetTuple(0, system.Transform.data());
    }
    points.CoordinateSystems.push_back(system);
    image.Arrays.push_back(std::move(points));

    selfsim::GiftiDataArray triangles;
    triangles.Intent = selfsim::GiftiIntentTriangle;
    triangles.Type = selfsim::GiftiType::Int32;
    triangles.Columns = 3;
    vtkCellArray* polys = input->GetPolys();
    triangles.Rows = polys->GetNumberOfCells();
    triangles.Values.reserve(static_cast<size_t>(3 * triangles.Rows));
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
    {
      if (size != 3)
      {
        return fail("a polygon of " + std::to_string(size) +
            " corners (GIfTI stores triangles: run vtkTriangleFilter first)",
          vtkErrorCode::UserError);
      }
      for (int c = 0; c < 3; ++c)
      {
        triangles.Values.push_back(static_cast<double>(ids[c]));
      }
    }
    if (n > std::numeric_limits<std::int32_t>::max())
    {
      return fail("more vertices than int32 indices reach", vtkErrorCode::UserError);
    }
    image.Arrays.push_back(std::move(triangles));
  }
  bool anyLabels = false;
  std::set<int> labelValues;
  if (this->WritePointData)
  {
    vtkPointData* pointData = input->GetPointData();
    for (int a = 0; a < pointData->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* data = pointData->GetArray(a);
      if (!data || !data->GetName() || data->GetNumberOfTuples() != n)
      {
        continue;
      }
      selfsim::GiftiDataArray array;
      array.Rows = n;
      array.Columns = data->GetNumberOfComponents();
      array.Metadata.emplace_back("Name", data->GetName());
      const int type = data->GetDataType();
      const bool integral = type != VTK_FLOAT && type != VTK_DOUBLE;
      array.Type = type == VTK_UNSIGNED_CHAR ? selfsim::GiftiType::UInt8
        : integral                           ? selfsim::GiftiType::Int32
                                             : selfsim::GiftiType::Float32;
      array.Intent = integral ? selfsim::GiftiIntentLabel
        : array.Columns == 1  ? selfsim::GiftiIntentShape
                              : selfsim::GiftiIntentNone;
      array.Values.resize(static_cast<size_t>(n * array.Columns));
      for (vtkIdType t = 0; t < n; ++t)
      {
        for (int c = 0; c < array.Columns; ++c)
        {
          double value = data->GetComponent(t, c);
          if (integral)
          {
            if (value < std::numeric_limits<std::int32_t>::min() ||
              value > std::numeric_limits<std::int32_t>::max())
            {
              return fail(
                std::string("the point array ") + data->GetName() + " has values outside int32",
                vtkErrorCode::UserError);
            }
            labelValues.insert(static_cast<int>(value));
          }
          else
          {
            value = static_cast<float>(value);
          }
          array.Values[static_cast<size_t>(t * array.Columns + c)] = value;
        }
      }
      anyLabels = anyLabels || integral;
      image.Arrays.push_back(std::move(array));
    }
  }
  if (image.Arrays.empty())
  {
    return fail("nothing to write (WriteSurface is off and there are no point arrays)",
      vtkErrorCode::UserError);
  }
  if (anyLabels)
  {
    image.Labels = selfsim::GiftiLabelTableFromFieldData(input->GetFieldData());
    if (image.Labels.empty())
    {
      for (int value : labelValues)
      {
        selfsim::GiftiLabel label;
        label.Key = value;
        label.Name = std::to_string(value);
        label.Colour = LabelColour(image.Labels.size());
        image.Labels.push_back(label);
      }
    }
  }
  const std::string problem =
    selfsim::WriteGifti(image, static_cast<selfsim::GiftiEncoding>(this->Encoding), this->FileName);
  if (!problem.empty())
  {
    return fail(problem, vtkErrorCode::CannotOpenFileError);
  }
}

void vtkGIfTIWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Encoding: " << this->Encoding << "\n";
  os << indent << "WriteSurface: " << this->WriteSurface << "\n";
  os << indent << "WritePointData: " << this->WritePointData << "\n";
}
