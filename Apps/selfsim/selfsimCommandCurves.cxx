// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim curves: the k most similar placements of a curve on the surface (Algorithms.md §7), with
// accept/reject feedback into a similarity model (§7.7) and geometry transfer.
#include "selfsimApp.h"
#include "selfsimLabels.h"

#include "vtkCurveGeometryTransfer.h"
#include "vtkCurvePropagation.h"
#include "vtkMeshReader.h"
#include "vtkMeshWriter.h"
#include "vtkSimilaritySession.h"
#include "vtkSurfaceCurveReader.h"
#include "vtkSurfaceCurveWriter.h"

#include <vtkCellData.h>
#include <vtkIdList.h>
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
struct CurvesOptions
{
  std::string Mesh, Curve, Output, Signature, Source, Model, Accepted, Template, Transfer,
    Alignment;
  std::vector<int> Accept, Reject;
  int Suggestions = 0, Seeds = 0, Seed = 1;
  double Scale = -1.0;
  bool Closed = false, Commit = false, ScaleByLength = false, Quiet = false;
};

bool IsCurveFile(const std::string& path)
{
  const std::string extension =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));
  return extension == ".json" || extension == ".obj";
}

/// Writes curves to path: .json and .obj through the curve writer, else as a mesh file.
bool WriteCurves(vtkPolyData* curves, const std::string& path)
{
  if (IsCurveFile(path))
  {
    vtkNew<vtkSurfaceCurveWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(curves);
    return writer->Write() == 1;
  }
  vtkNew<vtkMeshWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(curves);
  return writer->Write() == 1;
}

bool CheckCurveOutput(const std::string& path)
{
  return path.empty() || IsCurveFile(path) || CheckOutputExtension(path);
}
} // namespace

Runner AddCurvesCommand(CLI::App& parent)
{
  auto options = std::make_shared<CurvesOptions>();
  CLI::App* command = parent.add_subcommand("curves",
    "Suggest where else a curve fits the surface (Algorithms.md §7: unrolling, seeds, L-BFGS)");
  command->add_option("MESH", options->Mesh, "Mesh with a signature (e.g. from ssds)")->required();
  command
    ->add_option("--curve", options->Curve,
      "The source curve: curve JSON or OBJ (.json, .obj, from selfsim curves -o) or a polyline "
      "(.vtp, .vtk) near the surface, projected onto it; FaceId and Barycentric point arrays are "
      "used when present")
    ->required();
  command
    ->add_option("-o,--output", options->Output,
      "Suggestions: .json or .obj (curve files), or a polydata (.vtp keeps the arrays)")
    ->required();
  vtkNew<vtkCurvePropagation> defaults;
  command
    ->add_option("-k,--suggestions", options->Suggestions,
      "How many " + DefaultText(defaults->GetNumberOfSuggestions()))
    ->check(CLI::Range(1, 1000));
  command
    ->add_option("--seeds", options->Seeds,
      "Random faces to start from " + DefaultText(defaults->GetNumberOfSeeds()))
    ->check(CLI::Range(1, 1000000));
  command->add_option(
    "--seed", options->Seed, "Random seed " + DefaultText(defaults->GetRandomSeed()));
  command->add_option("--signature", options->Signature,
    "Signature point array " + DefaultText(defaults->GetSignatureArrayName()));
  command->add_option("--scale", options->Scale,
    "Scale to read a multi-scale signature at (default: the model's scale with its exceptions, "
    "else the mesh's SimilarityScale, else the middle sample)");
  command->add_flag("--closed", options->Closed,
    "The curve is closed (also when its polyline repeats its first point)");
  command->add_option("--source", options->Source, "Also write the source curve on the surface");
  command->add_option("--model", options->Model,
    "Similarity model (JSON): if it exists, suggestions follow its scale and exceptions and "
    "avoid its labeled faces; --accept/--reject write into it (the source's faces as similar)");
  command
    ->add_option("--accept", options->Accept,
      "Suggestions (from 0, as this command gives them without --accept/--reject) to label similar")
    ->delimiter(',');
  command->add_option("--reject", options->Reject, "Suggestions to label dissimilar")
    ->delimiter(',');
  command->add_flag("--commit", options->Commit,
    "Also remember this relation set (scale, interval, exceptions) in the model");
  command->add_option(
    "--accepted", options->Accepted, "Write the accepted curves (.json, .obj, .vtp)");
  command->add_option("--template", options->Template,
    "Geometry authored around the source curve, copied onto the accepted curves (or all "
    "suggestions)");
  command->add_option("--transfer", options->Transfer, "Where to write the copies of --template");
  command
    ->add_option("--alignment", options->Alignment,
      "How copies follow their curves: best-fit (all points, filter default) or first-point "
      "(the frame at the curve's start)")
    ->check(CLI::IsMember({ "best-fit", "first-point" }));
  command->add_flag("--scale-by-length", options->ScaleByLength,
    "Scale each copy by its curve's length over the source's");
  command->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");
  return [options]()
  {
    if (!CheckCurveOutput(options->Output) || !CheckCurveOutput(options->Source) ||
      !CheckCurveOutput(options->Accepted) || !CheckCurveOutput(options->Transfer))
    {
      return 2;
    }
    const bool feedback = !options->Accept.empty() || !options->Reject.empty();
    if ((feedback || options->Commit) && options->Model.empty())
    {
      PrintError("--accept, --reject and --commit write labels into a model: give --model FILE");
      return 2;
    }
    if (options->Template.empty() != options->Transfer.empty())
    {
      PrintError("--template and --transfer go together");
      return 2;
    }
    if (!options->Accepted.empty() && options->Accept.empty())
    {
      PrintError("--accepted writes the curves of --accept: give --accept too");
      return 2;
    }
    vtkNew<vtkMeshReader> mesh;
    mesh->SetFileName(options->Mesh.c_str());
    vtkSmartPointer<vtkAlgorithm> curve;
    if (IsCurveFile(options->Curve))
    {
      vtkNew<vtkSurfaceCurveReader> reader;
      reader->SetFileName(options->Curve.c_str());
      curve = reader;
    }
    else
    {
      vtkNew<vtkMeshReader> reader;
      reader->SetFileName(options->Curve.c_str());
      curve = reader;
    }
    // The workflow is vtkSimilaritySession's: the same labels, feedback and model as the studio.
    if (!Run(mesh) || !Run(curve))
    {
      return 1;
    }
    vtkNew<vtkPolyData> working;
    working->DeepCopy(mesh->GetOutput());
    // The session writes its own Label array: labels come from --model and the feedback, never
    // from the input mesh.
    working->GetCellData()->RemoveArray(selfsim::DefaultLabelArrayName);
    vtkNew<vtkSimilaritySession> session;
    session->SetMesh(working);
    vtkCurvePropagation* propagation = session->GetPropagation();
    session->SetSignatureArrayName(options->Signature.empty() ? propagation->GetSignatureArrayName()
                                                              : options->Signature.c_str());
    if (options->Seeds > 0)
    {
      propagation->SetNumberOfSeeds(options->Seeds);
    }
    propagation->SetRandomSeed(options->Seed);
    propagation->SetScale(options->Scale);
    propagation->SetClosed(options->Closed);
    vtkNew<vtkPolyData> source;
    source->ShallowCopy(curve->GetOutputDataObject(0));
    session->SetCurve(source);
    const int suggestions =
      options->Suggestions > 0 ? options->Suggestions : propagation->GetNumberOfSuggestions();

    // A model that exists gives φ (its scale and exceptions) and the places to avoid; the
    // source's faces are similar in it. Without one the first round reads the signature as the
    // filter does (a model of the source alone would only pick the flattest scale).
    const bool haveModel =
      !options->Model.empty() && vtksys::SystemTools::FileExists(options->Model, true);
    vtkNew<vtkIdList> sourceCells;
    if (!options->Model.empty())
    {
      // The source curve's faces first (no suggestions: only its place on the surface).
      propagation->SetNumberOfSuggestions(0);
      if (session->Suggest() < 0)
      {
        return 1;
      }
      vtkCurvePropagation::CoverFaces(propagation->GetOutput(2), -1, sourceCells);
    }
    propagation->SetNumberOfSuggestions(suggestions);
    if (haveModel)
    {
      if (!session->LoadModel(options->Model.c_str()) || session->Label(sourceCells, 1) < 0 ||
        !session->Query())
      {
        return 1;
      }
    }
    ShowProgress(propagation, "curves", options->Quiet);
    if (session->Suggest() < 0)
    {
      return 1;
    }
    vtkSmartPointer<vtkPolyData> accepted;
    if (feedback || options->Commit)
    {
      if (feedback)
      {
        // The accepted curves in the order given (GetSuggestions also checks the indices).
        accepted = vtkSmartPointer<vtkPolyData>::New();
        if (!propagation->GetSuggestions(ToIdList(options->Accept), accepted))
        {
          return 2;
        }
        for (int i : options->Reject)
        {
          if (i < 0 || i >= session->GetNumberOfSuggestions())
          {
            std::cerr << "selfsim: --reject " << i << " is not a suggestion (there are "
                      << session->GetNumberOfSuggestions() << ")\n";
            return 2;
          }
        }
        for (int i : options->Accept)
        {
          if (!session->Accept(i))
          {
            return 2;
          }
        }
        for (int i : options->Reject)
        {
          if (!session->Reject(i))
          {
            return 2;
          }
        }
      }
      else if (session->Label(sourceCells, 1) < 0)
      {
        return 1;
      }
      if (!session->Query())
      {
        return 1;
      }
      if (options->Commit)
      {
        // The set is remembered; its labels stay so that later rounds avoid those places.
        session->KeepLabelsOnCommitOn();
        if (!session->Commit() || !session->Query())
        {
          return 1;
        }
      }
      if (!session->SaveModel(options->Model.c_str()))
      {
        return 1;
      }
      if (!options->Quiet && feedback)
      {
        std::cerr << "selfsim: labeled " << options->Accept.size() << " accepted and "
                  << options->Reject.size() << " rejected suggestions in " << options->Model
                  << (options->Commit ? " (committed)" : "") << "; the next suggestions follow\n";
      }
      if (feedback)
      {
        // The next round sees the new labels.
        if (session->Suggest() < 0)
        {
          return 1;
        }
      }
    }
    if (!options->Source.empty() && !WriteCurves(propagation->GetOutput(1), options->Source))
    {
      return 1;
    }
    if (!options->Accepted.empty() && !WriteCurves(accepted, options->Accepted))
    {
      return 1;
    }
    if (!options->Template.empty())
    {
      vtkNew<vtkMeshReader> shape;
      shape->SetFileName(options->Template.c_str());
      vtkNew<vtkCurveGeometryTransfer> transfer;
      transfer->SetTemplateConnection(shape->GetOutputPort());
      transfer->SetSourceCurveConnection(propagation->GetOutputPort(1));
      if (accepted)
      {
        transfer->SetTargetCurvesData(accepted);
      }
      else
      {
        transfer->SetTargetCurvesConnection(propagation->GetOutputPort(0));
      }
      transfer->SetScaleByLength(options->ScaleByLength);
      if (options->Alignment == "first-point")
      {
        transfer->SetAlignmentToFirstPointFrame();
      }
      else if (options->Alignment == "best-fit")
      {
        transfer->SetAlignmentToBestFit();
      }
      if (!Run(transfer) || WriteMesh(transfer, options->Transfer, options->Quiet) != 0)
      {
        return 1;
      }
    }
    if (!options->Quiet)
    {
      const vtkIdType found = propagation->GetOutput()->GetNumberOfLines();
      std::cerr << "selfsim: " << found << (found == 1 ? " suggestion\n" : " suggestions\n");
    }
    if (IsCurveFile(options->Output))
    {
      if (!WriteCurves(propagation->GetOutput(), options->Output))
      {
        return 1;
      }
      if (!options->Quiet)
      {
        std::cerr << "selfsim: wrote " << options->Output << "\n";
      }
      return 0;
    }
    return WriteMesh(propagation, options->Output, options->Quiet);
  };
}
} // namespace app
} // namespace selfsim
