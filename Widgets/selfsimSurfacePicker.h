// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSurfacePicker.h
 * @brief Picking a mesh's surface under a display position, with the caches the widgets share
 * (private to SelfSim::Widgets).
 *
 * The mesh is picked directly (a ray from the camera through the display position against an
 * Embree scene of its triangles, or a vtkStaticCellLocator when it has other cells), not through
 * the renderer's props, so any actor may show it (coloured by a filter downstream, say) as long
 * as it is not transformed. The scene or locator, the cell centroids and the edge adjacency are
 * rebuilt only when the mesh's points or cells change, not when a label array does.
 */
#ifndef selfsimSurfacePicker_h
#define selfsimSurfacePicker_h

#include "SelfSimWidgetsModule.h"
#include "selfsimDualGraph.h"
#include "selfsimGeometryKey.h"
#include "selfsimSurfacePoint.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <memory>
#include <vector>

class vtkPolyData;
class vtkRenderer;
class vtkStaticCellLocator;
class vtkStaticPointLocator;

namespace selfsim
{
class RayCaster;

/// A pick is a surface point (Face: the picked cell; Barycentric: the weights of its points 0,
/// 1, 2, exact for triangles, of the first three points for other cells) seen from a camera.
struct SurfacePick : SurfacePoint
{
  double Position[3] = { 0.0, 0.0, 0.0 };
  /// Unit normal of the picked cell, turned towards the viewer.
  double Normal[3] = { 0.0, 0.0, 1.0 };
};

class SELFSIMWIDGETS_EXPORT SurfacePicker
{
public:
  SurfacePicker();
  ~SurfacePicker();

  void SetMesh(vtkPolyData* mesh);
  vtkPolyData* GetMesh() const { return this->Mesh; }

  /// The surface under display position (x, y) of renderer; false when the ray misses.
  bool Pick(vtkRenderer* renderer, double x, double y, SurfacePick& pick);

  /// The bounding-box diagonal of the mesh.
  double Diagonal();

  /// Cells whose centroids lie within radius of centre (Euclidean reach), or whose shortest
  /// path from start through edge-adjacent cells' centroids is within radius (geodesic
  /// reach; start's own distance is that of its centroid from centre). Sorted.
  std::vector<vtkIdType> CellsWithin(
    const double centre[3], vtkIdType start, double radius, bool geodesic);

  /// Unit normal of a cell.
  void CellNormal(vtkIdType cell, double normal[3]);

private:
  /// Rebuilds the ray caster (or the locator) when the mesh's geometry changed.
  void Update();
  /// Builds the centroids and the edge adjacency (first dab after a geometry change).
  void UpdateNeighbourhoods();

  vtkSmartPointer<vtkPolyData> Mesh;
  /// The mesh's points and cells without its attributes (what the locator sees).
  vtkSmartPointer<vtkPolyData> Geometry;
  bool NeighbourhoodsBuilt = false;
  /// Picks cast one ray against an Embree scene of the triangles when every cell is a triangle,
  /// otherwise they intersect the line with a cell locator (strips, polygons, lines).
  std::unique_ptr<RayCaster> Rays;
  vtkSmartPointer<vtkStaticCellLocator> Locator;
  vtkSmartPointer<vtkStaticPointLocator> CentroidLocator;
  vtkSmartPointer<vtkPolyData> CentroidCloud;
  std::vector<double> Centroids;   // 3 per cell
  DualGraph CellGraph;             // cells sharing an edge
  std::vector<double> CellLengths; // per CellGraph entry: the distance between the centroids
  GraphDijkstra Search;
  GeometryKey CachedGeometry;
};
} // namespace selfsim

#endif
