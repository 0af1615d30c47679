// SPDX-License-Identifier: GPL-3.0-or-later
// Geodesic fans (12 spokes × 8 samples, ω_geom, extent 2% of the diagonal) on the turbine blade
// (99,519 vertices) and a subdivided icosphere: fans per second for the whole mesh, exact
// comparisons per second and the similarity map of one vertex against all (the studio's step
// after a click). Peers in the same run: the paper's numbers are of 2004 hardware, so the peer
// measured here is the naive construction the issue names, fans from geodesic-distance
// isolines, built in full for a few centres: one heat-method distance solve from the centre
// (factorisation done once, outside the time), the isoline of every sample radius cut from the
// faces within the extent, and on each isoline the point at each spoke's polar angle in the
// centre's tangent plane (spoke 0 along the same polar base). Its samples are compared with the
// straightest-geodesic ones (the mean distance, as a fraction of the extent); that offset mixes
// the two constructions' parametrisations (projected tangent-plane angles, interpolated linearly
// along each isoline segment, against conformal angles) with the heat method's own error.
//
// Usage: BenchFans [--quick]   (without ../shared/data: the icosphere only)
#include "selfsimBenchTiming.h"
#include "selfsimFanNeighbours.h"
#include "selfsimFanQuantization.h"
#include "selfsimGeodesicFans.h"
#include "selfsimHeatGeodesics.h"
#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"
#include "selfsimStraightestGeodesics.h"
#include "selfsimTestMeshes.h"

#include <vtksys/SystemTools.hxx>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace
{
using selfsim::bench::Median;
using selfsim::bench::Seconds;
constexpr double TwoPi = 6.28318530717958647692;

/// The naive fan of centre p from its geodesic distances d (#V): sample (s, j) is where the
/// isoline d = r·(j+1)/R meets the half-line of polar angle 2πs/S in p's tangent plane (t the
/// polar base, n the normal; angles counter-clockwise about n); NaN where no isoline segment
/// spans that angle. Returns the S·R positions, spoke-major.
std::vector<Eigen::Vector3d> IsolineFan(const selfsim::TriangleMesh& mesh, const Eigen::VectorXd& d,
  int p, const Eigen::Vector3d& t, const Eigen::Vector3d& n, const selfsim::FanOptions& options)
{
  const int S = options.Spokes, R = options.Samples;
  const Eigen::Vector3d centre = mesh.Vertices.row(p).transpose(), side = n.cross(t);
  std::vector<Eigen::Vector3d> samples(
    static_cast<size_t>(S * R), Eigen::Vector3d::Constant(std::nan("")));
  std::vector<double> best(static_cast<size_t>(S * R), std::numeric_limits<double>::infinity());
  std::vector<int> near; // the faces that reach inside the extent
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const Eigen::RowVector3i face = mesh.Faces.row(f);
    if (std::min({ d[face[0]], d[face[1]], d[face[2]] }) < options.Extent)
    {
      near.push_back(f);
    }
  }
  auto angleOf = [&](const Eigen::Vector3d& x)
  {
    const double a = std::atan2((x - centre).dot(side), (x - centre).dot(t));
    return a < 0.0 ? a + TwoPi : a;
  };
  for (int j = 0; j < R; ++j)
  {
    const double radius = options.Extent * (j + 1) / R;
    for (int f : near)
    {
      // The isoline's segment in face f: where d = radius on two of its edges.
      Eigen::Vector3d ends[2];
      int count = 0;
      for (int e = 0; e < 3 && count < 2; ++e)
      {
        const int a = mesh.Faces(f, e), b = mesh.Faces(f, (e + 1) % 3);
        if ((d[a] - radius) * (d[b] - radius) < 0.0)
        {
          const double w = (radius - d[a]) / (d[b] - d[a]);
          ends[count++] =
            (1.0 - w) * mesh.Vertices.row(a).transpose() + w * mesh.Vertices.row(b).transpose();
        }
      }
      if (count < 2)
      {
        continue;
      }
      const double a0 = angleOf(ends[0]);
      double span = angleOf(ends[1]) - a0;
      span = span > TwoPi / 2 ? span - TwoPi : span < -TwoPi / 2 ? span + TwoPi : span;
      for (int s = 0; s < S; ++s)
      {
        double offset = TwoPi * s / S - a0;
        offset = offset > TwoPi / 2 ? offset - TwoPi
          : offset < -TwoPi / 2     ? offset + TwoPi
                                    : offset;
        if (span == 0.0 || offset / span < 0.0 || offset / span > 1.0)
        {
          continue;
        }
        const Eigen::Vector3d x = ends[0] + (offset / span) * (ends[1] - ends[0]);
        const size_t i = static_cast<size_t>(s * R + j);
        if ((x - centre).norm() < best[i]) // the nearest crossing of that half-line
        {
          best[i] = (x - centre).norm();
          samples[i] = x;
        }
      }
    }
  }
  return samples;
}

void Report(const char* name, selfsim::TriangleMesh mesh, int repetitions, bool peer)
{
  selfsim::FaceMatrix oriented; // as vtkGeodesicFans does
  selfsim::OrientFaces(
    mesh.Vertices, mesh.Faces, selfsim::ComputeEdgeTopology(mesh.Faces), oriented, false);
  mesh.Faces = oriented;
  const auto setupStart = std::chrono::steady_clock::now();
  const selfsim::StraightestGeodesics geodesics(mesh.Vertices, mesh.Faces);
  const Eigen::MatrixXd normals =
    selfsim::VertexNormals(mesh.Vertices, mesh.Faces, selfsim::VertexNormalWeighting::Area);
  const double setup = Seconds(setupStart);
  selfsim::FanOptions options;
  options.Extent = 0.02 * selfsim::PrincipalBoxDiagonal(mesh.Vertices);
  selfsim::FanSignal geometry;
  geometry.Geometry = true;
  selfsim::FanSet fans;
  std::vector<double> build, map;
  for (int r = 0; r < repetitions; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    selfsim::ComputeFans(geodesics, normals, { geometry }, options, fans);
    build.push_back(Seconds(start));
  }
  const selfsim::FanView view = selfsim::ViewOf(fans);
  Eigen::VectorXd distance, rotation;
  Eigen::VectorXi shift;
  for (int r = 0; r < repetitions; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    selfsim::CompareToAll(view, r * 101 % view.Count, distance, shift, rotation);
    map.push_back(Seconds(start));
  }
  // One thread, pair by pair: the comparison's own rate.
  std::vector<double> work;
  const int pairs = 200000;
  double sink = 0.0;
  const auto serialStart = std::chrono::steady_clock::now();
  for (int i = 0; i < pairs; ++i)
  {
    sink += selfsim::CompareFans(view, i % view.Count, (i * 7919) % view.Count, work).Distance;
  }
  const double serial = Seconds(serialStart);
  // Quantised spokes (1024 codewords): training and coding once, then the map by lookups.
  selfsim::SpokeQuantizer quantizer;
  const auto trainStart = std::chrono::steady_clock::now();
  quantizer.Train(view, 1024);
  const double train = Seconds(trainStart);
  std::vector<std::uint16_t> codes;
  std::vector<float> errors;
  const auto encodeStart = std::chrono::steady_clock::now();
  quantizer.EncodeAll(view, codes, &errors);
  const double encode = Seconds(encodeStart);
  std::vector<double> asymmetric, symmetric;
  for (int r = 0; r < repetitions; ++r)
  {
    auto start = std::chrono::steady_clock::now();
    quantizer.CompareToAll(view, codes, errors, r * 101 % view.Count, distance, shift, rotation);
    asymmetric.push_back(Seconds(start));
    start = std::chrono::steady_clock::now();
    quantizer.CompareToAll(
      view, codes, errors, r * 101 % view.Count, distance, shift, rotation, true);
    symmetric.push_back(Seconds(start));
  }
  // The 50 nearest fans by the kd-tree over every rotation (16 principal components).
  selfsim::FanNeighbours tree;
  const auto treeStart = std::chrono::steady_clock::now();
  tree.Build(view, 16);
  const double treeBuild = Seconds(treeStart);
  std::vector<double> queries;
  for (int r = 0; r < 5 * repetitions; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    sink += tree.Query(view, r * 977 % view.Count, 50).size();
    queries.push_back(Seconds(start));
  }
  const int n = mesh.NumberOfVertices();
  std::printf("%s: %d vertices, %d faces (rings %.2f s)\n", name, n, mesh.NumberOfFaces(), setup);
  std::printf("  fans: %.3f s for all, %.0f fans/s (medians of %d, %d threads)\n", Median(build),
    n / Median(build), repetitions, omp_get_max_threads());
  std::printf("  similarity map (one vertex against all): %.1f ms, %.2g comparisons/s; one "
              "thread, pair by pair: %.2g comparisons/s (checksum %.3g)\n",
    1e3 * Median(map), n / Median(map), pairs / serial, sink);
  std::printf("  quantised map (1024 codewords; training %.2f s, coding %.3f s once): asymmetric "
              "%.1f ms (%.2g comparisons/s), symmetric table %.1f ms (%.2g/s); ratio exact / "
              "quantised map %.2f, %.2f\n",
    train, encode, 1e3 * Median(asymmetric), n / Median(asymmetric), 1e3 * Median(symmetric),
    n / Median(symmetric), Median(map) / Median(asymmetric), Median(map) / Median(symmetric));
  std::printf("  kd-tree over all rotations (%d points; build %.2f s once): the 50 nearest fans "
              "in %.3f ms, against the exact map's %.1f ms\n",
    tree.NumberOfPoints(), treeBuild, 1e3 * Median(queries), 1e3 * Median(map));
  if (!peer)
  {
    return;
  }
  selfsim::HeatGeodesicSolver heat;
  const auto factorStart = std::chrono::steady_clock::now();
  if (!heat.Precompute(mesh.Vertices, mesh.Faces))
  {
    std::printf("  peer: the heat factorisation failed\n");
    return;
  }
  const double factor = Seconds(factorStart);
  std::vector<double> peerFans;
  double offsets = 0.0;
  int compared = 0, missing = 0;
  for (int c = 0; c < 5; ++c)
  {
    const int centre = c * 997 % n;
    const auto start = std::chrono::steady_clock::now();
    const Eigen::VectorXd d = heat.Compute({ centre });
    const std::vector<Eigen::Vector3d> naive = IsolineFan(mesh, d, centre,
      fans.PolarBase.row(centre).transpose(), fans.Normals.row(centre).transpose(), options);
    peerFans.push_back(Seconds(start));
    std::vector<selfsim::SurfacePoint> points;
    std::vector<unsigned char> reached;
    selfsim::FanPoints(geodesics, centre, options, points, reached);
    for (size_t i = 0; i < naive.size(); ++i)
    {
      if (!reached[i] || !naive[i].allFinite())
      {
        missing += 1;
        continue;
      }
      offsets += (naive[i] - selfsim::SurfacePosition(mesh.Vertices, mesh.Faces, points[i])).norm();
      compared += 1;
    }
  }
  const double perFan = Median(peerFans);
  std::printf("  peer, fans from heat-geodesic isolines (a solve, the isolines within the extent "
              "and their points at the spokes' angles): %.1f ms a fan (factorisation %.2f s "
              "once): %.1f fans/s; ratio fans/s SelfSim/peer %.0f; its samples %.3g of the "
              "extent from ours on average (%d compared, %d missing in one of the two)\n",
    1e3 * perFan, factor, 1.0 / perFan, (n / Median(build)) * perFan,
    compared ? offsets / compared / options.Extent : 0.0, compared, missing);
}
} // namespace

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::printf("threads: %d\n", omp_get_max_threads());
  Report("icosphere", selfsim::test::Icosphere(quick ? 4 : 7), quick ? 1 : 5, !quick);
  if (quick)
  {
    return 0;
  }
  const std::string path = std::string(SELFSIM_SHARED_DATA_DIR) + "/vtk-data/turbineblade.ply";
  selfsim::TriangleMesh blade;
  if (!vtksys::SystemTools::FileExists(path) || !selfsim::test::LoadCleanMesh(path, blade))
  {
    std::printf("turbine blade: skipped (no %s)\n", path.c_str());
    return 0;
  }
  Report("turbine blade", blade, 5, true);
  return 0;
}
