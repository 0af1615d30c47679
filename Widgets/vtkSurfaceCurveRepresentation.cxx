// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSurfaceCurveRepresentation.h"

#include "selfsimSurfacePicker.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkSurfaceCurveRepresentation);

struct vtkSurfaceCurveRepresentation::Internals
{
  selfsim::SurfacePicker Picker;
  std::vector<selfsim::SurfacePick> Points;
  int Dragged = -1;
  bool Drawing = false;
  double LastDisplay[2] = { 0.0, 0.0 };
  vtkNew<vtkPolyData> Line, Handles;
  vtkNew<vtkPolyDataMapper> LineMapper, HandleMapper;
  vtkNew<vtkActor> LineActor, HandleActor;
  vtkNew<vtkSphereSource> Sphere;
  vtkNew<vtkGlyph3D> Glyphs;
};

vtkSurfaceCurveRepresentation::vtkSurfaceCurveRepresentation()
  : Internal(new Internals)
{
  Internals& internal = *this->Internal;
  internal.LineMapper->SetInputData(internal.Line);
  internal.LineActor->SetMapper(internal.LineMapper);
  internal.LineActor->GetProperty()->SetColor(0.95, 0.55, 0.05);
  internal.LineActor->GetProperty()->SetLineWidth(3.0);
  internal.LineActor->GetProperty()->LightingOff();
  internal.LineActor->PickableOff();
  internal.Sphere->SetThetaResolution(12);
  internal.Sphere->SetPhiResolution(8);
  internal.Glyphs->SetInputData(internal.Handles);
  internal.Glyphs->SetSourceConnection(internal.Sphere->GetOutputPort());
  internal.Glyphs->ScalingOff();
  internal.HandleMapper->SetInputConnection(internal.Glyphs->GetOutputPort());
  internal.HandleActor->SetMapper(internal.HandleMapper);
  internal.HandleActor->GetProperty()->SetColor(0.95, 0.85, 0.2);
  internal.HandleActor->PickableOff();
  this->InteractionState = Outside;
}

vtkSurfaceCurveRepresentation::~vtkSurfaceCurveRepresentation() = default;

void vtkSurfaceCurveRepresentation::SetMesh(vtkPolyData* mesh)
{
  if (mesh != this->Internal->Picker.GetMesh())
  {
    this->Internal->Picker.SetMesh(mesh);
    this->Internal->Points.clear();
    this->Modified();
  }
}

vtkPolyData* vtkSurfaceCurveRepresentation::GetMesh()
{
  return this->Internal->Picker.GetMesh();
}

int vtkSurfaceCurveRepresentation::NearestPoint(double x, double y)
{
  Internals& internal = *this->Internal;
  if (!this->Renderer)
  {
    return -1;
  }
  int best = -1;
  double bestDistance = this->PointTolerance;
  for (size_t i = 0; i < internal.Points.size(); ++i)
  {
    const double* p = internal.Points[i].Position;
    this->Renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
    this->Renderer->WorldToDisplay();
    double display[3];
    this->Renderer->GetDisplayPoint(display);
    const double distance = std::hypot(display[0] - x, display[1] - y);
    if (distance <= bestDistance)
    {
      bestDistance = distance;
      best = static_cast<int>(i);
    }
  }
  return best;
}

int vtkSurfaceCurveRepresentation::ComputeInteractionState(int X, int Y, int)
{
  Internals& internal = *this->Internal;
  if (internal.Dragged >= 0)
  {
    this->InteractionState = Dragging;
  }
  else if (internal.Drawing)
  {
    this->InteractionState = Drawing;
  }
  else if (this->Mode == Points && this->NearestPoint(X, Y) >= 0)
  {
    this->InteractionState = NearPoint;
  }
  else
  {
    selfsim::SurfacePick pick;
    this->InteractionState = internal.Picker.GetMesh() &&
        internal.Picker.Pick(this->Renderer, static_cast<double>(X), static_cast<double>(Y), pick)
      ? OnSurface
      : Outside;
  }
  return this->InteractionState;
}

void vtkSurfaceCurveRepresentation::StartWidgetInteraction(double eventPos[2])
{
  Internals& internal = *this->Internal;
  if (this->Mode == Points)
  {
    internal.Dragged = this->NearestPoint(eventPos[0], eventPos[1]);
    if (internal.Dragged >= 0)
    {
      this->InteractionState = Dragging;
      return;
    }
  }
  selfsim::SurfacePick pick;
  if (!internal.Picker.Pick(this->Renderer, eventPos[0], eventPos[1], pick))
  {
    return;
  }
  if (this->Mode == FreeHand)
  {
    internal.Points.clear();
  }
  internal.Points.push_back(pick);
  internal.Drawing = true;
  internal.LastDisplay[0] = eventPos[0];
  internal.LastDisplay[1] = eventPos[1];
  this->InteractionState = Drawing;
  this->Modified();
}

void vtkSurfaceCurveRepresentation::WidgetInteraction(double eventPos[2])
{
  Internals& internal = *this->Internal;
  selfsim::SurfacePick pick;
  if (internal.Dragged >= 0)
  {
    if (internal.Picker.Pick(this->Renderer, eventPos[0], eventPos[1], pick))
    {
      internal.Points[static_cast<size_t>(internal.Dragged)] = pick;
      this->Modified();
    }
    return;
  }
  if (!internal.Drawing || this->Mode != FreeHand)
  {
    return;
  }
  if (std::hypot(eventPos[0] - internal.LastDisplay[0], eventPos[1] - internal.LastDisplay[1]) <
    this->SampleSpacing)
  {
    return;
  }
  // Off the surface the stroke pauses; it goes on where it comes back (the gap is bridged by
  // the curve model).
  if (internal.Picker.Pick(this->Renderer, eventPos[0], eventPos[1], pick))
  {
    internal.Points.push_back(pick);
    internal.LastDisplay[0] = eventPos[0];
    internal.LastDisplay[1] = eventPos[1];
    this->Modified();
  }
}

void vtkSurfaceCurveRepresentation::EndWidgetInteraction(double[2])
{
  this->Internal->Drawing = false;
  this->Internal->Dragged = -1;
  this->InteractionState = OnSurface;
}

int vtkSurfaceCurveRepresentation::GetNumberOfCurvePoints()
{
  return static_cast<int>(this->Internal->Points.size());
}

vtkIdType vtkSurfaceCurveRepresentation::GetCurvePointCell(int i)
{
  return i >= 0 && i < this->GetNumberOfCurvePoints()
    ? this->Internal->Points[static_cast<size_t>(i)].Face
    : -1;
}

int vtkSurfaceCurveRepresentation::GetCurvePointBarycentric(int i, double weights[3])
{
  if (i < 0 || i >= this->GetNumberOfCurvePoints())
  {
    return 0;
  }
  for (int k = 0; k < 3; ++k)
  {
    weights[k] = this->Internal->Points[static_cast<size_t>(i)].Barycentric[k];
  }
  return 1;
}

int vtkSurfaceCurveRepresentation::GetCurvePointPosition(int i, double position[3])
{
  if (i < 0 || i >= this->GetNumberOfCurvePoints())
  {
    return 0;
  }
  for (int k = 0; k < 3; ++k)
  {
    position[k] = this->Internal->Points[static_cast<size_t>(i)].Position[k];
  }
  return 1;
}

int vtkSurfaceCurveRepresentation::AddCurvePoint(vtkIdType cell, const double weights[3])
{
  Internals& internal = *this->Internal;
  vtkPolyData* mesh = internal.Picker.GetMesh();
  if (!mesh || cell < 0 || cell >= mesh->GetNumberOfCells())
  {
    return 0;
  }
  vtkNew<vtkIdList> ids;
  mesh->GetCellPoints(cell, ids);
  if (ids->GetNumberOfIds() < 3)
  {
    return 0;
  }
  selfsim::SurfacePick pick;
  pick.Face = static_cast<int>(cell);
  for (int k = 0; k < 3; ++k)
  {
    pick.Barycentric[k] = weights[k];
    pick.Position[k] = 0.0;
  }
  for (int k = 0; k < 3; ++k)
  {
    double x[3];
    mesh->GetPoint(ids->GetId(k), x);
    for (int d = 0; d < 3; ++d)
    {
      pick.Position[d] += weights[k] * x[d];
    }
  }
  internal.Picker.CellNormal(cell, pick.Normal);
  internal.Points.push_back(pick);
  this->Modified();
  return 1;
}

int vtkSurfaceCurveRepresentation::RemoveLastCurvePoint()
{
  if (this->Internal->Points.empty())
  {
    return 0;
  }
  this->Internal->Points.pop_back();
  this->Modified();
  return 1;
}

void vtkSurfaceCurveRepresentation::ClearCurve()
{
  if (!this->Internal->Points.empty())
  {
    this->Internal->Points.clear();
    this->Modified();
  }
}

void vtkSurfaceCurveRepresentation::GetCurve(vtkPolyData* curve)
{
  if (!curve)
  {
    return;
  }
  vtkNew<vtkPolyData> out;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> faces;
  faces->SetName("FaceId");
  vtkNew<vtkDoubleArray> weights;
  weights->SetName("Barycentric");
  weights->SetNumberOfComponents(3);
  vtkNew<vtkIdList> line;
  for (const selfsim::SurfacePick& p : this->Internal->Points)
  {
    line->InsertNextId(points->InsertNextPoint(p.Position));
    faces->InsertNextValue(p.Face);
    weights->InsertNextTuple(p.Barycentric.data());
  }
  if (this->ClosedCurve && line->GetNumberOfIds() >= 3)
  {
    line->InsertNextId(0);
  }
  vtkNew<vtkCellArray> lines;
  if (line->GetNumberOfIds() > 0)
  {
    lines->InsertNextCell(line);
  }
  out->SetPoints(points);
  out->SetLines(lines);
  out->GetPointData()->AddArray(faces);
  out->GetPointData()->AddArray(weights);
  curve->ShallowCopy(out);
}

void vtkSurfaceCurveRepresentation::BuildRepresentation()
{
  Internals& internal = *this->Internal;
  if (this->GetMTime() <= this->BuildTime)
  {
    return;
  }
  const double diagonal = internal.Picker.Diagonal();
  const double lift = this->LiftFraction * diagonal;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdList> line;
  for (const selfsim::SurfacePick& p : internal.Points)
  {
    line->InsertNextId(points->InsertNextPoint(p.Position[0] + lift * p.Normal[0],
      p.Position[1] + lift * p.Normal[1], p.Position[2] + lift * p.Normal[2]));
  }
  if (this->ClosedCurve && line->GetNumberOfIds() >= 3)
  {
    line->InsertNextId(0);
  }
  vtkNew<vtkCellArray> lines;
  if (line->GetNumberOfIds() > 1)
  {
    lines->InsertNextCell(line);
  }
  internal.Line->Initialize();
  internal.Line->SetPoints(points);
  internal.Line->SetLines(lines);
  internal.Handles->Initialize();
  internal.Handles->SetPoints(points);
  internal.Sphere->SetRadius(0.004 * diagonal);
  this->BuildTime.Modified();
}

void vtkSurfaceCurveRepresentation::GetActors(vtkPropCollection* props)
{
  props->AddItem(this->Internal->LineActor);
  props->AddItem(this->Internal->HandleActor);
}

void vtkSurfaceCurveRepresentation::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internal->LineActor->ReleaseGraphicsResources(window);
  this->Internal->HandleActor->ReleaseGraphicsResources(window);
}

int vtkSurfaceCurveRepresentation::RenderOpaqueGeometry(vtkViewport* viewport)
{
  if (!this->GetVisibility() || this->Internal->Points.empty())
  {
    return 0;
  }
  this->BuildRepresentation();
  int count = this->Internal->LineActor->RenderOpaqueGeometry(viewport);
  if (this->Mode == Points)
  {
    count += this->Internal->HandleActor->RenderOpaqueGeometry(viewport);
  }
  return count;
}

void vtkSurfaceCurveRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mesh: " << this->GetMesh() << "\n";
  os << indent << "Mode: " << (this->Mode == FreeHand ? "FreeHand" : "Points") << "\n";
  os << indent << "ClosedCurve: " << (this->ClosedCurve ? "On" : "Off") << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "PointTolerance: " << this->PointTolerance << "\n";
  os << indent << "LiftFraction: " << this->LiftFraction << "\n";
  os << indent << "NumberOfCurvePoints: " << this->Internal->Points.size() << "\n";
}
