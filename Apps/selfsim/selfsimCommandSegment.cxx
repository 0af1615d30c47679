// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim segment: min-cut segments of the parts a similarity map finds.
#include "selfsimApp.h"

#include "vtkMeshReader.h"
#include "vtkMeshWriter.h"
#include "vtkMinCutSegmentation.h"
#include "vtkSimilarityMap.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtksys/SystemTools.hxx>

#include <iostream>
#include <memory>

namespace selfsim
{
namespace app
{
namespace
{
struct SegmentOptions
{
  SimilarityInput Input;
  std::string Output;
  bool Pieces = false;
  bool NoSplit = false;
  bool Quiet = false;
  double OutsideWeight = 0.0, SimilarWeight = 0.0, DihedralWeight = 0.0, LengthWeight = 0.0;
  CLI::Option *Outside = nullptr, *Similar = nullptr, *Dihedral = nullptr, *Length = nullptr;
};

/// OUT's directory and stem with "_segment<i>" and OUT's extension.
std::string PiecePath(const std::string& output, int segment)
{
  std::string directory = vtksys::SystemTools::GetFilenamePath(output);
  if (!directory.empty())
  {
    directory += "/";
  }
  return directory + vtksys::SystemTools::GetFilenameWithoutLastExtension(output) + "_segment" +
    std::to_string(segment) + vtksys::SystemTools::GetFilenameLastExtension(output);
}
} // namespace

Runner AddSegmentCommand(CLI::App& parent)
{
  auto options = std::make_shared<SegmentOptions>();
  CLI::App* command = parent.add_subcommand(
    "segment", "Min-cut segmentation: one segment per part similar to the labeled faces");
  AddSimilarityOptions(command, options->Input);
  command
    ->add_option(
      "-o,--output", options->Output, "Output mesh with SegmentId (.vtp keeps all arrays)")
    ->required();
  command->add_option("--model", options->Input.Model,
    "Similarity model (JSON) read if it exists: its committed sets act on this query");
  command->add_flag("--pieces", options->Pieces,
    "Also write each segment to its own file, OUT's name with _segment<i>");
  vtkNew<vtkMinCutSegmentation> defaults;
  command->add_flag("--no-split", options->NoSplit,
    "Keep copies joined through similar cells as one segment (filter default: one per copy)");
  options->Outside = command->add_option("--outside-weight", options->OutsideWeight,
    "Sink link of cells outside the interval, per median distance " +
      DefaultText(defaults->GetOutsideWeight()));
  options->Similar = command->add_option("--similar-weight", options->SimilarWeight,
    "Soft source link of unlabeled similar cells; 0 ties them " +
      DefaultText(defaults->GetSimilarWeight()));
  options->Dihedral = command->add_option("--dihedral-weight", options->DihedralWeight,
    "eta, the dihedral term " + DefaultText(defaults->GetDihedralWeight()));
  options->Length = command->add_option("--length-weight", options->LengthWeight,
    "gamma, the edge-length term " + DefaultText(defaults->GetLengthWeight()));
  command->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");
  return [options]()
  {
    if (!CheckOutputExtension(options->Output))
    {
      return 2;
    }
    vtkNew<vtkMeshReader> reader;
    vtkNew<vtkSimilarityMap> map;
    if (const int code = ConfigureSimilarity(options->Input, reader, map))
    {
      return code;
    }
    vtkNew<vtkMinCutSegmentation> segmentation;
    segmentation->SetInputConnection(map->GetOutputPort());
    if (options->NoSplit)
    {
      segmentation->SplitInstancesOff();
    }
    if (options->Outside->count())
    {
      segmentation->SetOutsideWeight(options->OutsideWeight);
    }
    if (options->Similar->count())
    {
      segmentation->SetSimilarWeight(options->SimilarWeight);
    }
    if (options->Dihedral->count())
    {
      segmentation->SetDihedralWeight(options->DihedralWeight);
    }
    if (options->Length->count())
    {
      segmentation->SetLengthWeight(options->LengthWeight);
    }
    segmentation->SetGenerateSegmentPieces(options->Pieces);
    ShowProgress(segmentation, "segment", options->Quiet);
    if (!Run(segmentation))
    {
      return 1;
    }
    vtkPolyData* result = segmentation->GetOutput();
    vtkNew<vtkMeshWriter> writer;
    writer->SetFileName(options->Output.c_str());
    writer->SetInputData(result);
    if (writer->Write() == 0 || writer->GetErrorCode() != 0)
    {
      return 1;
    }
    const int count =
      static_cast<int>(result->GetFieldData()->GetArray("SegmentCount")->GetComponent(0, 0));
    if (options->Pieces)
    {
      vtkMultiBlockDataSet* pieces = segmentation->GetSegmentPieces();
      for (int s = 0; s < count; ++s)
      {
        vtkNew<vtkMeshWriter> pieceWriter;
        pieceWriter->SetFileName(PiecePath(options->Output, s).c_str());
        pieceWriter->SetInputData(pieces->GetBlock(static_cast<unsigned int>(s)));
        if (pieceWriter->Write() == 0 || pieceWriter->GetErrorCode() != 0)
        {
          return 1;
        }
      }
    }
    if (!options->Quiet)
    {
      vtkDataArray* sizes = result->GetFieldData()->GetArray("SegmentCellCount");
      std::cout << "segments " << count << "\ncells per segment";
      for (vtkIdType s = 0; s < sizes->GetNumberOfTuples(); ++s)
      {
        std::cout << " " << sizes->GetComponent(s, 0);
      }
      std::cout << "\n";
      std::cerr << "selfsim: wrote " << options->Output;
      if (options->Pieces && count > 0)
      {
        std::cerr << " and " << count << " pieces (" << PiecePath(options->Output, 0) << " ...)";
      }
      std::cerr << "\n";
    }
    return 0;
  };
}
} // namespace app
} // namespace selfsim
