// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim convert IN OUT [repairs]: converts between mesh formats, optionally repairing.
#include "selfsimApp.h"

#include <vtkMeshReader.h>
#include <vtkMeshValidator.h>
#include <vtkNew.h>

#include <iostream>
#include <memory>

namespace selfsim
{
namespace app
{
namespace
{
struct ConvertOptions
{
  std::string Input;
  std::string Output;
  bool Repair = false;
  bool MergeDuplicates = false;
  bool DropUnreferenced = false;
  bool DropDegenerate = false;
  bool Orient = false;
  bool LargestComponent = false;
  double Tolerance = -1.0;
  bool Ascii = false;
  bool Quiet = false;
};
} // namespace

Runner AddConvertCommand(CLI::App& parent)
{
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* command = parent.add_subcommand("convert",
    "Convert a mesh between formats (.vtp .vtk .ply .obj .stl .off .gii .gii.gz, FreeSurfer "
    "lh.white …), optionally repairing it");
  command->add_option("IN", options->Input, "Input mesh")->required();
  command->add_option("OUT", options->Output, "Output mesh; the format follows the extension")
    ->required();
  command->add_flag("--repair", options->Repair,
    "All repairs below: merge duplicates, drop unreferenced points and degenerate faces, orient");
  command->add_flag("--merge-duplicates", options->MergeDuplicates, "Merge duplicate points");
  command
    ->add_option("--tolerance", options->Tolerance,
      "Merge distance relative to the bounding-box diagonal (default: the validator's)")
    ->check(CLI::Range(0.0, 1.0));
  command->add_flag("--drop-unreferenced", options->DropUnreferenced, "Remove unused points");
  command->add_flag("--drop-degenerate", options->DropDegenerate, "Remove degenerate faces");
  command->add_flag(
    "--orient", options->Orient, "Make orientation consistent, outward on closed components");
  command->add_flag("--largest-component", options->LargestComponent,
    "Keep only the connected component with the most faces (not part of --repair: it drops "
    "parts; for CT isosurfaces with specks)");
  command->add_flag("--ascii", options->Ascii, "Write ASCII where the format offers a choice");
  command->add_flag("-q,--quiet", options->Quiet, "Print nothing on success");
  return [options]()
  {
    if (!CheckOutputExtension(options->Output))
    {
      return 2;
    }
    vtkNew<vtkMeshReader> reader;
    reader->SetFileName(options->Input.c_str());
    vtkNew<vtkMeshValidator> validator;
    validator->SetInputConnection(reader->GetOutputPort());
    validator->SetMergeDuplicatePoints(options->Repair || options->MergeDuplicates);
    validator->SetRemoveUnreferencedPoints(options->Repair || options->DropUnreferenced);
    validator->SetRemoveDegenerateFaces(options->Repair || options->DropDegenerate);
    validator->SetMakeOrientationConsistent(options->Repair || options->Orient);
    validator->SetKeepLargestComponent(options->LargestComponent);
    if (options->Tolerance >= 0.0)
    {
      validator->SetDuplicateTolerance(options->Tolerance);
    }
    if (!Run(validator))
    {
      return 1;
    }
    return WriteMesh(validator, options->Output, options->Quiet, !options->Ascii);
  };
}
} // namespace app
} // namespace selfsim
