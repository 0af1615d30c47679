// SPDX-License-Identifier: GPL-3.0-or-later
// The studio's fan mode (Documentation/Algorithms.md §10): click a vertex, see every place whose
// geodesic fan matches it, then paint, push or smooth them all at once, with undo. The work is
// the filters' (vtkGeodesicFans once per geometry, vtkFanSimilarityMap per click, the editing
// filters per key); the studio keeps the edited mesh and its undo stack.
#include "selfsimStudio.h"

#include "vtkFanSimilarityMap.h"
#include "vtkGeodesicFans.h"
#include "vtkMeshWriter.h"
#include "vtkSimilarityDeform.h"
#include "vtkSimilarityFilter.h"
#include "vtkSimilarityPaint.h"

#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkProperty.h>

#include <chrono>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace selfsim
{
namespace studio
{
void Studio::EnsureEdited()
{
  if (this->Edited)
  {
    return;
  }
  // The edits change a copy: the signature, labels and session keep the mesh as loaded.
  this->Edited = vtkSmartPointer<vtkPolyData>::New();
  this->Edited->DeepCopy(this->Mesh);
  this->EditClick->SetClientData(this);
  this->EditClick->SetCallback(
    [](vtkObject* caller, unsigned long event, void* client, void*)
    {
      auto* studio = static_cast<Studio*>(client);
      const int* at = static_cast<vtkRenderWindowInteractor*>(caller)->GetEventPosition();
      // A press on the mesh picks (and in fan mode a drag from it pushes): neither turns the
      // camera.
      if ((studio->FanMode && studio->OnFanMouse(event, at[0], at[1])) ||
        (studio->SemanticMode && studio->OnSemanticMouse(event, at[0], at[1])))
      {
        studio->EditClick->AbortFlagOn();
      }
    });
  for (unsigned long event : { vtkCommand::LeftButtonPressEvent, vtkCommand::MouseMoveEvent,
         vtkCommand::LeftButtonReleaseEvent })
  {
    this->Interactor->AddObserver(event, this->EditClick, 10.0);
  }
}

void Studio::WriteEdited()
{
  vtkNew<vtkMeshWriter> writer;
  const std::string path = this->OutputBase() + "_edited.vtp";
  writer->SetFileName(path.c_str());
  writer->SetInputData(this->Edited);
  const bool ok = writer->Write() != 0;
  std::printf("%s %s\n", ok ? "wrote" : "could not write", path.c_str());
  std::fflush(stdout);
}

vtkIdType Studio::PickVertex(int x, int y)
{
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.0005);
  picker->PickFromListOn();
  picker->AddPickList(this->MeshActor); // not the spokes drawn over it
  if (!picker->Pick(x, y, 0.0, this->Renderer) || picker->GetCellId() < 0)
  {
    return -1;
  }
  // The picked cell's corner nearest to the hit.
  vtkNew<vtkIdList> corners;
  this->Edited->GetCellPoints(picker->GetCellId(), corners);
  double hit[3];
  picker->GetPickPosition(hit);
  double best = 1e300;
  vtkIdType nearest = -1;
  for (vtkIdType id : *corners)
  {
    double p[3];
    this->Edited->GetPoint(id, p);
    const double d = std::hypot(p[0] - hit[0], p[1] - hit[1], p[2] - hit[2]);
    if (d < best)
    {
      best = d;
      nearest = id;
    }
  }
  return nearest;
}

void Studio::ToggleFanMode()
{
  if (this->SemanticMode)
  {
    this->ToggleSemanticMode(); // one editing mode at a time
  }
  this->FanMode = !this->FanMode;
  this->FanDragging = this->FanDragMoved = false; // a drag never survives leaving the mode
  if (this->FanMode && !this->Fans->GetInput())
  {
    this->EnsureEdited();
    this->Fans->SetInputData(this->Edited);
    this->FanMap->SetInputConnection(this->Fans->GetOutputPort());
    this->Spokes->SetInputConnection(this->Fans->GetOutputPort());
    this->SpokeMapper->SetInputConnection(this->Spokes->GetOutputPort());
    this->SpokeMapper->ScalarVisibilityOff();
    // Drawn over the surface they lie on.
    this->SpokeMapper->SetRelativeCoincidentTopologyLineOffsetParameters(-2.0, -8.0);
    this->SpokeMapper->SetRelativeCoincidentTopologyPointOffsetParameter(-8.0);
    this->SpokeActor->SetMapper(this->SpokeMapper);
    this->SpokeActor->GetProperty()->SetColor(0.1, 0.25, 0.6);
    this->SpokeActor->GetProperty()->SetLineWidth(2.0);
    this->SpokeActor->GetProperty()->SetPointSize(5.0);
    this->SpokeActor->GetProperty()->LightingOff();
    this->SpokeActor->VisibilityOff();
    this->Renderer->AddActor(this->SpokeActor);
    this->FanPush->SetInputConnection(this->FanMap->GetOutputPort());
  }
  this->Brush->SetEnabled(!this->FanMode && !this->CurveMode);
  this->CurveWidget->SetEnabled(!this->FanMode && this->CurveMode);
  if (this->FanMode)
  {
    this->ShowEdited();
    this->SetStatus("fan mode: click a vertex; drag or Up/Down push, b paints, o smooths every "
                    "similar place, u undoes, l live, f leaves");
    this->Render();
  }
  else
  {
    this->SpokeActor->VisibilityOff();
    this->Recolour();
  }
}

bool Studio::OnFanMouse(unsigned long event, int x, int y)
{
  if (event == vtkCommand::LeftButtonPressEvent)
  {
    this->FanDragging = this->FanPick(x, y, true);
    this->FanDragMoved = false;
    this->FanDragY = y;
    return this->FanDragging;
  }
  if (event == vtkCommand::MouseMoveEvent && this->FanDragging)
  {
    this->PreviewFanPush(y - this->FanDragY);
    return true;
  }
  if (event == vtkCommand::MouseMoveEvent && this->FanLive)
  {
    this->FanPick(x, y, false); // shows the map when the vertex or the mesh changed
    return false;
  }
  if (event == vtkCommand::LeftButtonReleaseEvent && this->FanDragging)
  {
    this->FanDragging = false;
    if (!this->FanDragMoved)
    {
      return true; // a click
    }
    // Back where it started (or a failed preview): nothing to apply, the map shown again.
    if (std::abs(y - this->FanDragY) >= 3 && this->PreviewFanPush(y - this->FanDragY))
    {
      this->CommitEdit(this->FanPush->GetOutput(), "fan edit drag");
    }
    else
    {
      this->ShowFanSimilarity();
    }
    return true;
  }
  return false;
}

bool Studio::PreviewFanPush(int dy)
{
  // A few pixels of jitter is still a click; beyond, the whole window's height pushes by a tenth
  // of the mesh's diagonal.
  if (!this->FanDragMoved && std::abs(dy) < 3)
  {
    return false;
  }
  this->FanDragMoved = true;
  vtkDataArray* normals = this->FanMap->GetOutput()->GetPointData()->GetArray("FanNormal");
  if (!normals || this->FanVertex >= normals->GetNumberOfTuples())
  {
    return false;
  }
  const double* n = normals->GetTuple3(this->FanVertex);
  const double step =
    0.1 * this->Edited->GetLength() * dy / std::max(1, this->Window->GetSize()[1]);
  this->FanPush->SetDisplacement(step * n[0], step * n[1], step * n[2]);
  this->FanPush->Update();
  if (this->FanPush->GetErrorCode() != 0)
  {
    return false;
  }
  this->MeshMapper->SetInputData(this->FanPush->GetOutput());
  this->SpokeActor->VisibilityOff();
  char line[120];
  std::snprintf(line, sizeof(line), "pushing every similar place by %.3g (release to apply)", step);
  this->SetStatus(line);
  this->Render();
  return true;
}

bool Studio::FanPick(int x, int y, bool force)
{
  const vtkIdType before = this->FanVertex;
  const vtkIdType picked = this->PickVertex(x, y);
  if (picked < 0)
  {
    return false;
  }
  this->FanVertex = picked;
  if (force || this->FanVertex != before || this->Edited->GetMTime() != this->FanShownTime)
  {
    this->ShowFanSimilarity();
  }
  return true;
}

void Studio::ShowFanSimilarity()
{
  if (this->FanVertex < 0)
  {
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  this->FanMap->SetSourceVertex(this->FanVertex);
  this->FanMap->Update();
  this->FanShownTime = this->Edited->GetMTime();
  const double ms =
    1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (this->FanMap->GetErrorCode() != 0)
  {
    this->SetStatus("no fan similarity (see the terminal)");
    this->Render();
    return;
  }
  vtkPolyData* map = this->FanMap->GetOutput();
  this->Spokes->SetVertex(this->FanVertex);
  this->Spokes->Update();
  this->SpokeActor->SetVisibility(this->Spokes->GetErrorCode() == 0);
  vtkDataArray* similarity = map->GetPointData()->GetArray("FanSimilarity");
  vtkIdType similar = 0;
  for (vtkIdType v = 0; v < similarity->GetNumberOfTuples(); ++v)
  {
    similar += similarity->GetComponent(v, 0) > 0.0;
  }
  this->MeshMapper->SetInputData(map);
  this->MeshMapper->SetScalarModeToUsePointFieldData();
  this->MeshMapper->SetColorModeToMapScalars();
  this->MeshMapper->SelectColorArray("FanSimilarity");
  this->MeshMapper->SetLookupTable(this->FanColours);
  this->MeshMapper->UseLookupTableScalarRangeOn();
  this->MeshMapper->ScalarVisibilityOn();
  std::printf("fan vertex %lld: %lld similar vertices (alpha %.4g, map %.1f ms)\n",
    static_cast<long long>(this->FanVertex), static_cast<long long>(similar),
    map->GetFieldData()->GetArray("FanAlpha")->GetComponent(0, 0), ms);
  std::fflush(stdout);
  char line[200];
  std::snprintf(line, sizeof(line),
    "fan vertex %lld: %lld similar (map %.1f ms); drag or Up/Down push, b paint, o smooth, u undo",
    static_cast<long long>(this->FanVertex), static_cast<long long>(similar), ms);
  this->SetStatus(line);
  this->Render();
}

void Studio::ShowEdited()
{
  this->SpokeActor->VisibilityOff(); // traced on the geometry before the edit
  this->MeshMapper->SetInputData(this->Edited);
  vtkDataArray* colours = this->Edited->GetPointData()->GetArray("Colour");
  if (colours)
  {
    this->MeshMapper->SetScalarModeToUsePointFieldData();
    this->MeshMapper->SetColorModeToDirectScalars();
    this->MeshMapper->SelectColorArray("Colour");
    this->MeshMapper->ScalarVisibilityOn();
  }
  else
  {
    this->MeshMapper->ScalarVisibilityOff();
  }
}

bool Studio::OnFanKey(const std::string& key)
{
  if (!this->FanMode)
  {
    return false;
  }
  vtkSmartPointer<vtkPolyDataAlgorithm> edit;
  if (key == "b")
  {
    auto paint = vtkSmartPointer<vtkSimilarityPaint>::New();
    edit = paint;
  }
  else if (key == "Up" || key == "Down")
  {
    auto deform = vtkSmartPointer<vtkSimilarityDeform>::New();
    if (this->FanVertex >= 0 && this->FanMap->GetOutput()->GetPointData()->GetArray("FanNormal"))
    {
      const double* n = this->FanMap->GetOutput()
                          ->GetPointData()
                          ->GetArray("FanNormal")
                          ->GetTuple3(this->FanVertex);
      const double step = (key == "Up" ? 0.01 : -0.01) * this->Edited->GetLength();
      deform->SetDisplacement(step * n[0], step * n[1], step * n[2]);
    }
    edit = deform;
  }
  else if (key == "o")
  {
    edit = this->FanSmooth.Get();
  }
  else if (key == "u")
  {
    this->FanDragging = this->FanDragMoved = false;
    if (!this->FanUndo.empty())
    {
      this->Edited->DeepCopy(this->FanUndo.back());
      this->FanUndo.pop_back();
      this->ShowEdited();
      this->SetStatus("fan edit undone");
      this->Render();
    }
    return true;
  }
  else if (key == "l")
  {
    this->FanLive = !this->FanLive;
    this->SetStatus(this->FanLive ? "live fan map: move the mouse over the surface"
                                  : "live fan map off: click a vertex");
    this->Render();
    return true;
  }
  else if (key == "e")
  {
    this->WriteEdited();
    return true;
  }
  else
  {
    return key != "f" && key != "h" && key != "Escape" && key != "w" && key != "F12";
  }
  if (this->FanVertex < 0)
  {
    this->SetStatus("fan mode: click a vertex first");
    this->Render();
    return true;
  }
  edit->SetInputConnection(this->FanMap->GetOutputPort());
  edit->Update();
  if (edit->GetErrorCode() != 0)
  {
    return true;
  }
  this->CommitEdit(edit->GetOutput(), "fan edit " + key);
  return true;
}

void Studio::CommitEdit(vtkPolyData* out, const std::string& what)
{
  auto before = vtkSmartPointer<vtkPolyData>::New();
  before->DeepCopy(this->Edited);
  this->FanUndo.push_back(before);
  // New points only when they moved: painting keeps the geometry, so the traced surfaces of the
  // fan filters stay cached.
  bool moved = out->GetNumberOfPoints() != this->Edited->GetNumberOfPoints();
  for (vtkIdType p = 0; !moved && p < out->GetNumberOfPoints(); ++p)
  {
    const double* a = out->GetPoint(p);
    double b[3];
    this->Edited->GetPoint(p, b);
    moved = a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
  }
  if (moved)
  {
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->DeepCopy(out->GetPoints());
    this->Edited->SetPoints(points);
  }
  if (vtkDataArray* colours = out->GetPointData()->GetArray("Colour"))
  {
    this->Edited->GetPointData()->AddArray(colours);
  }
  this->Edited->Modified();
  if (this->SemanticMode && this->SemanticWeight->GetMode() == vtkSemanticWeight::Label)
  {
    std::printf("%s of label %s\n", what.c_str(), this->SemanticWeight->GetLabelName());
  }
  else
  {
    std::printf("%s at vertex %lld\n", what.c_str(),
      static_cast<long long>(
        this->SemanticMode ? this->SemanticWeight->GetSourceVertex() : this->FanVertex));
  }
  std::fflush(stdout);
  if (this->SemanticMode)
  {
    this->ShowSemanticWeight();
    this->SetStatus(what + "; u undoes");
  }
  else
  {
    this->ShowEdited();
    this->SetStatus(what + "; click again to see the new similarity, u undoes");
  }
  this->Render();
}
} // namespace studio
} // namespace selfsim
