// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim-studio: the paper's workflow in one window (paper 000 §3 scenarios A and B, §4, §6):
// open a mesh, paint similar/dissimilar faces, watch the similarity map, commit relation sets,
// segment, draw a curve and place it elsewhere. A plain VTK render window: the mesh, a status
// line, a Figure-4 chart and a help overlay (h).
#include "vtkCurveGeometryTransfer.h"
#include "vtkCurvePropagation.h"
#include "vtkHeatKernelSignature.h"
#include "vtkLabelBrushRepresentation.h"
#include "vtkLabelBrushWidget.h"
#include "vtkMeshReader.h"
#include "vtkMeshWriter.h"
#include "vtkMinCutSegmentation.h"
#include "vtkSimilarityMap.h"
#include "vtkSimilarityModel.h"
#include "vtkSmoothShapeDiameterSignature.h"
#include "vtkSpectralSignature.h"
#include "vtkSurfaceCurveRepresentation.h"
#include "vtkSurfaceCurveWidget.h"
#include "vtkSurfaceCurveWriter.h"
#include "vtkWaveKernelSignature.h"

#include <CLI/CLI.hpp>

#include <vtkActor.h>
#include <vtkAxis.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkChartXY.h>
#include <vtkColorSeries.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkInteractorEventRecorder.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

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
                       "  e                export labelled mesh, segments, accepted curves\n"
                       "  F12 or w         screenshot\n"
                       "  r                reset the camera\n"
                       "  h                this help";

struct Options
{
  std::string Mesh, Signature = "ssds", Model, Template, Play, Screenshot, Save, OutputDirectory;
  int Width = 1000, Height = 750, Suggestions = 4, Scales = 0;
  bool NoCache = false;
};

class Studio
{
public:
  explicit Studio(const Options& options)
    : Opts(options)
  {
  }

  int Run();

private:
  bool LoadMesh();
  void BuildScene();
  void Recolour();
  void UpdateLabelsOverlay();
  void UpdateChart();
  void SetStatus(const std::string& extra = "");
  void OnKey(const std::string& key);
  void Segment();
  void Propose();
  void Decide(bool accept);
  void Transfer();
  void Export();
  void Screenshot(const std::string& path);
  std::string Base() const;
  /// Where exports and screenshots go: --output-dir, else next to the mesh.
  std::string OutputBase() const;
  std::string ArrayName() const;
  void Render() { this->Window->Render(); }

  Options Opts;
  vtkNew<vtkPolyData> Mesh; // the signature and the brush's Label array live here
  vtkNew<vtkSimilarityMap> Map;
  vtkNew<vtkMinCutSegmentation> Segmentation;
  bool HaveMap = false, Segmented = false, CurveMode = false, Help = false, Cancelled = false;
  double LastUpdateMs = 0.0, LastStrokeMs = 0.0;
  int Screenshots = 0;

  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkRenderer> Renderer, ChartRenderer;
  vtkNew<vtkPolyDataMapper> MeshMapper, LabelMapper, SuggestionMapper, CopyMapper;
  vtkNew<vtkActor> MeshActor, LabelActor, SuggestionActor, CopyActor;
  vtkNew<vtkPolyData> LabelOverlay;
  vtkNew<vtkTextActor> Status, HelpOverlay;
  vtkNew<vtkColorTransferFunction> ScoreColours;
  vtkNew<vtkLookupTable> SegmentColours, SimilarColours;
  bool ShowScores = false;
  vtkNew<vtkChartXY> Chart;
  vtkNew<vtkContextActor> ChartActor;
  vtkNew<vtkLabelBrushWidget> Brush;
  vtkNew<vtkSurfaceCurveWidget> CurveWidget;
  vtkNew<vtkCallbackCommand> StrokeDone, KeyPressed, Progress;

  // Curve suggestions: the last proposal, the one picked, and the decisions.
  vtkNew<vtkCurvePropagation> Propagation;
  vtkNew<vtkPolyData> SuggestionTubes;
  int Picked = -1;
  std::vector<int> Decisions; // per suggestion: 0 undecided, 1 accepted, 2 rejected
  vtkNew<vtkPolyData> Accepted;
};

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

bool Studio::LoadMesh()
{
  const std::string name = this->ArrayName();
  const std::string cache = this->Base() + "." + this->Opts.Signature + ".vtp";
  // The cache is used when it is newer than the mesh and says it was made from a file of the
  // mesh's size.
  const std::string size = std::to_string(vtksys::SystemTools::FileLength(this->Opts.Mesh));
  int newer = 0;
  if (!this->Opts.NoCache && vtksys::SystemTools::FileExists(cache, true) &&
    vtksys::SystemTools::FileTimeCompare(cache, this->Opts.Mesh, &newer) && newer > 0)
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(cache.c_str());
    reader->Update();
    vtkPolyData* cached = reader->GetOutput();
    auto* source = vtkStringArray::SafeDownCast(cached->GetFieldData()->GetAbstractArray("StudioSourceSize"));
    if (cached->GetPointData()->GetArray(name.c_str()) && source && source->GetNumberOfValues() == 1 &&
      source->GetValue(0) == size)
    {
      this->Mesh->ShallowCopy(cached);
      std::cerr << "selfsim-studio: " << name << " from " << cache << "\n";
      return true;
    }
  }
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(this->Opts.Mesh.c_str());
  reader->Update();
  if (reader->GetErrorCode() != 0)
  {
    return false;
  }
  vtkPolyData* read = reader->GetOutput();
  if (read->GetPointData()->GetArray(name.c_str()) &&
    read->GetFieldData()->GetArray((name + "Scales").c_str()))
  {
    this->Mesh->ShallowCopy(read); // the mesh carries the signature already
    std::cerr << "selfsim-studio: " << name << " from " << this->Opts.Mesh << "\n";
    return true;
  }
  vtkSmartPointer<vtkPolyDataAlgorithm> signature;
  if (this->Opts.Signature == "hks")
  {
    signature = vtkSmartPointer<vtkHeatKernelSignature>::New();
  }
  else if (this->Opts.Signature == "wks")
  {
    signature = vtkSmartPointer<vtkWaveKernelSignature>::New();
  }
  else
  {
    auto ssds = vtkSmartPointer<vtkSmoothShapeDiameterSignature>::New();
    if (this->Opts.Scales > 0)
    {
      ssds->SetNumberOfScales(this->Opts.Scales);
    }
    signature = ssds;
  }
  if (auto* spectral = vtkSpectralSignature::SafeDownCast(signature))
  {
    if (this->Opts.Scales > 0)
    {
      spectral->SetNumberOfScales(this->Opts.Scales);
    }
  }
  signature->SetInputConnection(reader->GetOutputPort());
  // Progress on the window (or stderr headless); Escape cancels.
  this->Progress->SetClientData(this);
  this->Progress->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void* data)
    {
      auto* self = static_cast<Studio*>(client);
      auto* algorithm = static_cast<vtkAlgorithm*>(caller);
      const double fraction = *static_cast<double*>(data);
      const int done = static_cast<int>(std::lround(30.0 * std::min(std::max(fraction, 0.0), 1.0)));
      const std::string bar = std::string(static_cast<size_t>(done), '#') + std::string(static_cast<size_t>(30 - done), '.');
      char text[200];
      std::snprintf(text, sizeof(text), "computing %s [%s] %3.0f%%   (Escape cancels)",
        self->ArrayName().c_str(), bar.c_str(), 100.0 * fraction);
      if (self->Opts.Play.empty())
      {
        self->Status->SetInput(text);
        self->Window->Render();
        self->Interactor->ProcessEvents();
      }
      if (self->Cancelled)
      {
        algorithm->SetAbortExecute(1);
      }
    });
  signature->AddObserver(vtkCommand::ProgressEvent, this->Progress);
  signature->Update();
  if (this->Cancelled || signature->GetErrorCode() != 0 || !signature->GetOutput()->GetPointData()->GetArray(name.c_str()))
  {
    std::cerr << "selfsim-studio: " << (this->Cancelled ? "cancelled" : "no signature") << "\n";
    return false;
  }
  this->Mesh->ShallowCopy(signature->GetOutput());
  vtkNew<vtkStringArray> source;
  source->SetName("StudioSourceSize");
  source->InsertNextValue(size);
  this->Mesh->GetFieldData()->AddArray(source);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(cache.c_str());
  writer->SetInputData(this->Mesh);
  writer->SetDataModeToBinary();
  if (!this->Opts.NoCache && writer->Write())
  {
    std::cerr << "selfsim-studio: cached " << name << " in " << cache << "\n";
  }
  return true;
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
  this->StrokeDone->SetCallback(
    [](vtkObject*, unsigned long, void* client, void*) { static_cast<Studio*>(client)->Recolour(); });
  this->Brush->AddObserver(vtkCommand::EndInteractionEvent, this->StrokeDone);
  this->KeyPressed->SetClientData(this);
  this->KeyPressed->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void*)
    {
      const char* key = static_cast<vtkRenderWindowInteractor*>(caller)->GetKeySym();
      static_cast<Studio*>(client)->OnKey(key ? key : "");
    });
  this->Interactor->AddObserver(vtkCommand::KeyPressEvent, this->KeyPressed);
  this->Map->SetInputData(this->Mesh);
  this->Map->SetSignatureArrayName(this->ArrayName().c_str());
  this->Map->SetLabelArrayName("Label");
}

void Studio::UpdateLabelsOverlay()
{
  vtkDataArray* labels = this->Mesh->GetCellData()->GetArray("Label");
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  if (labels)
  {
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
    {
      const double label = labels->GetComponent(c, 0);
      if (label == 1.0 || label == 2.0)
      {
        this->Mesh->GetCellPoints(c, ids);
        cells->InsertNextCell(ids);
        label == 1.0 ? colours->InsertNextTuple3(40, 170, 70) : colours->InsertNextTuple3(210, 50, 40);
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
  vtkDataArray* labels = this->Mesh->GetCellData()->GetArray("Label");
  bool anySimilar = false;
  for (vtkIdType c = 0; labels && c < labels->GetNumberOfTuples() && !anySimilar; ++c)
  {
    anySimilar = labels->GetComponent(c, 0) == 1.0;
  }
  this->Segmented = false;
  if (!anySimilar)
  {
    this->HaveMap = false;
    this->MeshMapper->SetInputData(this->Mesh);
    this->MeshMapper->ScalarVisibilityOff();
    this->Chart->SetVisible(false);
    this->SetStatus("paint a few faces similar (left drag)");
    this->Render();
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  this->Map->Update();
  this->LastUpdateMs = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  this->HaveMap = this->Map->GetErrorCode() == 0;
  if (!this->HaveMap)
  {
    this->SetStatus("no similarity map (see the terminal)");
    this->Render();
    return;
  }
  vtkPolyData* out = this->Map->GetOutput();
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
  vtkDataArray* similar = out->GetPointData()->GetArray("Similar");
  long long count = 0;
  for (vtkIdType v = 0; v < similar->GetNumberOfTuples(); ++v)
  {
    count += similar->GetComponent(v, 0) != 0.0;
  }
  this->UpdateChart();
  this->SetStatus();
  this->Render();
  // Stroke to picture: labels overlay, map, chart and the render; shown from the next status.
  this->LastStrokeMs =
    1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - strokeStart).count();
  std::printf("similar vertices: %lld of %lld (map %.1f ms, stroke to picture %.1f ms)\n", count,
    static_cast<long long>(similar->GetNumberOfTuples()), this->LastUpdateMs, this->LastStrokeMs);
  std::fflush(stdout);
  this->SetStatus();
}

void Studio::UpdateChart()
{
  vtkPolyData* out = this->Map->GetOutput();
  const std::string name = this->ArrayName();
  vtkDataArray* signature = out->GetPointData()->GetArray(name.c_str());
  vtkDataArray* scales = out->GetFieldData()->GetArray((name + "Scales").c_str());
  vtkDataArray* objective = out->GetFieldData()->GetArray("ScaleObjective");
  vtkDataArray* used = out->GetCellData()->GetArray("SimilarityLabel");
  if (!signature || !scales || !objective || !used)
  {
    this->Chart->SetVisible(false);
    return;
  }
  this->Chart->ClearPlots();
  const vtkIdType a = scales->GetNumberOfTuples();
  // Up to 5 vertices of each label, spread over the labeled faces.
  std::vector<vtkIdType> picks[2];
  std::vector<vtkIdType> labeled[2];
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < used->GetNumberOfTuples(); ++c)
  {
    const int label = static_cast<int>(used->GetComponent(c, 0));
    if (label == 1 || label == 2)
    {
      out->GetCellPoints(c, ids);
      labeled[label - 1].push_back(ids->GetId(0));
    }
  }
  for (int k = 0; k < 2; ++k)
  {
    for (int i = 0; i < 5 && !labeled[k].empty(); ++i)
    {
      picks[k].push_back(labeled[k][labeled[k].size() * static_cast<size_t>(i) / 5]);
    }
  }
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x;
  x->SetName("log10 scale");
  table->AddColumn(x);
  vtkNew<vtkDoubleArray> e;
  e->SetName("E_scale");
  table->AddColumn(e);
  std::vector<std::string> columns;
  for (int k = 0; k < 2; ++k)
  {
    for (size_t i = 0; i < picks[k].size(); ++i)
    {
      vtkNew<vtkDoubleArray> column;
      columns.push_back((k == 0 ? "similar " : "dissimilar ") + std::to_string(i));
      column->SetName(columns.back().c_str());
      table->AddColumn(column);
    }
  }
  table->SetNumberOfRows(a);
  for (vtkIdType j = 0; j < a; ++j)
  {
    table->SetValue(j, 0, std::log10(std::max(scales->GetComponent(j, 0), 1e-300)));
    table->SetValue(j, 1, objective->GetComponent(j, 0));
    int column = 2;
    for (int k = 0; k < 2; ++k)
    {
      for (vtkIdType v : picks[k])
      {
        table->SetValue(j, column++, signature->GetComponent(v, static_cast<int>(j)));
      }
    }
  }
  int column = 2;
  for (int k = 0; k < 2; ++k)
  {
    for (size_t i = 0; i < picks[k].size(); ++i)
    {
      vtkPlot* line = this->Chart->AddPlot(vtkChart::LINE);
      line->SetInputData(table, 0, column++);
      k == 0 ? line->SetColor(40, 170, 70, 255) : line->SetColor(210, 50, 40, 255);
    }
  }
  vtkPlot* energy = this->Chart->AddPlot(vtkChart::LINE);
  energy->SetInputData(table, 0, 1);
  energy->SetColor(60, 60, 60, 255);
  energy->GetPen()->SetLineType(vtkPen::DASH_LINE);
  this->Chart->SetPlotCorner(energy, 1);
  // t_s and the interval.
  const double ts = std::log10(std::max(out->GetFieldData()->GetArray("SimilarityScale")->GetComponent(0, 0), 1e-300));
  vtkDataArray* interval = out->GetFieldData()->GetArray("SimilarityInterval");
  vtkNew<vtkTable> marks;
  vtkNew<vtkDoubleArray> mx, low, high;
  mx->SetName("x");
  low->SetName("interval min");
  high->SetName("interval max");
  marks->AddColumn(mx);
  marks->AddColumn(low);
  marks->AddColumn(high);
  marks->SetNumberOfRows(2);
  marks->SetValue(0, 0, table->GetValue(0, 0).ToDouble());
  marks->SetValue(1, 0, table->GetValue(a - 1, 0).ToDouble());
  for (int r = 0; r < 2; ++r)
  {
    marks->SetValue(r, 1, interval->GetComponent(0, 0));
    marks->SetValue(r, 2, interval->GetComponent(1, 0));
  }
  for (int c = 1; c <= 2; ++c)
  {
    vtkPlot* bound = this->Chart->AddPlot(vtkChart::LINE);
    bound->SetInputData(marks, 0, c);
    bound->SetColor(230, 140, 20, 255);
  }
  vtkNew<vtkTable> chosen;
  vtkNew<vtkDoubleArray> cx, cy;
  cx->SetName("t_s");
  cy->SetName("chosen scale");
  chosen->AddColumn(cx);
  chosen->AddColumn(cy);
  chosen->SetNumberOfRows(2);
  double range[2] = { interval->GetComponent(0, 0), interval->GetComponent(1, 0) };
  for (vtkIdType j = 0; j < a; ++j)
  {
    for (int c = 2; c < table->GetNumberOfColumns(); ++c)
    {
      range[0] = std::min(range[0], table->GetValue(j, c).ToDouble());
      range[1] = std::max(range[1], table->GetValue(j, c).ToDouble());
    }
  }
  chosen->SetValue(0, 0, ts);
  chosen->SetValue(1, 0, ts);
  chosen->SetValue(0, 1, range[0]);
  chosen->SetValue(1, 1, range[1]);
  vtkPlot* mark = this->Chart->AddPlot(vtkChart::LINE);
  mark->SetInputData(chosen, 0, 1);
  mark->SetColor(30, 30, 30, 255);
  mark->SetWidth(2.0);
  this->Chart->SetVisible(true);
}

void Studio::SetStatus(const std::string& extra)
{
  std::ostringstream text;
  text << (this->CurveMode ? "curve" : "brush");
  vtkDataArray* labels = this->Mesh->GetCellData()->GetArray("Label");
  int counts[3] = { 0, 0, 0 };
  for (vtkIdType c = 0; labels && c < labels->GetNumberOfTuples(); ++c)
  {
    const int label = static_cast<int>(labels->GetComponent(c, 0));
    counts[label >= 0 && label <= 2 ? label : 0]++;
  }
  text << " | labeled " << counts[1] << " similar, " << counts[2] << " dissimilar";
  if (this->HaveMap)
  {
    vtkPolyData* out = this->Map->GetOutput();
    vtkDataArray* similar = out->GetPointData()->GetArray("Similar");
    long long count = 0;
    for (vtkIdType v = 0; similar && v < similar->GetNumberOfTuples(); ++v)
    {
      count += similar->GetComponent(v, 0) != 0.0;
    }
    char line[200];
    std::snprintf(line, sizeof(line), " | similar %lld/%lld | t_s %.3g | map %.1f ms, stroke %.0f ms",
      count, static_cast<long long>(out->GetNumberOfPoints()),
      out->GetFieldData()->GetArray("SimilarityScale")->GetComponent(0, 0), this->LastUpdateMs,
      this->LastStrokeMs);
    text << line;
  }
  if (this->Map->GetModel()->GetNumberOfCommittedSets() > 0)
  {
    text << " | sets " << this->Map->GetModel()->GetNumberOfCommittedSets();
  }
  text << " | h: help";
  if (!extra.empty())
  {
    text << "\n" << extra;
  }
  this->Status->SetInput(text.str().c_str());
}

void Studio::Segment()
{
  if (this->Segmented)
  {
    this->Recolour();
    return;
  }
  if (!this->HaveMap)
  {
    this->SetStatus("segmenting needs a similarity map: paint similar faces first");
    this->Render();
    return;
  }
  this->Segmentation->SetInputConnection(this->Map->GetOutputPort());
  this->Segmentation->Update();
  if (this->Segmentation->GetErrorCode() != 0)
  {
    this->SetStatus("no segments (see the terminal)");
    this->Render();
    return;
  }
  vtkPolyData* segments = this->Segmentation->GetOutput();
  vtkDataArray* ids = segments->GetCellData()->GetArray("SegmentId");
  const int count = static_cast<int>(segments->GetFieldData()->GetArray("SegmentCount")->GetComponent(0, 0));
  this->MeshMapper->SetInputData(segments);
  this->MeshMapper->SetScalarModeToUseCellFieldData();
  this->MeshMapper->SelectColorArray("SegmentId");
  this->MeshMapper->SetColorModeToMapScalars();
  this->MeshMapper->SetLookupTable(this->SegmentColours);
  this->MeshMapper->UseLookupTableScalarRangeOn();
  this->MeshMapper->ScalarVisibilityOn();
  this->Segmented = true;
  std::printf("segments: %d\n", count);
  std::fflush(stdout);
  (void)ids;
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
  this->Propagation->SetInputData(this->HaveMap ? this->Map->GetOutput() : this->Mesh.Get());
  this->Propagation->SetCurveData(curve);
  this->Propagation->SetSignatureArrayName(this->ArrayName().c_str());
  this->Propagation->SetNumberOfSuggestions(this->Opts.Suggestions);
  this->Propagation->SetAvoidLabelArrayName("Label");
  this->Propagation->Update();
  const int found = static_cast<int>(this->Propagation->GetOutput()->GetNumberOfLines());
  this->Decisions.assign(static_cast<size_t>(found), 0);
  this->Picked = found > 0 ? 0 : -1;
  std::printf("suggestions: %d\n", found);
  std::fflush(stdout);
  this->Decide(false); // redraw without deciding
}

void Studio::Decide(bool accept)
{
  vtkPolyData* suggestions = this->Propagation->GetOutput();
  // Draw: undecided blue, picked light blue, accepted green, rejected red.
  vtkNew<vtkTubeFilter> tubes;
  vtkNew<vtkPolyData> coloured;
  coloured->ShallowCopy(suggestions);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("Colour");
  colours->SetNumberOfComponents(3);
  for (size_t i = 0; i < this->Decisions.size(); ++i)
  {
    const int d = this->Decisions[i];
    if (d == 1)
    {
      colours->InsertNextTuple3(40, 170, 70);
    }
    else if (d == 2)
    {
      colours->InsertNextTuple3(210, 50, 40);
    }
    else if (static_cast<int>(i) == this->Picked)
    {
      colours->InsertNextTuple3(90, 170, 250);
    }
    else
    {
      colours->InsertNextTuple3(30, 70, 200);
    }
  }
  coloured->GetCellData()->SetScalars(colours);
  tubes->SetInputData(coloured);
  tubes->SetRadius(0.004 * this->Mesh->GetLength());
  tubes->SetNumberOfSides(8);
  tubes->Update();
  this->SuggestionTubes->ShallowCopy(tubes->GetOutput());
  (void)accept;
  std::ostringstream text;
  text << this->Decisions.size() << " suggestions; picked " << this->Picked + 1
       << " (1-9 pick, a accept, j reject, t transfer, e export)";
  this->SetStatus(text.str());
  this->Render();
}

void Studio::OnKey(const std::string& key)
{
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
  else if (key == "x")
  {
    this->Brush->GetLabelBrushRepresentation()->ClearLabels();
    this->Recolour();
  }
  else if (key == "k")
  {
    if (this->HaveMap && this->Map->GetModel()->Commit())
    {
      // The set is remembered; its labels are cleared for the next one (scenario B).
      this->Brush->GetLabelBrushRepresentation()->ClearLabels();
      std::printf("committed sets: %d\n", this->Map->GetModel()->GetNumberOfCommittedSets());
      this->Recolour();
    }
  }
  else if (key == "s" || key == "l")
  {
    const std::string model = this->Opts.Model.empty() ? this->Base() + ".model.json" : this->Opts.Model;
    const bool ok = key == "s"
      ? (this->HaveMap && this->Map->GetModel()->Save(model.c_str()) == 1)
      : this->Map->GetModel()->Load(model.c_str(), this->Mesh, this->ArrayName().c_str()) == 1;
    this->SetStatus((ok ? (key == "s" ? "saved " : "loaded ") : std::string("could not use ")) + model);
    std::printf("%s model %s\n", ok ? (key == "s" ? "saved" : "loaded") : "could not use", model.c_str());
    std::fflush(stdout);
    if (ok && key == "l")
    {
      // The model's labels come back as the map's regions: show them through the map.
      this->Map->Update();
      this->HaveMap = this->Map->GetErrorCode() == 0;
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
    this->SetStatus(this->CurveMode ? "drag on the surface to draw a curve (c closes it), p suggests" : "");
    this->Render();
  }
  else if (key == "p")
  {
    this->Propose();
  }
  else if (key.size() == 1 && key[0] >= '1' && key[0] <= '9')
  {
    const int i = key[0] - '1';
    if (i < static_cast<int>(this->Decisions.size()))
    {
      this->Picked = i;
      this->Decide(false);
    }
  }
  else if ((key == "a" || key == "j") && this->Picked >= 0 &&
    this->Picked < static_cast<int>(this->Decisions.size()))
  {
    // Accepted and rejected covers become similar and dissimilar labels (paper §6.2 step 5).
    this->Decisions[static_cast<size_t>(this->Picked)] = key == "a" ? 1 : 2;
    vtkNew<vtkIdList> cells;
    this->Propagation->GetCoverFaces(this->Picked, cells);
    vtkDataArray* labels = this->Mesh->GetCellData()->GetArray("Label");
    if (!labels)
    {
      vtkNew<vtkIntArray> created;
      created->SetName("Label");
      created->SetNumberOfValues(this->Mesh->GetNumberOfCells());
      created->Fill(0);
      this->Mesh->GetCellData()->AddArray(created);
      labels = created;
    }
    for (vtkIdType c : *cells)
    {
      labels->SetComponent(c, 0, key == "a" ? 1 : 2);
    }
    labels->Modified();
    this->Recolour();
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
    this->Screenshot(this->OutputBase() + "_studio_" + std::to_string(++this->Screenshots) + ".png");
  }
}

void Studio::Transfer()
{
  if (this->Opts.Template.empty())
  {
    this->SetStatus("start the studio with --template T.vtp to copy a geometry onto accepted curves");
    this->Render();
    return;
  }
  vtkNew<vtkIdList> ranks;
  for (size_t i = 0; i < this->Decisions.size(); ++i)
  {
    if (this->Decisions[i] == 1)
    {
      ranks->InsertNextId(static_cast<vtkIdType>(i));
    }
  }
  if (ranks->GetNumberOfIds() == 0 || !this->Propagation->GetSuggestions(ranks, this->Accepted))
  {
    this->SetStatus("accept a suggestion first (a)");
    this->Render();
    return;
  }
  vtkNew<vtkMeshReader> shape;
  shape->SetFileName(this->Opts.Template.c_str());
  vtkNew<vtkCurveGeometryTransfer> transfer;
  transfer->SetTemplateConnection(shape->GetOutputPort());
  transfer->SetSourceCurveConnection(this->Propagation->GetOutputPort(1));
  transfer->SetTargetCurvesData(this->Accepted);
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
    writer->Write();
    this->SetStatus("copied the template onto " + std::to_string(ranks->GetNumberOfIds()) +
      " curves: " + path);
  }
  this->Render();
}

void Studio::Export()
{
  std::vector<std::string> written;
  if (this->HaveMap)
  {
    vtkNew<vtkMeshWriter> writer;
    const std::string path = this->OutputBase() + "_labelled.vtp";
    writer->SetFileName(path.c_str());
    writer->SetInputConnection(this->Map->GetOutputPort());
    if (writer->Write())
    {
      written.push_back(path);
    }
  }
  if (this->Segmented)
  {
    vtkNew<vtkMeshWriter> writer;
    const std::string path = this->OutputBase() + "_segments.vtp";
    writer->SetFileName(path.c_str());
    writer->SetInputConnection(this->Segmentation->GetOutputPort());
    if (writer->Write())
    {
      written.push_back(path);
    }
  }
  vtkNew<vtkIdList> ranks;
  for (size_t i = 0; i < this->Decisions.size(); ++i)
  {
    if (this->Decisions[i] == 1)
    {
      ranks->InsertNextId(static_cast<vtkIdType>(i));
    }
  }
  if (ranks->GetNumberOfIds() > 0 && this->Propagation->GetSuggestions(ranks, this->Accepted))
  {
    vtkNew<vtkSurfaceCurveWriter> writer;
    const std::string path = this->OutputBase() + "_accepted_curves.json";
    writer->SetFileName(path.c_str());
    writer->SetInputData(this->Accepted);
    if (writer->Write())
    {
      written.push_back(path);
    }
  }
  std::string text = written.empty() ? "nothing to export yet" : "wrote";
  for (const std::string& path : written)
  {
    text += " " + path;
    std::printf("wrote %s\n", path.c_str());
  }
  this->SetStatus(text);
  this->Render();
}

void Studio::Screenshot(const std::string& path)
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
  std::printf("screenshot %s\n", path.c_str());
  std::fflush(stdout);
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
    this->OnKey("l");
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
  if (!this->Opts.Screenshot.empty())
  {
    this->Screenshot(this->Opts.Screenshot);
  }
  if (!this->Opts.Save.empty() && this->HaveMap)
  {
    vtkNew<vtkMeshWriter> writer;
    writer->SetFileName(this->Opts.Save.c_str());
    writer->SetInputConnection(this->Map->GetOutputPort());
    if (!writer->Write())
    {
      return 1;
    }
  }
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  Options options;
  CLI::App app("SelfSim Studio: paint similar and dissimilar faces, see the self-similarity map, "
               "segment, propagate curves (press h in the window for the keys)");
  app.add_option("MESH", options.Mesh, "Mesh to open (.vtp .vtk .ply .obj .stl .off)")->required()->check(CLI::ExistingFile);
  app.add_option("--signature", options.Signature, "ssds (default), hks or wks; cached next to the mesh")
    ->check(CLI::IsMember({ "ssds", "hks", "wks" }));
  app.add_option("--model", options.Model, "Similarity model file (s saves, l loads; read at start if it exists)");
  app.add_option("--template", options.Template, "Geometry to copy onto accepted curves (t)");
  app.add_option("-k,--suggestions", options.Suggestions, "Curve suggestions per request (default 4)")
    ->check(CLI::Range(1, 9));
  app.add_option("--scales", options.Scales, "Scales of the signature when it is computed (default: the filter's)")
    ->check(CLI::Range(2, 10000));
  app.add_option("--play", options.Play, "Headless: replay a recorded event stream, then exit");
  app.add_option("--screenshot", options.Screenshot, "Write the window to this PNG at the end");
  app.add_option("--save", options.Save, "Write the similarity map (Similar, SimilarityScore, ...) at the end");
  app.add_option("--width", options.Width, "Window width (default 1000)")->check(CLI::Range(200, 8000));
  app.add_option("--height", options.Height, "Window height (default 750)")->check(CLI::Range(200, 8000));
  app.add_option("--output-dir", options.OutputDirectory,
    "Where exports (e) and screenshots (w) go (default: next to the mesh)");
  app.add_flag("--no-cache", options.NoCache, "Compute the signature even when a cache exists, and do not write one");
  CLI11_PARSE(app, argc, argv);
  Studio studio(options);
  return studio.Run();
}
