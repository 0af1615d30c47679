// SPDX-License-Identifier: GPL-3.0-or-later
// The interactor widgets: recorded event streams (vtkInteractorEventRecorder) replayed on a
// render window, asserting which faces got which labels and which points the curve has; an
// image baseline of both widgets on the jack. Needs a display (scripts/test.sh: xvfb-run).
#include "selfsimRegressionImage.h"
#include "selfsimTestMeshes.h"
#include "vtkCurvePropagation.h"
#include "vtkLabelBrushRepresentation.h"
#include "vtkLabelBrushWidget.h"
#include "vtkSurfaceCurveRepresentation.h"
#include "vtkSurfaceCurveWidget.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkInteractorEventRecorder.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

/// Rendering needs an X display (Debian's VTK is X-only): scripts/test.sh runs under xvfb-run.
#define SELFSIM_REQUIRE_DISPLAY()                                                                  \
  if (!std::getenv("DISPLAY"))                                                                     \
  {                                                                                                \
    GTEST_SKIP() << "needs an X display (run under xvfb-run)";                                     \
  }

namespace
{
/// A window looking down −z (parallel projection) at mesh, with an interactor.
struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;

  explicit Scene(vtkPolyData* mesh, int size = 400)
  {
    this->Mapper->SetInputData(mesh);
    this->Actor->SetMapper(this->Mapper);
    this->Renderer->AddActor(this->Actor);
    this->Renderer->SetBackground(1.0, 1.0, 1.0);
    this->Window->AddRenderer(this->Renderer);
    this->Window->SetSize(size, size);
    this->Window->SetMultiSamples(0);
    this->Interactor->SetRenderWindow(this->Window);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetPosition(0.0, 0.0, 10.0);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetParallelScale(1.2);
    this->Renderer->ResetCameraClippingRange();
    this->Interactor->Initialize();
    this->Window->Render();
  }

  /// Display coordinates of a world point.
  void ToDisplay(double x, double y, double z, int display[2])
  {
    this->Renderer->SetWorldPoint(x, y, z, 1.0);
    this->Renderer->WorldToDisplay();
    double d[3];
    this->Renderer->GetDisplayPoint(d);
    display[0] = static_cast<int>(std::lround(d[0]));
    display[1] = static_cast<int>(std::lround(d[1]));
  }

  /// Replays a recorded stream (StreamVersion 1.1: event x y modifiers keycode repeat keysym).
  void Play(const std::string& events)
  {
    vtkNew<vtkInteractorEventRecorder> recorder;
    recorder->SetInteractor(this->Interactor);
    recorder->ReadFromInputStringOn();
    const std::string stream = "# StreamVersion 1.1\n" + events;
    recorder->SetInputString(stream.c_str());
    recorder->Play();
    recorder->Off();
  }
};

/// One line of a recorded stream.
std::string Event(const std::string& name, const int at[2], int modifiers = 0)
{
  return name + " " + std::to_string(at[0]) + " " + std::to_string(at[1]) + " " +
    std::to_string(modifiers) + " 0 0 0\n";
}

std::string Key(const std::string& keySym, int keyCode, const int at[2])
{
  return "KeyPressEvent " + std::to_string(at[0]) + " " + std::to_string(at[1]) + " 0 " +
    std::to_string(keyCode) + " 1 " + keySym + "\n" + "KeyReleaseEvent " + std::to_string(at[0]) +
    " " + std::to_string(at[1]) + " 0 " + std::to_string(keyCode) + " 1 " + keySym + "\n";
}

/// A drag along the segment (x0, y0) → (x1, y1) in world units (z = 0) in the given steps.
std::string Drag(Scene& scene, double x0, double y0, double x1, double y1, int steps, int modifiers,
  const std::string& button = "Left")
{
  std::string events;
  int at[2];
  scene.ToDisplay(x0, y0, 0.0, at);
  events += Event("MouseMoveEvent", at, modifiers);
  events += Event(button + "ButtonPressEvent", at, modifiers);
  for (int k = 1; k <= steps; ++k)
  {
    const double t = static_cast<double>(k) / steps;
    scene.ToDisplay(x0 + t * (x1 - x0), y0 + t * (y1 - y0), 0.0, at);
    events += Event("MouseMoveEvent", at, modifiers);
  }
  events += Event(button + "ButtonReleaseEvent", at, modifiers);
  return events;
}

Eigen::Vector3d Centroid(vtkPolyData* mesh, vtkIdType cell)
{
  vtkNew<vtkIdList> ids;
  mesh->GetCellPoints(cell, ids);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (vtkIdType id : *ids)
  {
    double x[3];
    mesh->GetPoint(id, x);
    sum += Eigen::Vector3d(x[0], x[1], x[2]);
  }
  return sum / static_cast<double>(ids->GetNumberOfIds());
}

double SegmentDistance(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double t = std::min(1.0, std::max(0.0, (x - a).dot(ab) / ab.squaredNorm()));
  return (x - (a + t * ab)).norm();
}

/// Counts the events a widget invokes.
struct EventCounter
{
  std::map<unsigned long, int> Counts;
  vtkNew<vtkCallbackCommand> Command;
  EventCounter()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long event, void* self, void*)
      { ++static_cast<EventCounter*>(self)->Counts[event]; });
  }
  void Watch(vtkObject* object)
  {
    for (unsigned long event : { vtkCommand::StartInteractionEvent, vtkCommand::InteractionEvent,
           vtkCommand::EndInteractionEvent })
    {
      object->AddObserver(event, this->Command);
    }
  }
};
} // namespace

// Strokes on a plane (radius 0.1, Euclidean reach): similar along a left drag, dissimilar with
// Shift and with the right button, erased with Control; every cell whose centroid is within
// the dabs' cover of the stroke is labeled and none farther than the radius; `u` undoes one
// stroke at a time back to all zeros; a press off the mesh paints nothing.
TEST(LabelBrush, StrokesEraseAndUndo)
{
  SELFSIM_REQUIRE_DISPLAY();
  vtkSmartPointer<vtkPolyData> grid =
    selfsim::test::ToPolyData(selfsim::test::TriangularGrid(2.0, 0.04));
  Scene scene(grid);
  vtkNew<vtkLabelBrushWidget> brush;
  brush->SetInteractor(scene.Interactor);
  brush->CreateDefaultRepresentation();
  vtkLabelBrushRepresentation* rep = brush->GetLabelBrushRepresentation();
  rep->SetMesh(grid);
  rep->SetBrushRadius(0.1);
  rep->SetReachToEuclidean();
  brush->On();
  EventCounter counter;
  counter.Watch(brush);

  scene.Play(Drag(scene, -0.5, 0.3, 0.5, 0.3, 10, 0));
  vtkDataArray* labels = grid->GetCellData()->GetArray("Label");
  ASSERT_NE(labels, nullptr);
  EXPECT_EQ(counter.Counts[vtkCommand::StartInteractionEvent], 1);
  EXPECT_EQ(counter.Counts[vtkCommand::EndInteractionEvent], 1);
  EXPECT_GE(counter.Counts[vtkCommand::InteractionEvent], 10);
  // Dabs are at most half a radius apart: the capsule of radius √(r² − (r/4)²) is covered.
  const double covered = std::sqrt(0.1 * 0.1 - 0.025 * 0.025) - 0.005;
  // Cells near the stroke at height y have the label; with exclusive, no cell farther than the
  // radius has it.
  auto check = [&](double y, int label, bool exclusive)
  {
    const Eigen::Vector3d a(-0.5, y, 0.0), b(0.5, y, 0.0);
    int inside = 0;
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
    {
      const double d = SegmentDistance(Centroid(grid, c), a, b);
      if (d < covered)
      {
        EXPECT_EQ(labels->GetComponent(c, 0), label) << c;
        ++inside;
      }
      else if (exclusive && d > 0.1 + 0.005)
      {
        EXPECT_NE(labels->GetComponent(c, 0), label) << c;
      }
    }
    EXPECT_GT(inside, 100);
  };
  check(0.3, 1, true);
  EXPECT_EQ(rep->GetNumberOfUndoSteps(), 1);

  scene.Play(Drag(scene, -0.5, -0.3, 0.5, -0.3, 10, 1)); // Shift: dissimilar
  check(-0.3, 2, true);
  check(0.3, 1, true);
  scene.Play(Drag(scene, -0.5, 0.0, 0.5, 0.0, 10, 0, "Right")); // right button: dissimilar
  check(0.0, 2, false);
  check(-0.3, 2, false);
  scene.Play(Drag(scene, -0.5, 0.3, 0.5, 0.3, 10, 2)); // Control: erase
  check(0.3, 0, false);
  EXPECT_EQ(rep->GetNumberOfUndoSteps(), 4);
  vtkNew<vtkIdList> erased;
  rep->GetLastStroke(erased, nullptr);
  const vtkIdType erasedCount = rep->GetNumberOfCellsChangedByStroke();
  EXPECT_EQ(erased->GetNumberOfIds(), erasedCount);
  EXPECT_GT(erasedCount, 100);

  // A press off the mesh (beyond its corner) paints nothing and starts no stroke.
  int outside[2];
  scene.ToDisplay(1.15, 1.15, 0.0, outside);
  const int starts = counter.Counts[vtkCommand::StartInteractionEvent];
  scene.Play(Event("LeftButtonPressEvent", outside) + Event("LeftButtonReleaseEvent", outside));
  EXPECT_EQ(counter.Counts[vtkCommand::StartInteractionEvent], starts);
  EXPECT_EQ(rep->GetNumberOfUndoSteps(), 4);

  // Undo: the erase first (the similar stroke is back), then everything.
  int centre[2];
  scene.ToDisplay(0.0, 0.0, 0.0, centre);
  scene.Play(Key("u", 'u', centre));
  check(0.3, 1, true);
  scene.Play(Key("u", 'u', centre) + Key("u", 'u', centre) + Key("u", 'u', centre));
  EXPECT_EQ(rep->GetNumberOfUndoSteps(), 0);
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    ASSERT_EQ(labels->GetComponent(c, 0), 0.0) << c;
  }
  EXPECT_FALSE(rep->Undo());
  // Clearing is an undoable step but not a stroke: the last stroke stays what it was.
  labels->SetComponent(0, 0, 1.0);
  rep->ClearLabels();
  EXPECT_EQ(labels->GetComponent(0, 0), 0.0);
  EXPECT_EQ(rep->GetNumberOfUndoSteps(), 1);
  EXPECT_EQ(rep->GetNumberOfCellsChangedByStroke(), erasedCount);
  vtkNew<vtkIdList> last;
  rep->GetLastStroke(last, nullptr);
  EXPECT_EQ(last->GetNumberOfIds(), erasedCount);
  brush->Off();
}

// A triangle mesh is picked by an Embree ray, a mesh with other cells (here the same triangles
// stored as strips) by a cell locator: the same stroke labels the same cells either way, up to
// cells whose centroids lie at the brush's rim (the two picks differ by float rounding).
TEST(LabelBrush, RayAndLocatorPicksAgree)
{
  SELFSIM_REQUIRE_DISPLAY();
  vtkSmartPointer<vtkPolyData> triangles =
    selfsim::test::ToPolyData(selfsim::test::TriangularGrid(2.0, 0.04));
  vtkNew<vtkPolyData> strips;
  strips->SetPoints(triangles->GetPoints());
  vtkNew<vtkCellArray> stripCells;
  for (vtkIdType c = 0; c < triangles->GetNumberOfCells(); ++c)
  {
    vtkNew<vtkIdList> ids;
    triangles->GetCellPoints(c, ids);
    stripCells->InsertNextCell(ids);
  }
  strips->SetStrips(stripCells);
  ASSERT_EQ(strips->GetNumberOfCells(), triangles->GetNumberOfCells());

  std::vector<double> painted[2];
  vtkPolyData* meshes[2] = { triangles, strips };
  for (int m = 0; m < 2; ++m)
  {
    Scene scene(meshes[m]);
    vtkNew<vtkLabelBrushWidget> brush;
    brush->SetInteractor(scene.Interactor);
    brush->CreateDefaultRepresentation();
    vtkLabelBrushRepresentation* rep = brush->GetLabelBrushRepresentation();
    rep->SetMesh(meshes[m]);
    rep->SetBrushRadius(0.1);
    rep->SetReachToEuclidean();
    brush->On();
    scene.Play(Drag(scene, -0.6, -0.4, 0.5, 0.45, 12, 0));
    vtkDataArray* labels = meshes[m]->GetCellData()->GetArray("Label");
    ASSERT_NE(labels, nullptr);
    for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
    {
      painted[m].push_back(labels->GetComponent(c, 0));
    }
    brush->Off();
  }
  int labeled = 0, different = 0;
  for (size_t c = 0; c < painted[0].size(); ++c)
  {
    labeled += painted[0][c] == 1.0;
    different += painted[0][c] != painted[1][c];
  }
  EXPECT_GT(labeled, 300);
  EXPECT_LE(different, labeled / 100);
}

// Two sheets side by side with a gap narrower than the brush: a dab by the gap reaches the
// other sheet with Euclidean reach and not with the default geodesic reach.
TEST(LabelBrush, GeodesicReachStaysOnItsSheet)
{
  SELFSIM_REQUIRE_DISPLAY();
  selfsim::TriangleMesh left = selfsim::test::TriangularGrid(1.0, 0.04);
  selfsim::TriangleMesh both;
  both.Vertices.resize(2 * left.Vertices.rows(), 3);
  both.Vertices << left.Vertices, left.Vertices;
  const double shift = 0.5 + 0.02; // sheets at x ∈ [−1.02, −0.02] and [0.02, 1.02], about
  both.Vertices.topRows(left.Vertices.rows()).col(0).array() -= shift;
  both.Vertices.bottomRows(left.Vertices.rows()).col(0).array() += shift;
  both.Faces.resize(2 * left.Faces.rows(), 3);
  both.Faces << left.Faces, left.Faces.array() + static_cast<int>(left.Vertices.rows());
  const vtkIdType firstRight = left.Faces.rows();
  for (const int reach :
    { vtkLabelBrushRepresentation::Geodesic, vtkLabelBrushRepresentation::Euclidean })
  {
    vtkSmartPointer<vtkPolyData> sheets = selfsim::test::ToPolyData(both);
    Scene scene(sheets);
    vtkNew<vtkLabelBrushWidget> brush;
    brush->SetInteractor(scene.Interactor);
    brush->CreateDefaultRepresentation();
    brush->GetLabelBrushRepresentation()->SetMesh(sheets);
    brush->GetLabelBrushRepresentation()->SetBrushRadius(0.15);
    brush->GetLabelBrushRepresentation()->SetReach(reach);
    brush->On();
    int at[2];
    scene.ToDisplay(-0.08, 0.0, 0.0, at);
    scene.Play(Event("MouseMoveEvent", at) + Event("LeftButtonPressEvent", at) +
      Event("LeftButtonReleaseEvent", at));
    vtkDataArray* labels = sheets->GetCellData()->GetArray("Label");
    ASSERT_NE(labels, nullptr);
    int onLeft = 0, onRight = 0;
    for (vtkIdType c = 0; c < sheets->GetNumberOfCells(); ++c)
    {
      (c < firstRight ? onLeft : onRight) += labels->GetComponent(c, 0) == 1.0;
    }
    EXPECT_GT(onLeft, 10);
    if (reach == vtkLabelBrushRepresentation::Geodesic)
    {
      EXPECT_EQ(onRight, 0);
    }
    else
    {
      EXPECT_GT(onRight, 0);
    }
    brush->Off();
  }
}

// Free hand: a drag leaves one point per move, each on the surface under its event (1e-6), in
// a face of the mesh with barycentric weights summing to 1; `c` closes it, BackSpace removes
// the last point. Points mode: clicks add points, a drag moves one, Escape clears. The drawn
// curve is a source vtkCurvePropagation reads as it is.
TEST(SurfaceCurveWidget, FreeHandAndPoints)
{
  SELFSIM_REQUIRE_DISPLAY();
  vtkSmartPointer<vtkPolyData> grid =
    selfsim::test::ToPolyData(selfsim::test::TriangularGrid(2.0, 0.05));
  vtkNew<vtkDoubleArray> field;
  field->SetName("X");
  for (vtkIdType v = 0; v < grid->GetNumberOfPoints(); ++v)
  {
    double x[3];
    grid->GetPoint(v, x);
    field->InsertNextValue(x[0] + 0.3 * x[1] * x[1]);
  }
  grid->GetPointData()->AddArray(field);
  Scene scene(grid);
  vtkNew<vtkSurfaceCurveWidget> widget;
  widget->SetInteractor(scene.Interactor);
  widget->CreateDefaultRepresentation();
  vtkSurfaceCurveRepresentation* rep = widget->GetSurfaceCurveRepresentation();
  rep->SetMesh(grid);
  widget->On();
  EventCounter counter;
  counter.Watch(widget);

  scene.Play(Drag(scene, -0.4, -0.2, 0.4, 0.2, 20, 0));
  ASSERT_EQ(rep->GetNumberOfCurvePoints(), 21);
  EXPECT_EQ(counter.Counts[vtkCommand::EndInteractionEvent], 1);
  for (int i = 0; i < 21; ++i)
  {
    const double t = i / 20.0;
    double x[3], w[3];
    ASSERT_TRUE(rep->GetCurvePointPosition(i, x));
    ASSERT_TRUE(rep->GetCurvePointBarycentric(i, w));
    EXPECT_NEAR(x[2], 0.0, 1e-12);
    // Display positions are whole pixels: 2.4 world units over 400 pixels.
    EXPECT_NEAR(x[0], -0.4 + 0.8 * t, 0.004);
    EXPECT_NEAR(x[1], -0.2 + 0.4 * t, 0.004);
    EXPECT_NEAR(w[0] + w[1] + w[2], 1.0, 1e-12);
    EXPECT_GE(std::min({ w[0], w[1], w[2] }), 0.0);
    const vtkIdType cell = rep->GetCurvePointCell(i);
    ASSERT_GE(cell, 0);
    // The weights reproduce the position in the cell.
    vtkNew<vtkIdList> ids;
    grid->GetCellPoints(cell, ids);
    double y[3] = { 0.0, 0.0, 0.0 };
    for (int k = 0; k < 3; ++k)
    {
      double p[3];
      grid->GetPoint(ids->GetId(k), p);
      for (int d = 0; d < 3; ++d)
      {
        y[d] += w[k] * p[d];
      }
    }
    EXPECT_NEAR(y[0], x[0], 1e-6);
    EXPECT_NEAR(y[1], x[1], 1e-6);
  }
  int centre[2];
  scene.ToDisplay(0.0, 0.0, 0.0, centre);
  scene.Play(Key("c", 'c', centre));
  vtkNew<vtkPolyData> curve;
  rep->GetCurve(curve);
  ASSERT_EQ(curve->GetNumberOfLines(), 1);
  vtkNew<vtkIdList> line;
  curve->GetLines()->GetCellAtId(0, line);
  EXPECT_EQ(line->GetNumberOfIds(), 22);
  EXPECT_EQ(line->GetId(21), line->GetId(0));
  ASSERT_NE(curve->GetPointData()->GetArray("FaceId"), nullptr);
  ASSERT_NE(curve->GetPointData()->GetArray("Barycentric"), nullptr);

  // The drawn curve as a propagation source (its face ids used as they are).
  vtkNew<vtkCurvePropagation> propagation;
  propagation->SetInputData(grid);
  propagation->SetCurveData(curve);
  propagation->SetSignatureArrayName("X");
  propagation->SetNumberOfSuggestions(2);
  propagation->Update();
  EXPECT_EQ(propagation->GetErrorCode(), 0u);
  EXPECT_EQ(propagation->GetOutput(1)->GetNumberOfPoints(), 21);

  scene.Play(Key("BackSpace", 8, centre));
  EXPECT_EQ(rep->GetNumberOfCurvePoints(), 20);

  // Points mode: three clicks, then drag the middle point, then clear.
  rep->SetModeToPoints();
  scene.Play(Key("Escape", 27, centre));
  EXPECT_EQ(rep->GetNumberOfCurvePoints(), 0);
  std::string clicks;
  for (const double x : { -0.5, 0.0, 0.5 })
  {
    int at[2];
    scene.ToDisplay(x, 0.5, 0.0, at);
    clicks += Event("MouseMoveEvent", at) + Event("LeftButtonPressEvent", at) +
      Event("LeftButtonReleaseEvent", at);
  }
  scene.Play(clicks);
  ASSERT_EQ(rep->GetNumberOfCurvePoints(), 3);
  scene.Play(Drag(scene, 0.0, 0.5, 0.1, -0.5, 5, 0));
  ASSERT_EQ(rep->GetNumberOfCurvePoints(), 3);
  double moved[3];
  rep->GetCurvePointPosition(1, moved);
  EXPECT_NEAR(moved[0], 0.1, 0.004);
  EXPECT_NEAR(moved[1], -0.5, 0.004);
  rep->GetCurvePointPosition(2, moved);
  EXPECT_NEAR(moved[0], 0.5, 0.004);
  scene.Play(Key("Escape", 27, centre));
  EXPECT_EQ(rep->GetNumberOfCurvePoints(), 0);
  widget->Off();
}

// Both widgets on the jack, labels coloured (grey, green, red), the brush cursor and a drawn
// curve: compared with Testing/Data/Baseline/widgets_jack.png (SELFSIM_UPDATE_BASELINES=1
// writes it).
TEST(Widgets, ImageBaseline)
{
  SELFSIM_REQUIRE_DISPLAY();
  vtkNew<vtkPolyData> jack;
  jack->DeepCopy(selfsim::test::MakeJack().Mesh);
  Scene scene(jack, 360);
  vtkNew<vtkLookupTable> colours;
  colours->SetNumberOfTableValues(3);
  colours->SetTableValue(0, 0.8, 0.8, 0.8);
  colours->SetTableValue(1, 0.2, 0.75, 0.3);
  colours->SetTableValue(2, 0.85, 0.2, 0.15);
  colours->SetTableRange(0, 2);
  colours->Build();
  scene.Mapper->SetScalarModeToUseCellFieldData();
  scene.Mapper->SelectColorArray("Label");
  scene.Mapper->SetLookupTable(colours);
  scene.Mapper->SetScalarRange(0, 2);
  scene.Mapper->ScalarVisibilityOn();
  scene.Renderer->GetActiveCamera()->SetParallelScale(1.45);

  vtkNew<vtkLabelBrushWidget> brush;
  brush->SetInteractor(scene.Interactor);
  brush->CreateDefaultRepresentation();
  brush->GetLabelBrushRepresentation()->SetMesh(jack);
  brush->GetLabelBrushRepresentation()->SetBrushRadius(0.12);
  brush->On();
  scene.Play(Drag(scene, 0.8, 0.0, 1.2, 0.0, 8, 0) + Drag(scene, 0.0, 0.8, 0.0, 1.2, 8, 1));
  brush->Off();
  vtkNew<vtkSurfaceCurveWidget> curve;
  curve->SetInteractor(scene.Interactor);
  curve->CreateDefaultRepresentation();
  curve->GetSurfaceCurveRepresentation()->SetMesh(jack);
  curve->On();
  scene.Play(Drag(scene, -1.1, 0.08, -0.8, -0.08, 10, 0));
  EXPECT_EQ(curve->GetSurfaceCurveRepresentation()->GetNumberOfCurvePoints(), 6); // 5 px apart
  brush->On();
  int hover[2];
  scene.ToDisplay(0.0, -1.0, 0.0, hover);
  scene.Play(Event("MouseMoveEvent", hover)); // the cursor, shown over the −y protrusion
  scene.Window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(scene.Window);
  grab->Update();
  const std::string image = selfsim::test::ScratchFile("widgets_jack.png");
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(image.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  const std::string baseline = std::string(SELFSIM_BASELINE_DIR) + "/widgets_jack.png";
  std::string report;
  EXPECT_TRUE(selfsim::test::RegressionTestImage(
    image, baseline, selfsim::test::ScratchFile(""), selfsim::test::RegressionThreshold, report))
    << report;
  curve->Off();
  brush->Off();
}
