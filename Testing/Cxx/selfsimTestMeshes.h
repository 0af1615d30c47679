// SPDX-License-Identifier: GPL-3.0-or-later
// Analytic test meshes shared by the SelfSim tests.
#ifndef selfsimTestMeshes_h
#define selfsimTestMeshes_h

#include "selfsimTriangleMesh.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <map>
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

/// Open cylinder around z, radius R, height H, n around, m along; staggered rings (every other
/// ring turned by half a step) unless staggered is false, which gives the prism over the n-gon
/// (a strip of its faces then develops onto the plane as (perimeter length, height)).
TriangleMesh Cylinder(int n, int m, double R, double H, bool staggered = true);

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

/// A sphere (part 0, radius 0.6) with six equal protrusions (parts 1–6: capsules of radius 0.13
/// reaching 1.3 along +x, −x, +y, −y, +z, −z), as MakeCreature builds it.
Creature MakeJack();

/// The jack with the point array `Radius` (distance from the centre: the same on every
/// protrusion at a given height).
vtkSmartPointer<vtkPolyData> JackWithRadius();

/// A closed ring of 24 points around the jack's +x protrusion at x = 1 (radius 0.14, just
/// inside the surface); repeatFirst closes the polyline by repeating point 0.
vtkSmartPointer<vtkPolyData> JackRingPolyline(bool repeatFirst);

/// Cells whose points all have the given part.
std::vector<vtkIdType> CellsOf(vtkPolyData* mesh, const std::vector<int>& part, int which);

/// Intersection over union of a map's similar points (`Similar` > 0.5) with the points whose
/// part is in truth.
double IoU(vtkPolyData* output, const std::vector<int>& part, const std::vector<int>& truth);
/// The share of part `which`'s points that a map calls similar.
double FractionSimilar(vtkPolyData* output, const std::vector<int>& part, int which);
/// The largest share of similar points among the given parts.
double LargestShare(
  vtkPolyData* output, const std::vector<int>& part, const std::vector<int>& parts);
/// mesh with an SSDS of 30 scales from 64 rays (fast, little sampling noise between copies).
vtkSmartPointer<vtkPolyData> WithSSDS(vtkPolyData* mesh);
/// mesh with the default HKS.
vtkSmartPointer<vtkPolyData> WithHKS(vtkPolyData* mesh);

/// A vtkIdList holding ids.
vtkSmartPointer<vtkIdList> IdList(const std::vector<vtkIdType>& ids);

/// A PSB mesh (../shared/data/psb/off/<id>.off, cleaned) with its Kalogerakis labels (label
/// name → 0-based cell ids); false when the shared data is absent.
bool LoadPSB(const std::string& id, const std::string& category, vtkSmartPointer<vtkPolyData>& mesh,
  std::map<std::string, std::vector<vtkIdType>>& labels);

/// The connected pieces (through shared points) of the given cells, in the order of their
/// first cell in the list; each piece's cells sorted.
std::vector<std::vector<vtkIdType>> ConnectedPieces(
  vtkPolyData* mesh, const std::vector<vtkIdType>& cells);

/// The piece holding the first of the cells.
std::vector<vtkIdType> OnePiece(vtkPolyData* mesh, const std::vector<vtkIdType>& cells);

/// Path of a file in the project's Data/ folder.
std::string DataFile(const std::string& name);

/// A fresh scratch path in the build tree for files a test writes.
std::string ScratchFile(const std::string& name);
} // namespace test
} // namespace selfsim

#endif
