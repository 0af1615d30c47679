// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmarks of the signatures against their peers, in one run:
// - shape diameter: SelfSim (Embree, per face) against CGAL 5.5 sdf_values (AABB tree), same
//   cone, ray count and sampler, raw values on both sides;
// - SSDS: the anchored solver against the per-scale SimplicialLDLT loop (the published code's
//   method), with the largest difference between their columns;
// - signature cost: SSDS (shape diameter + 100 smoothing scales, the defaults) against HKS
//   (200 Laplace–Beltrami eigenpairs + 100 times, the defaults), both from the mesh: the SSDS
//   paper's claim is that SSDS is far cheaper than a spectral signature.
//
// - isosurface meshes (--isosurface): SSDS against its own SDF and against the per-scale LDLT
//   loop on marching-cubes surfaces: the bundled creature and the InVesalius CT cranium after
//   the repair `selfsim convert --repair --largest-component` makes.
//
// Usage: BenchSignatures [--quick | --isosurface [creature | isidore_horse | invesalius_cranium]]
//   (--quick: the bundled joint only, fewer scales)
// Meshes from ../shared/data are used when present (skipped otherwise).
#include "selfsimLaplaceBeltrami.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimMeshValidation.h"
#include "selfsimShapeDiameter.h"
#include "selfsimSmoothShapeDiameter.h"
#include "selfsimSpectralSignatures.h"
#include "selfsimTestCGAL.h"
#include "selfsimTestMeshes.h"

#include <CGAL/mesh_segmentation.h>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtksys/SystemTools.hxx>

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace
{
using SurfaceMesh = selfsim::test::CGALMesh;

double Seconds(const std::function<void()>& work)
{
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Median wall time of repeats runs.
double Median(int repeats, const std::function<void()>& work)
{
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r)
  {
    times.push_back(Seconds(work));
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

long PeakMemoryMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
}

bool Load(const std::string& path, selfsim::TriangleMesh& mesh)
{
  return selfsim::test::LoadCleanMesh(path, mesh);
}

void BenchShapeDiameter(
  const std::string& name, const selfsim::TriangleMesh& mesh, int rays, int repeats)
{
  SurfaceMesh cgal = selfsim::test::ToCGAL(mesh);
  auto sdf = cgal.add_property_map<SurfaceMesh::Face_index, double>("f:sdf", 0.0).first;
  selfsim::ShapeDiameterOptions options;
  options.NumberOfRays = rays;
  long long cast = 0;
  const double ours = Median(repeats,
    [&] { cast = selfsim::ShapeDiameterPerFace(mesh.Vertices, mesh.Faces, options).NumberOfRays; });
  const double theirs = Median(std::max(1, repeats / 2),
    [&] { CGAL::sdf_values(cgal, sdf, 2.0 * M_PI / 3.0, static_cast<std::size_t>(rays), false); });
  std::printf("sdf  %-22s %7d faces %5d rays/face  SelfSim %8.3f s (%5.2f M rays/s)  CGAL %8.3f s  "
              "ratio CGAL/SelfSim %6.1f\n",
    name.c_str(), mesh.NumberOfFaces(), rays, ours, cast / ours / 1e6, theirs, theirs / ours);
  std::fflush(stdout);
}

void BenchSSDS(
  const std::string& name, const selfsim::TriangleMesh& mesh, int scales, int directScales)
{
  const Eigen::VectorXd s = selfsim::ShapeDiameterPerVertex(mesh.Vertices, mesh.Faces, {}).Values;
  for (const char* gridName : { "log-length", "paper" })
  {
    const bool paper = std::strcmp(gridName, "paper") == 0;
    const Eigen::VectorXd t = paper
      ? selfsim::PaperScaleGrid(scales)
      : selfsim::LogLengthScaleGrid(mesh.Vertices, mesh.Faces, scales);
    selfsim::SmoothShapeDiameterOptions options;
    selfsim::SmoothShapeDiameterStatistics statistics;
    Eigen::MatrixXd fast;
    const long before = PeakMemoryMiB();
    const double anchored = Seconds(
      [&] {
        fast = selfsim::SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, t, options, &statistics);
      });
    const long peak = PeakMemoryMiB();
    // The per-scale loop on every (scales / directScales)-th scale, timed and scaled up.
    std::vector<int> columns;
    for (int j = 0; j < scales; j += std::max(1, scales / directScales))
    {
      columns.push_back(j);
    }
    Eigen::VectorXd subset(static_cast<Eigen::Index>(columns.size()));
    for (size_t k = 0; k < columns.size(); ++k)
    {
      subset[static_cast<Eigen::Index>(k)] = t[columns[k]];
    }
    options.Solver = selfsim::SmoothingSolver::Direct;
    Eigen::MatrixXd direct;
    const double loop =
      Seconds([&]
        { direct = selfsim::SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, subset, options); }) *
      static_cast<double>(scales) / static_cast<double>(columns.size());
    double difference = 0.0;
    for (size_t k = 0; k < columns.size(); ++k)
    {
      const Eigen::VectorXd a = fast.col(columns[k]), b = direct.col(static_cast<Eigen::Index>(k));
      difference = std::max(difference, (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff());
    }
    std::printf("ssds %-22s %7d vertices %4d scales (%s)  anchored %7.2f s (%d factorisations, "
                "%lld iterations, peak %ld MiB, +%ld)  per-scale LDLT %8.2f s%s  ratio %5.1f  "
                "max column difference %.1e\n",
      name.c_str(), static_cast<int>(mesh.Vertices.rows()), scales, gridName, anchored,
      statistics.NumberOfFactorizations, statistics.NumberOfIterations, peak, peak - before, loop,
      static_cast<int>(columns.size()) < scales ? " (extrapolated)" : "", loop / anchored,
      difference);
    std::fflush(stdout);
  }
}

void BenchSignatureCost(const std::string& name, const selfsim::TriangleMesh& mesh, int repeats)
{
  double sdfTime = 0.0, eigenTime = 0.0;
  const double ssds = Median(repeats,
    [&]
    {
      Eigen::VectorXd s;
      sdfTime =
        Seconds([&] { s = selfsim::ShapeDiameterPerVertex(mesh.Vertices, mesh.Faces, {}).Values; });
      const Eigen::VectorXd t = selfsim::LogLengthScaleGrid(mesh.Vertices, mesh.Faces, 100);
      selfsim::SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, t, {});
    });
  const double hks = Median(repeats,
    [&]
    {
      selfsim::EigenpairResult pairs;
      eigenTime =
        Seconds([&] { pairs = selfsim::LaplaceBeltramiEigenpairs(mesh.Vertices, mesh.Faces, {}); });
      const Eigen::VectorXd t = selfsim::HeatKernelTimes(pairs.Values, 100);
      selfsim::HeatKernelSignature(pairs.Values, pairs.Vectors, t);
    });
  std::printf("cost %-22s %7d vertices  SSDS %7.2f s (SDF %.2f s)  HKS %7.2f s (eigenpairs "
              "%.2f s)  ratio HKS/SSDS %5.2f\n",
    name.c_str(), static_cast<int>(mesh.Vertices.rows()), ssds, sdfTime, hks, eigenTime,
    hks / ssds);
  std::fflush(stdout);
}
} // namespace

/// The mesh at path as `selfsim convert --repair --largest-component` leaves it.
bool LoadRepaired(const std::string& path, selfsim::TriangleMesh& mesh)
{
  selfsim::TriangleMesh raw;
  if (!Load(path, raw))
  {
    return false;
  }
  selfsim::RepairOptions options;
  options.RemoveUnreferencedVertices = true;
  options.MergeDuplicateVertices = true;
  options.RemoveDegenerateFaces = true;
  options.MakeOrientationConsistent = true;
  options.KeepLargestComponent = true;
  selfsim::RepairMesh(raw.Vertices, raw.Faces, options, mesh.Vertices, mesh.Faces);
  return true;
}

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const bool isosurface = argc > 1 && std::strcmp(argv[1], "--isosurface") == 0;
  std::printf("threads: %d\n", omp_get_max_threads());
  const std::string shared = SELFSIM_SHARED_DATA_DIR;
  selfsim::TriangleMesh mesh;
  if (quick)
  {
    if (Load(std::string(SELFSIM_DATA_DIR) + "/joint.off", mesh))
    {
      BenchShapeDiameter("joint", mesh, 25, 1);
      BenchSSDS("joint", mesh, 10, 10);
      BenchSignatureCost("joint", mesh, 1);
    }
    return 0;
  }
  if (isosurface)
  {
    // An optional second argument names the one mesh to run (creature, invesalius_cranium).
    const std::string only = argc > 2 ? argv[2] : "";
    if ((only.empty() || only == "creature") &&
      LoadRepaired(std::string(SELFSIM_DATA_DIR) + "/creature.vtp", mesh))
    {
      BenchSignatureCost("creature", mesh, 3);
      BenchSSDS("creature", mesh, 100, 100);
    }
    // A scanned (not isosurface) mesh of the same size as the creature, for contrast.
    if ((only.empty() || only == "isidore_horse") &&
      Load(shared + "/HexOpt/isidore_horse.obj", mesh))
    {
      BenchSignatureCost("isidore_horse", mesh, 3);
      BenchSSDS("isidore_horse", mesh, 100, 100);
    }
    if ((only.empty() || only == "invesalius_cranium") &&
      LoadRepaired(shared + "/invesalius-examples/surface_0.vtp", mesh))
    {
      BenchSignatureCost("invesalius_cranium", mesh, 1);
      BenchSSDS("invesalius_cranium", mesh, 100, 10);
    }
    return 0;
  }
  if (Load(std::string(SELFSIM_DATA_DIR) + "/human_man.obj", mesh))
  {
    BenchShapeDiameter("human_man", mesh, 25, 3);
    BenchShapeDiameter("human_man", mesh, 64, 3);
    BenchSignatureCost("human_man", mesh, 3);
  }
  if (Load(shared + "/HexOpt/isidore_horse.obj", mesh))
  {
    BenchShapeDiameter("isidore_horse", mesh, 25, 3);
    BenchShapeDiameter("isidore_horse", mesh, 64, 3);
    BenchSSDS("isidore_horse", mesh, 100, 100);
    BenchSignatureCost("isidore_horse", mesh, 3);
  }
  if (Load(shared + "/vtk-data/turbineblade.ply", mesh))
  {
    BenchShapeDiameter("turbineblade", mesh, 25, 1);
    BenchShapeDiameter("turbineblade", mesh, 64, 1);
    BenchSSDS("turbineblade", mesh, 100, 10);
    BenchSignatureCost("turbineblade", mesh, 1);
  }
  return 0;
}
