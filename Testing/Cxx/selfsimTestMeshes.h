// SPDX-License-Identifier: GPL-3.0-or-later
// Analytic test meshes shared by the SelfSim tests.
#ifndef selfsimTestMeshes_h
#define selfsimTestMeshes_h

#include "selfsimTriangleMesh.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <string>
#include <vector>

class vtkIdList;

class vtkPolyData;

namespace selfsim
{
namespace test
{
/// Subdivided icosahedron on the sphere of the given radius (levels 5 → 10242 vertices); with
/// projectToSphere false, only the 12 corners are on it and the faces stay flat (Figure 9).
TriangleMesh Icosphere(int levels, double radius = 1.0, bool projectToSphere = true);

/// Torus around the z axis, major radius R, minor radius r, n×m quads split in two.
TriangleMesh Torus(int n, int m, double R, double r);

/// Regular (n+1)×(n+1) grid on [0, size]², each square split along the same diagonal.
TriangleMesh Grid(int n, double size = 1.0);

/// Equilateral triangles covering about [−size/2, size/2]² with spacing h (rows offset by h/2).
TriangleMesh TriangularGrid(double size, double h);

/// Open cylinder around z, radius R, height H, n around, m along.
TriangleMesh Cylinder(int n, int m, double R, double H);

/// Latitude–longitude sphere: n around, m from pole to pole (a different tessellation from
/// the icosphere, with poles).
TriangleMesh UVSphere(int n, int m, double radius = 1.0);

/// Applies x ↦ s·Rx + t with R a fixed, generic rotation.
VertexMatrix RigidMotion(const VertexMatrix& V, double scale = 1.0);

/// vtkPolyData of a kernel mesh (triangles).
vtkSmartPointer<vtkPolyData> ToPolyData(const TriangleMesh& mesh);

/// Reads a mesh file and drops unreferenced points (so that peers see the same mesh); false
/// (and a message on stdout) when the file is missing or unreadable.
bool LoadCleanMesh(const std::string& path, TriangleMesh& mesh);

/// The similarity scenario shape: an ellipsoidal body (part 0), four thin long fingers (parts
/// 1–4) and four thicker short toes (parts 5–8) at quarter turns about x; a marching-cubes
/// surface of their union (so each protrusion meets the body in a concave crease), and every
/// vertex's part (the primitive it is nearest to).
struct Creature
{
  vtkSmartPointer<vtkPolyData> Mesh;
  std::vector<int> Part;
};

Creature MakeCreature();

/// Cells whose points all have the given part.
std::vector<vtkIdType> CellsOf(vtkPolyData* mesh, const std::vector<int>& part, int which);

/// A vtkIdList holding ids.
vtkSmartPointer<vtkIdList> IdList(const std::vector<vtkIdType>& ids);

/// Path of a file in the project's Data/ folder.
std::string DataFile(const std::string& name);

/// A fresh scratch path in the build tree for files a test writes.
std::string ScratchFile(const std::string& name);
} // namespace test
} // namespace selfsim

#endif
