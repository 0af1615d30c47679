// SPDX-License-Identifier: GPL-3.0-or-later
// The semantic descriptor (vtkSemanticSignature) on labeled PSB models, one per category: the
// heat method (the default: on the intrinsic Delaunay triangulation, a quarter of h²; then at
// h², and at h² on the mesh's own triangles) against exact polyhedral distances
// (CGAL's Surface_mesh_shortest_path, the peer and the reference) in the same run: the time of
// each (the heat method's with its factorisation) and the heat method's mean difference from
// the exact distances, as a fraction of their mean.
//
// Usage: BenchSemantic [--quick]   (--quick, or without ../shared/data: an icosphere only)
#include "selfsimBenchTiming.h"
#include "selfsimTestMeshes.h"
#include "vtkMeshReader.h"
#include "vtkSemanticLabelReader.h"
#include "vtkSemanticSignature.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkFieldData.h>
#include <vtkStringArray.h>
#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace
{
using selfsim::bench::Median;
using selfsim::bench::Seconds;

struct Run
{
  double Time = 0.0;
  vtkSmartPointer<vtkDataArray> Distances;
};

Run Describe(vtkPolyData* mesh, int method, double timeFactor, bool intrinsic)
{
  vtkNew<vtkSemanticSignature> signature;
  signature->SetInputData(mesh);
  signature->SetMethod(method);
  signature->SetHeatTimeFactor(timeFactor);
  signature->SetIntrinsicDelaunay(intrinsic);
  const auto start = std::chrono::steady_clock::now();
  signature->Update();
  Run run;
  run.Time = Seconds(start);
  if (signature->GetErrorCode() == 0)
  {
    run.Distances = signature->GetOutput()->GetPointData()->GetArray("SemanticDistance");
  }
  return run;
}

/// Mean |a − b| over finite entries, divided by the mean of b.
double RelativeDifference(vtkDataArray* a, vtkDataArray* b)
{
  double difference = 0.0, total = 0.0;
  for (vtkIdType v = 0; v < a->GetNumberOfTuples(); ++v)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      const double x = a->GetComponent(v, c), y = b->GetComponent(v, c);
      if (std::isfinite(x) && std::isfinite(y))
      {
        difference += std::abs(x - y);
        total += y;
      }
    }
  }
  return total > 0.0 ? difference / total : 0.0;
}

void Report(const std::string& name, vtkPolyData* mesh, int labels)
{
  const Run heat = Describe(mesh, vtkSemanticSignature::Heat, 0.25, true);
  const Run crane = Describe(mesh, vtkSemanticSignature::Heat, 1.0, true);
  const Run extrinsic = Describe(mesh, vtkSemanticSignature::Heat, 1.0, false);
  const Run exact = Describe(mesh, vtkSemanticSignature::Exact, 1.0, false);
  if (!heat.Distances || !crane.Distances || !extrinsic.Distances || !exact.Distances)
  {
    std::printf("%-22s failed\n", name.c_str());
    return;
  }
  std::printf("%-22s %6lld %6lld %3d   %6.3f %7.2f %6.0f   %6.2f%% %6.2f%% %6.2f%%\n", name.c_str(),
    static_cast<long long>(mesh->GetNumberOfPoints()),
    static_cast<long long>(mesh->GetNumberOfCells()), labels, heat.Time, exact.Time,
    exact.Time / heat.Time, 100.0 * RelativeDifference(heat.Distances, exact.Distances),
    100.0 * RelativeDifference(crane.Distances, exact.Distances),
    100.0 * RelativeDifference(extrinsic.Distances, exact.Distances));
  std::fflush(stdout);
}
} // namespace

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::printf("%-22s %6s %6s %3s   %6s %7s %6s   %7s %7s %7s\n", "model", "verts", "faces", "L",
    "heat s", "exact s", "ratio", "default", "iDT t=1", "ext t=1");
  std::printf("(times with the factorisation: the heat method as vtkSemanticSignature's defaults "
              "run it (intrinsic Delaunay, a quarter of h^2), exact; ratio: exact / heat time; "
              "then mean |heat - exact| / mean exact for the default, for the intrinsic Delaunay "
              "triangulation at t = h^2 and for the mesh's own triangles at t = h^2 (Crane et "
              "al.'s choice))\n");
  {
    const selfsim::TriangleMesh sphere = selfsim::test::Icosphere(quick ? 3 : 5);
    vtkSmartPointer<vtkPolyData> mesh = selfsim::test::ToPolyData(sphere);
    vtkNew<vtkIntArray> label;
    label->SetName("SemanticLabel");
    for (int f = 0; f < sphere.NumberOfFaces(); ++f)
    {
      const double z = sphere.Vertices.row(sphere.Faces(f, 0)).z();
      const double x = sphere.Vertices.row(sphere.Faces(f, 0)).x();
      label->InsertNextValue(z > 0.3 ? 0 : x > 0.0 ? 1 : 2);
    }
    mesh->GetCellData()->AddArray(label);
    vtkNew<vtkStringArray> names;
    names->SetName("SemanticLabelNames");
    for (const char* n : { "cap", "east", "west" })
    {
      names->InsertNextValue(n);
    }
    mesh->GetFieldData()->AddArray(names);
    Report("icosphere", mesh, 3);
  }
  if (quick)
  {
    return 0;
  }
  const std::string root = std::string(SELFSIM_SHARED_DATA_DIR) + "/psb/";
  const std::string labelRoot = root + "labels_kalogerakis2010/";
  if (!vtksys::SystemTools::FileExists(labelRoot))
  {
    std::printf("PSB: skipped (no %s)\n", labelRoot.c_str());
    return 0;
  }
  vtksys::Directory categories;
  categories.Load(labelRoot);
  std::vector<std::string> names;
  for (unsigned long i = 0; i < categories.GetNumberOfFiles(); ++i)
  {
    const std::string category = categories.GetFile(i);
    if (category[0] != '.' && vtksys::SystemTools::FileIsDirectory(labelRoot + category))
    {
      names.push_back(category);
    }
  }
  std::sort(names.begin(), names.end());
  for (const std::string& category : names)
  {
    vtksys::Directory files;
    files.Load(labelRoot + category);
    std::vector<std::string> ids;
    for (unsigned long i = 0; i < files.GetNumberOfFiles(); ++i)
    {
      const std::string file = files.GetFile(i);
      if (file.size() > 11 && file.substr(file.size() - 11) == "_labels.txt")
      {
        ids.push_back(file.substr(0, file.size() - 11));
      }
    }
    if (ids.empty())
    {
      continue;
    }
    std::sort(ids.begin(), ids.end(),
      [](const std::string& a, const std::string& b) { return std::stoi(a) < std::stoi(b); });
    const std::string id = ids.front();
    vtkNew<vtkMeshReader> reader;
    reader->SetFileName((root + "off/" + id + ".off").c_str());
    vtkNew<vtkSemanticLabelReader> labels;
    labels->SetInputConnection(reader->GetOutputPort());
    labels->SetFileName((labelRoot + category + "/" + id + "_labels.txt").c_str());
    labels->Update();
    if (labels->GetErrorCode() != 0)
    {
      std::printf("%-22s labels not read\n", (category + " " + id).c_str());
      continue;
    }
    vtkPolyData* mesh = labels->GetOutput();
    Report(category + " " + id, mesh,
      static_cast<int>(
        mesh->GetFieldData()->GetAbstractArray("SemanticLabelNames")->GetNumberOfValues()));
  }
  return 0;
}
