// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkSurfaceCurveRepresentation
 * @brief   A curve drawn on a surface, kept as face ids and barycentric coordinates (Algorithms.md
 *          §7.1: the source curve of vtkCurvePropagation).
 *
 * In FreeHand mode a drag samples the surface under the mouse every SampleSpacing pixels; in
 * Points mode each click adds a point at the end, and dragging a point moves it. Every point is
 * a surface point: the picked cell and the barycentric weights of its points 0, 1, 2 (the
 * mesh is picked directly, as vtkLabelBrushRepresentation does: the actor showing it must not
 * be transformed). Points may be sparser than the mesh: the curve model bridges the gaps.
 * GetCurve() gives the polyline with the point arrays `FaceId` (vtkIdTypeArray) and
 * `Barycentric` (vtkDoubleArray, 3) that vtkCurvePropagation reads as they are; a closed curve
 * repeats its first point id at the end.
 *
 * The curve is drawn lifted off the surface by LiftFraction of the bounding-box diagonal along
 * the picked cells' normals, with spheres at the points in Points mode.
 *
 * @warning Barycentric coordinates are exact on triangles; on other polygons they weight the
 * cell's first three points.
 *
 * @sa vtkSurfaceCurveWidget vtkCurvePropagation vtkLabelBrushRepresentation
 */
#ifndef vtkSurfaceCurveRepresentation_h
#define vtkSurfaceCurveRepresentation_h

#include "SelfSimWidgetsModule.h"

#include <vtkWidgetRepresentation.h>

#include <memory>

class vtkPolyData;

class SELFSIMWIDGETS_EXPORT vtkSurfaceCurveRepresentation : public vtkWidgetRepresentation
{
public:
  static vtkSurfaceCurveRepresentation* New();
  vtkTypeMacro(vtkSurfaceCurveRepresentation, vtkWidgetRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The surface the curve lies on.
  void SetMesh(vtkPolyData* mesh);
  vtkPolyData* GetMesh();

  enum ModeType
  {
    FreeHand = 0, ///< a drag draws the curve (replacing the previous one)
    Points = 1    ///< clicks add points at the end; dragging a point moves it
  };
  ///@{
  /// How the mouse draws. Default FreeHand.
  vtkSetClampMacro(Mode, int, FreeHand, Points);
  vtkGetMacro(Mode, int);
  void SetModeToFreeHand() { this->SetMode(FreeHand); }
  void SetModeToPoints() { this->SetMode(Points); }
  ///@}

  ///@{
  /// The last point connects to the first. Default off.
  vtkSetMacro(ClosedCurve, vtkTypeBool);
  vtkGetMacro(ClosedCurve, vtkTypeBool);
  vtkBooleanMacro(ClosedCurve, vtkTypeBool);
  ///@}

  ///@{
  /// Free-hand sampling distance in pixels. Default 5, range [1, 1000].
  vtkSetClampMacro(SampleSpacing, double, 1.0, 1000.0);
  vtkGetMacro(SampleSpacing, double);
  ///@}

  ///@{
  /// How close (pixels) a press must be to a point to drag it in Points mode. Default 8, range
  /// [1, 1000].
  vtkSetClampMacro(PointTolerance, double, 1.0, 1000.0);
  vtkGetMacro(PointTolerance, double);
  ///@}

  ///@{
  /// How far the drawn curve floats off the surface, as a fraction of the bounding-box
  /// diagonal. Default 0.002, range [0, 0.1].
  vtkSetClampMacro(LiftFraction, double, 0.0, 0.1);
  vtkGetMacro(LiftFraction, double);
  ///@}

  enum InteractionStateType
  {
    Outside = 0, ///< off the mesh
    OnSurface,   ///< over the mesh
    NearPoint,   ///< over a point that a drag would move (Points mode)
    Drawing,     ///< a free-hand stroke or a new point is under way
    Dragging     ///< a point is being moved
  };
  int ComputeInteractionState(int X, int Y, int modify = 0) override;
  void StartWidgetInteraction(double eventPos[2]) override;
  void WidgetInteraction(double eventPos[2]) override;
  void EndWidgetInteraction(double eventPos[2]) override;

  ///@{
  /// The curve's points.
  int GetNumberOfCurvePoints();
  /// The input cell id of point i (−1 for a bad index).
  vtkIdType GetCurvePointCell(int i);
  /// Barycentric weights of point i; 0 for a bad index (1 on success).
  int GetCurvePointBarycentric(int i, double weights[3]);
  /// Position of point i on the surface; 0 for a bad index (1 on success).
  int GetCurvePointPosition(int i, double position[3]);
  ///@}

  /// Appends a point (cell, weights of its points 0, 1, 2); 0 when the cell is not in the mesh.
  int AddCurvePoint(vtkIdType cell, const double weights[3]);
  /// Removes the last point; 0 when the curve is empty.
  int RemoveLastCurvePoint();
  void ClearCurve();

  /// The curve as one polyline with `FaceId` and `Barycentric` point arrays (empty without
  /// points); closed curves of 3 or more points repeat the first id.
  void GetCurve(vtkPolyData* curve);

  ///@{
  /// Rendering (VTK's representation API).
  void BuildRepresentation() override;
  void GetActors(vtkPropCollection* props) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  ///@}

protected:
  vtkSurfaceCurveRepresentation();
  ~vtkSurfaceCurveRepresentation() override;

  int Mode = FreeHand;
  vtkTypeBool ClosedCurve = 0;
  double SampleSpacing = 5.0;
  double PointTolerance = 8.0;
  double LiftFraction = 0.002;

private:
  vtkSurfaceCurveRepresentation(const vtkSurfaceCurveRepresentation&) = delete;
  void operator=(const vtkSurfaceCurveRepresentation&) = delete;

  /// The point within PointTolerance pixels of (x, y), or −1.
  int NearestPoint(double x, double y);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
