// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkHeatGeodesicDistance
 * @brief   Geodesic distance from a set of source points by the heat method.
 *
 * Computes, for every point, the geodesic distance along the surface to the nearest source
 * point with the heat method (Crane, Weischedel and Wardetzky, "Geodesics in heat", ACM TOG
 * 2013): a short heat flow from all sources at once (time TimeFactor·h², h the mean edge
 * length; Neumann and Dirichlet solutions averaged on meshes with boundary), its normalised
 * gradient, and a Poisson solve. The three factorisations are cached and reused as long as the
 * input's geometry (its points and cells) and TimeFactor do not change, so changing only the
 * sources costs three back-substitutions.
 *
 * Output arrays:
 * - `GeodesicDistance` (point data, vtkDoubleArray, 1 component, mesh units): 0 at the
 *   sources; −1 on points that no source can reach (other connected components, unused points).
 *
 * @warning The input must be a surface of polygons or triangle strips (triangulated
 * internally). Accuracy is that of the heat method: about 1% on well-shaped meshes, worse on
 * meshes with many obtuse triangles.
 *
 * @sa vtkMeshValidator vtkDijkstraGraphGeodesicPath
 */
#ifndef vtkHeatGeodesicDistance_h
#define vtkHeatGeodesicDistance_h

#include "SelfSimMeshModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>

class vtkIdList;

class SELFSIMMESH_EXPORT vtkHeatGeodesicDistance : public vtkPolyDataAlgorithm
{
public:
  static vtkHeatGeodesicDistance* New();
  vtkTypeMacro(vtkHeatGeodesicDistance, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Point ids of the sources (at least one is required). Default: empty.
  void SetSourcePointIds(vtkIdList* ids);
  vtkIdList* GetSourcePointIds();
  void AddSourcePointId(vtkIdType id);
  void RemoveAllSourcePointIds();
  ///@}

  ///@{
  /**
   * Heat time as a multiple of the squared mean edge length. Default 1 (the paper's choice),
   * range [0.01, 100]. Larger values give smoother, less accurate distances.
   */
  vtkSetClampMacro(TimeFactor, double, 0.01, 100.0);
  vtkGetMacro(TimeFactor, double);
  ///@}

  /// Number of times the factorisations were (re)built; tests use it to check the cache.
  vtkGetMacro(NumberOfFactorizations, int);

protected:
  vtkHeatGeodesicDistance();
  ~vtkHeatGeodesicDistance() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TimeFactor = 1.0;
  int NumberOfFactorizations = 0;
  vtkIdList* SourcePointIds;

private:
  vtkHeatGeodesicDistance(const vtkHeatGeodesicDistance&) = delete;
  void operator=(const vtkHeatGeodesicDistance&) = delete;

  struct Cache;
  std::unique_ptr<Cache> SolverCache;
};

#endif
