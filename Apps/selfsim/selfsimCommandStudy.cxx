// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim study stability | sensitivity: the survey's descriptor studies as CSV tables and bar
// charts.
#include "selfsimApp.h"

#include "vtkDescriptorSensitivity.h"
#include "vtkDescriptorStability.h"
#include "vtkMeshReader.h"
#include "vtkRingDescriptors.h"

#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <vector>

namespace selfsim
{
namespace app
{
namespace
{
struct StudyOptions
{
  std::vector<std::string> Meshes;
  std::string Output, Descriptors, Variants, Chart;
  int Seed = 1;
  bool Quiet = false;
};

struct SensitivityOptions
{
  std::vector<std::string> Meshes;
  std::string Output, Descriptors, Points, Chart, Sampler;
  bool Quiet = false;
};

bool IsInteger(const std::string& text)
{
  return !text.empty() &&
    std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string BaseName(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/**
 * Reads the points CSV (mesh, vertex, set; an optional header line; '#' comments): mesh is an
 * index into meshes or one of them by path or file name, set any label. Fills the table's
 * Mesh, Vertex, Set columns; "" or why not.
 */
std::string ReadPoints(
  const std::string& path, const std::vector<std::string>& meshes, vtkTable* table)
{
  std::ifstream in(path);
  if (!in)
  {
    return "cannot read '" + path + "'";
  }
  vtkNew<vtkIntArray> meshColumn, vertexColumn, setColumn;
  meshColumn->SetName("Mesh");
  vertexColumn->SetName("Vertex");
  setColumn->SetName("Set");
  std::map<std::string, int> setIds;
  for (const CsvRow& row : ReadCsvRows(in))
  {
    const std::vector<std::string>& fields = row.Fields;
    const std::string where = path + ":" + std::to_string(row.Line);
    if (fields.size() != 3)
    {
      return where + ": expected mesh,vertex,set";
    }
    if (!IsInteger(fields[1]))
    {
      if (meshColumn->GetNumberOfTuples() == 0 && setIds.empty())
      {
        continue; // a header
      }
      return where + ": the vertex '" + fields[1] + "' is not a vertex id";
    }
    int mesh = -1;
    for (size_t i = 0; i < meshes.size() && mesh < 0; ++i)
    {
      if (fields[0] == meshes[i] || fields[0] == BaseName(meshes[i]))
      {
        mesh = static_cast<int>(i);
      }
    }
    if (mesh < 0 && IsInteger(fields[0]) && std::stoul(fields[0]) < meshes.size())
    {
      mesh = std::stoi(fields[0]);
    }
    if (mesh < 0)
    {
      return where + ": '" + fields[0] +
        "' is none of the meshes given (by path, file name or index)";
    }
    const auto set = setIds.emplace(fields[2], static_cast<int>(setIds.size())).first->second;
    meshColumn->InsertNextValue(mesh);
    vertexColumn->InsertNextValue(std::stoi(fields[1]));
    setColumn->InsertNextValue(set);
  }
  table->AddColumn(meshColumn);
  table->AddColumn(vertexColumn);
  table->AddColumn(setColumn);
  return {};
}
} // namespace

Runner AddStudyCommand(CLI::App& parent)
{
  auto options = std::make_shared<StudyOptions>();
  CLI::App* study =
    parent.add_subcommand("study", "Descriptor studies of the survey (Heider et al. 2011)");
  study->require_subcommand(1);
  CLI::App* command = study->add_subcommand("stability",
    "How much descriptors change under decimation, noise and smoothing (CSV: mesh, descriptor, "
    "variant, mean and max difference)");
  command->add_option("MESHES", options->Meshes, "Meshes to study")->required();
  command->add_option("-o,--output", options->Output, "Output CSV")->required();
  command->add_option("--descriptors", options->Descriptors,
    "Comma-separated descriptors (filter default: ND, DP and the curvatures, HIST and VERT)");
  command->add_option("--variants", options->Variants,
    "Comma-separated decimate<P>, noise<D>, smooth<N> (filter default: the survey's seven)");
  command->add_option("--seed", options->Seed,
    "Seed of the noise " + DefaultText(vtkNew<vtkDescriptorStability>()->GetRandomSeed()));
  command->add_option("--chart", options->Chart,
    "Also draw the mean differences (averaged over the meshes) as a bar chart PNG (needs a "
    "display, e.g. xvfb-run)");
  command->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");

  auto sensitivity = std::make_shared<SensitivityOptions>();
  CLI::App* sensitive = study->add_subcommand("sensitivity",
    "How well descriptors tell sets of corresponding points apart (CSV: descriptor, spread, "
    "rank, each also relative to the mean over descriptors)");
  sensitive->add_option("MESHES", sensitivity->Meshes, "Meshes holding the points")->required();
  sensitive
    ->add_option("--points", sensitivity->Points,
      "CSV of mesh,vertex,set (mesh: a MESHES path, its file name or index from 0)")
    ->required();
  sensitive->add_option("-o,--output", sensitivity->Output, "Output CSV")->required();
  sensitive->add_option("--descriptors", sensitivity->Descriptors,
    "Comma-separated descriptors (filter default: ND, DP and the curvatures, HIST and VERT)");
  sensitive->add_option("--sampler", sensitivity->Sampler, "sphere, geodesic or expmap rings")
    ->check(CLI::IsMember({ "sphere", "geodesic", "expmap" }));
  sensitive->add_option("--chart", sensitivity->Chart,
    "Also draw the relative spread and rank as a bar chart PNG (needs a display)");
  sensitive->add_flag("-q,--quiet", sensitivity->Quiet, "No progress bar, no messages on success");

  return [options, sensitivity, sensitive]()
  {
    if (sensitive->parsed())
    {
      vtkNew<vtkTable> points;
      const std::string error = ReadPoints(sensitivity->Points, sensitivity->Meshes, points);
      if (!error.empty())
      {
        PrintError(error);
        return 2;
      }
      vtkNew<vtkDescriptorSensitivity> filter;
      std::vector<vtkSmartPointer<vtkMeshReader>> readers;
      for (const std::string& mesh : sensitivity->Meshes)
      {
        readers.push_back(vtkSmartPointer<vtkMeshReader>::New());
        readers.back()->SetFileName(mesh.c_str());
        filter->AddInputConnection(0, readers.back()->GetOutputPort());
      }
      filter->SetPointsData(points);
      if (!sensitivity->Descriptors.empty())
      {
        filter->SetDescriptors(sensitivity->Descriptors.c_str());
      }
      if (!sensitivity->Sampler.empty())
      {
        filter->SetRingSampler(sensitivity->Sampler == "sphere" ? vtkRingDescriptors::SphereSampler
            : sensitivity->Sampler == "geodesic" ? vtkRingDescriptors::GeodesicSampler
                                                 : vtkRingDescriptors::ExponentialMapSampler);
      }
      ShowProgress(filter, "sensitivity", sensitivity->Quiet);
      if (!Run(filter))
      {
        return 1;
      }
      vtkTable* table = filter->GetOutput();
      std::ostringstream csv;
      csv << "descriptor,spread,rank,spread_relative,rank_relative\n";
      BarChart chart;
      chart.Title = "Sensitivity (Heider et al. 2011, §5): smaller is better";
      chart.ValueTitle = "relative to the mean over descriptors";
      chart.Series = { "Spread", "Rank" };
      chart.Values.assign(2, {});
      for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
      {
        csv << table->GetValue(row, 0).ToString() << "," << table->GetValue(row, 1).ToDouble()
            << "," << table->GetValue(row, 2).ToDouble() << ","
            << table->GetValue(row, 3).ToDouble() << "," << table->GetValue(row, 4).ToDouble()
            << "\n";
        chart.Categories.push_back(table->GetValue(row, 0).ToString());
        chart.Values[0].push_back(table->GetValue(row, 3).ToDouble());
        chart.Values[1].push_back(table->GetValue(row, 4).ToDouble());
      }
      if (const int failed = WriteTextFile(sensitivity->Output, csv.str()))
      {
        return failed;
      }
      if (!sensitivity->Chart.empty())
      {
        const std::string chartError = WriteBarChart(sensitivity->Chart, chart);
        if (!chartError.empty())
        {
          PrintError(chartError);
          return 1;
        }
      }
      if (!sensitivity->Quiet)
      {
        std::cerr << "selfsim: wrote " << sensitivity->Output
                  << (sensitivity->Chart.empty() ? "" : " and " + sensitivity->Chart) << "\n";
      }
      return 0;
    }
    // The CSV is written whole at the end: a failing mesh leaves no half table behind.
    std::ostringstream csv;
    csv << "mesh,descriptor,variant,mean_difference,max_difference\n";
    BarChart chart;
    chart.Title =
      "Stability (Heider et al. 2011, §4): mean difference after each change, smaller is better";
    chart.ValueTitle = "mean difference of the normalised descriptor";
    std::map<std::pair<std::string, std::string>, double> sums;
    for (const std::string& mesh : options->Meshes)
    {
      vtkNew<vtkMeshReader> reader;
      reader->SetFileName(mesh.c_str());
      vtkNew<vtkDescriptorStability> stability;
      stability->SetInputConnection(reader->GetOutputPort());
      if (!options->Descriptors.empty())
      {
        stability->SetDescriptors(options->Descriptors.c_str());
      }
      if (!options->Variants.empty())
      {
        stability->SetVariants(options->Variants.c_str());
      }
      stability->SetRandomSeed(options->Seed);
      ShowProgress(stability, "stability", options->Quiet);
      if (!Run(stability))
      {
        return 1;
      }
      vtkTable* table = stability->GetOutput();
      for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
      {
        const std::string descriptor = table->GetValue(row, 0).ToString();
        const std::string variant = table->GetValue(row, 1).ToString();
        csv << mesh << "," << descriptor << "," << variant << ","
            << table->GetValue(row, 2).ToDouble() << "," << table->GetValue(row, 3).ToDouble()
            << "\n";
        if (std::find(chart.Categories.begin(), chart.Categories.end(), descriptor) ==
          chart.Categories.end())
        {
          chart.Categories.push_back(descriptor);
        }
        if (std::find(chart.Series.begin(), chart.Series.end(), variant) == chart.Series.end())
        {
          chart.Series.push_back(variant);
        }
        sums[{ variant, descriptor }] +=
          table->GetValue(row, 2).ToDouble() / options->Meshes.size();
      }
    }
    for (const std::string& variant : chart.Series)
    {
      chart.Values.emplace_back();
      for (const std::string& descriptor : chart.Categories)
      {
        chart.Values.back().push_back(sums[{ variant, descriptor }]);
      }
    }
    if (!options->Chart.empty())
    {
      const std::string chartError = WriteBarChart(options->Chart, chart);
      if (!chartError.empty())
      {
        PrintError(chartError);
        return 1;
      }
    }
    if (const int failed = WriteTextFile(options->Output, csv.str()))
    {
      return failed;
    }
    if (!options->Quiet)
    {
      std::cerr << "selfsim: wrote " << options->Output << "\n";
    }
    return 0;
  };
}
} // namespace app
} // namespace selfsim
