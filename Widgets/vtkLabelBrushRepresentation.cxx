// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkLabelBrushRepresentation.h"

#include "selfsimLabelHistory.h"
#include "selfsimSurfacePicker.h"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkPropCollection.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkLabelBrushRepresentation);

struct vtkLabelBrushRepresentation::Internals
{
  selfsim::SurfacePicker Picker;
  vtkNew<vtkRegularPolygonSource> Circle;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  bool CursorVisible = false;
  bool Stroking = false;
  /// The strokes: each cell's value before a stroke first changed it.
  selfsim::LabelHistory History;
  /// The last finished stroke's changes (for GetLastStroke), in cell order: a ClearLabels,
  /// also a step of History, does not replace it.
  std::vector<selfsim::LabelHistory::Change> LastStroke;
  bool HaveLast = false;
  double LastDisplay[2] = { 0.0, 0.0 };
  double LastWorld[3] = { 0.0, 0.0, 0.0 };
};

vtkLabelBrushRepresentation::vtkLabelBrushRepresentation()
  : Internal(new Internals)
{
  this->SetLabelArrayName("Label");
  Internals& internal = *this->Internal;
  internal.Circle->SetNumberOfSides(48);
  internal.Circle->GeneratePolygonOff();
  internal.Circle->GeneratePolylineOn();
  internal.Mapper->SetInputConnection(internal.Circle->GetOutputPort());
  internal.Actor->SetMapper(internal.Mapper);
  internal.Actor->GetProperty()->SetLineWidth(2.0);
  internal.Actor->GetProperty()->LightingOff();
  internal.Actor->PickableOff();
  this->InteractionState = Outside;
}

vtkLabelBrushRepresentation::~vtkLabelBrushRepresentation()
{
  this->SetLabelArrayName(nullptr);
}

void vtkLabelBrushRepresentation::SetMesh(vtkPolyData* mesh)
{
  if (mesh != this->Internal->Picker.GetMesh())
  {
    this->Internal->Picker.SetMesh(mesh);
    this->Internal->History.Clear();
    this->Internal->LastStroke.clear();
    this->Modified();
  }
}

vtkPolyData* vtkLabelBrushRepresentation::GetMesh()
{
  return this->Internal->Picker.GetMesh();
}

double vtkLabelBrushRepresentation::GetEffectiveBrushRadius()
{
  return this->BrushRadius > 0.0 ? this->BrushRadius
                                 : this->BrushRadiusFraction * this->Internal->Picker.Diagonal();
}

namespace
{
/// The mesh's label array, created (zeros, vtkIntArray) when missing; null without a mesh.
vtkDataArray* LabelsOf(vtkPolyData* mesh, const char* name)
{
  if (!mesh || !name)
  {
    return nullptr;
  }
  vtkDataArray* labels = mesh->GetCellData()->GetArray(name);
  if (!labels || labels->GetNumberOfTuples() != mesh->GetNumberOfCells())
  {
    vtkNew<vtkIntArray> created;
    created->SetName(name);
    created->SetNumberOfValues(mesh->GetNumberOfCells());
    created->Fill(0);
    mesh->GetCellData()->AddArray(created);
    labels = created;
  }
  return labels;
}
} // namespace

int vtkLabelBrushRepresentation::ComputeInteractionState(int X, int Y, int)
{
  Internals& internal = *this->Internal;
  selfsim::SurfacePick pick;
  const bool hit = internal.Picker.GetMesh() &&
    internal.Picker.Pick(this->Renderer, static_cast<double>(X), static_cast<double>(Y), pick);
  const bool wasVisible = internal.CursorVisible;
  internal.CursorVisible = hit;
  if (hit)
  {
    // The circle slightly in front of the surface so that it is not hidden in it.
    const double radius = this->GetEffectiveBrushRadius();
    const double lift = 1e-3 * internal.Picker.Diagonal();
    internal.Circle->SetCenter(pick.Position[0] + lift * pick.Normal[0],
      pick.Position[1] + lift * pick.Normal[1], pick.Position[2] + lift * pick.Normal[2]);
    internal.Circle->SetNormal(pick.Normal);
    internal.Circle->SetRadius(radius);
    this->NeedToRenderOn();
  }
  else if (wasVisible)
  {
    this->NeedToRenderOn();
  }
  this->InteractionState = internal.Stroking ? Painting : (hit ? OnSurface : Outside);
  return this->InteractionState;
}

bool vtkLabelBrushRepresentation::Dab(double x, double y)
{
  Internals& internal = *this->Internal;
  selfsim::SurfacePick pick;
  if (!internal.Picker.Pick(this->Renderer, x, y, pick))
  {
    return false;
  }
  vtkDataArray* labels = LabelsOf(internal.Picker.GetMesh(), this->LabelArrayName);
  const double radius = this->GetEffectiveBrushRadius();
  bool changed = false;
  for (vtkIdType cell :
    internal.Picker.CellsWithin(pick.Position, pick.Face, radius, this->Reach == Geodesic))
  {
    const double old = labels->GetComponent(cell, 0);
    if (old != this->PaintLabel)
    {
      internal.History.Record(cell, old);
      labels->SetComponent(cell, 0, this->PaintLabel);
      changed = true;
    }
  }
  if (changed)
  {
    labels->Modified();
  }
  internal.HaveLast = true;
  internal.LastDisplay[0] = x;
  internal.LastDisplay[1] = y;
  for (int d = 0; d < 3; ++d)
  {
    internal.LastWorld[d] = pick.Position[d];
  }
  return true;
}

void vtkLabelBrushRepresentation::StartWidgetInteraction(double eventPos[2])
{
  Internals& internal = *this->Internal;
  internal.Stroking = true;
  internal.History.Begin();
  internal.HaveLast = false;
  this->Dab(eventPos[0], eventPos[1]);
  this->InteractionState = Painting;
  this->UpdateCursorColour();
}

void vtkLabelBrushRepresentation::WidgetInteraction(double eventPos[2])
{
  Internals& internal = *this->Internal;
  if (!internal.Stroking)
  {
    return;
  }
  selfsim::SurfacePick pick;
  if (internal.HaveLast && internal.Picker.Pick(this->Renderer, eventPos[0], eventPos[1], pick))
  {
    // Fill in dabs at most half a radius apart between the last dab and this one.
    double gap = 0.0;
    for (int d = 0; d < 3; ++d)
    {
      gap +=
        (pick.Position[d] - internal.LastWorld[d]) * (pick.Position[d] - internal.LastWorld[d]);
    }
    const int steps =
      static_cast<int>(std::ceil(std::sqrt(gap) / (0.5 * this->GetEffectiveBrushRadius())));
    const double from[2] = { internal.LastDisplay[0], internal.LastDisplay[1] };
    for (int k = 1; k < std::min(steps, 1000); ++k)
    {
      const double t = static_cast<double>(k) / steps;
      this->Dab(from[0] + t * (eventPos[0] - from[0]), from[1] + t * (eventPos[1] - from[1]));
    }
  }
  this->Dab(eventPos[0], eventPos[1]);
  this->ComputeInteractionState(static_cast<int>(eventPos[0]), static_cast<int>(eventPos[1]));
}

void vtkLabelBrushRepresentation::EndWidgetInteraction(double[2])
{
  Internals& internal = *this->Internal;
  if (!internal.Stroking)
  {
    return;
  }
  internal.Stroking = false;
  internal.History.End();
  internal.LastStroke = internal.History.LastStep();
  this->InteractionState = internal.CursorVisible ? OnSurface : Outside;
}

int vtkLabelBrushRepresentation::Undo()
{
  Internals& internal = *this->Internal;
  vtkDataArray* labels = LabelsOf(internal.Picker.GetMesh(), this->LabelArrayName);
  // Not while a stroke is open: it would close the stroke's step halfway.
  if (internal.Stroking || internal.History.NumberOfSteps() == 0 || !labels)
  {
    return 0;
  }
  for (const auto& [cell, old] : internal.History.Undo())
  {
    labels->SetComponent(static_cast<vtkIdType>(cell), 0, old);
  }
  labels->Modified();
  return 1;
}

int vtkLabelBrushRepresentation::GetNumberOfUndoSteps()
{
  return this->Internal->History.NumberOfSteps();
}

vtkIdType vtkLabelBrushRepresentation::GetNumberOfCellsChangedByStroke()
{
  const Internals& internal = *this->Internal;
  return static_cast<vtkIdType>(
    internal.Stroking ? internal.History.CellsInStep() : internal.LastStroke.size());
}

void vtkLabelBrushRepresentation::ClearLabels()
{
  Internals& internal = *this->Internal;
  vtkDataArray* labels = LabelsOf(internal.Picker.GetMesh(), this->LabelArrayName);
  if (!labels || internal.Stroking)
  {
    return;
  }
  internal.History.Begin();
  for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
  {
    if (labels->GetComponent(c, 0) != 0.0)
    {
      internal.History.Record(c, labels->GetComponent(c, 0));
      labels->SetComponent(c, 0, 0.0);
    }
  }
  if (internal.History.End() > 0)
  {
    labels->Modified();
  }
}

void vtkLabelBrushRepresentation::SetMaximumUndoSteps(int steps)
{
  steps = std::max(0, std::min(steps, 100000));
  if (steps != this->Internal->History.MaximumSteps())
  {
    this->Internal->History.SetMaximumSteps(steps);
    this->Modified();
  }
}

int vtkLabelBrushRepresentation::GetMaximumUndoSteps()
{
  return this->Internal->History.MaximumSteps();
}

void vtkLabelBrushRepresentation::GetLastStroke(vtkIdList* cells, vtkDoubleArray* before)
{
  if (cells)
  {
    cells->Reset();
  }
  if (before)
  {
    before->Reset();
    before->SetNumberOfComponents(1);
  }
  for (const auto& [cell, old] : this->Internal->LastStroke)
  {
    if (cells)
    {
      cells->InsertNextId(static_cast<vtkIdType>(cell));
    }
    if (before)
    {
      before->InsertNextValue(old);
    }
  }
}

void vtkLabelBrushRepresentation::UpdateCursorColour()
{
  static const double colours[3][3] = { { 0.6, 0.6, 0.6 }, { 0.1, 0.75, 0.2 }, { 0.9, 0.15, 0.1 } };
  const double* colour = colours[this->PaintLabel];
  this->Internal->Actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
}

void vtkLabelBrushRepresentation::BuildRepresentation()
{
  this->UpdateCursorColour();
  this->Internal->Circle->Update();
}

void vtkLabelBrushRepresentation::GetActors(vtkPropCollection* props)
{
  props->AddItem(this->Internal->Actor);
}

void vtkLabelBrushRepresentation::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internal->Actor->ReleaseGraphicsResources(window);
}

int vtkLabelBrushRepresentation::RenderOpaqueGeometry(vtkViewport* viewport)
{
  if (!this->Internal->CursorVisible || !this->GetVisibility())
  {
    return 0;
  }
  this->BuildRepresentation();
  return this->Internal->Actor->RenderOpaqueGeometry(viewport);
}

void vtkLabelBrushRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mesh: " << this->GetMesh() << "\n";
  os << indent << "LabelArrayName: " << (this->LabelArrayName ? this->LabelArrayName : "(none)")
     << "\n";
  os << indent << "BrushRadius: " << this->BrushRadius << "\n";
  os << indent << "BrushRadiusFraction: " << this->BrushRadiusFraction << "\n";
  os << indent << "Reach: " << (this->Reach == Geodesic ? "Geodesic" : "Euclidean") << "\n";
  os << indent << "PaintLabel: " << this->PaintLabel << "\n";
  os << indent << "NumberOfUndoSteps: " << this->Internal->History.NumberOfSteps() << "\n";
  os << indent << "MaximumUndoSteps: " << this->Internal->History.MaximumSteps() << "\n";
}
