// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim: the SelfSim command line. Subcommands parse arguments, set filter parameters and
// write files; every default lives in the filters.
#include "selfsimApp.h"
#include "selfsimCommandLine.h"

int main(int argc, char** argv)
{
  selfsim::cli::UseHugePages(argv);
  CLI::App app{ "SelfSim: shape self-similarity on triangle meshes" };
  app.require_subcommand(1);
  app.set_version_flag("--version", "selfsim 0.1.0");
  bool quiet = false;
  app.add_flag("--quiet-warnings", quiet, "Do not print VTK warnings");

  selfsim::app::Runner info = selfsim::app::AddInfoCommand(app);
  selfsim::app::Runner convert = selfsim::app::AddConvertCommand(app);
  selfsim::app::Runner sdf = selfsim::app::AddShapeDiameterCommand(app);
  selfsim::app::Runner ssds = selfsim::app::AddSmoothShapeDiameterCommand(app);
  selfsim::app::Runner eigen = selfsim::app::AddEigenpairsCommand(app);
  selfsim::app::Runner hks = selfsim::app::AddHeatKernelCommand(app);
  selfsim::app::Runner wks = selfsim::app::AddWaveKernelCommand(app);
  selfsim::app::Runner similar = selfsim::app::AddSimilarCommand(app);
  selfsim::app::Runner segment = selfsim::app::AddSegmentCommand(app);
  selfsim::app::Runner rings = selfsim::app::AddRingsCommand(app);
  selfsim::app::Runner reduce = selfsim::app::AddReduceCommand(app);
  selfsim::app::Runner study = selfsim::app::AddStudyCommand(app);
  selfsim::app::Runner curves = selfsim::app::AddCurvesCommand(app);
  selfsim::app::Runner fans = selfsim::app::AddFansCommand(app);
  selfsim::app::Runner edit = selfsim::app::AddEditCommand(app);
  selfsim::app::Runner semantic = selfsim::app::AddSemanticCommand(app);
  selfsim::app::Runner label = selfsim::app::AddLabelCommand(app);
  selfsim::app::Runner batch = selfsim::app::AddBatchCommand(app, &argc, &argv);

  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& error)
  {
    return app.exit(error);
  }
  selfsim::app::InstallOutputWindow(quiet);
  if (const int refused = selfsim::cli::CheckOutputs(app, "selfsim"))
  {
    return refused;
  }
  return selfsim::cli::RunGuarded("selfsim",
    [&]() -> int
    {
      if (app.got_subcommand("info"))
      {
        return info();
      }
      if (app.got_subcommand("convert"))
      {
        return convert();
      }
      if (app.got_subcommand("sdf"))
      {
        return sdf();
      }
      if (app.got_subcommand("similar"))
      {
        return similar();
      }
      if (app.got_subcommand("study"))
      {
        return study();
      }
      if (app.got_subcommand("reduce"))
      {
        return reduce();
      }
      if (app.got_subcommand("curves"))
      {
        return curves();
      }
      if (app.got_subcommand("fans"))
      {
        return fans();
      }
      if (app.got_subcommand("edit"))
      {
        return edit();
      }
      if (app.got_subcommand("semantic"))
      {
        return semantic();
      }
      if (app.got_subcommand("label"))
      {
        return label();
      }
      if (app.got_subcommand("batch"))
      {
        return batch();
      }
      if (app.got_subcommand("rings"))
      {
        return rings();
      }
      if (app.got_subcommand("segment"))
      {
        return segment();
      }
      if (app.got_subcommand("ssds"))
      {
        return ssds();
      }
      if (app.got_subcommand("eigen"))
      {
        return eigen();
      }
      if (app.got_subcommand("hks"))
      {
        return hks();
      }
      if (app.got_subcommand("wks"))
      {
        return wks();
      }
      return 2;
    });
}
