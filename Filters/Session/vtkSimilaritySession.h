// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkSimilaritySession
 * @brief   The interactive self-similarity workflow as one object: labels with undo, queries,
 * committed relation sets, segments, curve suggestions with accept and reject, export.
 *
 * Graus, Jacobson, Gingold, "Interacting with Self-Similarity" (CAD 2021), §3 (scenarios A and
 * B), §4 and §6.2; Documentation/Algorithms.md §5, §6 and §7.7. The studio, the `selfsim`
 * command line and Python scripts drive the same object, so the workflow means the same
 * everywhere:
 *
 * - **Labels** live in the mesh's cell array `Label` (0 none, 1 similar, 2 dissimilar), which
 *   the session creates when missing. Every change made through the session (Label,
 *   ClearLabels, Accept, Reject) and every change handed to it (AdoptLabelChange, e.g. a brush
 *   stroke) is one step of one undo history.
 * - **Query** updates the similarity map (GetMap, with its model GetModel) on the labels;
 *   **Commit** remembers its relation set and clears the labels for the next one (scenario B);
 *   SaveModel and LoadModel read and write the model file, labels included.
 * - **Segment** cuts the current map (GetSegmentation).
 * - **Suggest** places the curve (SetCurve) elsewhere (GetPropagation), on the map when there
 *   is one (its perturbed signature at the chosen scale), avoiding labeled faces. **Accept** and
 *   **Reject** label a suggestion's faces similar or dissimilar and the source curve's faces
 *   similar (the source is what the suggestions are compared with), as one undoable step, so
 *   the next query and the next suggestions learn from them.
 * - **Export** writes the labeled map, the segments and the accepted curves next to a base
 *   path.
 *
 * The session only connects filters and sets their inputs; their parameters are set on the
 * filters themselves (GetMap()->SetMethodToPaper(), GetPropagation()->SetNumberOfSeeds(...)).
 * Nothing is computed until a method asks for it.
 *
 * @warning The mesh must carry a multi-scale signature (vtkSmoothShapeDiameterSignature,
 * vtkHeatKernelSignature, vtkWaveKernelSignature) for Query, and is modified in place (its
 * `Label` array): give the session a copy to keep the original.
 *
 * @sa vtkSimilarityMap vtkSimilarityModel vtkMinCutSegmentation vtkCurvePropagation
 * vtkLabelBrushWidget
 */
#ifndef vtkSimilaritySession_h
#define vtkSimilaritySession_h

#include "SelfSimSessionModule.h"

#include <vtkObject.h>

#include <memory>

class vtkCurvePropagation;
class vtkDataArray;
class vtkIdList;
class vtkMinCutSegmentation;
class vtkPolyData;
class vtkSimilarityMap;
class vtkSimilarityModel;
class vtkStringArray;

class SELFSIMSESSION_EXPORT vtkSimilaritySession : public vtkObject
{
public:
  static vtkSimilaritySession* New();
  vtkTypeMacro(vtkSimilaritySession, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The mesh worked on, with its signature; its `Label` cell array is the labels. Setting a
  /// mesh forgets the undo history, the map, the segments and the suggestions (not the model).
  void SetMesh(vtkPolyData* mesh);
  vtkPolyData* GetMesh();
  ///@}

  ///@{
  /// The signature array queried and compared along curves (it overrides the propagation's
  /// own SignatureArrayName). Default none: the first multi-scale point array.
  void SetSignatureArrayName(const char* name);
  const char* GetSignatureArrayName();
  ///@}

  ///@{
  /// The filters of the workflow, for their parameters.
  vtkSimilarityMap* GetMap();
  vtkSimilarityModel* GetModel();
  vtkMinCutSegmentation* GetSegmentation();
  vtkCurvePropagation* GetPropagation();
  ///@}

  // --- Labels -----------------------------------------------------------------------------

  /// Sets cells to label (0 none, 1 similar, 2 dissimilar) as one undoable step; returns the
  /// number of cells that changed, −1 (with an error) for a bad label or cell.
  int Label(vtkIdList* cells, int label);
  /// Sets every label to 0 as one undoable step; returns the number of cells that changed.
  int ClearLabels();
  /**
   * Records a change already made to the labels (e.g. a brush stroke: the cells it changed and
   * their labels before it, vtkLabelBrushRepresentation::GetLastStroke) as one undoable step.
   */
  void AdoptLabelChange(vtkIdList* cells, vtkDataArray* before);
  /// Undoes the last step (exactly the labels before it; an Accept or Reject also gets its
  /// decision back while its suggestions are current). Returns 1, or 0 when there is nothing to
  /// undo.
  int Undo();
  int GetNumberOfUndoSteps();
  /// Cells with the given label.
  vtkIdType GetNumberOfLabeledCells(int label);

  // --- The similarity map -----------------------------------------------------------------

  /**
   * Updates the map on the current labels. Returns 1 with a map, 0 without one: no similar
   * label yet (no error), or the map failed (its error was reported).
   */
  int Query();
  /// The map of the last successful Query (null before one, or after the labels changed).
  vtkPolyData* GetSimilarityMap();
  /// Vertices the current map classifies similar (0 without a map).
  vtkIdType GetNumberOfSimilarPoints();
  /// Commits the current map's relation set and clears the labels (and the undo history) for
  /// the next one. Returns 1, or 0 (with an error) without a current map.
  int Commit();
  ///@{
  /// Commit keeps the labels instead of clearing them (later suggestions then still avoid the
  /// committed places; the undo history is cleared either way). Default off.
  vtkSetMacro(KeepLabelsOnCommit, vtkTypeBool);
  vtkGetMacro(KeepLabelsOnCommit, vtkTypeBool);
  vtkBooleanMacro(KeepLabelsOnCommit, vtkTypeBool);
  ///@}
  int GetNumberOfCommittedSets();
  /// Writes the model: the committed sets and the labels of the last map queried (also after a
  /// Commit). Needs a query first.
  int SaveModel(const char* fileName);
  /// Reads a model saved for this mesh: its labels become the `Label` array (one undoable step)
  /// and its committed sets replace the current ones. Nothing changes on error.
  int LoadModel(const char* fileName);

  // --- Segments ---------------------------------------------------------------------------

  /// Segments the current map. Returns 1 with segments, 0 (with an error) otherwise.
  int Segment();
  /// The segments of the last successful Segment (null before one, or after the map changed).
  vtkPolyData* GetSegments();
  int GetNumberOfSegments();

  // --- Curve suggestions ------------------------------------------------------------------

  /// The source curve (a polyline on or near the surface, or a curve file's polydata).
  void SetCurve(vtkPolyData* curve);
  vtkPolyData* GetCurve();
  /**
   * Places the curve elsewhere: GetPropagation()'s NumberOfSuggestions suggestions on the
   * current map (or on the mesh's signature without one), avoiding labeled faces. Forgets
   * earlier decisions. Returns the number of suggestions, −1 (with an error) on failure.
   */
  int Suggest();
  int GetNumberOfSuggestions();
  /// The suggestions of the last Suggest (one polyline each, best first), and the source curve
  /// on the surface.
  vtkPolyData* GetSuggestions();
  vtkPolyData* GetSourceCurve();
  enum Decision
  {
    Undecided = 0,
    Accepted = 1,
    Rejected = 2
  };
  /// The decision on suggestion i (Undecided for a bad index).
  int GetDecision(int i);
  /// Labels suggestion i's faces similar (Accept) or dissimilar (Reject), and the source curve's
  /// faces similar, as one undoable step. Returns 1, or 0 (with an error) for a bad index.
  int Accept(int i);
  int Reject(int i);
  /// The accepted suggestions, in rank order, into out (with their arrays). Returns 1, or 0 when
  /// none.
  int GetAcceptedCurves(vtkPolyData* out);

  // --- Export -----------------------------------------------------------------------------

  /**
   * Writes `<base>_labelled.vtp` (the current map, or the labeled mesh without one),
   * `<base>_segments.vtp` (with segments) and `<base>_accepted_curves.json` (with accepted
   * suggestions); written (optional) receives the paths. Returns the number of files written,
   * −1 (with an error) when a write fails.
   */
  int Export(const char* base, vtkStringArray* written = nullptr);

protected:
  vtkSimilaritySession();
  ~vtkSimilaritySession() override;

  vtkTypeBool KeepLabelsOnCommit = 0;

private:
  vtkSimilaritySession(const vtkSimilaritySession&) = delete;
  void operator=(const vtkSimilaritySession&) = delete;

  int Decide(int i, int decision);
  vtkDataArray* Labels(bool create);
  /// After a change of the labels: the map and what follows it are no longer current.
  void LabelsChanged();

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
