// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkSurfaceCurveWidget
 * @brief   Draws a curve on a surface, free-hand or point by point (Algorithms.md §7.1): the source
 *          curve of vtkCurvePropagation, by hand.
 *
 * Bindings: in FreeHand mode a left-button drag on the mesh draws a new curve; in Points mode a
 * left click adds a point at the end and a drag from a point moves it. `c` toggles closed,
 * BackSpace removes the last point, Escape clears the curve. Presses off the mesh go to the
 * interactor style. The widget invokes StartInteractionEvent, InteractionEvent (every new or
 * moved point) and EndInteractionEvent (the curve changed: read it with
 * GetSurfaceCurveRepresentation()->GetCurve()). The widget holds no algorithm: the curve is face
 * ids and barycentric coordinates, the gaps between sparse points are the curve model's to
 * bridge. (vtkContourWidget with vtkPolygonalSurfacePointPlacer snaps to vertices and follows
 * edges; this one keeps points inside faces.)
 *
 * @sa vtkSurfaceCurveRepresentation vtkCurvePropagation vtkLabelBrushWidget
 */
#ifndef vtkSurfaceCurveWidget_h
#define vtkSurfaceCurveWidget_h

#include "SelfSimWidgetsModule.h"

#include <vtkAbstractWidget.h>

class vtkSurfaceCurveRepresentation;

class SELFSIMWIDGETS_EXPORT vtkSurfaceCurveWidget : public vtkAbstractWidget
{
public:
  static vtkSurfaceCurveWidget* New();
  vtkTypeMacro(vtkSurfaceCurveWidget, vtkAbstractWidget);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetRepresentation(vtkSurfaceCurveRepresentation* representation);
  vtkSurfaceCurveRepresentation* GetSurfaceCurveRepresentation();
  void CreateDefaultRepresentation() override;

protected:
  vtkSurfaceCurveWidget();
  ~vtkSurfaceCurveWidget() override = default;

  static void SelectAction(vtkAbstractWidget* widget);
  static void MoveAction(vtkAbstractWidget* widget);
  static void EndSelectAction(vtkAbstractWidget* widget);
  static void ToggleClosedAction(vtkAbstractWidget* widget);
  static void RemoveLastAction(vtkAbstractWidget* widget);
  static void ClearAction(vtkAbstractWidget* widget);

  /// Tells observers the curve changed and renders.
  void CurveChanged();
  bool Active = false;

private:
  vtkSurfaceCurveWidget(const vtkSurfaceCurveWidget&) = delete;
  void operator=(const vtkSurfaceCurveWidget&) = delete;
};

#endif
