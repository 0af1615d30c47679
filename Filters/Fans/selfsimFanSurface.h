// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimFanSurface.h
 * @brief The surface fans are traced on, built once per geometry: the faces oriented
 * consistently (closed components outward, for counter-clockwise angles), their straightest
 * geodesics and the unit area-weighted normals (Documentation/Algorithms.md §10.2–10.3).
 *
 * No VTK inside. Every fan filter (the fans, their spokes, fan smoothing) needs the same three
 * things from a mesh's points and cells and nothing from its attribute arrays, so a filter keeps
 * one FanSurfaceCache keyed on selfsim::GeometryKey and rebuilds only when the geometry changes.
 */
#ifndef selfsimFanSurface_h
#define selfsimFanSurface_h

#include "SelfSimFansModule.h"
#include "selfsimGeometryKey.h"
#include "selfsimStraightestGeodesics.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <memory>

namespace selfsim
{
struct FanSurface
{
  /// #F×3: the input's faces, consistently oriented.
  FaceMatrix Oriented;
  /// #V×3: unit area-weighted vertex normals of the oriented faces (zero rows for vertices in
  /// no face).
  Eigen::MatrixXd Normals;
  std::unique_ptr<const StraightestGeodesics> Geodesics;
};

/// The fan surface of (V #V×3, F #F×3).
SELFSIMFANS_EXPORT std::shared_ptr<const FanSurface> MakeFanSurface(
  const VertexMatrix& V, const FaceMatrix& F);

/// One filter's cached fan surface: Get rebuilds it when key differs from the cached key.
class SELFSIMFANS_EXPORT FanSurfaceCache
{
public:
  std::shared_ptr<const FanSurface> Get(
    const GeometryKey& key, const VertexMatrix& V, const FaceMatrix& F);
  void Clear();

private:
  GeometryKey Key;
  std::shared_ptr<const FanSurface> Surface;
};
} // namespace selfsim

#endif
