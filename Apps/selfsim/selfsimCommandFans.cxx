// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim fans: the geodesic fans of every vertex; selfsim edit: paint, deform or smooth every
// place similar to one vertex (Zelinka & Garland 2004).
#include "selfsimApp.h"

#include "vtkFanSimilarityMap.h"
#include "vtkGeodesicFans.h"
#include "vtkMeshReader.h"
#include "vtkSimilarityDeform.h"
#include "vtkSimilarityFilter.h"
#include "vtkSimilarityPaint.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <iostream>
#include <memory>
#include <vector>

namespace selfsim
{
namespace app
{
namespace
{
struct FanOptionValues
{
  int Spokes = 0, Samples = 0;
  double Extent = 0.0;
  std::string Signals;
};

/// --spokes, --samples, --extent and --signal, with the filter's defaults in the help.
void AddFanOptions(CLI::App* command, FanOptionValues& values)
{
  vtkNew<vtkGeodesicFans> defaults;
  command
    ->add_option(
      "--spokes", values.Spokes, "Spokes per fan " + DefaultText(defaults->GetNumberOfSpokes()))
    ->check(CLI::Range(3, 64));
  command
    ->add_option("--samples", values.Samples,
      "Samples per spoke " + DefaultText(defaults->GetSamplesPerSpoke()))
    ->check(CLI::Range(1, 64));
  command
    ->add_option("--extent", values.Extent,
      "Spoke length as a fraction of the bounding-box diagonal " +
        DefaultText(defaults->GetExtent()))
    ->check(CLI::Range(1e-4, 0.5));
  command->add_option("--signal", values.Signals,
    "Signals: 'geometry', point arrays and NAME@SCALE (one scale of a multi-scale signature), "
    "each with an optional :weight, comma-separated " +
      DefaultText(defaults->GetSignals()));
}

/// The mesh read and its fans computed with the command's options (progress on stderr).
struct FanPipeline
{
  vtkNew<vtkMeshReader> Reader;
  vtkNew<vtkGeodesicFans> Fans;

  FanPipeline(const std::string& mesh, const FanOptionValues& values, bool quiet)
  {
    this->Reader->SetFileName(mesh.c_str());
    this->Fans->SetInputConnection(this->Reader->GetOutputPort());
    if (values.Spokes > 0)
    {
      this->Fans->SetNumberOfSpokes(values.Spokes);
    }
    if (values.Samples > 0)
    {
      this->Fans->SetSamplesPerSpoke(values.Samples);
    }
    if (values.Extent > 0.0)
    {
      this->Fans->SetExtent(values.Extent);
    }
    if (!values.Signals.empty())
    {
      this->Fans->SetSignals(values.Signals.c_str());
    }
    ShowProgress(this->Fans, "fans", quiet);
  }
};

struct FansCommandOptions
{
  std::string Mesh, Output;
  FanOptionValues Fan;
  bool Quiet = false;
};

struct EditOptions
{
  std::string Operation, Mesh, Output;
  FanOptionValues Fan;
  long long At = -1;
  double Alpha = 0.0, Strength = 0.5, Opacity = 1.0, Height = 0.0;
  std::vector<double> Colour, Displacement;
  bool Invert = false, Tangential = false, Quiet = false;
};
} // namespace

Runner AddFansCommand(CLI::App& parent)
{
  auto options = std::make_shared<FansCommandOptions>();
  CLI::App* command = parent.add_subcommand(
    "fans", "Geodesic fans of every vertex (spokes of straightest geodesics with signals)");
  command->add_option("MESH", options->Mesh, "Input mesh")->required();
  command->add_option("-o,--output", options->Output, "Output mesh (.vtp keeps the fan arrays)")
    ->required();
  AddFanOptions(command, options->Fan);
  command->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");
  return [options]()
  {
    if (!CheckOutputExtension(options->Output))
    {
      return 2;
    }
    FanPipeline pipeline(options->Mesh, options->Fan, options->Quiet);
    if (!Run(pipeline.Fans))
    {
      return 1;
    }
    return WriteMesh(pipeline.Fans, options->Output, options->Quiet);
  };
}

Runner AddEditCommand(CLI::App& parent)
{
  auto options = std::make_shared<EditOptions>();
  CLI::App* command = parent.add_subcommand("edit",
    "Paint, deform or smooth every place similar to one vertex (its geodesic fan similarity)");
  command->add_option("OPERATION", options->Operation, "paint, deform or smooth")
    ->required()
    ->check(CLI::IsMember({ "paint", "deform", "smooth" }));
  command->add_option("MESH", options->Mesh, "Input mesh")->required();
  command->add_option("--at", options->At, "The source vertex (a point id)")
    ->required()
    ->check(CLI::NonNegativeNumber);
  command->add_option("-o,--output", options->Output, "Output mesh")->required();
  vtkNew<vtkFanSimilarityMap> mapDefaults;
  command
    ->add_option("--alpha", options->Alpha,
      "Similarity threshold on the fan distance (0: the distance of the " +
        std::to_string(mapDefaults->GetSimilarFraction()) + " most similar fraction)")
    ->check(CLI::NonNegativeNumber);
  AddFanOptions(command, options->Fan);
  vtkNew<vtkSimilarityPaint> paintDefaults;
  command->add_option("--colour", options->Colour, "paint: RGB in [0, 1] (default 0.85 0.2 0.1)")
    ->expected(3)
    ->check(CLI::Range(0.0, 1.0));
  command
    ->add_option(
      "--opacity", options->Opacity, "paint: opacity " + DefaultText(paintDefaults->GetOpacity()))
    ->check(CLI::Range(0.0, 1.0));
  command->add_flag("--invert", options->Invert, "paint: the dissimilar places instead");
  command->add_option("--height", options->Height,
    "deform: the source's move along its normal, in mesh units (default 0)");
  command
    ->add_option("--displacement", options->Displacement,
      "deform: the source's move as x y z (with --tangential, carried in the matched frames)")
    ->expected(3);
  command->add_flag("--tangential", options->Tangential,
    "deform: move along the matched frames, not only the normals");
  vtkNew<vtkSimilarityFilter> filterDefaults;
  command
    ->add_option("--strength", options->Strength,
      "smooth: towards the fan mean (negative: sharpen) " +
        DefaultText(filterDefaults->GetStrength()))
    ->check(CLI::Range(-1.0, 1.0));
  command->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");
  return [options]()
  {
    if (!CheckOutputExtension(options->Output))
    {
      return 2;
    }
    FanPipeline pipeline(options->Mesh, options->Fan, options->Quiet);
    vtkNew<vtkFanSimilarityMap> map;
    map->SetInputConnection(pipeline.Fans->GetOutputPort());
    map->SetSourceVertex(static_cast<vtkIdType>(options->At));
    map->SetAlpha(options->Alpha);
    vtkSmartPointer<vtkPolyDataAlgorithm> edit;
    if (options->Operation == "paint")
    {
      vtkNew<vtkSimilarityPaint> paint;
      if (options->Colour.size() == 3)
      {
        paint->SetPaintColour(options->Colour.data());
      }
      paint->SetOpacity(options->Opacity);
      paint->SetInvertSimilarity(options->Invert);
      edit = paint;
    }
    else if (options->Operation == "deform")
    {
      vtkNew<vtkSimilarityDeform> deform;
      deform->SetNormalOnly(!options->Tangential);
      if (options->Displacement.size() == 3)
      {
        deform->SetDisplacement(options->Displacement.data());
      }
      else
      {
        // Along the source's normal: the map's output carries it (FanNormal).
        if (!Run(map))
        {
          return 1;
        }
        const double* normal =
          map->GetOutput()->GetPointData()->GetArray("FanNormal")->GetTuple3(options->At);
        deform->SetDisplacement(
          options->Height * normal[0], options->Height * normal[1], options->Height * normal[2]);
      }
      edit = deform;
    }
    else
    {
      vtkNew<vtkSimilarityFilter> smooth;
      smooth->SetStrength(options->Strength);
      edit = smooth;
    }
    edit->SetInputConnection(map->GetOutputPort());
    if (!Run(edit))
    {
      return 1;
    }
    if (!options->Quiet)
    {
      std::cerr << "selfsim: " << options->Operation << " at vertex " << options->At
                << " with alpha "
                << map->GetOutput()->GetFieldData()->GetArray("FanAlpha")->GetComponent(0, 0)
                << "\n";
    }
    return WriteMesh(edit, options->Output, options->Quiet);
  };
}
} // namespace app
} // namespace selfsim
