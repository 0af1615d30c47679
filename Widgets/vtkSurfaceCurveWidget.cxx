// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSurfaceCurveWidget.h"

#include "vtkSurfaceCurveRepresentation.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkEvent.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkWidgetCallbackMapper.h>
#include <vtkWidgetEvent.h>

vtkStandardNewMacro(vtkSurfaceCurveWidget);

vtkSurfaceCurveWidget::vtkSurfaceCurveWidget()
{
  vtkWidgetCallbackMapper* map = this->CallbackMapper;
  map->SetCallbackMethod(
    vtkCommand::LeftButtonPressEvent, vtkWidgetEvent::Select, this, SelectAction);
  map->SetCallbackMethod(vtkCommand::MouseMoveEvent, vtkWidgetEvent::Move, this, MoveAction);
  map->SetCallbackMethod(
    vtkCommand::LeftButtonReleaseEvent, vtkWidgetEvent::EndSelect, this, EndSelectAction);
  map->SetCallbackMethod(vtkCommand::KeyPressEvent, vtkEvent::AnyModifier, 'c', 1, "c",
    vtkWidgetEvent::ModifyEvent, this, ToggleClosedAction);
  map->SetCallbackMethod(vtkCommand::KeyPressEvent, vtkEvent::AnyModifier, 8, 1, "BackSpace",
    vtkWidgetEvent::Delete, this, RemoveLastAction);
  map->SetCallbackMethod(vtkCommand::KeyPressEvent, vtkEvent::AnyModifier, 27, 1, "Escape",
    vtkWidgetEvent::Reset, this, ClearAction);
}

void vtkSurfaceCurveWidget::SetRepresentation(vtkSurfaceCurveRepresentation* representation)
{
  this->Superclass::SetWidgetRepresentation(representation);
}

vtkSurfaceCurveRepresentation* vtkSurfaceCurveWidget::GetSurfaceCurveRepresentation()
{
  return vtkSurfaceCurveRepresentation::SafeDownCast(this->WidgetRep);
}

void vtkSurfaceCurveWidget::CreateDefaultRepresentation()
{
  if (!this->WidgetRep)
  {
    this->WidgetRep = vtkSurfaceCurveRepresentation::New();
  }
}

void vtkSurfaceCurveWidget::CurveChanged()
{
  this->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  this->EventCallbackCommand->SetAbortFlag(1);
  this->Render();
}

void vtkSurfaceCurveWidget::SelectAction(vtkAbstractWidget* widget)
{
  auto* self = static_cast<vtkSurfaceCurveWidget*>(widget);
  vtkSurfaceCurveRepresentation* rep = self->GetSurfaceCurveRepresentation();
  if (!rep || !self->Interactor)
  {
    return;
  }
  const int* position = self->Interactor->GetEventPosition();
  if (rep->ComputeInteractionState(position[0], position[1]) ==
    vtkSurfaceCurveRepresentation::Outside)
  {
    return;
  }
  double eventPosition[2] = { static_cast<double>(position[0]), static_cast<double>(position[1]) };
  self->Active = true;
  self->GrabFocus(self->EventCallbackCommand);
  self->StartInteraction();
  self->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  rep->StartWidgetInteraction(eventPosition);
  self->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  self->EventCallbackCommand->SetAbortFlag(1);
  self->Render();
}

void vtkSurfaceCurveWidget::MoveAction(vtkAbstractWidget* widget)
{
  auto* self = static_cast<vtkSurfaceCurveWidget*>(widget);
  vtkSurfaceCurveRepresentation* rep = self->GetSurfaceCurveRepresentation();
  if (!rep || !self->Active)
  {
    return;
  }
  const int* position = self->Interactor->GetEventPosition();
  double eventPosition[2] = { static_cast<double>(position[0]), static_cast<double>(position[1]) };
  const int before = rep->GetNumberOfCurvePoints();
  const vtkMTimeType time = rep->GetMTime();
  rep->WidgetInteraction(eventPosition);
  if (rep->GetNumberOfCurvePoints() != before || rep->GetMTime() != time)
  {
    self->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
    self->Render();
  }
  self->EventCallbackCommand->SetAbortFlag(1);
}

void vtkSurfaceCurveWidget::EndSelectAction(vtkAbstractWidget* widget)
{
  auto* self = static_cast<vtkSurfaceCurveWidget*>(widget);
  vtkSurfaceCurveRepresentation* rep = self->GetSurfaceCurveRepresentation();
  if (!rep || !self->Active)
  {
    return;
  }
  const int* position = self->Interactor->GetEventPosition();
  double eventPosition[2] = { static_cast<double>(position[0]), static_cast<double>(position[1]) };
  rep->EndWidgetInteraction(eventPosition);
  self->Active = false;
  self->ReleaseFocus();
  self->EndInteraction();
  self->CurveChanged();
}

void vtkSurfaceCurveWidget::ToggleClosedAction(vtkAbstractWidget* widget)
{
  auto* self = static_cast<vtkSurfaceCurveWidget*>(widget);
  if (vtkSurfaceCurveRepresentation* rep = self->GetSurfaceCurveRepresentation())
  {
    rep->SetClosedCurve(!rep->GetClosedCurve());
    self->CurveChanged();
  }
}

void vtkSurfaceCurveWidget::RemoveLastAction(vtkAbstractWidget* widget)
{
  auto* self = static_cast<vtkSurfaceCurveWidget*>(widget);
  vtkSurfaceCurveRepresentation* rep = self->GetSurfaceCurveRepresentation();
  if (rep && rep->RemoveLastCurvePoint())
  {
    self->CurveChanged();
  }
}

void vtkSurfaceCurveWidget::ClearAction(vtkAbstractWidget* widget)
{
  auto* self = static_cast<vtkSurfaceCurveWidget*>(widget);
  vtkSurfaceCurveRepresentation* rep = self->GetSurfaceCurveRepresentation();
  if (rep && rep->GetNumberOfCurvePoints() > 0)
  {
    rep->ClearCurve();
    self->CurveChanged();
  }
}

void vtkSurfaceCurveWidget::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Active: " << (this->Active ? "yes" : "no") << "\n";
}
