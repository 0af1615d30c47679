// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkLabelBrushRepresentation
 * @brief   The label brush's geometry and painting: a cursor on the surface and the cell label
 *          array it writes (Algorithms.md §5.1: similar and dissimilar regions).
 *
 * The representation paints the cell array LabelArrayName (`Label` by default, created as a
 * vtkIntArray of zeros when the mesh has none; any numeric array is written in place) of the
 * mesh given to SetMesh(): 1 similar, 2 dissimilar, 0 erased, the values vtkSimilarityMap reads.
 * A dab labels the cells within the brush radius of the surface point under the cursor: by
 * default the cells reached through edge-adjacent cells' centroids within the radius (Reach
 * Geodesic, so a dab on one finger does not spill onto the next), or every cell whose centroid
 * lies within the radius (Euclidean). Dabs along a drag are filled in so that a fast stroke
 * leaves no gaps. Each stroke is one undo step (Undo()). The array is marked modified after each
 * dab, so pipelines reading it update.
 *
 * The mesh is picked directly (a ray against an Embree scene of its triangles, or a cell
 * locator when it has other cells; rebuilt only when its points or cells change), so the actor that
 * shows it may be coloured by any filter downstream but must not be transformed. The cursor is a
 * circle of the brush radius on the surface's tangent plane under the mouse, green (similar), red
 * (dissimilar) or grey (erase).
 *
 * @sa vtkLabelBrushWidget vtkSimilarityMap vtkSurfaceCurveRepresentation
 */
#ifndef vtkLabelBrushRepresentation_h
#define vtkLabelBrushRepresentation_h

#include "SelfSimWidgetsModule.h"

#include <vtkWidgetRepresentation.h>

#include <memory>

class vtkActor;
class vtkDoubleArray;
class vtkIdList;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRegularPolygonSource;

class SELFSIMWIDGETS_EXPORT vtkLabelBrushRepresentation : public vtkWidgetRepresentation
{
public:
  static vtkLabelBrushRepresentation* New();
  vtkTypeMacro(vtkLabelBrushRepresentation, vtkWidgetRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The mesh painted (its cell array LabelArrayName is written).
  void SetMesh(vtkPolyData* mesh);
  vtkPolyData* GetMesh();

  ///@{
  /// The cell array written. Default `Label`.
  vtkSetStringMacro(LabelArrayName);
  vtkGetStringMacro(LabelArrayName);
  ///@}

  ///@{
  /// Brush radius in world units; ≤ 0: BrushRadiusFraction of the mesh's bounding-box diagonal.
  /// Default −1.
  vtkSetMacro(BrushRadius, double);
  vtkGetMacro(BrushRadius, double);
  ///@}

  ///@{
  /// Brush radius as a fraction of the bounding-box diagonal when BrushRadius ≤ 0. Default
  /// 0.03, range [1e-6, 1].
  vtkSetClampMacro(BrushRadiusFraction, double, 1e-6, 1.0);
  vtkGetMacro(BrushRadiusFraction, double);
  ///@}

  /// The radius in world units that dabs use.
  double GetEffectiveBrushRadius();

  enum ReachType
  {
    Geodesic = 0, ///< cells connected to the one under the cursor, path length within the radius
    Euclidean = 1 ///< every cell whose centroid is within the radius
  };
  ///@{
  /// Which cells a dab reaches. Default Geodesic.
  vtkSetClampMacro(Reach, int, Geodesic, Euclidean);
  vtkGetMacro(Reach, int);
  void SetReachToGeodesic() { this->SetReach(Geodesic); }
  void SetReachToEuclidean() { this->SetReach(Euclidean); }
  ///@}

  ///@{
  /// The label the next stroke writes: 1 similar, 2 dissimilar, 0 erase. Default 1.
  vtkSetClampMacro(PaintLabel, int, 0, 2);
  vtkGetMacro(PaintLabel, int);
  ///@}

  enum InteractionStateType
  {
    Outside = 0, ///< the cursor is off the mesh
    OnSurface,   ///< over the mesh
    Painting     ///< a stroke is under way
  };

  /// Picks under (X, Y), moves the cursor there; Outside or OnSurface (Painting during a stroke).
  int ComputeInteractionState(int X, int Y, int modify = 0) override;

  ///@{
  /// A stroke: Start begins one (and paints a dab at the position), WidgetInteraction paints
  /// along the drag, End closes the undo step.
  void StartWidgetInteraction(double eventPos[2]) override;
  void WidgetInteraction(double eventPos[2]) override;
  void EndWidgetInteraction(double eventPos[2]) override;
  ///@}

  /// Undoes the last stroke (exactly the values before it). Returns 1, or 0 when there is nothing
  /// to undo or a stroke is under way.
  int Undo();
  /// Strokes that can be undone (at most MaximumUndoSteps are kept).
  int GetNumberOfUndoSteps();
  /// Cells the current or last stroke changed (ClearLabels does not count as a stroke).
  vtkIdType GetNumberOfCellsChangedByStroke();
  /// Sets every cell's label to 0 as one undoable step (ignored while a stroke is under way).
  void ClearLabels();

  ///@{
  /// Strokes kept for Undo(); 0 keeps none (when a vtkSimilaritySession keeps the history:
  /// hand it each stroke with GetLastStroke). Default 100, range [0, 100000].
  void SetMaximumUndoSteps(int steps);
  int GetMaximumUndoSteps();
  ///@}

  /// The cells the last finished stroke changed (in increasing order) and the label each had
  /// before it (either argument may be null).
  void GetLastStroke(vtkIdList* cells, vtkDoubleArray* before);

  ///@{
  /// Rendering (VTK's representation API).
  void BuildRepresentation() override;
  void GetActors(vtkPropCollection* props) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  ///@}

protected:
  vtkLabelBrushRepresentation();
  ~vtkLabelBrushRepresentation() override;

  char* LabelArrayName = nullptr;
  double BrushRadius = -1.0;
  double BrushRadiusFraction = 0.03;
  int Reach = Geodesic;
  int PaintLabel = 1;

private:
  vtkLabelBrushRepresentation(const vtkLabelBrushRepresentation&) = delete;
  void operator=(const vtkLabelBrushRepresentation&) = delete;

  /// Paints one dab at the surface under display position (x, y); false when it misses.
  bool Dab(double x, double y);
  void UpdateCursorColour();

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
