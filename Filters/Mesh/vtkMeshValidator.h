// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMeshValidator
 * @brief   Checks a triangle mesh and repairs what can be repaired without guessing.
 *
 * vtkMeshValidator counts, for the polygons and triangle strips of its input (polygons are
 * triangulated, strips expanded, vertices and lines ignored with a warning): vertices, faces,
 * edges, connected components (through shared vertices), boundary loops and edges, non-manifold
 * edges (more than two faces), non-manifold vertices (faces around the vertex form more than
 * one fan), degenerate faces (area below DegenerateAreaTolerance times the squared
 * bounding-box diagonal), duplicate vertices (identical coordinates) and near duplicates
 * (within DuplicateTolerance times the diagonal), unreferenced points, edges whose two faces
 * disagree on orientation, non-orientable patches, the Euler characteristic and the genus.
 *
 * With no repair option on, the output is the input, unchanged, plus the report in field data.
 * With any repair option on, the output is a triangle mesh: duplicates merged onto the lowest
 * point id of each cluster (faces that collapse are removed), degenerate faces removed,
 * only the largest connected component kept (KeepLargestComponent: the one with the most faces,
 * e.g. the bone of a CT isosurface without its specks), unreferenced points removed, orientation
 * made consistent per edge-connected patch and outward for closed patches, in that order. Point and
 * cell data follow their points and cells (a triangle of a split polygon or strip takes that cell's
 * data). The report always describes the input.
 *
 * Output arrays (field data, one tuple each; the counts are vtkIdTypeArray):
 * - `NumberOfVertices`, `NumberOfFaces` (triangles after triangulation), `NumberOfEdges`,
 *   `NumberOfComponents`, `NumberOfBoundaryLoops`, `NumberOfBoundaryEdges`,
 *   `NumberOfNonManifoldEdges`, `NumberOfNonManifoldVertices`, `NumberOfDegenerateFaces`,
 *   `NumberOfDuplicateVertices`, `NumberOfNearDuplicateVertices`,
 *   `NumberOfUnreferencedVertices`, `NumberOfInconsistentEdges`,
 *   `NumberOfNonOrientablePatches`, `EulerCharacteristic`, `Genus` (−1 when undefined).
 * - `OrientationConsistent`, `OutwardOriented` (vtkIntArray, 0 or 1).
 * - `BoundingBoxDiagonal` (vtkDoubleArray, mesh units).
 * - `ValidationReport` (vtkStringArray): the human-readable report.
 * - After a repair: `NumberOfMergedVertices`, `NumberOfRemovedVertices`,
 *   `NumberOfRemovedFaces`, `NumberOfFlippedFaces`, `NumberOfRemovedComponents`
 *   (vtkIdTypeArray).
 * - With PassInputIds: point array `InputPointIds` and cell array `InputCellIds`
 *   (vtkIdTypeArray, 1 component) mapping the output back to the input.
 *
 * Error codes (GetErrorCode() after Update(), output empty): EmptyInputError,
 * NoPolygonsError, NonFiniteCoordinatesError, RepeatedPointIdsError, InvalidPointIdsError,
 * TooLargeError (more than 100 million points or 200 million triangles: the kernels' 32-bit
 * indices).
 *
 * @warning Polygon cells that repeat a point id are an error unless RemoveDegenerateFaces is
 * on, which drops them. Non-finite coordinates are always an error.
 *
 * @sa vtkMeshReader vtkCleanPolyData vtkPolyDataNormals vtkFeatureEdges
 */
#ifndef vtkMeshValidator_h
#define vtkMeshValidator_h

#include "SelfSimMeshModule.h"

#include <vtkErrorCode.h>
#include <vtkPolyDataAlgorithm.h>

#include <string>

class SELFSIMMESH_EXPORT vtkMeshValidator : public vtkPolyDataAlgorithm
{
public:
  static vtkMeshValidator* New();
  vtkTypeMacro(vtkMeshValidator, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Error codes reported through GetErrorCode() (shared by every SelfSim mesh filter).
  enum InputErrorCodes
  {
    EmptyInputError = vtkErrorCode::UserError + 1,
    NoPolygonsError,
    NonFiniteCoordinatesError,
    RepeatedPointIdsError,
    InvalidPointIdsError,
    TooLargeError
  };

  ///@{
  /**
   * Area below which a face counts as degenerate, relative to the squared bounding-box
   * diagonal. Default 1e-12, range [0, 1].
   */
  vtkSetClampMacro(DegenerateAreaTolerance, double, 0.0, 1.0);
  vtkGetMacro(DegenerateAreaTolerance, double);
  ///@}

  ///@{
  /**
   * Distance below which two points count as near duplicates (and are merged by
   * MergeDuplicatePoints), relative to the bounding-box diagonal. 0 means identical
   * coordinates only. Default 1e-6, range [0, 1].
   */
  vtkSetClampMacro(DuplicateTolerance, double, 0.0, 1.0);
  vtkGetMacro(DuplicateTolerance, double);
  ///@}

  ///@{
  /// Repair: remove points used by no face. Default off.
  vtkSetMacro(RemoveUnreferencedPoints, vtkTypeBool);
  vtkGetMacro(RemoveUnreferencedPoints, vtkTypeBool);
  vtkBooleanMacro(RemoveUnreferencedPoints, vtkTypeBool);
  ///@}

  ///@{
  /// Repair: merge points within DuplicateTolerance. Default off.
  vtkSetMacro(MergeDuplicatePoints, vtkTypeBool);
  vtkGetMacro(MergeDuplicatePoints, vtkTypeBool);
  vtkBooleanMacro(MergeDuplicatePoints, vtkTypeBool);
  ///@}

  ///@{
  /// Repair: remove degenerate faces and polygons that repeat a point id. Default off.
  vtkSetMacro(RemoveDegenerateFaces, vtkTypeBool);
  vtkGetMacro(RemoveDegenerateFaces, vtkTypeBool);
  vtkBooleanMacro(RemoveDegenerateFaces, vtkTypeBool);
  ///@}

  ///@{
  /// Repair: make orientation consistent per patch, and outward on closed patches. Default off.
  vtkSetMacro(MakeOrientationConsistent, vtkTypeBool);
  vtkGetMacro(MakeOrientationConsistent, vtkTypeBool);
  vtkBooleanMacro(MakeOrientationConsistent, vtkTypeBool);
  ///@}

  ///@{
  /// Repair: keep only the connected component with the most faces (components through shared
  /// vertices; the first on a tie). Default off, and not part of SetRepair(): it drops parts.
  vtkSetMacro(KeepLargestComponent, vtkTypeBool);
  vtkGetMacro(KeepLargestComponent, vtkTypeBool);
  vtkBooleanMacro(KeepLargestComponent, vtkTypeBool);
  ///@}

  /// Turns the four cleaning repairs (not KeepLargestComponent) on or off at once.
  void SetRepair(bool repair);

  ///@{
  /// Add `InputPointIds` and `InputCellIds` to the output. Default off.
  vtkSetMacro(PassInputIds, vtkTypeBool);
  vtkGetMacro(PassInputIds, vtkTypeBool);
  vtkBooleanMacro(PassInputIds, vtkTypeBool);
  ///@}

  /// The human-readable report of the last update (empty before the first or after an error).
  const char* GetReportText() const { return this->ReportText.c_str(); }

protected:
  vtkMeshValidator();
  ~vtkMeshValidator() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool AnyRepair() const;

  double DegenerateAreaTolerance = 1e-12;
  double DuplicateTolerance = 1e-6;
  vtkTypeBool RemoveUnreferencedPoints = false;
  vtkTypeBool MergeDuplicatePoints = false;
  vtkTypeBool RemoveDegenerateFaces = false;
  vtkTypeBool MakeOrientationConsistent = false;
  vtkTypeBool KeepLargestComponent = false;
  vtkTypeBool PassInputIds = false;
  std::string ReportText;

private:
  vtkMeshValidator(const vtkMeshValidator&) = delete;
  void operator=(const vtkMeshValidator&) = delete;
};

#endif
