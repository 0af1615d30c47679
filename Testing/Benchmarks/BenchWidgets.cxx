// SPDX-License-Identifier: GPL-3.0-or-later
// Picking and painting on a 1.3M-face mesh (issue 9: "fast on 1M faces"): the label brush's
// pick (an Embree ray against its triangles) and a geodesic dab of radius 3% of the diagonal,
// against the named peer in the same run, vtkCellPicker with a vtkStaticCellLocator. First-use
// costs (building locators, centroids, adjacency) are reported apart from the per-event costs.
//
// Usage: BenchWidgets [--quick]   (quick: a 20k-face sphere)
#include "selfsimBenchTiming.h"
#include "selfsimTestMeshes.h"
#include "vtkLabelBrushRepresentation.h"

#include <vtkActor.h>
#include <vtkCellPicker.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace
{
using selfsim::bench::Median;
using selfsim::bench::Seconds;

} // namespace

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  vtkSmartPointer<vtkPolyData> mesh =
    selfsim::test::ToPolyData(selfsim::test::Icosphere(quick ? 5 : 8));
  std::printf("mesh: %lld faces\n", static_cast<long long>(mesh->GetNumberOfCells()));
  // A renderer and camera give the rays; nothing is rendered.
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(renderer);
  window->SetSize(800, 800);
  renderer->ResetCamera();

  // Display positions inside the sphere's silhouette (radius ≈ 0.6 of the half-width).
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(400.0 - 200.0, 400.0 + 200.0);
  std::vector<std::array<double, 2>> positions(quick ? 100 : 1000);
  for (auto& p : positions)
  {
    p = { coordinate(random), coordinate(random) };
  }

  vtkNew<vtkLabelBrushRepresentation> brush;
  brush->SetRenderer(renderer);
  brush->SetMesh(mesh);
  auto start = std::chrono::steady_clock::now();
  brush->ComputeInteractionState(400, 400);
  const double brushFirst = Seconds(start);
  std::vector<double> brushPick, brushDab;
  int hits = 0;
  for (const auto& p : positions)
  {
    start = std::chrono::steady_clock::now();
    hits += brush->ComputeInteractionState(static_cast<int>(p[0]), static_cast<int>(p[1])) !=
      vtkLabelBrushRepresentation::Outside;
    brushPick.push_back(Seconds(start));
  }
  double firstDab = 0.0;
  vtkIdType firstCells = 0;
  for (const auto& p : positions)
  {
    double at[2] = { p[0], p[1] };
    start = std::chrono::steady_clock::now();
    brush->StartWidgetInteraction(at);
    brush->EndWidgetInteraction(at);
    if (firstDab == 0.0)
    {
      firstDab = Seconds(start); // builds the centroids and adjacency
      firstCells = brush->GetNumberOfCellsChangedByStroke();
    }
    else
    {
      brushDab.push_back(Seconds(start));
    }
  }

  vtkNew<vtkCellPicker> picker;
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(mesh);
  picker->AddLocator(locator);
  picker->SetTolerance(0.0);
  start = std::chrono::steady_clock::now();
  picker->Pick(400, 400, 0, renderer);
  const double peerFirst = Seconds(start);
  std::vector<double> peerPick;
  int peerHits = 0;
  for (const auto& p : positions)
  {
    start = std::chrono::steady_clock::now();
    peerHits += picker->Pick(p[0], p[1], 0, renderer) != 0;
    peerPick.push_back(Seconds(start));
  }
  std::printf("first pick: brush %.1f ms (ray scene), vtkCellPicker %.1f ms (locator)\n",
    1e3 * brushFirst, 1e3 * peerFirst);
  std::printf(
    "pick: brush %.1f us, vtkCellPicker + vtkStaticCellLocator %.1f us (hits %d, %d of %zu); "
    "ratio peer/brush %.2f\n",
    1e6 * Median(brushPick), 1e6 * Median(peerPick), hits, peerHits, positions.size(),
    Median(peerPick) / Median(brushPick));
  std::printf(
    "dab (geodesic, radius 3%% of the diagonal, %lld cells painted by the first): first %.1f ms "
    "(centroids, adjacency), then %.2f ms\n",
    static_cast<long long>(firstCells), 1e3 * firstDab, 1e3 * Median(brushDab));
  return 0;
}
