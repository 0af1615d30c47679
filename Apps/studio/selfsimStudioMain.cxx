// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim-studio: the paper's workflow in one window (Documentation/Algorithms.md §5.1 scenarios
// A and B, §5, §6, §7): open a mesh, paint similar/dissimilar faces, watch the similarity map,
// commit relation sets, segment, draw a curve and place it elsewhere.
#include "selfsimCommandLine.h"
#include "selfsimStudio.h"

#include <CLI/CLI.hpp>

using selfsim::studio::Options;
using selfsim::studio::Studio;

int main(int argc, char* argv[])
{
  selfsim::cli::UseHugePages(argv);
  Options options;
  CLI::App app("SelfSim Studio: paint similar and dissimilar faces, see the self-similarity map, "
               "segment, propagate curves (press h in the window for the keys)");
  app
    .add_option(
      "MESH", options.Mesh, "Mesh to open (.vtp .vtk .ply .obj .stl .off .gii .gii.gz, FreeSurfer)")
    ->required()
    ->check(CLI::ExistingFile);
  app
    .add_option(
      "--signature", options.Signature, "ssds (default), hks or wks; cached next to the mesh")
    ->check(CLI::IsMember({ "ssds", "hks", "wks" }));
  app.add_option("--model", options.Model,
    "Similarity model file (s saves, l loads; read at start if it exists)");
  app.add_option("--template", options.Template, "Geometry to copy onto accepted curves (t)");
  app
    .add_option(
      "-k,--suggestions", options.Suggestions, "Curve suggestions per request (default 4)")
    ->check(CLI::Range(1, 9));
  app
    .add_option("--scales", options.Scales,
      "Scales of the signature when it is computed (default: the filter's)")
    ->check(CLI::Range(2, 10000));
  app.add_option("--play", options.Play, "Headless: replay a recorded event stream, then exit");
  app.add_option("--screenshot", options.Screenshot, "Write the window to this PNG at the end");
  app.add_option(
    "--save", options.Save, "Write the similarity map (Similar, SimilarityScore, ...) at the end");
  app.add_option("--width", options.Width, "Window width (default 1000)")
    ->check(CLI::Range(200, 8000));
  app.add_option("--height", options.Height, "Window height (default 750)")
    ->check(CLI::Range(200, 8000));
  app.add_option("--output-dir", options.OutputDirectory,
    "Where exports (e) and screenshots (w) go (default: next to the mesh)");
  app
    .add_option("--semantic-labels", options.SemanticLabels,
      "Part labels of the mesh (a PSB labels file) for the semantic mode (d)")
    ->check(CLI::ExistingFile);
  app.add_flag("--no-cache", options.NoCache,
    "Compute the signature even when a cache exists, and do not write one");
  CLI11_PARSE(app, argc, argv);
  selfsim::cli::InstallOutputWindow("selfsim-studio", false);
  if (const int refused = selfsim::cli::CheckOutputs(app, "selfsim-studio"))
  {
    return refused;
  }
  return selfsim::cli::RunGuarded("selfsim-studio",
    [&]() -> int
    {
      Studio studio(options);
      return studio.Run();
    });
}
