// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSurfaceCurveWriter.h"

#include "selfsimCurvePolyData.h"
#include "selfsimError.h"
#include "selfsimFiles.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtksys/SystemTools.hxx>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>

vtkStandardNewMacro(vtkSurfaceCurveWriter);

namespace
{
std::string Number(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

nlohmann::json Tuple(vtkDataArray* array, vtkIdType id)
{
  nlohmann::json values = nlohmann::json::array();
  for (int c = 0; c < array->GetNumberOfComponents(); ++c)
  {
    values.push_back(array->GetComponent(id, c));
  }
  return values;
}
} // namespace

vtkSurfaceCurveWriter::vtkSurfaceCurveWriter() = default;

vtkSurfaceCurveWriter::~vtkSurfaceCurveWriter()
{
  this->SetFileName(nullptr);
}

vtkPolyData* vtkSurfaceCurveWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

int vtkSurfaceCurveWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkSurfaceCurveWriter::WriteData()
{
  vtkPolyData* input = this->GetInput();
  if (!input)
  {
    return;
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No file name: call SetFileName() first.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  const std::string extension =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(this->FileName));
  const std::vector<selfsim::CurveLine> lines = selfsim::CurveLines(input);
  std::string text;
  if (extension == ".json")
  {
    vtkPointData* pd = input->GetPointData();
    vtkDataArray* face = pd->GetArray("FaceId");
    vtkDataArray* barycentric = pd->GetArray("Barycentric");
    vtkDataArray* tangent = pd->GetArray("Tangent");
    vtkDataArray* normal = pd->GetArray("Normal");
    vtkDataArray* energy = input->GetCellData()->GetArray("Energy");
    vtkDataArray* rank = input->GetCellData()->GetArray("Rank");
    const bool cellsAreLines = input->GetNumberOfCells() == input->GetNumberOfLines();
    nlohmann::json curves = nlohmann::json::array();
    for (size_t i = 0; i < lines.size(); ++i)
    {
      nlohmann::json curve = { { "closed", lines[i].Closed } };
      const vtkIdType cell = static_cast<vtkIdType>(i);
      if (energy && cellsAreLines && input->GetNumberOfLines() > 0)
      {
        curve["energy"] = energy->GetComponent(cell, 0);
      }
      if (rank && cellsAreLines && input->GetNumberOfLines() > 0)
      {
        curve["rank"] = static_cast<long long>(rank->GetComponent(cell, 0));
      }
      nlohmann::json points = nlohmann::json::array();
      for (vtkIdType id : lines[i].Points)
      {
        double x[3];
        input->GetPoint(id, x);
        nlohmann::json point = { { "position", { x[0], x[1], x[2] } } };
        if (face && barycentric && barycentric->GetNumberOfComponents() == 3)
        {
          point["face"] = static_cast<long long>(face->GetComponent(id, 0));
          point["barycentric"] = Tuple(barycentric, id);
        }
        if (tangent && tangent->GetNumberOfComponents() == 3)
        {
          point["tangent"] = Tuple(tangent, id);
        }
        if (normal && normal->GetNumberOfComponents() == 3)
        {
          point["normal"] = Tuple(normal, id);
        }
        points.push_back(std::move(point));
      }
      curve["points"] = std::move(points);
      curves.push_back(std::move(curve));
    }
    // One point per line: readable, and diffs stay small.
    std::ostringstream out;
    out << "{\n \"format\": \"selfsim-surface-curves\",\n \"version\": 1,\n \"curves\": [";
    for (size_t i = 0; i < curves.size(); ++i)
    {
      nlohmann::json& curve = curves[i];
      nlohmann::json points = std::move(curve["points"]);
      curve.erase("points");
      const std::string head = curve.dump();
      out << (i ? ",\n" : "\n") << "  " << head.substr(0, head.size() - 1) << ", \"points\": [";
      for (size_t k = 0; k < points.size(); ++k)
      {
        out << (k ? ",\n" : "\n") << "   " << points[k].dump();
      }
      out << "\n  ]}";
    }
    out << "\n ]\n}\n";
    text = out.str();
  }
  else if (extension == ".obj")
  {
    std::ostringstream out;
    out << "# selfsim surface curves: one polyline (l) per curve; a closed curve repeats its "
           "first vertex\n";
    for (vtkIdType id = 0; id < input->GetNumberOfPoints(); ++id)
    {
      double x[3];
      input->GetPoint(id, x);
      out << "v " << Number(x[0]) << " " << Number(x[1]) << " " << Number(x[2]) << "\n";
    }
    for (const selfsim::CurveLine& line : lines)
    {
      out << "l";
      for (vtkIdType id : line.Points)
      {
        out << " " << id + 1;
      }
      if (line.Closed)
      {
        out << " " << line.Points.front() + 1;
      }
      out << "\n";
    }
    text = out.str();
  }
  else
  {
    vtkErrorMacro(<< "Cannot tell the format of '" << this->FileName
                  << "': curves are written as .json or .obj.");
    this->SetErrorCode(vtkErrorCode::UnrecognizedFileTypeError);
    return;
  }
  try
  {
    selfsim::WriteTextAtomically(this->FileName, text);
  }
  catch (const std::exception& error) // not only selfsim::Error
  {
    vtkErrorMacro(<< error.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

void vtkSurfaceCurveWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
