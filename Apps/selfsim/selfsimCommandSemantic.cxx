// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim semantic: the continuous semantic descriptor of a labeled mesh (Léon et al. 2016) and,
// optionally, the semantic metric from one point.
#include "selfsimApp.h"

#include "vtkMeshReader.h"
#include "vtkSemanticDistanceMap.h"
#include "vtkSemanticLabelReader.h"
#include "vtkSemanticSignature.h"

#include <vtkNew.h>

#include <iostream>
#include <memory>

namespace selfsim
{
namespace app
{
namespace
{
struct SemanticOptions
{
  std::string Mesh, Labels, Output, LabelSet;
  long long From = -1;
  bool Exact = false, Extrinsic = false, Raw = false, Quiet = false;
  unsigned int Seed = 0; // vtkSemanticSignature's type: CLI11 refuses larger values
};
} // namespace

Runner AddSemanticCommand(CLI::App& parent)
{
  auto options = std::make_shared<SemanticOptions>();
  CLI::App* command = parent.add_subcommand(
    "semantic", "Semantic descriptor: every point's geodesic distance to each labeled part");
  command->add_option("MESH", options->Mesh, "Input mesh")->required();
  command
    ->add_option("--labels", options->Labels,
      "Part labels file (a name line, then its 1-based face ids; the PSB's format); without it "
      "the mesh's own cell array SemanticLabel and field SemanticLabelNames")
    ->check(CLI::ExistingFile);
  command->add_option("-o,--output", options->Output, "Output mesh (.vtp keeps every array)")
    ->required();
  command->add_option("--label-set", options->LabelSet,
    "The descriptor's labels in order, comma-separated (default: the mesh's own)");
  command->add_flag("--exact", options->Exact,
    "Exact polyhedral distances (CGAL; slower) instead of the heat method");
  command->add_flag("--extrinsic", options->Extrinsic,
    "Heat method on the mesh's own triangles (at Crane et al.'s time h^2), not its intrinsic "
    "Delaunay triangulation");
  command->add_flag("--raw", options->Raw, "Distances in mesh units (not divided by sqrt(area))");
  command->add_option("--seed", options->Seed, "Seed of the label samples (default 0)");
  command->add_option(
    "--from", options->From, "Also the semantic metric (SemanticMetric) from this point id");
  command->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");
  return [options]()
  {
    if (!CheckOutputExtension(options->Output))
    {
      return 2;
    }
    vtkNew<vtkMeshReader> reader;
    reader->SetFileName(options->Mesh.c_str());
    vtkNew<vtkSemanticLabelReader> labels;
    vtkNew<vtkSemanticSignature> signature;
    if (!options->Labels.empty())
    {
      labels->SetInputConnection(reader->GetOutputPort());
      labels->SetFileName(options->Labels.c_str());
      signature->SetInputConnection(labels->GetOutputPort());
    }
    else
    {
      signature->SetInputConnection(reader->GetOutputPort());
    }
    if (!options->LabelSet.empty())
    {
      signature->SetLabelSet(options->LabelSet.c_str());
    }
    if (options->Exact)
    {
      signature->SetMethodToExact();
    }
    signature->SetIntrinsicDelaunay(!options->Extrinsic);
    if (options->Extrinsic)
    {
      signature->SetHeatTimeFactor(1.0); // the shorter default time is for intrinsic operators
    }
    signature->SetNormalizeBySize(!options->Raw);
    signature->SetSeed(options->Seed);
    ShowProgress(signature, "semantic", options->Quiet);
    vtkAlgorithm* last = signature;
    vtkNew<vtkSemanticDistanceMap> metric;
    if (options->From >= 0)
    {
      metric->SetInputConnection(signature->GetOutputPort());
      metric->SetSourceVertex(options->From);
      last = metric;
    }
    if (!Run(last))
    {
      return 1;
    }
    return WriteMesh(last, options->Output, options->Quiet);
  };
}
} // namespace app
} // namespace selfsim
