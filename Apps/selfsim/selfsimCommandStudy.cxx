// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim study stability: the survey's stability study as a CSV table.
#include "selfsimApp.h"

#include "vtkDescriptorStability.h"
#include "vtkMeshReader.h"

#include <vtkNew.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <fstream>
#include <iostream>
#include <memory>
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
  std::string Output, Descriptors, Variants;
  int Seed = 1;
  bool Quiet = false;
};
} // namespace

Runner AddStudyCommand(CLI::App& parent)
{
  auto options = std::make_shared<StudyOptions>();
  CLI::App* study = parent.add_subcommand("study", "Descriptor studies of the survey (paper 003)");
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
  command->add_option("--seed", options->Seed, "Seed of the noise (default 1)");
  command->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");
  return [options]()
  {
    std::ofstream csv(options->Output);
    if (!csv)
    {
      PrintError("cannot write '" + options->Output + "'");
      return 2;
    }
    csv << "mesh,descriptor,variant,mean_difference,max_difference\n";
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
        csv << mesh << "," << table->GetValue(row, 0).ToString() << ","
            << table->GetValue(row, 1).ToString() << "," << table->GetValue(row, 2).ToDouble()
            << "," << table->GetValue(row, 3).ToDouble() << "\n";
      }
    }
    if (!csv)
    {
      PrintError("writing '" + options->Output + "' failed");
      return 1;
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
