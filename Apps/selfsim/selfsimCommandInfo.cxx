// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim info MESH [--json]: the validation report of a mesh.
#include "selfsimApp.h"

#include <vtkAbstractArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkMeshReader.h>
#include <vtkMeshValidator.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace selfsim
{
namespace app
{
namespace
{
struct InfoOptions
{
  std::string Mesh;
  bool Json = false;
};

/// The report's field arrays as JSON (counts as integers, flags as booleans).
nlohmann::ordered_json ReportAsJson(vtkFieldData* fieldData, const std::string& file)
{
  nlohmann::ordered_json json;
  json["file"] = file;
  for (int i = 0; i < fieldData->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = fieldData->GetAbstractArray(i);
    const std::string name = array->GetName() ? array->GetName() : "";
    if (name == "ValidationReport" || array->GetNumberOfTuples() != 1)
    {
      continue;
    }
    vtkDataArray* data = vtkDataArray::SafeDownCast(array);
    if (!data)
    {
      continue;
    }
    const double value = data->GetTuple1(0);
    if (name == "OrientationConsistent" || name == "OutwardOriented")
    {
      json[name] = value != 0.0;
    }
    else if (data->GetDataType() == VTK_DOUBLE || data->GetDataType() == VTK_FLOAT)
    {
      json[name] = value;
    }
    else
    {
      json[name] = static_cast<long long>(value);
    }
  }
  return json;
}
} // namespace

Runner AddInfoCommand(CLI::App& parent)
{
  auto options = std::make_shared<InfoOptions>();
  CLI::App* command = parent.add_subcommand("info", "Validate a mesh and print its report");
  command
    ->add_option(
      "MESH", options->Mesh, "Mesh file (.vtp .vtk .ply .obj .stl .off .gii .gii.gz, FreeSurfer)")
    ->required();
  command->add_flag("--json", options->Json, "Print the report as JSON");
  return [options]()
  {
    vtkNew<vtkMeshReader> reader;
    reader->SetFileName(options->Mesh.c_str());
    vtkNew<vtkMeshValidator> validator;
    validator->SetInputConnection(reader->GetOutputPort());
    if (!Run(validator))
    {
      return 1;
    }
    if (options->Json)
    {
      std::cout << ReportAsJson(validator->GetOutput()->GetFieldData(), options->Mesh).dump(2)
                << "\n";
    }
    else
    {
      std::cout << options->Mesh << "\n" << validator->GetReportText();
    }
    return 0;
  };
}
} // namespace app
} // namespace selfsim
