// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimRayCaster.h"

#include "selfsimMeshOperators.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>

namespace selfsim
{

struct RayCaster::Internals
{
  RTCDevice Device = nullptr;
  RTCScene Scene = nullptr;
  Eigen::MatrixXd FaceNormals;
  double Offset = 0.0;

  ~Internals()
  {
    if (this->Scene)
    {
      rtcReleaseScene(this->Scene);
    }
    if (this->Device)
    {
      rtcReleaseDevice(this->Device);
    }
  }
};

RayCaster::RayCaster() = default;
RayCaster::~RayCaster() = default;

bool RayCaster::IsBuilt() const
{
  return this->Impl != nullptr;
}

double RayCaster::GetOffset() const
{
  return this->Impl ? this->Impl->Offset : 0.0;
}

bool RayCaster::Build(const VertexMatrix& V, const FaceMatrix& F, double relativeOffset)
{
  this->Impl.reset();
  if (V.rows() == 0 || F.rows() == 0)
  {
    return false;
  }
  auto impl = std::make_unique<Internals>();
  impl->Device = rtcNewDevice(nullptr);
  if (!impl->Device)
  {
    return false;
  }
  impl->Scene = rtcNewScene(impl->Device);
  rtcSetSceneFlags(impl->Scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl->Scene, RTC_BUILD_QUALITY_HIGH);

  RTCGeometry geometry = rtcNewGeometry(impl->Device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
    RTC_FORMAT_FLOAT3, 3 * sizeof(float), static_cast<size_t>(V.rows())));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0,
    RTC_FORMAT_UINT3, 3 * sizeof(unsigned), static_cast<size_t>(F.rows())));
  if (!vertices || !indices)
  {
    rtcReleaseGeometry(geometry);
    return false;
  }
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      vertices[3 * v + d] = static_cast<float>(V(v, d));
    }
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      indices[3 * f + c] = static_cast<unsigned>(F(f, c));
    }
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl->Scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl->Scene);
  if (rtcGetDeviceError(impl->Device) != RTC_ERROR_NONE)
  {
    return false;
  }
  impl->FaceNormals = FaceNormals(V, F);
  impl->Offset = relativeOffset * BoundingBoxDiagonal(V);
  this->Impl = std::move(impl);
  return true;
}

RayHit RayCaster::Cast(
  const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double maxDistance) const
{
  RayHit result;
  if (!this->Impl)
  {
    return result;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit query;
  query.ray.org_x = static_cast<float>(origin[0]);
  query.ray.org_y = static_cast<float>(origin[1]);
  query.ray.org_z = static_cast<float>(origin[2]);
  query.ray.dir_x = static_cast<float>(direction[0]);
  query.ray.dir_y = static_cast<float>(direction[1]);
  query.ray.dir_z = static_cast<float>(direction[2]);
  query.ray.tnear = static_cast<float>(this->Impl->Offset / std::max(direction.norm(), 1e-300));
  query.ray.tfar = std::isfinite(maxDistance) ? static_cast<float>(maxDistance)
                                              : std::numeric_limits<float>::infinity();
  query.ray.time = 0.0f;
  query.ray.mask = 0xFFFFFFFFu;
  query.ray.id = 0;
  query.ray.flags = 0;
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(this->Impl->Scene, &context, &query);
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID)
  {
    return result;
  }
  result.Face = static_cast<int>(query.hit.primID);
  result.Distance = query.ray.tfar;
  result.U = query.hit.u;
  result.V = query.hit.v;
  result.FromInside = this->Impl->FaceNormals.row(result.Face).dot(direction) > 0.0;
  return result;
}

void RayCaster::CastMany(const Eigen::MatrixXd& origins, const Eigen::MatrixXd& directions,
  Eigen::VectorXd& distances, Eigen::VectorXi& faces, Eigen::VectorXi& fromInside) const
{
  const Eigen::Index count = origins.rows();
  distances.resize(count);
  faces.resize(count);
  fromInside.resize(count);
#pragma omp parallel for schedule(dynamic, 256)
  for (Eigen::Index r = 0; r < count; ++r)
  {
    const RayHit hit = this->Cast(origins.row(r).transpose(), directions.row(r).transpose());
    distances[r] = hit.Distance;
    faces[r] = hit.Face;
    fromInside[r] = hit.FromInside ? 1 : 0;
  }
}

} // namespace selfsim
