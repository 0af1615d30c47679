// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimFanSurface.h"

#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"

namespace selfsim
{
std::shared_ptr<const FanSurface> MakeFanSurface(const VertexMatrix& V, const FaceMatrix& F)
{
  auto surface = std::make_shared<FanSurface>();
  OrientFaces(V, F, ComputeEdgeTopology(F), surface->Oriented, false);
  surface->Normals = VertexNormals(V, surface->Oriented, VertexNormalWeighting::Area);
  surface->Geodesics = std::make_unique<const StraightestGeodesics>(V, surface->Oriented);
  return surface;
}

std::shared_ptr<const FanSurface> FanSurfaceCache::Get(
  const GeometryKey& key, const VertexMatrix& V, const FaceMatrix& F)
{
  if (!this->Surface || key.IsEmpty() || key != this->Key)
  {
    this->Surface.reset();
    this->Surface = MakeFanSurface(V, F);
    this->Key = key;
  }
  return this->Surface;
}

void FanSurfaceCache::Clear()
{
  this->Surface.reset();
  this->Key = GeometryKey();
}
} // namespace selfsim
