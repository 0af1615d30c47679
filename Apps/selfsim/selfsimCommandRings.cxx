// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim rings: the survey's ring-based and expanding local descriptors.
#include "selfsimApp.h"

#include "vtkMeshReader.h"
#include "vtkRingDescriptors.h"
#include "vtkShapeDiameterFunction.h"

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <iostream>
#include <memory>

namespace selfsim
{
namespace app
{
namespace
{
struct RingsOptions
{
  std::string Mesh, Output, Descriptors, Sampler;
  bool List = false, Quiet = false;
  int Rings = 0, Samples = 0;
  double Spacing = 0.0;
};
} // namespace

Runner AddRingsCommand(CLI::App& parent)
{
  auto options = std::make_shared<RingsOptions>();
  CLI::App* command = parent.add_subcommand(
    "rings", "Ring-based local shape descriptors (the survey's <Metric>-<Sampling> catalogue)");
  command->add_option("MESH", options->Mesh, "Input mesh");
  command->add_option("--descriptors", options->Descriptors,
    "Comma-separated names, e.g. ND-HIST,Mean-DIST,LEN (see --list; filter default ND-HIST)");
  command->add_option("-o,--output", options->Output, "Output mesh (.vtp keeps all arrays)");
  command->add_flag("--list", options->List, "Print the catalogue and exit");
  vtkNew<vtkRingDescriptors> defaults;
  command
    ->add_option(
      "--rings", options->Rings, "Number of rings R " + DefaultText(defaults->GetNumberOfRings()))
    ->check(CLI::Range(1, 50));
  command
    ->add_option(
      "--spacing", options->Spacing, "Ring spacing r in mesh units (filter default 0.0375*B/R)")
    ->check(CLI::PositiveNumber);
  command
    ->add_option("--samples", options->Samples,
      "Samples per 2*pi*r of ring length " + DefaultText(defaults->GetSamplesPerRing()))
    ->check(CLI::Range(3, 1000));
  command
    ->add_option("--sampler", options->Sampler,
      "How rings are found: sphere (Euclidean), geodesic, expmap (filter default sphere)")
    ->check(CLI::IsMember({ "sphere", "geodesic", "expmap" }));
  command->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");
  return [options]()
  {
    if (options->List)
    {
      for (int i = 0; i < vtkRingDescriptors::GetNumberOfCatalogueEntries(); ++i)
      {
        std::cout << vtkRingDescriptors::GetCatalogueEntry(i) << "\n";
      }
      return 0;
    }
    if (options->Mesh.empty() || options->Output.empty())
    {
      PrintError("rings needs MESH and -o OUT (or --list)");
      return 2;
    }
    if (!CheckOutputExtension(options->Output))
    {
      return 2;
    }
    vtkNew<vtkMeshReader> reader;
    reader->SetFileName(options->Mesh.c_str());
    vtkNew<vtkRingDescriptors> rings;
    if (!options->Descriptors.empty())
    {
      rings->SetDescriptors(options->Descriptors.c_str());
    }
    if (!options->Sampler.empty())
    {
      rings->SetRingSampler(options->Sampler == "sphere" ? vtkRingDescriptors::SphereSampler
          : options->Sampler == "geodesic"               ? vtkRingDescriptors::GeodesicSampler
                                           : vtkRingDescriptors::ExponentialMapSampler);
    }
    if (options->Rings > 0)
    {
      rings->SetNumberOfRings(options->Rings);
    }
    if (options->Spacing > 0.0)
    {
      rings->SetRingSpacing(options->Spacing);
    }
    if (options->Samples > 0)
    {
      rings->SetSamplesPerRing(options->Samples);
    }
    // SDF descriptors need the shape diameter: computed first when the mesh lacks it.
    vtkNew<vtkShapeDiameterFunction> sdf;
    rings->SetInputConnection(reader->GetOutputPort());
    if (std::string(rings->GetDescriptors()).find("SDF") != std::string::npos)
    {
      if (!Run(reader))
      {
        return 1;
      }
      if (!reader->GetOutput()->GetPointData()->GetArray(rings->GetShapeDiameterArrayName()))
      {
        sdf->SetInputConnection(reader->GetOutputPort());
        ShowProgress(sdf, "sdf", options->Quiet);
        rings->SetInputConnection(sdf->GetOutputPort());
      }
    }
    ShowProgress(rings, "rings", options->Quiet);
    if (!Run(rings))
    {
      return 1;
    }
    return WriteMesh(rings, options->Output, options->Quiet);
  };
}
} // namespace app
} // namespace selfsim
