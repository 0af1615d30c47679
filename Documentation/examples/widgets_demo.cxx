// SPDX-License-Identifier: GPL-3.0-or-later
// Paint similar/dissimilar faces and draw a curve on a mesh; the similarity map recolours after
// every stroke (Documentation/Algorithms.md §5.1 scenario A, §5, §7). The C++ twin of
// widgets_demo.py:
//
//   selfsimWidgetsDemo MESH [--play EVENTS] [--screenshot OUT.png] [--size N]
//
// Keys: left drag paints similar, Shift + left (or right) dissimilar, Control + left erases,
// `u` undoes a stroke; `m` switches between the brush and the curve widget.
#include "vtkLabelBrushRepresentation.h"
#include "vtkLabelBrushWidget.h"
#include "vtkMeshReader.h"
#include "vtkSimilarityMap.h"
#include "vtkSmoothShapeDiameterSignature.h"
#include "vtkSurfaceCurveRepresentation.h"
#include "vtkSurfaceCurveWidget.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkInteractorEventRecorder.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
struct Demo
{
  vtkNew<vtkPolyData> Mesh;
  vtkNew<vtkSimilarityMap> Map;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkLookupTable> Colours;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkLabelBrushWidget> Brush;
  vtkNew<vtkSurfaceCurveWidget> Curve;

  /// After every stroke: the cheap similarity step on the new labels, then the colours.
  void Recolour()
  {
    vtkDataArray* labels = this->Mesh->GetCellData()->GetArray("Label");
    if (!labels || labels->GetRange()[1] < 1.0)
    {
      this->Mapper->SetInputData(this->Mesh);
      this->Mapper->ScalarVisibilityOff();
      return;
    }
    const auto start = std::chrono::steady_clock::now();
    this->Map->Update();
    const double ms =
      1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    vtkPolyData* out = this->Map->GetOutput();
    vtkDataArray* similar = out->GetPointData()->GetArray("Similar");
    if (!similar)
    {
      return; // the map said why (e.g. every vertex labeled)
    }
    long long count = 0;
    for (vtkIdType v = 0; v < similar->GetNumberOfTuples(); ++v)
    {
      count += similar->GetComponent(v, 0) != 0.0;
    }
    std::printf("similar vertices: %lld of %lld (map update %.1f ms)\n", count,
      static_cast<long long>(similar->GetNumberOfTuples()), ms);
    this->Mapper->SetInputData(out);
    this->Mapper->SetScalarModeToUsePointFieldData();
    this->Mapper->SetColorModeToMapScalars();
    this->Mapper->SelectColorArray("Similar");
    this->Mapper->SetLookupTable(this->Colours);
    this->Mapper->SetScalarRange(0, 1);
    this->Mapper->ScalarVisibilityOn();
    this->Window->Render();
  }
};
} // namespace

int main(int argc, char* argv[])
{
  std::string mesh, play, screenshot;
  int size = 800;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--play") && i + 1 < argc)
    {
      play = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--screenshot") && i + 1 < argc)
    {
      screenshot = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
    {
      size = std::atoi(argv[++i]);
    }
    else
    {
      mesh = argv[i];
    }
  }
  if (mesh.empty())
  {
    std::fprintf(
      stderr, "usage: %s MESH [--play EVENTS] [--screenshot OUT.png] [--size N]\n", argv[0]);
    return 2;
  }
  Demo demo;
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(mesh.c_str());
  vtkNew<vtkSmoothShapeDiameterSignature> ssds;
  ssds->SetInputConnection(reader->GetOutputPort());
  ssds->Update();
  if (ssds->GetErrorCode() != 0)
  {
    return 1;
  }
  // The brush writes the Label array of this data object; the map reads it.
  demo.Mesh->ShallowCopy(ssds->GetOutput());
  demo.Map->SetInputData(demo.Mesh);
  demo.Map->SetSignatureArrayName("SSDS");
  demo.Colours->SetNumberOfTableValues(2);
  demo.Colours->SetTableValue(0, 0.80, 0.80, 0.80);
  demo.Colours->SetTableValue(1, 0.25, 0.55, 0.90);
  demo.Colours->SetTableRange(0, 1);
  demo.Colours->Build();
  demo.Mapper->SetInputData(demo.Mesh);
  demo.Mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(demo.Mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  demo.Window->AddRenderer(renderer);
  demo.Window->SetSize(size, size);
  demo.Window->SetMultiSamples(0);
  demo.Interactor->SetRenderWindow(demo.Window);
  renderer->ResetCamera();

  demo.Brush->SetInteractor(demo.Interactor);
  demo.Brush->CreateDefaultRepresentation();
  demo.Brush->GetLabelBrushRepresentation()->SetMesh(demo.Mesh);
  vtkNew<vtkCallbackCommand> recolour;
  recolour->SetClientData(&demo);
  recolour->SetCallback(
    [](vtkObject*, unsigned long, void* client, void*) { static_cast<Demo*>(client)->Recolour(); });
  demo.Brush->AddObserver(vtkCommand::EndInteractionEvent, recolour);
  demo.Curve->SetInteractor(demo.Interactor);
  demo.Curve->CreateDefaultRepresentation();
  demo.Curve->GetSurfaceCurveRepresentation()->SetMesh(demo.Mesh);
  vtkNew<vtkCallbackCommand> keys;
  keys->SetClientData(&demo);
  keys->SetCallback(
    [](vtkObject*, unsigned long, void* client, void*)
    {
      Demo* self = static_cast<Demo*>(client);
      const char* symbol = self->Interactor->GetKeySym();
      if (symbol && std::string(symbol) == "m")
      {
        const bool brush = self->Brush->GetEnabled() != 0;
        self->Brush->SetEnabled(!brush);
        self->Curve->SetEnabled(brush);
      }
    });
  demo.Interactor->AddObserver(vtkCommand::KeyPressEvent, keys);
  demo.Interactor->Initialize();
  demo.Brush->On();
  demo.Window->Render();
  if (!play.empty())
  {
    vtkNew<vtkInteractorEventRecorder> recorder;
    recorder->SetInteractor(demo.Interactor);
    recorder->SetFileName(play.c_str());
    recorder->Play();
    recorder->Off();
  }
  else
  {
    demo.Interactor->Start();
  }
  if (!screenshot.empty())
  {
    demo.Window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(demo.Window);
    grab->Update();
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(screenshot.c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
  }
  return 0;
}
