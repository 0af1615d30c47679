// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim similar: a self-similarity map from labels, with an optional saved model.
#include "selfsimApp.h"

#include "vtkMeshReader.h"
#include "vtkMeshWriter.h"
#include "vtkSimilarityMap.h"
#include "vtkSimilarityModel.h"

#include <nlohmann/json.hpp>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <iostream>
#include <memory>
#include <sstream>

namespace selfsim
{
namespace app
{
namespace
{
struct SimilarOptions
{
  SimilarityInput Input;
  std::string Output;
  bool Commit = false;
  bool Quiet = false;
};

/// "" when no cell is both similar and dissimilar, else which one is: one file saying both about
/// a face contradicts itself (the filter would let the later list win without a word).
std::string Contradiction(
  const std::vector<vtkIdType>& similar, const std::vector<vtkIdType>& dissimilar)
{
  std::vector<vtkIdType> a = similar, b = dissimilar, both;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
  if (both.empty())
  {
    return {};
  }
  return "cell " + std::to_string(both.front()) + " is labeled both similar and dissimilar (" +
    std::to_string(both.size()) + " cells are)";
}

/**
 * A labels file: JSON {"similar": [cell ids], "dissimilar": [cell ids]}, or text lines
 * "similar: 3 4 5" / "dissimilar: 9 10" (0-based input cell ids; # starts a comment). Returns
 * an error message, empty on success.
 */
std::string ReadLabels(
  const std::string& path, std::vector<vtkIdType>& similar, std::vector<vtkIdType>& dissimilar)
{
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{')
  {
    try
    {
      const nlohmann::json labels = nlohmann::json::parse(text);
      for (const auto& [key, value] : labels.items())
      {
        if (key != "similar" && key != "dissimilar")
        {
          return "unknown key \"" + key + "\" (use \"similar\" and \"dissimilar\")";
        }
        std::vector<vtkIdType>& target = key == "similar" ? similar : dissimilar;
        for (const auto& id : value)
        {
          if (!id.is_number_integer() || id.get<long long>() < 0)
          {
            return "\"" + key + "\" holds " + id.dump() + ", not a cell id";
          }
          target.push_back(id.get<vtkIdType>());
        }
      }
    }
    catch (const std::exception& error)
    {
      return std::string("not valid JSON: ") + error.what();
    }
    return Contradiction(similar, dissimilar);
  }
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line))
  {
    ++number;
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") == std::string::npos)
    {
      continue;
    }
    const size_t colon = line.find(':');
    std::string key;
    if (colon != std::string::npos)
    {
      std::istringstream(line.substr(0, colon)) >> key;
    }
    if (key != "similar" && key != "dissimilar")
    {
      return "line " + std::to_string(number) +
        ": expected \"similar: ids...\" or \"dissimilar: ids...\"";
    }
    std::istringstream ids(line.substr(colon + 1));
    std::string token;
    while (ids >> token)
    {
      char* end = nullptr;
      const long long id = std::strtoll(token.c_str(), &end, 10);
      if (*end != '\0' || id < 0)
      {
        return "line " + std::to_string(number) + ": '" + token + "' is not a cell id";
      }
      (key == "similar" ? similar : dissimilar).push_back(static_cast<vtkIdType>(id));
    }
  }
  return Contradiction(similar, dissimilar);
}

} // namespace

void AddSimilarityOptions(CLI::App* command, SimilarityInput& input)
{
  command->add_option("MESH", input.Mesh, "Mesh with a multi-scale signature (e.g. from ssds)")
    ->required();
  command
    ->add_option("--labels", input.Labels,
      "A cell array of the mesh (0 none, 1 similar, 2 dissimilar), or a file: JSON "
      "{\"similar\": [ids], \"dissimilar\": [ids]} or lines \"similar: ids\" / \"dissimilar: "
      "ids\" (0-based cell ids)")
    ->required();
  command->add_option(
    "--signature", input.Signature, "Signature array (default: the first multi-scale one)");
  command->add_option("--rule", input.Rule, "Objective without dissimilar labels")
    ->check(CLI::IsMember({ "paper", "discriminative" }));
  command
    ->add_option("--method", input.Method,
      "Classification: multiscale (every scale sample, the default) or paper (one scale)")
    ->check(CLI::IsMember({ "multiscale", "paper" }));
}

int ConfigureSimilarity(const SimilarityInput& input, vtkMeshReader* reader, vtkSimilarityMap* map)
{
  reader->SetFileName(input.Mesh.c_str());
  map->SetInputConnection(reader->GetOutputPort());
  if (!input.Signature.empty())
  {
    map->SetSignatureArrayName(input.Signature.c_str());
  }
  if (input.Rule == "discriminative")
  {
    map->SetNoDissimilarRule(vtkSimilarityMap::DiscriminativeRule);
  }
  if (input.Method == "paper")
  {
    map->SetMethodToPaper();
  }
  else if (input.Method == "multiscale")
  {
    map->SetMethodToMultiScale();
  }
  if (!input.Model.empty() && vtksys::SystemTools::FileExists(input.Model, true))
  {
    if (!Run(reader) ||
      !map->GetModel()->Load(
        input.Model.c_str(), reader->GetOutput(), map->GetSignatureArrayName()))
    {
      return 1;
    }
    map->GetModel()->ClearRegions(); // this query's labels replace the saved ones
  }
  if (vtksys::SystemTools::FileExists(input.Labels, true))
  {
    std::vector<vtkIdType> similar, dissimilar;
    const std::string error = ReadLabels(input.Labels, similar, dissimilar);
    if (!error.empty())
    {
      PrintError("the labels file '" + input.Labels + "' is malformed: " + error);
      return 2;
    }
    map->SetLabelArrayName(nullptr);
    map->GetModel()->AddRegion(ToIdList(similar), 1);
    map->GetModel()->AddRegion(ToIdList(dissimilar), 2);
    return 0;
  }
  if (!Run(reader))
  {
    return 1;
  }
  if (!reader->GetOutput()->GetCellData()->GetArray(input.Labels.c_str()))
  {
    PrintError("'" + input.Labels + "' is neither a labels file nor a cell array of the mesh");
    return 2;
  }
  map->SetLabelArrayName(input.Labels.c_str());
  return 0;
}

Runner AddSimilarCommand(CLI::App& parent)
{
  auto options = std::make_shared<SimilarOptions>();
  CLI::App* command = parent.add_subcommand(
    "similar", "Self-similarity map: classify every vertex as similar or not to labeled faces");
  AddSimilarityOptions(command, options->Input);
  command->add_option("-o,--output", options->Output, "Output mesh (.vtp keeps all arrays)")
    ->required();
  command->add_option("--model", options->Input.Model,
    "Similarity model (JSON): read if it exists; with --commit, written back");
  command->add_flag(
    "--commit", options->Commit, "Remember this relation set in the model file (needs --model)");
  command->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");
  return [options]()
  {
    if (options->Commit && options->Input.Model.empty())
    {
      PrintError("--commit needs --model FILE");
      return 2;
    }
    if (!CheckOutputExtension(options->Output))
    {
      return 2;
    }
    vtkNew<vtkMeshReader> reader;
    vtkNew<vtkSimilarityMap> map;
    if (const int code = ConfigureSimilarity(options->Input, reader, map))
    {
      return code;
    }
    ShowProgress(map, "similar", options->Quiet);
    if (!Run(map))
    {
      return 1;
    }
    // Written before committing: the output is this query's map.
    vtkNew<vtkPolyData> result;
    result->ShallowCopy(map->GetOutput());
    vtkNew<vtkMeshWriter> writer;
    writer->SetFileName(options->Output.c_str());
    writer->SetInputData(result);
    if (writer->Write() == 0 || writer->GetErrorCode() != 0)
    {
      return 1;
    }
    if (options->Commit)
    {
      if (!map->GetModel()->Commit() || !map->GetModel()->Save(options->Input.Model.c_str()))
      {
        return 1;
      }
    }
    if (!options->Quiet)
    {
      vtkDataArray* similar = result->GetPointData()->GetArray("Similar");
      vtkIdType count = 0;
      for (vtkIdType v = 0; v < similar->GetNumberOfTuples(); ++v)
      {
        count += similar->GetComponent(v, 0) > 0.5;
      }
      vtkDataArray* interval = result->GetFieldData()->GetArray("SimilarityInterval");
      std::cout << "scale "
                << result->GetFieldData()->GetArray("SimilarityScale")->GetComponent(0, 0)
                << "\ninterval " << interval->GetComponent(0, 0) << " "
                << interval->GetComponent(1, 0) << "\nsimilar vertices " << count << " of "
                << similar->GetNumberOfTuples() << "\n";
      std::cerr << "selfsim: wrote " << options->Output;
      if (options->Commit)
      {
        std::cerr << " and " << options->Input.Model << " ("
                  << map->GetModel()->GetNumberOfCommittedSets() << " committed sets)";
      }
      std::cerr << "\n";
    }
    return 0;
  };
}
} // namespace app
} // namespace selfsim
