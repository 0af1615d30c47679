// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkLabelBrushWidget
 * @brief   Paints faces similar or dissimilar on a surface (Algorithms.md §5.1 scenario A, §9.2):
 *          the input of vtkSimilarityMap, by hand.
 *
 * Bindings: left button drag paints similar (label 1); Shift + left or the right button paints
 * dissimilar (2); Control + left erases (0); `u` undoes the last stroke. A press off the mesh is
 * left to the interactor style (the camera moves); over the mesh the widget takes the stroke.
 * Moving the mouse shows the brush on the surface. The widget invokes StartInteractionEvent at a
 * stroke's start, InteractionEvent after every dab and EndInteractionEvent at its end (observe
 * the last to update a vtkSimilarityMap: the label array has changed, and the map re-reads it).
 * All painting is done by the representation (vtkLabelBrushRepresentation): the widget only
 * writes the mesh's label array, it runs no algorithm.
 *
 * @sa vtkLabelBrushRepresentation vtkSimilarityMap vtkSurfaceCurveWidget
 */
#ifndef vtkLabelBrushWidget_h
#define vtkLabelBrushWidget_h

#include "SelfSimWidgetsModule.h"

#include <vtkAbstractWidget.h>

class vtkLabelBrushRepresentation;

class SELFSIMWIDGETS_EXPORT vtkLabelBrushWidget : public vtkAbstractWidget
{
public:
  static vtkLabelBrushWidget* New();
  vtkTypeMacro(vtkLabelBrushWidget, vtkAbstractWidget);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetRepresentation(vtkLabelBrushRepresentation* representation);
  vtkLabelBrushRepresentation* GetLabelBrushRepresentation();
  void CreateDefaultRepresentation() override;

protected:
  vtkLabelBrushWidget();
  ~vtkLabelBrushWidget() override = default;

  static void PaintSimilarAction(vtkAbstractWidget* widget);
  static void PaintDissimilarAction(vtkAbstractWidget* widget);
  static void EraseAction(vtkAbstractWidget* widget);
  static void MoveAction(vtkAbstractWidget* widget);
  static void EndStrokeAction(vtkAbstractWidget* widget);
  static void UndoAction(vtkAbstractWidget* widget);

  void BeginStroke(int label);
  bool Stroking = false;

private:
  vtkLabelBrushWidget(const vtkLabelBrushWidget&) = delete;
  void operator=(const vtkLabelBrushWidget&) = delete;
};

#endif
