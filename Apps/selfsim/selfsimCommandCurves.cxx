// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim curves: the k most similar placements of a curve on the surface (paper 000 §5).
#include "selfsimApp.h"

#include "vtkCurvePropagation.h"
#include "vtkMeshReader.h"
#include "vtkMeshWriter.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <iostream>
#include <memory>

namespace selfsim
{
namespace app
{
namespace
{
struct CurvesOptions
{
  std::string Mesh, Curve, Output, Signature, Source;
  int Suggestions = 0, Seeds = 0, Seed = 1;
  double Scale = -1.0;
  bool Closed = false, Quiet = false;
};
} // namespace

Runner AddCurvesCommand(CLI::App& parent)
{
  auto options = std::make_shared<CurvesOptions>();
  CLI::App* command = parent.add_subcommand(
    "curves", "Suggest where else a curve fits the surface (paper 000 §5: unrolling, seeds, L-BFGS)");
  command->add_option("MESH", options->Mesh, "Mesh with a signature (e.g. from ssds)")->required();
  command->add_option("--curve", options->Curve,
    "The source curve: a polyline (.vtp, .vtk, .obj) near the surface, projected onto it; "
    "FaceId and Barycentric point arrays are used when present")->required();
  command->add_option("-o,--output", options->Output, "Suggestions as polylines (.vtp keeps the arrays)")
    ->required();
  command->add_option("-k,--suggestions", options->Suggestions, "How many (filter default 5)")
    ->check(CLI::Range(1, 1000));
  command->add_option("--seeds", options->Seeds, "Random faces to start from (filter default 500)")
    ->check(CLI::Range(1, 1000000));
  command->add_option("--seed", options->Seed, "Random seed (default 1)");
  command->add_option("--signature", options->Signature, "Signature point array (filter default SSDS)");
  command->add_option("--scale", options->Scale,
    "Scale to read a multi-scale signature at (default: the mesh's SimilarityScale, else the middle)");
  command->add_flag("--closed", options->Closed, "The curve is closed (also when its polyline repeats its first point)");
  command->add_option("--source", options->Source, "Also write the source curve on the surface");
  command->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");
  return [options]()
  {
    if (!CheckOutputExtension(options->Output) ||
      (!options->Source.empty() && !CheckOutputExtension(options->Source)))
    {
      return 2;
    }
    vtkNew<vtkMeshReader> mesh, curve;
    mesh->SetFileName(options->Mesh.c_str());
    curve->SetFileName(options->Curve.c_str());
    vtkNew<vtkCurvePropagation> propagation;
    propagation->SetInputConnection(0, mesh->GetOutputPort());
    propagation->SetCurveConnection(curve->GetOutputPort());
    if (!options->Signature.empty())
    {
      propagation->SetSignatureArrayName(options->Signature.c_str());
    }
    if (options->Suggestions > 0)
    {
      propagation->SetNumberOfSuggestions(options->Suggestions);
    }
    if (options->Seeds > 0)
    {
      propagation->SetNumberOfSeeds(options->Seeds);
    }
    propagation->SetRandomSeed(options->Seed);
    propagation->SetScale(options->Scale);
    propagation->SetClosed(options->Closed);
    ShowProgress(propagation, "curves", options->Quiet);
    if (!Run(propagation))
    {
      return 1;
    }
    if (!options->Source.empty())
    {
      vtkNew<vtkMeshWriter> writer;
      writer->SetFileName(options->Source.c_str());
      writer->SetInputConnection(propagation->GetOutputPort(1));
      if (!writer->Write())
      {
        PrintError("cannot write '" + options->Source + "'");
        return 1;
      }
    }
    if (!options->Quiet)
    {
      const vtkIdType found = propagation->GetOutput()->GetNumberOfLines();
      std::cerr << "selfsim: " << found << (found == 1 ? " suggestion\n" : " suggestions\n");
    }
    return WriteMesh(propagation, options->Output, options->Quiet);
  };
}
} // namespace app
} // namespace selfsim
