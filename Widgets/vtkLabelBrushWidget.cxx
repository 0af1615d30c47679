// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkLabelBrushWidget.h"

#include "vtkLabelBrushRepresentation.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkEvent.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkWidgetCallbackMapper.h>
#include <vtkWidgetEvent.h>

vtkStandardNewMacro(vtkLabelBrushWidget);

vtkLabelBrushWidget::vtkLabelBrushWidget()
{
  // Widget events: Select similar, Rotate dissimilar, Delete erase (no closer VTK names).
  vtkWidgetCallbackMapper* map = this->CallbackMapper;
  map->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkEvent::NoModifier, 0, 0, nullptr,
    vtkWidgetEvent::Select, this, PaintSimilarAction);
  map->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkEvent::ShiftModifier, 0, 0, nullptr,
    vtkWidgetEvent::Rotate, this, PaintDissimilarAction);
  map->SetCallbackMethod(
    vtkCommand::RightButtonPressEvent, vtkWidgetEvent::Rotate, this, PaintDissimilarAction);
  map->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkEvent::ControlModifier, 0, 0, nullptr,
    vtkWidgetEvent::Delete, this, EraseAction);
  map->SetCallbackMethod(vtkCommand::MouseMoveEvent, vtkWidgetEvent::Move, this, MoveAction);
  map->SetCallbackMethod(
    vtkCommand::LeftButtonReleaseEvent, vtkWidgetEvent::EndSelect, this, EndStrokeAction);
  map->SetCallbackMethod(
    vtkCommand::RightButtonReleaseEvent, vtkWidgetEvent::EndSelect, this, EndStrokeAction);
  map->SetCallbackMethod(vtkCommand::KeyPressEvent, vtkEvent::AnyModifier, 'u', 1, "u",
    vtkWidgetEvent::Reset, this, UndoAction);
}

void vtkLabelBrushWidget::SetRepresentation(vtkLabelBrushRepresentation* representation)
{
  this->Superclass::SetWidgetRepresentation(representation);
}

vtkLabelBrushRepresentation* vtkLabelBrushWidget::GetLabelBrushRepresentation()
{
  return vtkLabelBrushRepresentation::SafeDownCast(this->WidgetRep);
}

void vtkLabelBrushWidget::CreateDefaultRepresentation()
{
  if (!this->WidgetRep)
  {
    this->WidgetRep = vtkLabelBrushRepresentation::New();
  }
}

void vtkLabelBrushWidget::BeginStroke(int label)
{
  vtkLabelBrushRepresentation* rep = this->GetLabelBrushRepresentation();
  if (!rep || !this->Interactor)
  {
    return;
  }
  const int* position = this->Interactor->GetEventPosition();
  if (rep->ComputeInteractionState(position[0], position[1]) ==
    vtkLabelBrushRepresentation::Outside)
  {
    return; // off the mesh: the interactor style gets the press
  }
  rep->SetPaintLabel(label);
  double eventPosition[2] = { static_cast<double>(position[0]), static_cast<double>(position[1]) };
  this->Stroking = true;
  this->GrabFocus(this->EventCallbackCommand);
  this->StartInteraction();
  this->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  rep->StartWidgetInteraction(eventPosition);
  this->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  this->EventCallbackCommand->SetAbortFlag(1);
  this->Render();
}

void vtkLabelBrushWidget::PaintSimilarAction(vtkAbstractWidget* widget)
{
  static_cast<vtkLabelBrushWidget*>(widget)->BeginStroke(1);
}

void vtkLabelBrushWidget::PaintDissimilarAction(vtkAbstractWidget* widget)
{
  static_cast<vtkLabelBrushWidget*>(widget)->BeginStroke(2);
}

void vtkLabelBrushWidget::EraseAction(vtkAbstractWidget* widget)
{
  static_cast<vtkLabelBrushWidget*>(widget)->BeginStroke(0);
}

void vtkLabelBrushWidget::MoveAction(vtkAbstractWidget* widget)
{
  auto* self = static_cast<vtkLabelBrushWidget*>(widget);
  vtkLabelBrushRepresentation* rep = self->GetLabelBrushRepresentation();
  if (!rep || !self->Interactor)
  {
    return;
  }
  const int* position = self->Interactor->GetEventPosition();
  if (self->Stroking)
  {
    double eventPosition[2] = { static_cast<double>(position[0]),
      static_cast<double>(position[1]) };
    rep->WidgetInteraction(eventPosition);
    self->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
    self->EventCallbackCommand->SetAbortFlag(1);
    self->Render();
    return;
  }
  rep->ComputeInteractionState(position[0], position[1]);
  if (rep->GetNeedToRender())
  {
    self->Render();
    rep->NeedToRenderOff();
  }
}

void vtkLabelBrushWidget::EndStrokeAction(vtkAbstractWidget* widget)
{
  auto* self = static_cast<vtkLabelBrushWidget*>(widget);
  vtkLabelBrushRepresentation* rep = self->GetLabelBrushRepresentation();
  if (!self->Stroking || !rep)
  {
    return;
  }
  const int* position = self->Interactor->GetEventPosition();
  double eventPosition[2] = { static_cast<double>(position[0]), static_cast<double>(position[1]) };
  rep->EndWidgetInteraction(eventPosition);
  self->Stroking = false;
  self->ReleaseFocus();
  self->EndInteraction();
  self->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  self->EventCallbackCommand->SetAbortFlag(1);
  self->Render();
}

void vtkLabelBrushWidget::UndoAction(vtkAbstractWidget* widget)
{
  auto* self = static_cast<vtkLabelBrushWidget*>(widget);
  vtkLabelBrushRepresentation* rep = self->GetLabelBrushRepresentation();
  if (self->Stroking || !rep || !rep->Undo())
  {
    return;
  }
  // An undo changes the labels like a stroke does.
  self->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  self->EventCallbackCommand->SetAbortFlag(1);
  self->Render();
}

void vtkLabelBrushWidget::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Stroking: " << (this->Stroking ? "yes" : "no") << "\n";
}
