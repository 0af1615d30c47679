// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimRayCaster.h"

#include "selfsimMeshOperators.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace selfsim
{

struct RayCaster::Internals
{
  RTCDevice Device = nullptr;
  RTCScene Scene = nullptr;
  Eigen::MatrixXd FaceNormals;
  /// The scene is stored relative to the bounding-box centre: float coordinates then keep
  /// their precision however far the mesh sits from the origin.
  Eigen::Vector3d Center = Eigen::Vector3d::Zero();
  double Offset = 0.0;
  double Diagonal = 0.0;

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
  // Watertight traversal: without it (13% faster) rays through edges and vertices slip
  // between faces, measured as 0.6–1.6% changes of the shape diameter under rigid motions.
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
  impl->Center = 0.5 * (V.colwise().minCoeff() + V.colwise().maxCoeff()).transpose();
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      vertices[3 * v + d] = static_cast<float>(V(v, d) - impl->Center[d]);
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
  impl->Diagonal = BoundingBoxDiagonal(V);
  impl->Offset = relativeOffset * impl->Diagonal;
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
  const Eigen::Vector3d local = origin - this->Impl->Center;
  query.ray.org_x = static_cast<float>(local[0]);
  query.ray.org_y = static_cast<float>(local[1]);
  query.ray.org_z = static_cast<float>(local[2]);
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
  result.Barycentric = Eigen::Vector3d(1.0 - query.hit.u - query.hit.v, query.hit.u, query.hit.v);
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

double RayCaster::GetBoundingBoxDiagonal() const
{
  return this->Impl ? this->Impl->Diagonal : 0.0;
}

void RayCaster::CastPacket(int count, const double* origins, const double* directions,
  double maxDistance, double* distances, int* faces, char* fromInside) const
{
  if (!this->Impl)
  {
    for (int k = 0; k < count; ++k)
    {
      distances[k] = std::numeric_limits<double>::infinity();
      faces[k] = -1;
      fromInside[k] = 0;
    }
    return;
  }
  const float far = std::isfinite(maxDistance) ? static_cast<float>(maxDistance)
                                               : std::numeric_limits<float>::infinity();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[16];
  const Eigen::Vector3d& c = this->Impl->Center;
  for (int lane = 0; lane < 16; ++lane)
  {
    const int k = std::min(lane, count - 1);
    valid[lane] = lane < count ? -1 : 0;
    packet.ray.org_x[lane] = static_cast<float>(origins[3 * k] - c[0]);
    packet.ray.org_y[lane] = static_cast<float>(origins[3 * k + 1] - c[1]);
    packet.ray.org_z[lane] = static_cast<float>(origins[3 * k + 2] - c[2]);
    packet.ray.dir_x[lane] = static_cast<float>(directions[3 * k]);
    packet.ray.dir_y[lane] = static_cast<float>(directions[3 * k + 1]);
    packet.ray.dir_z[lane] = static_cast<float>(directions[3 * k + 2]);
    packet.ray.tnear[lane] = static_cast<float>(this->Impl->Offset);
    packet.ray.tfar[lane] = far;
    packet.ray.time[lane] = 0.0f;
    packet.ray.mask[lane] = 0xFFFFFFFFu;
    packet.ray.id[lane] = static_cast<unsigned>(lane);
    packet.ray.flags[lane] = 0;
    packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
    packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, this->Impl->Scene, &context, &packet);
  for (int k = 0; k < count; ++k)
  {
    if (packet.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID)
    {
      distances[k] = std::numeric_limits<double>::infinity();
      faces[k] = -1;
      fromInside[k] = 0;
      continue;
    }
    const int face = static_cast<int>(packet.hit.primID[k]);
    distances[k] = packet.ray.tfar[k];
    faces[k] = face;
    const Eigen::Vector3d d(directions[3 * k], directions[3 * k + 1], directions[3 * k + 2]);
    fromInside[k] = this->Impl->FaceNormals.row(face).dot(d) > 0.0 ? 1 : 0;
  }
}

} // namespace selfsim
