// SPDX-License-Identifier: GPL-3.0-or-later
// Per-face shape diameter against CGAL's sdf_values (raw values, postprocessing off on both
// sides; same cone angle, ray count and sampler) on real meshes.
#include "selfsimPolyDataConversion.h"
#include "selfsimShapeDiameter.h"
#include "selfsimTestCGAL.h"
#include "selfsimTestMeshes.h"
#include "vtkMeshReader.h"

#include <CGAL/mesh_segmentation.h>

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
using SurfaceMesh = selfsim::test::CGALMesh;

double Pearson(const std::vector<double>& a, const std::vector<double>& b)
{
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    ma += a[i] / n;
    mb += b[i] / n;
  }
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

void Compare(const std::string& file, int rays)
{
  selfsim::TriangleMesh mesh;
  ASSERT_TRUE(selfsim::test::LoadCleanMesh(selfsim::test::DataFile(file), mesh));
  SurfaceMesh cgal = selfsim::test::ToCGAL(mesh);
  auto sdf = cgal.add_property_map<SurfaceMesh::Face_index, double>("f:sdf", 0.0).first;
  const double cone = 2.0 * M_PI / 3.0;
  CGAL::sdf_values(cgal, sdf, cone, static_cast<std::size_t>(rays), false);

  selfsim::ShapeDiameterOptions options;
  options.ConeAngle = cone;
  options.NumberOfRays = rays;
  options.Sampler = selfsim::ConeSampler::Biased;
  const selfsim::ShapeDiameterResult ours =
    selfsim::ShapeDiameterPerFace(mesh.Vertices, mesh.Faces, options);

  std::vector<double> a, b;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const double theirs = sdf[SurfaceMesh::Face_index(static_cast<SurfaceMesh::size_type>(f))];
    if (theirs >= 0.0 && ours.Valid[f])
    {
      a.push_back(ours.Values[f]);
      b.push_back(theirs);
    }
  }
  const double r = Pearson(a, b);
  std::printf("%s, %d rays: %zu of %d faces compared, Pearson r = %.4f\n", file.c_str(), rays,
    a.size(), mesh.NumberOfFaces(), r);
  EXPECT_GT(a.size(), 0.98 * mesh.NumberOfFaces());
  EXPECT_GE(r, 0.95);
}
} // namespace

TEST(ShapeDiameterCGAL, HumanBody)
{
  Compare("human_man.obj", 25);
}

TEST(ShapeDiameterCGAL, FootBones)
{
  Compare("footbones.ply", 25);
}

TEST(ShapeDiameterCGAL, Joint)
{
  Compare("joint.off", 64);
}
