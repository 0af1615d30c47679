// SPDX-License-Identifier: GPL-3.0-or-later
// The studio's scene: the mesh coloured by the session's map or segments, the labels drawn over
// it, the status line and the help; running and screenshots.
#include "selfsimStudio.h"
#include "selfsimCommandLine.h"

#include "selfsimLabels.h"
#include "vtkCurvePropagation.h"
#include "vtkLabelBrushRepresentation.h"
#include "vtkMeshWriter.h"
#include "vtkSurfaceCurveRepresentation.h"

#include <vtkAxis.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorSeries.h>
#include <vtkCommand.h>
#include <vtkContextScene.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInteractorEventRecorder.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkObjectFactory.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkProperty.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace selfsim
{
namespace studio
{
namespace
{
/// The trackball camera without its one-letter commands (w, s, e, q, p, f, 3 ...): the studio's
/// keys are its own; `r` still resets the camera.
class StudioStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static StudioStyle* New();
  vtkTypeMacro(StudioStyle, vtkInteractorStyleTrackballCamera);
  void OnChar() override
  {
    const char* key = this->Interactor ? this->Interactor->GetKeySym() : nullptr;
    if (key && std::string(key) == "r")
    {
      this->Superclass::OnChar();
    }
  }
};
vtkStandardNewMacro(StudioStyle);

const char* HelpText = "SelfSim Studio\n"
                       "  left drag        paint similar (brush mode)\n"
                       "  Shift+left/right paint dissimilar\n"
                       "  Ctrl+left        erase\n"
                       "  u                undo the last stroke\n"
                       "  x                clear the labels\n"
                       "  k                commit this relation set (scenario B)\n"
                       "  s / l            save / load the similarity model\n"
                       "  c                colour by similar / by score (diverging)\n"
                       "  g                segment (min cut); again: back to the map\n"
                       "  m                curve mode <-> brush mode\n"
                       "  p                suggest placements of the drawn curve\n"
                       "  1-9, a, j        pick a suggestion, accept it, reject it\n"
                       "  t                copy --template onto the accepted curves\n"
                       "  f                fan mode: click a vertex (its spokes show), then\n"
                       "                   drag up/down or Up/Down push, b paint, o smooth\n"
                       "                   every similar place, u undo, e save, l live map\n"
                       "  d                semantic mode (--semantic-labels): 1-9 pick a label,\n"
                       "                   click a point, i + click its isoline; o smooth,\n"
                       "                   n noise, Up/Down extrude by the weight, u undo\n"
                       "  e                export labelled mesh, segments, accepted curves\n"
                       "  F12 or w         screenshot\n"
                       "  r                reset the camera\n"
                       "  h                this help";

} // namespace

std::string Studio::Base() const
{
  const std::string directory = vtksys::SystemTools::GetFilenamePath(this->Opts.Mesh);
  const std::string name = vtksys::SystemTools::GetFilenameWithoutLastExtension(this->Opts.Mesh);
  return (directory.empty() ? std::string(".") : directory) + "/" + name;
}

std::string Studio::OutputBase() const
{
  if (this->Opts.OutputDirectory.empty())
  {
    return this->Base();
  }
  return this->Opts.OutputDirectory + "/" +
    vtksys::SystemTools::GetFilenameWithoutLastExtension(this->Opts.Mesh);
}

std::string Studio::ArrayName() const
{
  return this->Opts.Signature == "hks" ? "HKS" : (this->Opts.Signature == "wks" ? "WKS" : "SSDS");
}

void Studio::BuildScene()
{
  this->ScoreColours->SetColorSpaceToDiverging();
  this->ScoreColours->AddRGBPoint(-3.0, 0.23, 0.30, 0.75);
  this->ScoreColours->AddRGBPoint(0.0, 0.87, 0.87, 0.87);
  this->ScoreColours->AddRGBPoint(3.0, 0.85, 0.35, 0.08);
  this->SimilarColours->SetNumberOfTableValues(2);
  this->SimilarColours->SetTableValue(0, 0.87, 0.87, 0.87);
  this->SimilarColours->SetTableValue(1, 0.95, 0.58, 0.12);
  this->SimilarColours->SetTableRange(0, 1);
  vtkNew<vtkColorSeries> series;
  series->SetColorScheme(vtkColorSeries::BREWER_QUALITATIVE_SET3);
  series->BuildLookupTable(this->SegmentColours, vtkColorSeries::ORDINAL);
  this->SegmentColours->SetTableRange(0, this->SegmentColours->GetNumberOfTableValues() - 1);
  this->SegmentColours->SetBelowRangeColor(0.8, 0.8, 0.8, 1.0); // background: −1
  this->SegmentColours->UseBelowRangeColorOn();

  this->MeshMapper->SetInputData(this->Mesh);
  this->MeshMapper->ScalarVisibilityOff();
  this->MeshActor->SetMapper(this->MeshMapper);
  this->MeshActor->GetProperty()->SetColor(0.87, 0.87, 0.87);
  this->MeshActor->GetProperty()->SetSpecular(0.15);
  this->Renderer->AddActor(this->MeshActor);
  // Labeled faces drawn over the map, green similar, red dissimilar.
  this->LabelMapper->SetInputData(this->LabelOverlay);
  this->LabelMapper->SetScalarModeToUseCellData();
  this->LabelMapper->SetColorModeToDirectScalars();
  this->LabelMapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-1.0, -2.0);
  this->LabelActor->SetMapper(this->LabelMapper);
  this->Renderer->AddActor(this->LabelActor);
  this->SuggestionMapper->SetInputData(this->SuggestionTubes);
  this->SuggestionMapper->SetScalarModeToUseCellData();
  this->SuggestionMapper->SetColorModeToDirectScalars();
  this->SuggestionActor->SetMapper(this->SuggestionMapper);
  this->Renderer->AddActor(this->SuggestionActor);
  this->CopyActor->SetMapper(this->CopyMapper);
  this->CopyActor->GetProperty()->SetColor(0.9, 0.7, 0.1);
  this->CopyActor->VisibilityOff();
  this->Renderer->AddActor(this->CopyActor);
  this->Renderer->SetBackground(1.0, 1.0, 1.0);
  this->Renderer->SetBackground2(0.86, 0.89, 0.94);
  this->Renderer->GradientBackgroundOn();

  this->Status->GetTextProperty()->SetFontSize(15);
  this->Status->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  this->Status->GetTextProperty()->SetVerticalJustificationToTop();
  this->Status->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  this->Status->SetPosition(0.01, 0.99);
  this->Renderer->AddActor2D(this->Status);
  this->HelpOverlay->SetInput(HelpText);
  this->HelpOverlay->GetTextProperty()->SetFontSize(15);
  this->HelpOverlay->GetTextProperty()->SetFontFamilyToCourier();
  this->HelpOverlay->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  this->HelpOverlay->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 1.0);
  this->HelpOverlay->GetTextProperty()->SetBackgroundOpacity(0.85);
  this->HelpOverlay->GetTextProperty()->SetVerticalJustificationToTop();
  this->HelpOverlay->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  this->HelpOverlay->SetPosition(0.02, 0.90);
  this->HelpOverlay->VisibilityOff();
  this->Renderer->AddActor2D(this->HelpOverlay);

  // Figure 4: signatures of labeled vertices against scale, E_scale, t_s and the interval.
  this->ChartRenderer->SetViewport(0.64, 0.0, 1.0, 0.34);
  this->ChartRenderer->SetBackground(1.0, 1.0, 1.0);
  this->ChartRenderer->SetLayer(1);
  this->ChartRenderer->InteractiveOff();
  vtkNew<vtkContextScene> scene;
  scene->AddItem(this->Chart);
  this->ChartActor->SetScene(scene);
  this->ChartRenderer->AddActor(this->ChartActor);
  scene->SetRenderer(this->ChartRenderer);
  this->Chart->SetTitle("signature against scale (Figure 4)");
  this->Chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("log10 scale");
  this->Chart->GetAxis(vtkAxis::LEFT)->SetTitle(this->ArrayName());
  this->Chart->GetAxis(vtkAxis::RIGHT)->SetTitle("E_scale");
  this->Chart->SetVisible(false);

  this->FanColours->SetHueRange(0.0, 0.0); // white (dissimilar) to red (as similar as the pick)
  this->FanColours->SetSaturationRange(0.0, 1.0);
  this->FanColours->SetValueRange(0.95, 0.85);
  this->FanColours->SetTableRange(0.0, 1.0);
  this->FanColours->Build();
  this->Window->SetNumberOfLayers(2);
  this->Window->AddRenderer(this->Renderer);
  this->Window->AddRenderer(this->ChartRenderer);
  this->Window->SetSize(this->Opts.Width, this->Opts.Height);
  this->Window->SetMultiSamples(0);
  this->Window->SetWindowName("SelfSim Studio");
  this->Interactor->SetRenderWindow(this->Window);
  vtkNew<StudioStyle> style;
  this->Interactor->SetInteractorStyle(style);
  this->Renderer->ResetCamera();

  this->Brush->SetInteractor(this->Interactor);
  this->Brush->CreateDefaultRepresentation();
  this->Brush->GetLabelBrushRepresentation()->SetMesh(this->Mesh);
  this->CurveWidget->SetInteractor(this->Interactor);
  this->CurveWidget->CreateDefaultRepresentation();
  this->CurveWidget->GetSurfaceCurveRepresentation()->SetMesh(this->Mesh);
  this->StrokeDone->SetClientData(this);
  this->StrokeDone->SetCallback([](vtkObject*, unsigned long, void* client, void*)
    { static_cast<Studio*>(client)->OnStroke(); });
  this->Brush->AddObserver(vtkCommand::EndInteractionEvent, this->StrokeDone);
  // The session keeps the one undo history (strokes, decisions, clearing): the brush keeps none.
  this->Brush->GetLabelBrushRepresentation()->SetMaximumUndoSteps(0);
  this->KeyPressed->SetClientData(this);
  this->KeyPressed->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void*)
    {
      const char* key = static_cast<vtkRenderWindowInteractor*>(caller)->GetKeySym();
      static_cast<Studio*>(client)->OnKey(key ? key : "");
    });
  this->Interactor->AddObserver(vtkCommand::KeyPressEvent, this->KeyPressed);
  this->Session->SetSignatureArrayName(this->ArrayName().c_str());
  this->Session->GetPropagation()->SetNumberOfSuggestions(this->Opts.Suggestions);
}

void Studio::UpdateLabelsOverlay()
{
  vtkDataArray* labels = this->Mesh->GetCellData()->GetArray(selfsim::DefaultLabelArrayName);
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  if (labels)
  {
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
    {
      const int label = selfsim::LabelFromValue(labels->GetComponent(c, 0));
      if (label == selfsim::SimilarLabel || label == selfsim::DissimilarLabel)
      {
        this->Mesh->GetCellPoints(c, ids);
        cells->InsertNextCell(ids);
        label == selfsim::SimilarLabel ? colours->InsertNextTuple3(40, 170, 70)
                                       : colours->InsertNextTuple3(210, 50, 40);
      }
    }
  }
  this->LabelOverlay->Initialize();
  this->LabelOverlay->SetPoints(this->Mesh->GetPoints());
  this->LabelOverlay->SetPolys(cells);
  this->LabelOverlay->GetCellData()->SetScalars(colours);
}

void Studio::Recolour()
{
  const auto strokeStart = std::chrono::steady_clock::now();
  this->UpdateLabelsOverlay();
  this->Segmented = false;
  const auto start = std::chrono::steady_clock::now();
  const bool haveMap = this->Session->Query() == 1;
  this->LastUpdateMs =
    1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!haveMap)
  {
    this->MeshMapper->SetInputData(this->Mesh);
    this->MeshMapper->ScalarVisibilityOff();
    this->Chart->SetVisible(false);
    this->SetStatus(this->Session->GetNumberOfLabeledCells(selfsim::SimilarLabel) == 0
        ? "paint a few faces similar (left drag)"
        : "no similarity map (see the terminal)");
    this->Render();
    return;
  }
  vtkPolyData* out = this->Session->GetSimilarityMap();
  this->MeshMapper->SetInputData(out);
  this->MeshMapper->SetScalarModeToUsePointFieldData();
  this->MeshMapper->SetColorModeToMapScalars();
  if (this->ShowScores)
  {
    // Diverging, symmetric about the interval's ends (score 0), scaled to the scores seen.
    vtkDataArray* score = out->GetPointData()->GetArray("SimilarityScore");
    double range[2];
    score->GetRange(range);
    const double extent = std::max({ std::abs(range[0]), std::abs(range[1]), 1e-12 });
    this->ScoreColours->RemoveAllPoints();
    this->ScoreColours->AddRGBPoint(-extent, 0.23, 0.30, 0.75);
    this->ScoreColours->AddRGBPoint(0.0, 0.87, 0.87, 0.87);
    this->ScoreColours->AddRGBPoint(extent, 0.85, 0.35, 0.08);
    this->MeshMapper->SelectColorArray("SimilarityScore");
    this->MeshMapper->SetLookupTable(this->ScoreColours);
  }
  else
  {
    this->MeshMapper->SelectColorArray("Similar");
    this->MeshMapper->SetLookupTable(this->SimilarColours);
  }
  this->MeshMapper->UseLookupTableScalarRangeOn();
  this->MeshMapper->ScalarVisibilityOn();
  this->UpdateChart();
  this->SetStatus();
  this->Render();
  // Stroke to picture: labels overlay, map, chart and the render; shown from the next status.
  this->LastStrokeMs =
    1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - strokeStart).count();
  std::printf("similar vertices: %lld of %lld (map %.1f ms, stroke to picture %.1f ms)\n",
    static_cast<long long>(this->Session->GetNumberOfSimilarPoints()),
    static_cast<long long>(out->GetNumberOfPoints()), this->LastUpdateMs, this->LastStrokeMs);
  std::fflush(stdout);
  this->SetStatus();
}

void Studio::SetStatus(const std::string& extra)
{
  std::ostringstream text;
  text << (this->FanMode   ? "fan"
      : this->SemanticMode ? "semantic"
      : this->CurveMode    ? "curve"
                           : "brush");
  text << " | labeled " << this->Session->GetNumberOfLabeledCells(selfsim::SimilarLabel)
       << " similar, " << this->Session->GetNumberOfLabeledCells(selfsim::DissimilarLabel)
       << " dissimilar";
  if (vtkPolyData* out = this->Session->GetSimilarityMap())
  {
    char line[200];
    std::snprintf(line, sizeof(line),
      " | similar %lld/%lld | t_s %.3g | map %.1f ms, stroke %.0f ms",
      static_cast<long long>(this->Session->GetNumberOfSimilarPoints()),
      static_cast<long long>(out->GetNumberOfPoints()),
      out->GetFieldData()->GetArray("SimilarityScale")->GetComponent(0, 0), this->LastUpdateMs,
      this->LastStrokeMs);
    text << line;
  }
  if (this->Session->GetNumberOfCommittedSets() > 0)
  {
    text << " | sets " << this->Session->GetNumberOfCommittedSets();
  }
  text << " | h: help";
  if (!extra.empty())
  {
    text << "\n" << extra;
  }
  this->Status->SetInput(text.str().c_str());
}

bool Studio::Screenshot(const std::string& path)
{
  this->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(this->Window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    selfsim::cli::PrintError("selfsim-studio", "could not write the screenshot " + path);
    return false;
  }
  std::printf("screenshot %s\n", path.c_str());
  std::fflush(stdout);
  return true;
}

int Studio::Run()
{
  this->BuildScene();
  this->Interactor->Initialize();
  this->SetStatus("loading " + this->Opts.Mesh);
  if (this->Opts.Play.empty())
  {
    this->Render();
  }
  if (!this->LoadMesh())
  {
    return 1;
  }
  this->Session->SetMesh(this->Mesh);
  this->Brush->GetLabelBrushRepresentation()->SetMesh(this->Mesh);
  this->CurveWidget->GetSurfaceCurveRepresentation()->SetMesh(this->Mesh);
  this->MeshMapper->SetInputData(this->Mesh);
  // A three-quarter view: the default one looks straight along an axis.
  this->Renderer->ResetCamera();
  this->Renderer->GetActiveCamera()->Elevation(30.0);
  this->Renderer->GetActiveCamera()->Azimuth(20.0);
  this->Renderer->GetActiveCamera()->OrthogonalizeViewUp();
  this->Renderer->ResetCamera();
  this->Brush->On();
  if (!this->Opts.Model.empty() && vtksys::SystemTools::FileExists(this->Opts.Model, true))
  {
    // A model that exists but does not load stops the start: working on would later save a
    // model without the committed sets the user expects from that file.
    if (this->Session->LoadModel(this->Opts.Model.c_str()) != 1)
    {
      selfsim::cli::PrintError("selfsim-studio",
        "the model " + this->Opts.Model + " was not loaded (see above); fix it or name another");
      return 1;
    }
    std::printf("loaded model %s\n", this->Opts.Model.c_str());
    std::fflush(stdout);
  }
  this->Recolour();
  if (!this->Opts.Play.empty())
  {
    vtkNew<vtkInteractorEventRecorder> recorder;
    recorder->SetInteractor(this->Interactor);
    recorder->SetFileName(this->Opts.Play.c_str());
    recorder->Play();
    recorder->Off();
  }
  else
  {
    this->Interactor->Start();
  }
  // --save first: a run that cannot save leaves no screenshot either.
  if (!this->Opts.Save.empty() && !this->Session->GetSimilarityMap())
  {
    selfsim::cli::PrintError("selfsim-studio",
      "nothing to --save to " + this->Opts.Save +
        ": no similarity map (no face was labeled similar)");
    return 1;
  }
  if (!this->Opts.Screenshot.empty() && !this->Screenshot(this->Opts.Screenshot))
  {
    return 1;
  }
  if (!this->Opts.Save.empty())
  {
    vtkNew<vtkMeshWriter> writer;
    writer->SetFileName(this->Opts.Save.c_str());
    writer->SetInputData(this->Session->GetSimilarityMap());
    if (!writer->Write())
    {
      return 1;
    }
  }
  return 0;
}
} // namespace studio
} // namespace selfsim
