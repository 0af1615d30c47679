// SPDX-License-Identifier: GPL-3.0-or-later
// Semantic-aware editing (Algorithms.md §11.7) on PSB armadillo 281 (or, without ../shared/data
// or with --quick, a labeled icosphere): the weights of vtkSemanticWeight for a picked label,
// point and isoline, and the edits of vtkWeightedEdit. Its smoothing with weight 1 is uniform
// Laplacian smoothing, which is what vtkSmoothPolyDataFilter does: the peer, timed in the same
// run with the same steps and relaxation, and the largest difference between the two results.
//
// Usage: BenchEditing [--quick]
#include "selfsimBenchTiming.h"
#include "selfsimTestMeshes.h"
#include "vtkMeshReader.h"
#include "vtkSemanticLabelReader.h"
#include "vtkSemanticSignature.h"
#include "vtkSemanticWeight.h"
#include "vtkWeightedEdit.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmoothPolyDataFilter.h>
#include <vtkStringArray.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace
{
using selfsim::bench::Median;
using selfsim::bench::Seconds;

/// The median time of five runs of step.
double Time(const std::function<void()>& step)
{
  std::vector<double> times;
  for (int run = 0; run < 5; ++run)
  {
    const auto start = std::chrono::steady_clock::now();
    step();
    times.push_back(Seconds(start));
  }
  return Median(times);
}

vtkSmartPointer<vtkPolyData> LabeledIcosphere(int level)
{
  const selfsim::TriangleMesh sphere = selfsim::test::Icosphere(level);
  vtkSmartPointer<vtkPolyData> mesh = selfsim::test::ToPolyData(sphere);
  vtkNew<vtkIntArray> label;
  label->SetName("SemanticLabel");
  for (int f = 0; f < sphere.NumberOfFaces(); ++f)
  {
    const double z = sphere.Vertices.row(sphere.Faces(f, 0)).z();
    label->InsertNextValue(z > 0.3 ? 0 : 1);
  }
  mesh->GetCellData()->AddArray(label);
  vtkNew<vtkStringArray> names;
  names->SetName("SemanticLabelNames");
  names->InsertNextValue("cap");
  names->InsertNextValue("body");
  mesh->GetFieldData()->AddArray(names);
  return mesh;
}
} // namespace

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const std::string root = std::string(SELFSIM_SHARED_DATA_DIR) + "/psb/";
  const std::string meshFile = root + "off/281.off";
  const std::string labelFile = root + "labels_kalogerakis2010/Armadillo/281_labels.txt";
  vtkSmartPointer<vtkPolyData> labeled;
  std::string name = "icosphere";
  std::string label = "cap";
  if (!quick && vtksys::SystemTools::FileExists(meshFile) &&
    vtksys::SystemTools::FileExists(labelFile))
  {
    vtkNew<vtkMeshReader> reader;
    reader->SetFileName(meshFile.c_str());
    vtkNew<vtkSemanticLabelReader> labels;
    labels->SetInputConnection(reader->GetOutputPort());
    labels->SetFileName(labelFile.c_str());
    labels->Update();
    labeled = labels->GetOutput();
    name = "armadillo 281";
    label = "upperLeg";
  }
  else
  {
    labeled = LabeledIcosphere(quick ? 3 : 5);
  }
  vtkNew<vtkSemanticSignature> signature;
  signature->SetInputData(labeled);
  signature->Update();
  if (signature->GetErrorCode() != 0)
  {
    std::printf("%s: no descriptor\n", name.c_str());
    return 1;
  }
  vtkPolyData* described = signature->GetOutput();
  std::printf("%s: %lld vertices, %lld faces (median of 5 runs)\n", name.c_str(),
    static_cast<long long>(described->GetNumberOfPoints()),
    static_cast<long long>(described->GetNumberOfCells()));

  vtkNew<vtkSemanticWeight> weight;
  weight->SetInputData(described);
  weight->SetLabelName(label.c_str());
  for (int mode :
    { vtkSemanticWeight::Label, vtkSemanticWeight::Point, vtkSemanticWeight::Isoline })
  {
    weight->SetMode(mode);
    const double seconds = Time(
      [&]
      {
        weight->Modified();
        weight->Update();
      });
    std::printf("weight %-8s %8.2f ms\n",
      mode == vtkSemanticWeight::Label     ? "label"
        : mode == vtkSemanticWeight::Point ? "point"
                                           : "isoline",
      1e3 * seconds);
  }

  // Weight 1 everywhere for the comparison with the peer; the label's weight for the others.
  vtkNew<vtkPolyData> everywhere;
  everywhere->ShallowCopy(described);
  vtkNew<vtkDoubleArray> ones;
  ones->SetName("SemanticWeight");
  ones->SetNumberOfValues(described->GetNumberOfPoints());
  ones->Fill(1.0);
  everywhere->GetPointData()->AddArray(ones);
  const int steps = 20;
  const double relaxation = 0.5;
  vtkNew<vtkWeightedEdit> smooth;
  smooth->SetInputData(everywhere);
  smooth->SetIterations(steps);
  smooth->SetRelaxation(relaxation);
  const double ours = Time(
    [&]
    {
      smooth->Modified();
      smooth->Update();
    });
  vtkNew<vtkSmoothPolyDataFilter> peer;
  peer->SetInputData(everywhere);
  peer->SetNumberOfIterations(steps);
  peer->SetRelaxationFactor(relaxation);
  peer->SetConvergence(0.0);
  peer->FeatureEdgeSmoothingOff();
  peer->BoundarySmoothingOn();
  const double theirs = Time(
    [&]
    {
      peer->Modified();
      peer->Update();
    });
  double largest = 0.0;
  for (vtkIdType p = 0; p < described->GetNumberOfPoints(); ++p)
  {
    const double* a = smooth->GetOutput()->GetPoint(p);
    const double* b = peer->GetOutput()->GetPoint(p);
    largest = std::max(largest, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
  }
  std::printf("smooth (weight 1, %d steps of %.1f): %8.2f ms; vtkSmoothPolyDataFilter %8.2f ms; "
              "ratio %.2f; largest difference %.3g of a diagonal %.3g\n",
    steps, relaxation, 1e3 * ours, 1e3 * theirs, theirs / ours, largest, described->GetLength());

  weight->SetModeToLabel();
  weight->Update();
  vtkNew<vtkWeightedEdit> edit;
  edit->SetInputConnection(weight->GetOutputPort());
  for (int operation :
    { vtkWeightedEdit::Smooth, vtkWeightedEdit::Noise, vtkWeightedEdit::Extrude })
  {
    edit->SetOperation(operation);
    const double seconds = Time(
      [&]
      {
        edit->Modified();
        edit->Update();
      });
    std::printf("edit %-8s %8.2f ms\n",
      operation == vtkWeightedEdit::Smooth    ? "smooth"
        : operation == vtkWeightedEdit::Noise ? "noise"
                                              : "extrude",
      1e3 * seconds);
  }
  return 0;
}
