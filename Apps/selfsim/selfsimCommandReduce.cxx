// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim reduce: PCA + percentile normalisation of a descriptor, fitted or applied.
#include "selfsimApp.h"

#include "vtkDescriptorReduction.h"

#include <vtkNew.h>

#include <memory>

namespace selfsim
{
namespace app
{
namespace
{
struct ReduceOptions
{
  std::string Mesh, Output, Descriptor, Fit, Apply;
  int Components = 0;
  double KeepFraction = -1.0;
  bool Quiet = false;
};
} // namespace

Runner AddReduceCommand(CLI::App& parent)
{
  auto options = std::make_shared<ReduceOptions>();
  CLI::App* command = parent.add_subcommand(
    "reduce", "PCA and percentile normalisation of a descriptor (fit a transform or apply one)");
  command->add_option("MESH", options->Mesh, "Mesh with the descriptor (e.g. from rings)")
    ->required();
  command->add_option("--descriptor", options->Descriptor, "Descriptor point array, e.g. ND_HIST")
    ->required();
  command->add_option("-o,--output", options->Output, "Output mesh (.vtp keeps all arrays)")
    ->required();
  auto* fit =
    command->add_option("--fit", options->Fit, "Fit on this mesh, save the transform here");
  auto* apply =
    command->add_option("--apply", options->Apply, "Apply the transform saved in this file");
  fit->excludes(apply);
  command
    ->add_option("--components", options->Components,
      "Keep this many components (filter default: by --keep-fraction)")
    ->check(CLI::Range(1, 10000));
  command
    ->add_option("--keep-fraction", options->KeepFraction,
      "Keep components with eigenvalue >= this fraction of the first " +
        DefaultText(vtkNew<vtkDescriptorReduction>()->GetKeepFraction()))
    ->check(CLI::Range(0.0, 1.0));
  command->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");
  return [options]()
  {
    vtkNew<vtkDescriptorReduction> reduction;
    reduction->SetDescriptorArrayName(options->Descriptor.c_str());
    if (!options->Apply.empty())
    {
      reduction->SetMode(vtkDescriptorReduction::Apply);
      reduction->SetTransformFileName(options->Apply.c_str());
    }
    else if (!options->Fit.empty())
    {
      reduction->SetTransformFileName(options->Fit.c_str());
    }
    if (options->Components > 0)
    {
      reduction->SetNumberOfComponents(options->Components);
    }
    if (options->KeepFraction >= 0.0)
    {
      reduction->SetKeepFraction(options->KeepFraction);
    }
    return ReadRunWrite(options->Mesh, reduction, options->Output, "reduce", options->Quiet);
  };
}
} // namespace app
} // namespace selfsim
