// SPDX-License-Identifier: GPL-3.0-or-later
// The same mesh as a CGAL Surface_mesh, for tests and benchmarks against CGAL.
#ifndef selfsimTestCGAL_h
#define selfsimTestCGAL_h

#include "selfsimTriangleMesh.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

namespace selfsim
{
namespace test
{
using CGALKernel = CGAL::Simple_cartesian<double>;
using CGALMesh = CGAL::Surface_mesh<CGALKernel::Point_3>;

/// Vertex i and face f of mesh become vertex i and face f of the result.
inline CGALMesh ToCGAL(const TriangleMesh& mesh)
{
  CGALMesh result;
  std::vector<CGALMesh::Vertex_index> vertices;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    vertices.push_back(result.add_vertex(
      CGALKernel::Point_3(mesh.Vertices(v, 0), mesh.Vertices(v, 1), mesh.Vertices(v, 2))));
  }
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    result.add_face(
      vertices[mesh.Faces(f, 0)], vertices[mesh.Faces(f, 1)], vertices[mesh.Faces(f, 2)]);
  }
  return result;
}
} // namespace test
} // namespace selfsim

#endif
