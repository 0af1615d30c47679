// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimRayCaster.h
 * @brief Closest-hit ray queries against a triangle mesh with Embree 3, shared by every filter
 * that casts rays (shape diameter, visibility, picking).
 *
 * The scene is built once; queries are const and thread-safe (call them from OpenMP or
 * vtkSMPTools workers). Ray origins are pushed off the surface by an offset relative to the
 * bounding-box diagonal, so results do not depend on the mesh's units.
 */
#ifndef selfsimRayCaster_h
#define selfsimRayCaster_h

#include "SelfSimMeshModule.h"
#include "selfsimSurfacePoint.h"
#include "selfsimTriangleMesh.h"

#include <limits>
#include <memory>

namespace selfsim
{

/// A hit is a surface point (Face −1 on a miss) at a distance along the ray.
struct RayHit : SurfacePoint
{
  /// Distance from the ray origin to the hit (+infinity on a miss).
  double Distance = std::numeric_limits<double>::infinity();
  /// True when the ray travels along the hit face's normal, i.e. meets it from the inside of an
  /// outward-oriented mesh (CGAL's acceptance test for the shape diameter).
  bool FromInside = false;

  bool IsHit() const { return this->Face >= 0; }
};

class SELFSIMMESH_EXPORT RayCaster
{
public:
  RayCaster();
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /**
   * Builds the acceleration structure for V (#V×3) and F (#F×3). relativeOffset times the
   * bounding-box diagonal is the distance skipped at the start of every ray (default 1e-6).
   * Returns false when Embree reports an error or the mesh is empty.
   */
  bool Build(const VertexMatrix& V, const FaceMatrix& F, double relativeOffset = 1e-6);

  bool IsBuilt() const;

  /// The absolute start offset of every ray (mesh units).
  double GetOffset() const;

  /// Closest hit along origin + s·direction for offset < s < maxDistance; direction need not be
  /// unit length (distances are in units of its length).
  RayHit Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
    double maxDistance = std::numeric_limits<double>::infinity()) const;

  /**
   * Casts #R rays (origins and directions #R×3, unit directions) in parallel; writes #R
   * distances (+infinity on a miss), hit faces (−1 on a miss) and FromInside flags. The result
   * does not depend on the number of threads.
   */
  void CastMany(const Eigen::MatrixXd& origins, const Eigen::MatrixXd& directions,
    Eigen::VectorXd& distances, Eigen::VectorXi& faces, Eigen::VectorXi& fromInside) const;

  /**
   * Casts up to 16 rays with their own origins and unit directions (count×3 row-major arrays)
   * as one packet of 16 (meant for nearly parallel rays from nearby points); fills count
   * distances (+infinity on a miss), hit faces (−1 on a miss) and FromInside flags.
   * Thread-safe; maxDistance bounds every ray.
   */
  void CastPacket(int count, const double* origins, const double* directions, double maxDistance,
    double* distances, int* faces, char* fromInside) const;

  /// The bounding-box diagonal of the scene (mesh units).
  double GetBoundingBoxDiagonal() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace selfsim

#endif
