// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim-studio: a thin view of vtkSimilaritySession (Documentation/Algorithms.md §5–§7): the
// mesh, a status line, a Figure-4 chart and a help overlay in a plain VTK render window. The
// workflow (labels with undo, queries, commits, segments, suggestions, export) is the
// session's; the studio only turns keys and strokes into session calls and draws the results.
// Files by concern: selfsimStudio.cxx (scene, colours, status, run), selfsimStudioChart.cxx
// (the chart), selfsimStudioKeys.cxx (keys and the actions they start), selfsimStudioCache.cxx
// (the signature, computed with progress or read from its cache), selfsimStudioFans.cxx (the fan
// mode: pick, fan similarity, paint / push / smooth every similar place),
// selfsimStudioSemantic.cxx (the semantic mode: pick a label, a point or an isoline, see the
// weight, smooth / add noise / extrude), selfsimStudioMain.cxx (options).
#ifndef selfsimStudio_h
#define selfsimStudio_h

#include "vtkFanSimilarityMap.h"
#include "vtkFanSpokes.h"
#include "vtkGeodesicFans.h"
#include "vtkLabelBrushWidget.h"
#include "vtkSimilarityDeform.h"
#include "vtkSimilarityFilter.h"
#include "vtkSemanticSignature.h"
#include "vtkSemanticWeight.h"
#include "vtkSimilaritySession.h"
#include "vtkSurfaceCurveWidget.h"
#include "vtkWeightedEdit.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkChartXY.h>
#include <vtkColorTransferFunction.h>
#include <vtkContextActor.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <string>
#include <vector>

namespace selfsim
{
namespace studio
{
struct Options
{
  std::string Mesh, Signature = "ssds", Model, Template, Play, Screenshot, Save, OutputDirectory,
                    SemanticLabels;
  int Width = 1000, Height = 750, Suggestions = 4, Scales = 0;
  bool NoCache = false;
};

class Studio
{
public:
  explicit Studio(const Options& options)
    : Opts(options)
  {
  }

  int Run();

private:
  // selfsimStudioCache.cxx
  bool LoadMesh();
  // selfsimStudio.cxx
  void BuildScene();
  void Recolour();
  void UpdateLabelsOverlay();
  void SetStatus(const std::string& extra = "");
  bool Screenshot(const std::string& path); // false (after saying why) if not written
  std::string Base() const;
  /// Where exports and screenshots go: --output-dir, else next to the mesh.
  std::string OutputBase() const;
  std::string ArrayName() const;
  void Render() { this->Window->Render(); }
  // selfsimStudioChart.cxx
  void UpdateChart();
  // selfsimStudioKeys.cxx
  void OnKey(const std::string& key);
  void OnStroke();
  void Segment();
  void Propose();
  void DrawSuggestions();
  void Decide(bool accept);
  void Transfer();
  void Export();
  // selfsimStudioFans.cxx
  void ToggleFanMode();
  /// Picks the vertex at display (x, y) and shows its map (hovering: only when the vertex or the
  /// edited mesh changed since the map shown; force: always); false when nothing is there.
  bool FanPick(int x, int y, bool force);
  void ShowFanSimilarity();
  void ShowEdited();
  /// A key in fan mode; true when the fan mode took it.
  bool OnFanKey(const std::string& key);
  /// The mouse in fan mode: a left press picks and starts a drag, moving with the button down
  /// previews a push along the normal, the release commits it; without a button, the live map.
  /// True when the fan mode took the event (a press beside the mesh turns the camera).
  bool OnFanMouse(unsigned long event, int x, int y);
  /// A push by dy pixels along the picked vertex's normal, previewed (not yet an edit).
  bool PreviewFanPush(int dy);
  /// The edit's output becomes the edited mesh (points and colours), one undo step shared by
  /// the fan and semantic modes; what is printed ("fan edit b").
  void CommitEdit(vtkPolyData* edited, const std::string& what);
  /// The copy that the fan and semantic modes edit, and the mouse observer both use.
  void EnsureEdited();
  /// Writes the edited copy to <output base>_edited.vtp (key e in the fan and semantic modes).
  void WriteEdited();
  /// The mesh at display (x, y): the picked cell's corner nearest to the hit, or −1.
  vtkIdType PickVertex(int x, int y);
  // selfsimStudioSemantic.cxx
  void ToggleSemanticMode();
  /// The descriptor of the edited mesh from its part labels (--semantic-labels, or the cell
  /// array SemanticLabel); false, with the reason on the status line, without labels.
  bool DescribeSemantics();
  /// The weight of the current pick, shown on the edited mesh; false when there is none.
  bool ShowSemanticWeight();
  bool OnSemanticKey(const std::string& key);
  bool OnSemanticMouse(unsigned long event, int x, int y);

  Options Opts;
  vtkNew<vtkPolyData> Mesh; // the signature and the session's Label array live here
  vtkNew<vtkSimilaritySession> Session;
  bool Segmented = false, CurveMode = false, Help = false, Cancelled = false;
  double LastUpdateMs = 0.0, LastStrokeMs = 0.0;
  int Screenshots = 0;
  int Picked = -1;

  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkRenderer> Renderer, ChartRenderer;
  vtkNew<vtkPolyDataMapper> MeshMapper, LabelMapper, SuggestionMapper, CopyMapper;
  vtkNew<vtkActor> MeshActor, LabelActor, SuggestionActor, CopyActor;
  vtkNew<vtkPolyData> LabelOverlay, SuggestionTubes;
  vtkNew<vtkTextActor> Status, HelpOverlay;
  vtkNew<vtkColorTransferFunction> ScoreColours;
  vtkNew<vtkLookupTable> SegmentColours, SimilarColours;
  bool ShowScores = false;
  vtkNew<vtkChartXY> Chart;
  vtkNew<vtkContextActor> ChartActor;
  vtkNew<vtkLabelBrushWidget> Brush;
  vtkNew<vtkSurfaceCurveWidget> CurveWidget;
  vtkNew<vtkCallbackCommand> StrokeDone, KeyPressed, Progress;

  // The fan mode: the edited copy of the mesh, its fans and similarity, the edits' undo stack.
  bool FanMode = false;
  vtkIdType FanVertex = -1;
  vtkSmartPointer<vtkPolyData> Edited;
  vtkNew<vtkGeodesicFans> Fans;
  vtkNew<vtkFanSimilarityMap> FanMap;
  std::vector<vtkSmartPointer<vtkPolyData>> FanUndo;
  vtkNew<vtkLookupTable> FanColours;
  // The picked fan's spokes on the surface, the drag along the normal, the live map on hover.
  vtkNew<vtkFanSpokes> Spokes;
  vtkNew<vtkPolyDataMapper> SpokeMapper;
  vtkNew<vtkActor> SpokeActor;
  vtkNew<vtkSimilarityDeform> FanPush;
  bool FanDragging = false, FanDragMoved = false, FanLive = false;
  int FanDragY = 0;
  /// The edited mesh's modification time when the shown map was computed.
  vtkMTimeType FanShownTime = 0;
  /// One smoothing filter, so that its traced surface stays cached between uses.
  vtkNew<vtkSimilarityFilter> FanSmooth;
  vtkNew<vtkCallbackCommand> EditClick; // the mouse in the fan and semantic modes

  // The semantic mode (Algorithms.md §11.7): the descriptor of the edited mesh (computed once,
  // carried through the edits), the pick (a label, a point, a point and an isoline), its weight.
  bool SemanticMode = false, SemanticIsolineNext = false, SemanticPointPicked = false;
  std::vector<std::string> SemanticLabelNames;
  vtkNew<vtkSemanticSignature> SemanticDescriptor;
  vtkNew<vtkSemanticWeight> SemanticWeight;
  vtkNew<vtkWeightedEdit> SemanticEdit;
  vtkNew<vtkLookupTable> SemanticColours;
};
} // namespace studio
} // namespace selfsim

#endif
