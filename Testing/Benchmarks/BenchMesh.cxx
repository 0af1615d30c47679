// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmarks of the Mesh module: operator assembly, validation, ray casting, and heat-method
// geodesics against CGAL's Heat_method_3 (same mesh, same run; the ratio is printed).
//
// Meshes: a synthetic sphere, and from ../shared/data when present (skipped otherwise) the
// Isidore horse (19k vertices) and the VTK turbine blade (100k vertices).
#include "selfsimHeatGeodesics.h"
#include "selfsimMeshOperators.h"
#include "selfsimMeshValidation.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimRayCaster.h"
#include "selfsimTestCGAL.h"
#include "selfsimTestMeshes.h"
#include "vtkMeshReader.h"

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>

#include <benchmark/benchmark.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtksys/SystemTools.hxx>

#include <cstdio>
#include <unistd.h>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace
{
using SurfaceMesh = selfsim::test::CGALMesh;
using VertexIndex = SurfaceMesh::Vertex_index;
using CGALHeat = CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<SurfaceMesh>;

struct BenchMesh
{
  std::string Name;
  selfsim::TriangleMesh Mesh;
  SurfaceMesh Cgal;
};

std::vector<std::unique_ptr<BenchMesh>>& Meshes()
{
  static std::vector<std::unique_ptr<BenchMesh>> meshes;
  return meshes;
}

void AddMesh(const std::string& name, selfsim::TriangleMesh mesh)
{
  auto entry = std::make_unique<BenchMesh>();
  entry->Name = name + std::to_string(mesh.NumberOfVertices());
  entry->Cgal = selfsim::test::ToCGAL(mesh);
  entry->Mesh = std::move(mesh);
  Meshes().push_back(std::move(entry));
}

bool AddFile(const std::string& name, const std::string& path)
{
  selfsim::TriangleMesh mesh;
  if (!selfsim::test::LoadCleanMesh(path, mesh))
  {
    return false;
  }
  AddMesh(name, std::move(mesh));
  return true;
}

void OperatorAssembly(benchmark::State& state, BenchMesh* mesh)
{
  for (auto _ : state)
  {
    auto L = selfsim::CotangentLaplacian(mesh->Mesh.Vertices, mesh->Mesh.Faces);
    auto M = selfsim::MassMatrix(mesh->Mesh.Vertices, mesh->Mesh.Faces);
    benchmark::DoNotOptimize(L.nonZeros() + M.nonZeros());
  }
}

void HessianAssembly(benchmark::State& state, BenchMesh* mesh)
{
  for (auto _ : state)
  {
    auto Q = selfsim::HessianEnergy(mesh->Mesh.Vertices, mesh->Mesh.Faces);
    benchmark::DoNotOptimize(Q.nonZeros());
  }
}

void Validation(benchmark::State& state, BenchMesh* mesh)
{
  for (auto _ : state)
  {
    auto report = selfsim::ValidateMesh(mesh->Mesh.Vertices, mesh->Mesh.Faces);
    benchmark::DoNotOptimize(report.Genus);
  }
}

void RayCasting(benchmark::State& state, BenchMesh* mesh)
{
  selfsim::RayCaster caster;
  caster.Build(mesh->Mesh.Vertices, mesh->Mesh.Faces);
  const Eigen::MatrixXd normals = selfsim::VertexNormals(mesh->Mesh.Vertices, mesh->Mesh.Faces);
  const Eigen::MatrixXd origins = mesh->Mesh.Vertices;
  const Eigen::MatrixXd directions = -normals;
  Eigen::VectorXd distances;
  Eigen::VectorXi faces, inside;
  for (auto _ : state)
  {
    caster.CastMany(origins, directions, distances, faces, inside);
    benchmark::DoNotOptimize(distances.data());
  }
  state.counters["rays/s"] = benchmark::Counter(
    static_cast<double>(origins.rows()), benchmark::Counter::kIsIterationInvariantRate);
}

void HeatPrecomputeSelfSim(benchmark::State& state, BenchMesh* mesh)
{
  for (auto _ : state)
  {
    selfsim::HeatGeodesicSolver solver;
    solver.Precompute(mesh->Mesh.Vertices, mesh->Mesh.Faces);
    benchmark::DoNotOptimize(solver.GetTime());
  }
}

void HeatPrecomputeCGAL(benchmark::State& state, BenchMesh* mesh)
{
  for (auto _ : state)
  {
    CGALHeat solver(mesh->Cgal);
    benchmark::DoNotOptimize(&solver);
  }
}

void HeatQuerySelfSim(benchmark::State& state, BenchMesh* mesh)
{
  selfsim::HeatGeodesicSolver solver;
  solver.Precompute(mesh->Mesh.Vertices, mesh->Mesh.Faces);
  int source = 0;
  for (auto _ : state)
  {
    Eigen::VectorXd d = solver.Compute({ source });
    source = (source + 7919) % mesh->Mesh.NumberOfVertices();
    benchmark::DoNotOptimize(d.data());
  }
}

void HeatQueryCGAL(benchmark::State& state, BenchMesh* mesh)
{
  CGALHeat solver(mesh->Cgal);
  auto distance = mesh->Cgal.add_property_map<VertexIndex, double>("v:bench_distance", 0.0).first;
  int source = 0;
  for (auto _ : state)
  {
    solver.clear_sources();
    solver.add_source(VertexIndex(source));
    solver.estimate_geodesic_distances(distance);
    source = (source + 7919) % mesh->Mesh.NumberOfVertices();
    benchmark::DoNotOptimize(distance[VertexIndex(0)]);
  }
  mesh->Cgal.remove_property_map(distance);
}

/// Console output plus the median of every benchmark, for the ratio lines at the end.
class RatioReporter : public benchmark::ConsoleReporter
{
public:
  std::map<std::string, double> Medians; // name without aggregate suffix -> real time (ms)

  // Colours only on a terminal, so that saved output stays readable.
  RatioReporter()
    : benchmark::ConsoleReporter(isatty(fileno(stdout)) ? OO_Defaults : OO_Tabular)
  {
  }

  void ReportRuns(const std::vector<Run>& runs) override
  {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs)
    {
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      const bool single = run.run_type == Run::RT_Iteration && run.repetitions <= 1;
      if (median || single)
      {
        Medians[run.run_name.function_name] = run.GetAdjustedRealTime() *
          benchmark::GetTimeUnitMultiplier(benchmark::kMillisecond) /
          benchmark::GetTimeUnitMultiplier(run.time_unit);
      }
    }
  }
};
} // namespace

int main(int argc, char** argv)
{
  AddMesh("sphere", selfsim::test::Icosphere(4));
  AddMesh("sphere", selfsim::test::Icosphere(6));
  const std::string shared = SELFSIM_SHARED_DATA_DIR;
  AddFile("horse", shared + "/HexOpt/isidore_horse.obj");
  AddFile("turbineblade", shared + "/vtk-data/turbineblade.ply");

  for (const auto& mesh : Meshes())
  {
    BenchMesh* m = mesh.get();
    const std::string& n = m->Name;
    using Function = void (*)(benchmark::State&, BenchMesh*);
    const std::pair<const char*, Function> benchmarks[] = { { "Assembly_L_M", OperatorAssembly },
      { "Assembly_Hessian", HessianAssembly }, { "Validation", Validation },
      { "RayCasting_1perVertex", RayCasting }, { "HeatPrecompute_SelfSim", HeatPrecomputeSelfSim },
      { "HeatPrecompute_CGAL", HeatPrecomputeCGAL }, { "HeatQuery_SelfSim", HeatQuerySelfSim },
      { "HeatQuery_CGAL", HeatQueryCGAL } };
    for (const auto& entry : benchmarks)
    {
      benchmark::RegisterBenchmark((std::string(entry.first) + "/" + n).c_str(), entry.second, m)
        ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::printf("\nHeat-method geodesics, median wall time (ms), same run:\n");
  for (const auto& mesh : Meshes())
  {
    for (const char* phase : { "HeatPrecompute", "HeatQuery" })
    {
      const std::string ours = std::string(phase) + "_SelfSim/" + mesh->Name;
      const std::string peer = std::string(phase) + "_CGAL/" + mesh->Name;
      if (reporter.Medians.count(ours) && reporter.Medians.count(peer))
      {
        std::printf("  %-16s %-20s SelfSim %9.2f  CGAL %9.2f  ratio CGAL/SelfSim %.2f\n", phase,
          mesh->Name.c_str(), reporter.Medians[ours], reporter.Medians[peer],
          reporter.Medians[peer] / reporter.Medians[ours]);
      }
    }
  }
  benchmark::Shutdown();
  return 0;
}
