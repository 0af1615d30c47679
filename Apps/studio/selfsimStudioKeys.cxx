// SPDX-License-Identifier: GPL-3.0-or-later
// The studio's keys and strokes, each turned into vtkSimilaritySession calls, and the drawing of
// what they produce (segments, suggestions, transferred copies).
#include "selfsimStudio.h"

#include "vtkCurveGeometryTransfer.h"
#include "vtkCurvePropagation.h"
#include "vtkLabelBrushRepresentation.h"
#include "vtkMeshReader.h"
#include "vtkMeshWriter.h"
#include "vtkSurfaceCurveRepresentation.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkStringArray.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <cstdio>
#include <sstream>

namespace selfsim
{
namespace studio
{
void Studio::OnStroke()
{
  // The brush changed the labels: the session records the stroke as one undoable step.
  vtkNew<vtkIdList> cells;
  vtkNew<vtkDoubleArray> before;
  this->Brush->GetLabelBrushRepresentation()->GetLastStroke(cells, before);
  if (cells->GetNumberOfIds() > 0)
  {
    this->Session->AdoptLabelChange(cells, before);
  }
  this->Recolour();
}

void Studio::Segment()
{
  if (this->Segmented)
  {
    this->Recolour();
    return;
  }
  if (!this->Session->GetSimilarityMap())
  {
    this->SetStatus("segmenting needs a similarity map: paint similar faces first");
    this->Render();
    return;
  }
  if (!this->Session->Segment())
  {
    this->SetStatus("no segments (see the terminal)");
    this->Render();
    return;
  }
  const int count = this->Session->GetNumberOfSegments();
  this->MeshMapper->SetInputData(this->Session->GetSegments());
  this->MeshMapper->SetScalarModeToUseCellFieldData();
  this->MeshMapper->SelectColorArray("SegmentId");
  this->MeshMapper->SetColorModeToMapScalars();
  this->MeshMapper->SetLookupTable(this->SegmentColours);
  this->MeshMapper->UseLookupTableScalarRangeOn();
  this->MeshMapper->ScalarVisibilityOn();
  this->Segmented = true;
  std::printf("segments: %d\n", count);
  std::fflush(stdout);
  this->SetStatus(std::to_string(count) + (count == 1 ? " segment" : " segments") +
    " (g: back to the map, e: export)");
  this->Render();
}

void Studio::Propose()
{
  vtkNew<vtkPolyData> curve;
  this->CurveWidget->GetSurfaceCurveRepresentation()->GetCurve(curve);
  if (curve->GetNumberOfPoints() < 2)
  {
    this->SetStatus("draw a curve first (m: curve mode, then drag on the surface)");
    this->Render();
    return;
  }
  this->Session->SetCurve(curve);
  const int found = std::max(0, this->Session->Suggest());
  this->Picked = found > 0 ? 0 : -1;
  std::printf("suggestions: %d\n", found);
  std::fflush(stdout);
  this->DrawSuggestions();
}

void Studio::DrawSuggestions()
{
  vtkPolyData* suggestions = this->Session->GetSuggestions();
  if (!suggestions)
  {
    this->SuggestionTubes->Initialize();
    return;
  }
  // Undecided blue, picked light blue, accepted green, rejected red.
  vtkNew<vtkPolyData> coloured;
  coloured->ShallowCopy(suggestions);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("Colour");
  colours->SetNumberOfComponents(3);
  const int count = this->Session->GetNumberOfSuggestions();
  for (int i = 0; i < count; ++i)
  {
    const int decision = this->Session->GetDecision(i);
    if (decision == vtkSimilaritySession::Accepted)
    {
      colours->InsertNextTuple3(40, 170, 70);
    }
    else if (decision == vtkSimilaritySession::Rejected)
    {
      colours->InsertNextTuple3(210, 50, 40);
    }
    else if (i == this->Picked)
    {
      colours->InsertNextTuple3(90, 170, 250);
    }
    else
    {
      colours->InsertNextTuple3(30, 70, 200);
    }
  }
  coloured->GetCellData()->SetScalars(colours);
  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputData(coloured);
  tubes->SetRadius(0.004 * this->Mesh->GetLength());
  tubes->SetNumberOfSides(8);
  tubes->Update();
  this->SuggestionTubes->ShallowCopy(tubes->GetOutput());
  std::ostringstream text;
  text << count << " suggestions; picked " << this->Picked + 1
       << " (1-9 pick, a accept, j reject, t transfer, e export)";
  this->SetStatus(text.str());
  this->Render();
}

void Studio::Decide(bool accept)
{
  // The cover becomes similar or dissimilar, the source's similar (one undoable step).
  const int done =
    accept ? this->Session->Accept(this->Picked) : this->Session->Reject(this->Picked);
  if (done)
  {
    this->Recolour();
  }
  this->DrawSuggestions();
}

void Studio::OnKey(const std::string& key)
{
  if (key == "f")
  {
    this->ToggleFanMode();
    return;
  }
  if (key == "d")
  {
    this->ToggleSemanticMode();
    return;
  }
  if (this->OnFanKey(key) || this->OnSemanticKey(key))
  {
    return;
  }
  if (key == "h")
  {
    this->Help = !this->Help;
    this->HelpOverlay->SetVisibility(this->Help);
    this->Render();
  }
  else if (key == "Escape")
  {
    this->Cancelled = true;
  }
  else if (key == "u")
  {
    if (this->Session->Undo())
    {
      this->Recolour();
    }
  }
  else if (key == "x")
  {
    this->Session->ClearLabels();
    this->Recolour();
  }
  else if (key == "k")
  {
    if (this->Session->GetSimilarityMap() && this->Session->Commit())
    {
      // The set is remembered; the labels start over for the next one (scenario B).
      std::printf("committed sets: %d\n", this->Session->GetNumberOfCommittedSets());
      this->Recolour();
    }
  }
  else if (key == "s" || key == "l")
  {
    const std::string model =
      this->Opts.Model.empty() ? this->Base() + ".model.json" : this->Opts.Model;
    const bool ok = key == "s" ? this->Session->SaveModel(model.c_str()) == 1
                               : this->Session->LoadModel(model.c_str()) == 1;
    this->SetStatus(
      (ok ? (key == "s" ? "saved " : "loaded ") : std::string("could not use ")) + model);
    std::printf(
      "%s model %s\n", ok ? (key == "s" ? "saved" : "loaded") : "could not use", model.c_str());
    std::fflush(stdout);
    if (ok && key == "l")
    {
      this->Recolour();
    }
    this->Render();
  }
  else if (key == "c")
  {
    this->ShowScores = !this->ShowScores;
    this->Recolour();
  }
  else if (key == "g")
  {
    this->Segment();
  }
  else if (key == "m")
  {
    this->CurveMode = !this->CurveMode;
    this->Brush->SetEnabled(!this->CurveMode);
    this->CurveWidget->SetEnabled(this->CurveMode);
    this->SetStatus(
      this->CurveMode ? "drag on the surface to draw a curve (c closes it), p suggests" : "");
    this->Render();
  }
  else if (key == "p")
  {
    this->Propose();
  }
  else if (key.size() == 1 && key[0] >= '1' && key[0] <= '9')
  {
    const int i = key[0] - '1';
    if (i < this->Session->GetNumberOfSuggestions())
    {
      this->Picked = i;
      this->DrawSuggestions();
    }
  }
  else if ((key == "a" || key == "j") && this->Picked >= 0 &&
    this->Picked < this->Session->GetNumberOfSuggestions())
  {
    this->Decide(key == "a");
  }
  else if (key == "t")
  {
    this->Transfer();
  }
  else if (key == "e")
  {
    this->Export();
  }
  else if (key == "F12" || key == "w")
  {
    this->Screenshot(
      this->OutputBase() + "_studio_" + std::to_string(++this->Screenshots) + ".png");
  }
}

void Studio::Transfer()
{
  if (this->Opts.Template.empty())
  {
    this->SetStatus(
      "start the studio with --template T.vtp to copy a geometry onto accepted curves");
    this->Render();
    return;
  }
  vtkNew<vtkPolyData> accepted;
  if (!this->Session->GetAcceptedCurves(accepted))
  {
    this->SetStatus("accept a suggestion first (a)");
    this->Render();
    return;
  }
  vtkNew<vtkMeshReader> shape;
  shape->SetFileName(this->Opts.Template.c_str());
  vtkNew<vtkCurveGeometryTransfer> transfer;
  transfer->SetTemplateConnection(shape->GetOutputPort());
  transfer->SetSourceCurveConnection(this->Session->GetPropagation()->GetOutputPort(1));
  transfer->SetTargetCurvesData(accepted);
  transfer->Update();
  if (transfer->GetErrorCode() == 0)
  {
    vtkNew<vtkPolyData> copies;
    copies->ShallowCopy(transfer->GetOutput());
    this->CopyMapper->SetInputData(copies);
    this->CopyActor->VisibilityOn();
    vtkNew<vtkMeshWriter> writer;
    const std::string path = this->OutputBase() + "_transferred.vtp";
    writer->SetFileName(path.c_str());
    writer->SetInputData(copies);
    if (!writer->Write() || writer->GetErrorCode() != 0)
    {
      this->SetStatus("could not write " + path + " (see the terminal)");
    }
    else
    {
      this->SetStatus("copied the template onto " + std::to_string(accepted->GetNumberOfLines()) +
        " curves: " + path);
    }
  }
  this->Render();
}

void Studio::Export()
{
  vtkNew<vtkStringArray> written;
  this->Session->Export(this->OutputBase().c_str(), written);
  std::string text = written->GetNumberOfValues() == 0 ? "nothing to export yet" : "wrote";
  for (vtkIdType i = 0; i < written->GetNumberOfValues(); ++i)
  {
    text += " " + written->GetValue(i);
    std::printf("wrote %s\n", written->GetValue(i).c_str());
  }
  this->SetStatus(text);
  this->Render();
}
} // namespace studio
} // namespace selfsim
