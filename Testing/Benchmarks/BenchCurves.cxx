// SPDX-License-Identifier: GPL-3.0-or-later
// Curve propagation (SelfSim::Curves kernel): k = 10 suggestions from 500 seeds for a 50-point
// closed curve, on the turbine blade (99,519 vertices) and a subdivided sphere, split into
// seeding and optimisation. Goal (issue 8): under 300 ms on 2 cores at 100k vertices. The paper
// reports 4–27 s per result; its code is not packaged, so the peer in the same run is its choice
// of gradient, central differences, interleaved with the analytic one.
//
// Usage: BenchCurves [--quick]   (without ../shared/data: the sphere only)
#include "selfsimBenchTiming.h"
#include "selfsimCurvePropagation.h"
#include "selfsimMeshOperators.h"
#include "selfsimTestMeshes.h"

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

void Report(const char* name, const selfsim::TriangleMesh& mesh, int repetitions)
{
  const selfsim::CurveSurface surface(mesh.Vertices, mesh.Faces);
  // φ: a smooth field (height along the longest axis plus a ripple); the cost does not depend on
  // what the signature is.
  Eigen::VectorXd phi(mesh.Vertices.rows());
  for (Eigen::Index v = 0; v < phi.size(); ++v)
  {
    phi[v] = mesh.Vertices(v, 2) + 0.1 * std::sin(7.0 * mesh.Vertices(v, 0));
  }
  // A 50-point closed curve: a circle of 2% of the diagonal around vertex 0, in its tangent
  // plane, projected.
  const double diagonal = selfsim::BoundingBoxDiagonal(mesh.Vertices);
  const Eigen::MatrixXd normals = selfsim::VertexNormals(mesh.Vertices, mesh.Faces);
  const Eigen::Vector3d p = mesh.Vertices.row(0).transpose(), n = normals.row(0).transpose();
  const Eigen::Vector3d u = n.unitOrthogonal(), w = n.cross(u);
  selfsim::SurfaceCurve curve;
  curve.Closed = true;
  for (int i = 0; i < 50; ++i)
  {
    const double t = 2 * M_PI * i / 50;
    curve.Points.push_back(
      surface.Project(p + 0.02 * diagonal * (std::cos(t) * u + std::sin(t) * w)));
  }
  // Analytic gradient (eqs. 8–12) against central differences (the reference code's choice),
  // interleaved in the same run.
  std::vector<double> total[2], seeding[2], optimising[2];
  size_t found[2] = { 0, 0 };
  double best[2] = { 0.0, 0.0 };
  for (int r = 0; r < repetitions; ++r)
  {
    for (int fd = 0; fd < 2; ++fd)
    {
      selfsim::PropagationOptions options;
      options.Suggestions = 10;
      options.Seeds = 500;
      options.FiniteDifferenceGradient = fd == 1;
      selfsim::PropagationStatistics statistics;
      const auto start = std::chrono::steady_clock::now();
      const std::vector<selfsim::CurveSuggestion> suggestions =
        selfsim::PropagateCurve(surface, phi, curve, options, &statistics);
      total[fd].push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      seeding[fd].push_back(statistics.SeedSeconds);
      optimising[fd].push_back(statistics.OptimiseSeconds);
      found[fd] = suggestions.size();
      best[fd] = suggestions.empty() ? 0.0 : suggestions.front().Energy;
    }
  }
  for (int fd = 0; fd < 2; ++fd)
  {
    std::printf(
      "%s%s: %lld vertices, %zu suggestions (best energy %.3g): %.1f ms (seeding %.1f ms, "
      "optimising %.1f ms)\n",
      name, fd ? " [finite differences]" : "", static_cast<long long>(mesh.Vertices.rows()),
      found[fd], best[fd], 1e3 * Median(total[fd]), 1e3 * Median(seeding[fd]),
      1e3 * Median(optimising[fd]));
  }
  std::printf("%s: optimisation with finite differences / analytic = %.2f\n", name,
    Median(optimising[1]) / Median(optimising[0]));
}
} // namespace

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::printf("threads: %d\n", omp_get_max_threads());
  Report("icosphere", selfsim::test::Icosphere(quick ? 3 : 6), quick ? 1 : 5);
  if (quick)
  {
    return 0;
  }
  const std::string path = std::string(SELFSIM_SHARED_DATA_DIR) + "/vtk-data/turbineblade.ply";
  selfsim::TriangleMesh blade;
  if (!vtksys::SystemTools::FileExists(path) || !selfsim::test::LoadCleanMesh(path, blade))
  {
    std::printf("skipped: %s is not present\n", path.c_str());
    return 0;
  }
  Report("turbine blade", blade, 5);
  return 0;
}
