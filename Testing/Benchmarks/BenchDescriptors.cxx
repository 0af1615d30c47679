// SPDX-License-Identifier: GPL-3.0-or-later
// Ring descriptors (vtkRingDescriptors, R = 5): one descriptor (ND-HIST) with each ring sampler,
// on the turbine blade (99,519 vertices), the goal being under 3 s on 2 cores, and the whole
// catalogue on the horse (48,485) and the blade (the goal: under 60 s at 70k vertices); how the
// time grows with the ring radius (0.5, 1, 2 × the survey's spacing) and the vertex count.
// The survey (Heider et al. 2011) reports 2–10 s per descriptor below 30k vertices and up to an
// hour at 70k; its code is not packaged, so there is no peer in the same run. vtkCurvatures (VTK's
// curvature filter) is timed next to our quadric fit.
//
// Usage: BenchDescriptors [--quick]   (without ../shared/data: the quick sphere only)
#include "selfsimBenchTiming.h"
#include "selfsimTestMeshes.h"
#include "vtkRingDescriptors.h"

#include <vtkCurvatures.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>
#include <vtksys/SystemTools.hxx>

namespace
{
using selfsim::bench::Median;

double Time(vtkPolyData* mesh, const std::string& descriptors, double spacingFactor,
  int repetitions, int sampler = vtkRingDescriptors::SphereSampler)
{
  std::vector<double> times;
  for (int r = 0; r < repetitions; ++r)
  {
    vtkNew<vtkRingDescriptors> filter;
    filter->SetRingSampler(sampler);
    filter->SetInputData(mesh);
    filter->SetDescriptors(descriptors.c_str());
    if (spacingFactor != 1.0)
    {
      vtkNew<vtkRingDescriptors> probe; // the default spacing, from a cheap run
      probe->SetInputData(mesh);
      probe->SetDescriptors("LEN");
      probe->SetNumberOfRings(1);
      probe->Update();
      filter->SetRingSpacing(spacingFactor * 0.2 *
        probe->GetOutput()->GetFieldData()->GetArray("RingSpacing")->GetComponent(0, 0));
    }
    const auto start = std::chrono::steady_clock::now();
    filter->Update();
    times.push_back(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (filter->GetErrorCode() != 0)
    {
      return -1.0;
    }
  }
  return Median(times);
}

std::string Catalogue()
{
  std::string all;
  for (int i = 0; i < vtkRingDescriptors::GetNumberOfCatalogueEntries(); ++i)
  {
    const std::string name = vtkRingDescriptors::GetCatalogueEntry(i);
    if (name.rfind("SDF", 0) == 0)
    {
      continue; // needs a shape diameter array: timed with the SDF benchmarks
    }
    all += (all.empty() ? "" : ",") + name;
  }
  return all;
}

void Report(const char* name, vtkPolyData* mesh, bool catalogue)
{
  std::printf("%s: %lld vertices\n", name, static_cast<long long>(mesh->GetNumberOfPoints()));
  for (double factor : { 0.5, 1.0, 2.0 })
  {
    std::printf(
      "  ND-HIST, spacing %.1f x survey: %.3f s\n", factor, Time(mesh, "ND-HIST", factor, 3));
  }
  std::printf("  ND-HIST, geodesic rings: %.3f s\n",
    Time(mesh, "ND-HIST", 1.0, 1, vtkRingDescriptors::GeodesicSampler));
  std::printf("  ND-HIST, exponential-map rings: %.3f s\n",
    Time(mesh, "ND-HIST", 1.0, 1, vtkRingDescriptors::ExponentialMapSampler));
  std::printf("  Mean-HIST: %.3f s\n", Time(mesh, "Mean-HIST", 1.0, 3));
  for (const char* one : { "Mean-SAL", "FIT", "ANCE" })
  {
    std::printf("  %s: %.3f s\n", one, Time(mesh, one, 1.0, 1));
  }
  vtkNew<vtkCurvatures> curvatures;
  curvatures->SetInputData(mesh);
  curvatures->SetCurvatureTypeToMean();
  const auto start = std::chrono::steady_clock::now();
  curvatures->Update();
  std::printf("  vtkCurvatures (mean, one pass): %.3f s\n",
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if (catalogue)
  {
    const std::string all = Catalogue();
    std::printf("  whole catalogue without SDF (%d descriptors): %.3f s\n",
      static_cast<int>(std::count(all.begin(), all.end(), ',')) + 1, Time(mesh, all, 1.0, 1));
  }
}
} // namespace

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::printf("threads: %d\n", omp_get_max_threads());
  if (quick)
  {
    Report("icosphere", selfsim::test::ToPolyData(selfsim::test::Icosphere(3)), true);
    return 0;
  }
  const std::string root = std::string(SELFSIM_SHARED_DATA_DIR) + "/vtk-data/";
  for (const char* file : { "horse.ply", "turbineblade.ply" })
  {
    selfsim::TriangleMesh mesh;
    if (!vtksys::SystemTools::FileExists(root + file) ||
      !selfsim::test::LoadCleanMesh(root + file, mesh))
    {
      std::printf("skipped: %s%s is not present\n", root.c_str(), file);
      continue;
    }
    Report(file, selfsim::test::ToPolyData(mesh), true);
  }
  return 0;
}
