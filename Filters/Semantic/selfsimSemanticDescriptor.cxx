// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimSemanticDescriptor.h"
#include "selfsimFiles.h"

#include "selfsimError.h"
#include "selfsimHeatGeodesics.h"
#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"
#include "selfsimSplitMix64.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace selfsim
{
void RequireManifoldEdges(const FaceMatrix& F)
{
  const EdgeTopology topology = ComputeEdgeTopology(F);
  int nonManifold = 0;
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    nonManifold += topology.EdgeFaceCount(e) > 2;
  }
  if (nonManifold > 0)
  {
    throw Error("the mesh has " + std::to_string(nonManifold) +
      " non-manifold edges (shared by more than two faces), across which geodesic distances are "
      "not defined; split or remove them first (vtkMeshValidator counts them)");
  }
}

int SemanticSampleCount(double labelArea, double meshArea)
{
  if (!(labelArea > 0.0) || !(meshArea > 0.0))
  {
    return 0;
  }
  return static_cast<int>(std::lround(10.0 + 100.0 * labelArea / meshArea));
}

std::vector<std::vector<SurfacePoint>> SampleLabels(const VertexMatrix& V, const FaceMatrix& F,
  const std::vector<int>& faceLabels, int labels, std::uint64_t seed)
{
  if (static_cast<Eigen::Index>(faceLabels.size()) != F.rows())
  {
    throw Error("the labeling has " + std::to_string(faceLabels.size()) + " face labels for " +
      std::to_string(F.rows()) + " faces");
  }
  const Eigen::VectorXd area = FaceAreas(V, F);
  const double total = area.sum();
  if (!(total > 0.0))
  {
    throw Error("the mesh has no area");
  }
  std::vector<std::vector<int>> faces(static_cast<size_t>(std::max(labels, 0)));
  for (size_t f = 0; f < faceLabels.size(); ++f)
  {
    const int label = faceLabels[f];
    if (label < -1 || label >= labels)
    {
      throw Error("face " + std::to_string(f) + " has the label " + std::to_string(label) +
        " (labels are 0.." + std::to_string(labels - 1) + ", or -1 for none)");
    }
    if (label >= 0)
    {
      faces[static_cast<size_t>(label)].push_back(static_cast<int>(f));
    }
  }
  std::vector<std::vector<SurfacePoint>> samples(faces.size());
  for (size_t label = 0; label < faces.size(); ++label)
  {
    const std::vector<int>& own = faces[label];
    std::vector<double> cumulative(own.size());
    double sum = 0.0;
    for (size_t i = 0; i < own.size(); ++i)
    {
      sum += area[own[i]];
      cumulative[i] = sum;
    }
    const int count = SemanticSampleCount(sum, total);
    SplitMix64 random{ seed * 0x9E3779B97F4A7C15ull + label };
    for (int k = 0; k < count; ++k)
    {
      const double at = random.Uniform() * sum;
      const size_t i =
        std::min(static_cast<size_t>(
                   std::upper_bound(cumulative.begin(), cumulative.end(), at) - cumulative.begin()),
          own.size() - 1);
      // Uniform in the triangle: √u1 picks the distance from corner 0 (Turk 1990).
      const double r = std::sqrt(random.Uniform()), u = random.Uniform();
      SurfacePoint point;
      point.Face = own[i];
      point.Barycentric = Eigen::Vector3d(1.0 - r, r * (1.0 - u), r * u);
      samples[label].push_back(point);
    }
  }
  return samples;
}

Eigen::MatrixXd HeatSemanticDistances(const HeatGeodesicSolver& solver, const FaceMatrix& F,
  const std::vector<std::vector<SurfacePoint>>& samples, int vertices)
{
  if (!solver.IsReady())
  {
    throw Error("the heat-method solver is not factorised");
  }
  const int labels = static_cast<int>(samples.size());
  Eigen::MatrixXd distances(vertices, labels);
  std::string failure; // the first error of a worker (an exception must not leave the loop)
  // A label per thread: the solves are independent back-substitutions of one factorisation.
#pragma omp parallel for schedule(dynamic, 1)
  for (int label = 0; label < labels; ++label)
  {
    const std::vector<SurfacePoint>& own = samples[static_cast<size_t>(label)];
    if (own.empty())
    {
      distances.col(label).setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    try
    {
      std::vector<int> sources;
      for (const SurfacePoint& point : own)
      {
        Eigen::Index corner = 0;
        point.Barycentric.maxCoeff(&corner);
        sources.push_back(F(point.Face, static_cast<int>(corner)));
      }
      std::sort(sources.begin(), sources.end());
      sources.erase(std::unique(sources.begin(), sources.end()), sources.end());
      distances.col(label) = solver.Compute(sources);
    }
    catch (const std::exception& error)
    {
#pragma omp critical(selfsimHeatSemanticFailure)
      if (failure.empty())
      {
        failure = error.what();
      }
    }
  }
  if (!failure.empty())
  {
    throw Error("heat-method distances failed: " + failure);
  }
  return distances;
}

std::string ReadKalogerakisLabels(
  std::istream& in, int faces, std::vector<std::string>& names, std::vector<int>& faceLabels)
{
  names.clear();
  faceLabels.assign(static_cast<size_t>(std::max(faces, 0)), -1);
  std::string name, line;
  int lineNumber = 0;
  while (std::getline(in, name))
  {
    ++lineNumber;
    name.erase(name.find_last_not_of(" \t\r") + 1);
    name.erase(0, name.find_first_not_of(" \t"));
    if (name.empty())
    {
      continue; // blank lines between blocks
    }
    if (name.find_first_not_of("0123456789 \t") == std::string::npos)
    {
      return "line " + std::to_string(lineNumber) + " holds face ids where a label name belongs";
    }
    if (!IsValidUtf8(name))
    {
      // Label names end up in JSON (classifiers) and XML (meshes), which hold UTF-8 only.
      return "line " + std::to_string(lineNumber) +
        ": the label name is not UTF-8 text (save the file as UTF-8)";
    }
    if (!std::getline(in, line))
    {
      return "the label '" + name + "' (line " + std::to_string(lineNumber) +
        ") has no line of face ids after it";
    }
    ++lineNumber;
    const auto known = std::find(names.begin(), names.end(), name);
    const int label = static_cast<int>(known - names.begin());
    if (known == names.end())
    {
      names.push_back(name);
    }
    std::istringstream ids(line);
    std::string token;
    while (ids >> token)
    {
      char* end = nullptr;
      const long long id = std::strtoll(token.c_str(), &end, 10);
      if (*end != '\0' || id < 1 || id > faces)
      {
        return "line " + std::to_string(lineNumber) + " lists the face '" + token +
          "' (face ids are 1.." + std::to_string(faces) + ")";
      }
      int& slot = faceLabels[static_cast<size_t>(id - 1)];
      if (slot >= 0)
      {
        return "face " + std::to_string(id) + " is listed twice (for '" +
          names[static_cast<size_t>(slot)] + "' and for '" + name + "')";
      }
      slot = label;
    }
  }
  if (names.empty())
  {
    return "the file holds no label";
  }
  const auto missing = std::find(faceLabels.begin(), faceLabels.end(), -1);
  if (missing != faceLabels.end())
  {
    return std::to_string(std::count(faceLabels.begin(), faceLabels.end(), -1)) +
      " faces have no label (the first: face " + std::to_string(missing - faceLabels.begin() + 1) +
      ")";
  }
  return {};
}
} // namespace selfsim
