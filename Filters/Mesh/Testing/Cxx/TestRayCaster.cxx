// SPDX-License-Identifier: GPL-3.0-or-later
// Embree ray casting against analytic shapes.
#include "selfsimRayCaster.h"
#include "selfsimTestMeshes.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

using namespace selfsim;

TEST(RayCaster, ChordsOfASphere)
{
  const TriangleMesh sphere = test::Icosphere(5, 2.0);
  RayCaster caster;
  ASSERT_TRUE(caster.Build(sphere.Vertices, sphere.Faces));
  EXPECT_NEAR(caster.GetOffset(), 1e-6 * 4.0 * std::sqrt(3.0), 1e-6);
  // From a surface point inward at angle α to the inward normal the chord is 2R cos α.
  for (int v : { 0, 100, 5000 })
  {
    const Eigen::Vector3d p = sphere.Vertices.row(v).transpose();
    const Eigen::Vector3d inward = -p.normalized();
    const Eigen::Vector3d tangent = inward.unitOrthogonal();
    for (double alpha : { 0.0, 0.3, 0.9 })
    {
      const Eigen::Vector3d direction = std::cos(alpha) * inward + std::sin(alpha) * tangent;
      const RayHit hit = caster.Cast(p, direction);
      ASSERT_TRUE(hit.IsHit());
      EXPECT_NEAR(hit.Distance, 4.0 * std::cos(alpha), 4e-3);
      EXPECT_TRUE(hit.FromInside);
      EXPECT_GE(hit.Barycentric[1], 0.0);
      EXPECT_GE(hit.Barycentric[2], 0.0);
      EXPECT_LE(hit.Barycentric[1] + hit.Barycentric[2], 1.0 + 1e-6);
    }
  }
  // From outside, towards the centre: hits the outside of the near side.
  const RayHit outside = caster.Cast(Eigen::Vector3d(5, 0, 0), Eigen::Vector3d(-1, 0, 0));
  ASSERT_TRUE(outside.IsHit());
  EXPECT_NEAR(outside.Distance, 3.0, 2e-3);
  EXPECT_FALSE(outside.FromInside);
  // Away from the sphere: a miss.
  const RayHit miss = caster.Cast(Eigen::Vector3d(5, 0, 0), Eigen::Vector3d(1, 0, 0));
  EXPECT_FALSE(miss.IsHit());
  EXPECT_TRUE(std::isinf(miss.Distance));
  // maxDistance cuts the ray short.
  EXPECT_FALSE(caster.Cast(Eigen::Vector3d(5, 0, 0), Eigen::Vector3d(-1, 0, 0), 2.5).IsHit());
}

TEST(RayCaster, ManyRaysDoNotDependOnThreadCount)
{
  const TriangleMesh torus = test::Torus(60, 30, 2.0, 0.7);
  RayCaster caster;
  ASSERT_TRUE(caster.Build(torus.Vertices, torus.Faces));
  const int count = 20000;
  Eigen::MatrixXd origins = Eigen::MatrixXd::Zero(count, 3);
  Eigen::MatrixXd directions(count, 3);
  for (int r = 0; r < count; ++r)
  {
    const double phi = 2.399963229728653 * r; // golden angle
    const double z = 1.0 - 2.0 * (r + 0.5) / count;
    const double rho = std::sqrt(1.0 - z * z);
    directions.row(r) << rho * std::cos(phi), rho * std::sin(phi), z;
  }
  Eigen::VectorXd d1, d2;
  Eigen::VectorXi f1, f2, in1, in2;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  caster.CastMany(origins, directions, d1, f1, in1);
  omp_set_num_threads(2);
  caster.CastMany(origins, directions, d2, f2, in2);
  omp_set_num_threads(threads);
  EXPECT_EQ(f1, f2);
  EXPECT_EQ(in1, in2);
  for (int r = 0; r < count; ++r)
  {
    EXPECT_EQ(d1[r], d2[r]);
  }
  // From the centre of the hole, horizontal rays hit the inner wall at R − r from outside.
  int horizontal = 0;
  for (int r = 0; r < count; ++r)
  {
    if (std::abs(directions(r, 2)) < 1e-3)
    {
      EXPECT_NEAR(d1[r], 1.3, 0.01);
      EXPECT_EQ(in1[r], 0);
      ++horizontal;
    }
  }
  EXPECT_GT(horizontal, 0);
}

TEST(RayCaster, EmptyMeshIsRefused)
{
  RayCaster caster;
  EXPECT_FALSE(caster.Build(VertexMatrix(0, 3), FaceMatrix(0, 3)));
  EXPECT_FALSE(caster.IsBuilt());
  EXPECT_FALSE(caster.Cast(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()).IsHit());
}

TEST(RayCaster, PacketsMatchSingleRays)
{
  const TriangleMesh sphere = test::Icosphere(4, 1.0);
  VertexMatrix far = sphere.Vertices;
  far.rowwise() += Eigen::RowVector3d(3e3, 0.0, -1e3); // float precision far from the origin
  RayCaster caster;
  ASSERT_TRUE(caster.Build(far, sphere.Faces));
  EXPECT_NEAR(caster.GetBoundingBoxDiagonal(), 2.0 * std::sqrt(3.0), 0.05);
  double origins[48], directions[48], distances[16];
  int faces[16];
  char inside[16];
  for (int lane = 0; lane < 13; ++lane)
  {
    const Eigen::Vector3d p = far.row(10 * lane).transpose();
    // Aim just off the centre: through it, the icosphere's antipodal vertex is hit exactly,
    // where even Embree's robust mode may let the ray through.
    const Eigen::Vector3d d = (Eigen::Vector3d(3e3 + 0.013, 0.007, -1e3 - 0.011) - p).normalized();
    for (int k = 0; k < 3; ++k)
    {
      origins[3 * lane + k] = p[k];
      directions[3 * lane + k] = d[k];
    }
  }
  caster.CastPacket(13, origins, directions, 10.0, distances, faces, inside);
  for (int lane = 0; lane < 13; ++lane)
  {
    const RayHit hit = caster.Cast(
      Eigen::Vector3d(origins + 3 * lane), Eigen::Vector3d(directions + 3 * lane), 10.0);
    EXPECT_EQ(faces[lane], hit.Face);
    EXPECT_NEAR(distances[lane], 2.0, 2e-3)
      << "lane " << lane << " face " << faces[lane]; // a diameter
    EXPECT_EQ(inside[lane], 1);
  }
}
