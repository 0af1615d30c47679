// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimHeatGeodesics.h
 * @brief Geodesic distances by the heat method (Crane, Weischedel, Wardetzky 2013).
 *
 * Precompute() assembles and factorises the three sparse systems once (heat flow with Neumann
 * and, on meshes with boundary, Dirichlet conditions; the Poisson problem); every Compute() is
 * then three back-substitutions, so brush reach, geodesic rings and semantic distances can ask
 * many queries of one mesh.
 */
#ifndef selfsimHeatGeodesics_h
#define selfsimHeatGeodesics_h

#include "SelfSimMeshModule.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/SparseCholesky>

#include <memory>
#include <vector>

namespace selfsim
{

class SELFSIMMESH_EXPORT HeatGeodesicSolver
{
public:
  HeatGeodesicSolver();
  ~HeatGeodesicSolver();
  HeatGeodesicSolver(const HeatGeodesicSolver&) = delete;
  HeatGeodesicSolver& operator=(const HeatGeodesicSolver&) = delete;

  /**
   * Factorises the systems for the mesh (V #V×3, F #F×3). The heat time is
   * timeFactor · h², h the mean edge length (Crane et al.: timeFactor = 1). On meshes with
   * boundary the heat flows with Neumann and Dirichlet conditions are averaged. With
   * intrinsicDelaunay, the operators are those of the mesh's intrinsic Delaunay triangulation
   * (selfsimIntrinsicDelaunay.h; barycentric vertex areas): the same surface and vertices,
   * but no negative cotangent weights, which keeps the method accurate on poor triangles.
   * Returns false (and leaves the solver empty) when a factorisation fails.
   */
  bool Precompute(const VertexMatrix& V, const FaceMatrix& F, double timeFactor = 1.0,
    bool intrinsicDelaunay = false);

  bool IsReady() const;

  /**
   * #V distances from the nearest of the source vertices: one solve with all sources in the
   * initial condition, shifted per connected component so that the smallest value over its
   * sources is 0. Vertices in components without a source (and unreferenced vertices) get
   * +infinity. Sources out of range are ignored.
   */
  Eigen::VectorXd Compute(const std::vector<int>& sources) const;

  /// The heat time used (mesh units squared).
  double GetTime() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace selfsim

#endif
