// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSurfaceCurveReader.h"

#include "selfsimCurvePolyData.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtksys/SystemTools.hxx>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkSurfaceCurveReader);

namespace
{
using Json = nlohmann::json;

double Finite(const Json& value, const std::string& where)
{
  if (!value.is_number() || !std::isfinite(value.get<double>()))
  {
    throw std::runtime_error(where + " is not a finite number");
  }
  return value.get<double>();
}

void Triple(const Json& value, const std::string& where, double out[3])
{
  if (!value.is_array() || value.size() != 3)
  {
    throw std::runtime_error(where + " is not a list of 3 numbers");
  }
  for (int c = 0; c < 3; ++c)
  {
    out[c] = Finite(value[static_cast<size_t>(c)], where);
  }
}

/// The curves of a JSON document into out (a NewCurvePolyData); throws with the reason.
void ReadJson(const std::string& text, vtkPolyData* out)
{
  const Json document = Json::parse(text);
  if (!document.is_object() || document.value("format", "") != "selfsim-surface-curves")
  {
    throw std::runtime_error("it is not a selfsim-surface-curves file");
  }
  if (!document.contains("version") || !document["version"].is_number_integer() ||
    document["version"].get<int>() < 1 ||
    document["version"].get<int>() > vtkSurfaceCurveReader::GetFormatVersion())
  {
    throw std::runtime_error("its version is not one this SelfSim reads (1 to " +
      std::to_string(vtkSurfaceCurveReader::GetFormatVersion()) + ")");
  }
  if (!document.contains("curves") || !document["curves"].is_array())
  {
    throw std::runtime_error("it has no list 'curves'");
  }
  vtkPointData* pd = out->GetPointData();
  auto* faceIds = vtkIdTypeArray::SafeDownCast(pd->GetArray("FaceId"));
  auto* barycentric = vtkDoubleArray::SafeDownCast(pd->GetArray("Barycentric"));
  auto* tangents = vtkDoubleArray::SafeDownCast(pd->GetArray("Tangent"));
  auto* normals = vtkDoubleArray::SafeDownCast(pd->GetArray("Normal"));
  bool allFaces = true, allTangents = true, allNormals = true, allEnergies = true, allRanks = true;
  vtkNew<vtkDoubleArray> energy;
  energy->SetName("Energy");
  vtkNew<vtkIntArray> rank;
  rank->SetName("Rank");
  const Json& curves = document["curves"];
  for (size_t i = 0; i < curves.size(); ++i)
  {
    const std::string where = "curve " + std::to_string(i);
    const Json& curve = curves[i];
    if (!curve.is_object() || !curve.contains("points") || !curve["points"].is_array() ||
      curve["points"].empty())
    {
      throw std::runtime_error(where + " has no points");
    }
    const bool closed = curve.value("closed", false);
    vtkNew<vtkIdList> line;
    for (size_t k = 0; k < curve["points"].size(); ++k)
    {
      const Json& point = curve["points"][k];
      const std::string at = where + " point " + std::to_string(k);
      if (!point.is_object() || !point.contains("position"))
      {
        throw std::runtime_error(at + " has no position");
      }
      double x[3], value[3] = { 0.0, 0.0, 0.0 };
      Triple(point["position"], at + " position", x);
      line->InsertNextId(out->GetPoints()->InsertNextPoint(x));
      allFaces = allFaces && point.contains("face") && point.contains("barycentric");
      if (point.contains("face"))
      {
        if (!point["face"].is_number_integer() || point["face"].get<long long>() < 0)
        {
          throw std::runtime_error(at + " face is not a cell id");
        }
        faceIds->InsertNextValue(static_cast<vtkIdType>(point["face"].get<long long>()));
      }
      else
      {
        faceIds->InsertNextValue(-1);
      }
      if (point.contains("barycentric"))
      {
        Triple(point["barycentric"], at + " barycentric", value);
      }
      barycentric->InsertNextTuple(value);
      allTangents = allTangents && point.contains("tangent");
      value[0] = value[1] = value[2] = 0.0;
      if (point.contains("tangent"))
      {
        Triple(point["tangent"], at + " tangent", value);
      }
      tangents->InsertNextTuple(value);
      allNormals = allNormals && point.contains("normal");
      value[0] = value[1] = value[2] = 0.0;
      if (point.contains("normal"))
      {
        Triple(point["normal"], at + " normal", value);
      }
      normals->InsertNextTuple(value);
    }
    if (closed && line->GetNumberOfIds() > 2)
    {
      line->InsertNextId(line->GetId(0));
    }
    out->GetLines()->InsertNextCell(line);
    allEnergies = allEnergies && curve.contains("energy");
    energy->InsertNextValue(
      curve.contains("energy") ? Finite(curve["energy"], where + " energy") : 0.0);
    allRanks = allRanks && curve.contains("rank") && curve["rank"].is_number_integer();
    rank->InsertNextValue(allRanks ? curve["rank"].get<int>() : 0);
  }
  if (!allFaces)
  {
    pd->RemoveArray("FaceId");
    pd->RemoveArray("Barycentric");
  }
  if (!allTangents)
  {
    pd->RemoveArray("Tangent");
  }
  if (!allNormals)
  {
    pd->RemoveArray("Normal");
  }
  if (allEnergies && !curves.empty())
  {
    out->GetCellData()->AddArray(energy);
  }
  if (allRanks && !curves.empty())
  {
    out->GetCellData()->AddArray(rank);
  }
}

/// OBJ `v` and `l` lines into out; throws with the reason.
void ReadObj(std::istream& in, vtkPolyData* out)
{
  std::string text;
  std::vector<std::vector<long long>> lines;
  int number = 0;
  while (std::getline(in, text))
  {
    ++number;
    std::istringstream words(text);
    std::string key;
    if (!(words >> key) || key[0] == '#')
    {
      continue;
    }
    if (key == "v")
    {
      double x[3];
      if (!(words >> x[0] >> x[1] >> x[2]) || !std::isfinite(x[0] + x[1] + x[2]))
      {
        throw std::runtime_error("line " + std::to_string(number) + " is not 'v x y z'");
      }
      out->GetPoints()->InsertNextPoint(x);
    }
    else if (key == "l")
    {
      std::vector<long long> ids;
      std::string word;
      while (words >> word)
      {
        long long id = 0;
        try
        {
          id = std::stoll(word.substr(0, word.find('/')));
        }
        catch (const std::exception&)
        {
          throw std::runtime_error(
            "line " + std::to_string(number) + " has the index '" + word + "'");
        }
        // Negative indices count back from the vertices read so far.
        ids.push_back(id < 0 ? out->GetNumberOfPoints() + id : id - 1);
      }
      lines.push_back(ids);
    }
    else if (key == "f")
    {
      throw std::runtime_error(
        "it has faces (line " + std::to_string(number) + "): it is a mesh, not curves");
    }
  }
  for (size_t i = 0; i < lines.size(); ++i)
  {
    vtkNew<vtkIdList> line;
    for (long long id : lines[i])
    {
      if (id < 0 || id >= out->GetNumberOfPoints())
      {
        throw std::runtime_error("polyline " + std::to_string(i) + " names vertex " +
          std::to_string(id + 1) + " of " + std::to_string(out->GetNumberOfPoints()));
      }
      line->InsertNextId(static_cast<vtkIdType>(id));
    }
    out->GetLines()->InsertNextCell(line);
  }
  for (const char* name : { "FaceId", "Barycentric", "Tangent", "Normal" })
  {
    out->GetPointData()->RemoveArray(name);
  }
}
} // namespace

vtkSurfaceCurveReader::vtkSurfaceCurveReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkSurfaceCurveReader::~vtkSurfaceCurveReader()
{
  this->SetFileName(nullptr);
}

int vtkSurfaceCurveReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No file name: call SetFileName() first.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 0;
  }
  const std::string extension =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(this->FileName));
  if (extension != ".json" && extension != ".obj")
  {
    vtkErrorMacro(<< "Cannot tell the format of '" << this->FileName
                  << "': curves are read from .json or .obj.");
    this->SetErrorCode(vtkErrorCode::UnrecognizedFileTypeError);
    return 0;
  }
  std::ifstream in(this->FileName);
  if (!in)
  {
    vtkErrorMacro(<< "Cannot open '" << this->FileName << "'.");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return 0;
  }
  vtkSmartPointer<vtkPolyData> curves = selfsim::NewCurvePolyData();
  try
  {
    if (extension == ".json")
    {
      std::stringstream text;
      text << in.rdbuf();
      ReadJson(text.str(), curves);
    }
    else
    {
      ReadObj(in, curves);
    }
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro(<< "Cannot read curves from '" << this->FileName << "': " << error.what() << ".");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 0;
  }
  output->ShallowCopy(curves);
  return 1;
}

void vtkSurfaceCurveReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
