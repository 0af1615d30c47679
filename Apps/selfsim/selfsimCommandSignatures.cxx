// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim sdf and selfsim ssds: the shape diameter and its multi-scale smoothing.
#include "selfsimApp.h"

#include <vtkHeatKernelSignature.h>
#include <vtkLaplaceBeltramiEigenpairs.h>
#include <vtkNew.h>
#include <vtkWaveKernelSignature.h>
#include <vtkShapeDiameterFunction.h>
#include <vtkSmoothShapeDiameterSignature.h>

#include <map>
#include <memory>

namespace selfsim
{
namespace app
{
namespace
{
/// Options shared by both commands: they set the shape diameter filter.
struct ShapeDiameterOptions
{
  int Rays = 0;      // 0: the filter's default
  double Cone = 0.0; // 0: the filter's default
  std::string Preset;
};

void AddShapeDiameterOptions(CLI::App* command, ShapeDiameterOptions& options)
{
  vtkNew<vtkShapeDiameterFunction> defaults;
  command
    ->add_option(
      "--rays", options.Rays, "Rays per sample " + DefaultText(defaults->GetNumberOfRays()))
    ->check(CLI::Range(1, 10000));
  command
    ->add_option("--cone", options.Cone,
      "Cone opening angle in degrees " + DefaultText(defaults->GetConeAngle()))
    ->check(CLI::Range(1.0, 180.0));
  command
    ->add_option("--preset", options.Preset,
      "paper: the published code's choices (180°, 1000 rays, plain mean, ...)")
    ->check(CLI::IsMember({ "default", "paper" }));
}

void ApplyShapeDiameterOptions(
  vtkShapeDiameterFunction* filter, const ShapeDiameterOptions& options)
{
  if (options.Preset == "paper")
  {
    filter->SetPresetToPaper();
  }
  if (options.Rays > 0)
  {
    filter->SetNumberOfRays(options.Rays);
  }
  if (options.Cone > 0.0)
  {
    filter->SetConeAngle(options.Cone);
  }
}

struct SdfOptions
{
  std::string Mesh, Output;
  ShapeDiameterOptions Rays;
  bool PerFace = false;
  bool Normalized = false;
  bool Quiet = false;
};

struct SsdsOptions
{
  std::string Mesh, Output;
  ShapeDiameterOptions Rays;
  int Scales = 0;
  std::string Grid;
  bool Double = false;
  bool Quiet = false;
};
} // namespace

Runner AddShapeDiameterCommand(CLI::App& parent)
{
  auto options = std::make_shared<SdfOptions>();
  CLI::App* command = parent.add_subcommand("sdf", "Shape diameter function of a mesh");
  command->add_option("MESH", options->Mesh, "Input mesh")->required();
  command->add_option("-o,--output", options->Output, "Output mesh (.vtp keeps all arrays)")
    ->required();
  AddShapeDiameterOptions(command, options->Rays);
  command->add_flag("--per-face", options->PerFace, "One value per face instead of per point");
  command->add_flag(
    "--normalized", options->Normalized, "Also write ShapeDiameterNormalized and ShapeDiameterLog");
  command->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");
  return [options]()
  {
    vtkNew<vtkShapeDiameterFunction> filter;
    ApplyShapeDiameterOptions(filter, options->Rays);
    if (options->PerFace)
    {
      filter->SetSampleLocationToCells();
    }
    filter->SetComputeNormalizedValues(options->Normalized);
    return ReadRunWrite(options->Mesh, filter, options->Output, "sdf", options->Quiet);
  };
}

Runner AddSmoothShapeDiameterCommand(CLI::App& parent)
{
  auto options = std::make_shared<SsdsOptions>();
  CLI::App* command =
    parent.add_subcommand("ssds", "Smoothed shape diameter signature (one column per scale)");
  command->add_option("MESH", options->Mesh, "Input mesh")->required();
  command->add_option("-o,--output", options->Output, "Output mesh (.vtp keeps all arrays)")
    ->required();
  AddShapeDiameterOptions(command, options->Rays);
  command
    ->add_option("--scales", options->Scales,
      "Number of scales " +
        DefaultText(vtkNew<vtkSmoothShapeDiameterSignature>()->GetNumberOfScales()))
    ->check(CLI::Range(1, 10000));
  command
    ->add_option("--grid", options->Grid,
      "Scale grid: log-length (default, uniform in log smoothing length) or paper (t = i/N)")
    ->check(CLI::IsMember({ "paper", "log-length" }));
  command->add_flag("--double", options->Double, "Store SSDS as double instead of float");
  command->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");
  return [options]()
  {
    vtkNew<vtkSmoothShapeDiameterSignature> filter;
    if (options->Rays.Preset == "paper")
    {
      filter->SetPresetToPaper();
    }
    ApplyShapeDiameterOptions(filter->GetShapeDiameterFunction(), options->Rays);
    if (options->Scales > 0)
    {
      filter->SetNumberOfScales(options->Scales);
    }
    if (options->Grid == "paper")
    {
      filter->SetScaleGridToPaper();
    }
    else if (options->Grid == "log-length")
    {
      filter->SetScaleGridToLogLength();
    }
    if (options->Double)
    {
      filter->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    }
    return ReadRunWrite(options->Mesh, filter, options->Output, "ssds", options->Quiet);
  };
}
namespace
{
struct SpectralOptions
{
  std::string Mesh, Output;
  int Eigenpairs = 0; // 0: the filter's default
  int Scales = 0;
  bool Quiet = false;
};

std::shared_ptr<SpectralOptions> AddSpectralOptions(
  CLI::App& parent, const char* name, const char* description, bool scales)
{
  auto options = std::make_shared<SpectralOptions>();
  CLI::App* command = parent.add_subcommand(name, description);
  command->add_option("MESH", options->Mesh, "Input mesh")->required();
  command->add_option("-o,--output", options->Output, "Output mesh (.vtp keeps all arrays)")
    ->required();
  command
    ->add_option("--eigenpairs", options->Eigenpairs,
      "Number of eigenpairs " +
        DefaultText(vtkNew<vtkLaplaceBeltramiEigenpairs>()->GetNumberOfEigenpairs()))
    ->check(CLI::Range(1, 100000));
  if (scales)
  {
    command
      ->add_option("--scales", options->Scales,
        "Number of scales " + DefaultText(vtkNew<vtkHeatKernelSignature>()->GetNumberOfScales()))
      ->check(CLI::Range(1, 10000));
  }
  command->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");
  return options;
}
} // namespace

Runner AddEigenpairsCommand(CLI::App& parent)
{
  auto options = AddSpectralOptions(parent, "eigen", "Laplace-Beltrami eigenpairs", false);
  return [options]()
  {
    vtkNew<vtkLaplaceBeltramiEigenpairs> filter;
    if (options->Eigenpairs > 0)
    {
      filter->SetNumberOfEigenpairs(options->Eigenpairs);
    }
    return ReadRunWrite(options->Mesh, filter, options->Output, "eigen", options->Quiet);
  };
}

namespace
{
/// hks and wks differ only in their filter: both are vtkSpectralSignature subclasses.
template <typename Signature>
Runner AddSpectralSignatureCommand(CLI::App& parent, const char* name, const char* description)
{
  auto options = AddSpectralOptions(parent, name, description, true);
  const std::string label = name;
  return [options, label]()
  {
    vtkNew<Signature> filter;
    if (options->Eigenpairs > 0)
    {
      filter->GetEigenpairs()->SetNumberOfEigenpairs(options->Eigenpairs);
    }
    if (options->Scales > 0)
    {
      filter->SetNumberOfScales(options->Scales);
    }
    return ReadRunWrite(options->Mesh, filter, options->Output, label, options->Quiet);
  };
}
} // namespace

Runner AddHeatKernelCommand(CLI::App& parent)
{
  return AddSpectralSignatureCommand<vtkHeatKernelSignature>(
    parent, "hks", "Heat kernel signature");
}

Runner AddWaveKernelCommand(CLI::App& parent)
{
  return AddSpectralSignatureCommand<vtkWaveKernelSignature>(
    parent, "wks", "Wave kernel signature");
}
} // namespace app
} // namespace selfsim
