// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimExactGeodesics.h"

#include "selfsimError.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <omp.h>

#include <atomic>
#include <limits>
#include <string>

namespace selfsim
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Traits = CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh>;
using ShortestPaths = CGAL::Surface_mesh_shortest_path<Traits>;
} // namespace

Eigen::MatrixXd ExactSemanticDistances(const VertexMatrix& V, const FaceMatrix& F,
  const std::vector<std::vector<SurfacePoint>>& samples, const ProgressCallback& progress)
{
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertices;
  vertices.reserve(static_cast<size_t>(V.rows()));
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    vertices.push_back(mesh.add_vertex(Kernel::Point_3(V(v, 0), V(v, 1), V(v, 2))));
  }
  std::vector<Mesh::Face_index> faces;
  faces.reserve(static_cast<size_t>(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    const Mesh::Face_index face = mesh.add_face(vertices[static_cast<size_t>(F(f, 0))],
      vertices[static_cast<size_t>(F(f, 1))], vertices[static_cast<size_t>(F(f, 2))]);
    if (face == Mesh::null_face())
    {
      throw Error("exact distances need a consistently oriented manifold surface, and face " +
        std::to_string(f) +
        " breaks it (a non-manifold edge or vertex, or a flipped face); "
        "repair the mesh or use the heat method");
    }
    faces.push_back(face);
  }
  const int sets = static_cast<int>(samples.size());
  Eigen::MatrixXd distances(V.rows(), sets);
  std::atomic<int> done{ 0 };
  std::atomic<bool> stop{ false };
  std::string failure; // the first error of a worker (an exception must not leave the loop)
  // A set per thread: each has its own sequence tree over the shared (read-only) mesh.
#pragma omp parallel for schedule(dynamic, 1)
  for (int set = 0; set < sets; ++set)
  {
    const std::vector<SurfacePoint>& own = samples[static_cast<size_t>(set)];
    if (own.empty() || stop)
    {
      distances.col(set).setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    try
    {
      ShortestPaths paths(mesh);
      for (const SurfacePoint& point : own)
      {
        const Eigen::Vector3d x = SurfacePosition(V, F, point);
        // Located again in CGAL's own corner order of the face.
        const auto location = CGAL::Polygon_mesh_processing::locate_in_face(
          Kernel::Point_3(x[0], x[1], x[2]), faces[static_cast<size_t>(point.Face)], mesh);
        paths.add_source_point(location.first, location.second);
      }
      paths.build_sequence_tree();
      for (Eigen::Index v = 0; v < V.rows(); ++v)
      {
        const Mesh::Vertex_index vertex = vertices[static_cast<size_t>(v)];
        const double d = mesh.is_isolated(vertex)
          ? -1.0
          : CGAL::to_double(paths.shortest_distance_to_source_points(vertex).first);
        distances(v, set) = d >= 0.0 ? d : std::numeric_limits<double>::infinity();
      }
    }
    catch (const std::exception& error) // CGAL's failed preconditions throw, as may allocation
    {
#pragma omp critical(selfsimExactGeodesicsFailure)
      if (failure.empty())
      {
        failure = error.what();
      }
      stop = true;
      continue;
    }
    const int finished = ++done;
    if (progress && omp_get_thread_num() == 0) // progress only from the calling thread
    {
      if (!progress(static_cast<double>(finished) / sets))
      {
        stop = true;
      }
    }
  }
  if (!failure.empty())
  {
    throw Error("exact distances failed: " + failure);
  }
  if (stop)
  {
    throw Error("stopped");
  }
  return distances;
}
} // namespace selfsim
