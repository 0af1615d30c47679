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

#include <chrono>
#include <cmath>
#include <cstdio>

namespace selfsim
{
namespace studio
{
void Studio::ToggleFanMode()
{
  this->FanMode = !this->FanMode;
  if (this->FanMode && !this->Edited)
  {
    // The edits change a copy: the signature, labels and session keep the mesh as loaded.
    this->Edited = vtkSmartPointer<vtkPolyData>::New();
    this->Edited->DeepCopy(this->Mesh);
    this->Fans->SetInputData(this->Edited);
    this->FanMap->SetInputConnection(this->Fans->GetOutputPort());
    this->FanClick->SetClientData(this);
    this->FanClick->SetCallback(
      [](vtkObject* caller, unsigned long, void* client, void*)
      {
        auto* studio = static_cast<Studio*>(client);
        if (studio->FanMode)
        {
          const int* at = static_cast<vtkRenderWindowInteractor*>(caller)->GetEventPosition();
          studio->FanPick(at[0], at[1]);
          studio->FanClick->AbortFlagOn(); // a click picks; it does not turn the camera
        }
      });
    this->Interactor->AddObserver(vtkCommand::LeftButtonPressEvent, this->FanClick, 10.0);
  }
  this->Brush->SetEnabled(!this->FanMode && !this->CurveMode);
  this->CurveWidget->SetEnabled(!this->FanMode && this->CurveMode);
  if (this->FanMode)
  {
    this->ShowEdited();
    this->SetStatus("fan mode: click a vertex; b paints, Up/Down push, o smooths every similar "
                    "place, u undoes, f leaves");
    this->Render();
  }
  else
  {
    this->Recolour();
  }
}

void Studio::FanPick(int x, int y)
{
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.0005);
  if (!picker->Pick(x, y, 0.0, this->Renderer) || picker->GetCellId() < 0)
  {
    return;
  }
  // The picked cell's corner nearest to the hit.
  vtkNew<vtkIdList> corners;
  this->Edited->GetCellPoints(picker->GetCellId(), corners);
  double hit[3];
  picker->GetPickPosition(hit);
  double best = 1e300;
  for (vtkIdType id : *corners)
  {
    double p[3];
    this->Edited->GetPoint(id, p);
    const double d = std::hypot(p[0] - hit[0], p[1] - hit[1], p[2] - hit[2]);
    if (d < best)
    {
      best = d;
      this->FanVertex = id;
    }
  }
  this->ShowFanSimilarity();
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
  const double ms =
    1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (this->FanMap->GetErrorCode() != 0)
  {
    this->SetStatus("no fan similarity (see the terminal)");
    this->Render();
    return;
  }
  vtkPolyData* map = this->FanMap->GetOutput();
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
    "fan vertex %lld: %lld similar (map %.1f ms); b paint, Up/Down push, o smooth, u undo",
    static_cast<long long>(this->FanVertex), static_cast<long long>(similar), ms);
  this->SetStatus(line);
  this->Render();
}

void Studio::ShowEdited()
{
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
    edit = vtkSmartPointer<vtkSimilarityFilter>::New();
  }
  else if (key == "u")
  {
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
  else if (key == "e")
  {
    vtkNew<vtkMeshWriter> writer;
    const std::string path = this->OutputBase() + "_edited.vtp";
    writer->SetFileName(path.c_str());
    writer->SetInputData(this->Edited);
    const bool ok = writer->Write() != 0;
    std::printf("%s %s\n", ok ? "wrote" : "could not write", path.c_str());
    std::fflush(stdout);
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
  // The edit's result becomes the edited mesh (its points and colours), one undo step.
  auto before = vtkSmartPointer<vtkPolyData>::New();
  before->DeepCopy(this->Edited);
  this->FanUndo.push_back(before);
  vtkPolyData* out = edit->GetOutput();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->DeepCopy(out->GetPoints());
  this->Edited->SetPoints(points);
  if (vtkDataArray* colours = out->GetPointData()->GetArray("Colour"))
  {
    this->Edited->GetPointData()->AddArray(colours);
  }
  this->Edited->Modified();
  std::printf("fan edit %s at vertex %lld\n", key.c_str(), static_cast<long long>(this->FanVertex));
  std::fflush(stdout);
  this->ShowEdited();
  this->SetStatus("fan edit " + key + "; click again to see the new similarity, u undoes");
  this->Render();
  return true;
}
} // namespace studio
} // namespace selfsim
