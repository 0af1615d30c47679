// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimShapeDiameter.h"

#include "selfsimMeshTopology.h"
#include "selfsimRayCaster.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace selfsim
{
namespace
{
constexpr double GoldenAngle = M_PI * (3.0 - 2.23606797749978969640917366873128);
/// Disk samplers cannot reach 180° (tan of a right angle): they stop just short of it.
constexpr double MaximumDiskCone = M_PI * 179.0 / 180.0;

/// Median of values (reordered), averaging the two middle ones for an even count (CGAL).
double Median(std::vector<double>& values)
{
  const size_t half = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<long>(half), values.end());
  double median = values[half];
  if (values.size() % 2 == 0)
  {
    median = 0.5 * (median + *std::max_element(values.begin(), values.begin() + static_cast<long>(half)));
  }
  return median;
}

/// CGAL's rule: weighted mean of the rays within 1.5 MAD of the median, else the median.
double RobustMean(const std::vector<std::pair<double, double>>& rays, std::vector<double>& scratch)
{
  if (rays.size() == 1)
  {
    return rays[0].first;
  }
  scratch.clear();
  for (const auto& ray : rays)
  {
    scratch.push_back(ray.first);
  }
  const double median = Median(scratch);
  scratch.clear();
  for (const auto& ray : rays)
  {
    scratch.push_back(std::abs(ray.first - median));
  }
  const double deviation = Median(scratch);
  double total = 0.0, weights = 0.0;
  for (const auto& ray : rays)
  {
    if (std::abs(ray.first - median) <= 1.5 * deviation)
    {
      total += ray.first * ray.second;
      weights += ray.second;
    }
  }
  return weights > 0.0 ? total / weights : median;
}

/// Neighbour lists (CSC-like) of the vertex graph, without the vertex itself.
void VertexNeighbours(const FaceMatrix& F, int numberOfVertices, Eigen::VectorXi& offsets,
  Eigen::VectorXi& neighbours)
{
  const SparseMatrix pattern = VertexAdjacencyPattern(F, numberOfVertices);
  offsets.resize(numberOfVertices + 1);
  neighbours.resize(pattern.nonZeros() - numberOfVertices);
  int fill = 0;
  for (int v = 0; v < numberOfVertices; ++v)
  {
    offsets[v] = fill;
    for (SparseMatrix::InnerIterator it(pattern, v); it; ++it)
    {
      if (it.row() != v)
      {
        neighbours[fill++] = static_cast<int>(it.row());
      }
    }
  }
  offsets[numberOfVertices] = fill;
  neighbours.conservativeResize(fill);
}

/// Consistent, outward faces (open patches by the centroid-volume guess).
FaceMatrix OutwardFaces(const VertexMatrix& V, const FaceMatrix& F)
{
  FaceMatrix oriented;
  OrientFaces(V, F, ComputeEdgeTopology(F), oriented, true);
  return oriented;
}
} // namespace

void ConeDirections(
  const ShapeDiameterOptions& options, Eigen::MatrixXd& localDirections, Eigen::VectorXd& weights)
{
  const int count = std::max(1, options.NumberOfRays);
  localDirections.resize(count, 3);
  weights.resize(count);
  const double cone = std::min(std::max(options.ConeAngle, 1e-6), M_PI);
  for (int i = 0; i < count; ++i)
  {
    const double azimuth = i * GoldenAngle;
    Eigen::Vector3d direction;
    double weight = 1.0;
    if (options.Sampler == ConeSampler::SolidAngle)
    {
      const double cosTheta = 1.0 - (i + 0.5) / count * (1.0 - std::cos(0.5 * cone));
      const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
      direction << sinTheta * std::cos(azimuth), sinTheta * std::sin(azimuth), cosTheta;
    }
    else
    {
      const double fraction = static_cast<double>(i) / count;
      const double radius =
        options.Sampler == ConeSampler::Uniform ? std::sqrt(fraction) : fraction;
      if (options.Sampler == ConeSampler::Uniform)
      {
        weight = std::exp(-0.5 * (radius / 3.0) * (radius / 3.0));
      }
      const double halfCone = 0.5 * std::min(cone, MaximumDiskCone);
      direction << std::sin(halfCone) * radius * std::cos(azimuth),
        std::sin(halfCone) * radius * std::sin(azimuth), std::cos(halfCone);
      direction.normalize();
    }
    localDirections.row(i) = direction.transpose();
    weights[i] = weight;
  }
}

ShapeDiameterResult ShapeDiameterAtPoints(const RayCaster& caster, const Eigen::MatrixXd& origins,
  const Eigen::MatrixXd& inwardAxes, const Eigen::MatrixXd& references,
  const Eigen::MatrixXd& localDirections,
  const Eigen::VectorXd& weights, bool rejectOutliers, bool useWeights,
  const ProgressCallback& progress)
{
  const int numberOfPoints = static_cast<int>(origins.rows());
  const int count = static_cast<int>(localDirections.rows());
  ShapeDiameterResult result;
  result.Values = Eigen::VectorXd::Zero(numberOfPoints);
  result.Valid = Eigen::VectorXi::Zero(numberOfPoints);
  long long rays = 0;
  // Blocks of about 1% let the calling thread report progress between parallel sweeps.
  const int blockSize = std::max(256, numberOfPoints / 100 + 1);
  for (int begin = 0; begin < numberOfPoints; begin += blockSize)
  {
    const int end = std::min(numberOfPoints, begin + blockSize);
#pragma omp parallel reduction(+ : rays)
    {
      Eigen::MatrixXd directions(count, 3);
      std::vector<double> distances(static_cast<size_t>(count));
      std::vector<int> faces(static_cast<size_t>(count));
      std::vector<char> inside(static_cast<size_t>(count));
      std::vector<std::pair<double, double>> accepted;
      std::vector<double> scratch;
#pragma omp for schedule(dynamic, 16)
      for (int p = begin; p < end; ++p)
      {
        const Eigen::Vector3d axis = inwardAxes.row(p).transpose();
        if (!(axis.squaredNorm() > 0.5))
        {
          continue;
        }
        Eigen::Vector3d u = axis.unitOrthogonal();
        if (references.rows() == numberOfPoints)
        {
          const Eigen::Vector3d r = references.row(p).transpose();
          const Eigen::Vector3d projected = r - r.dot(axis) * axis;
          if (projected.norm() > 1e-6 * r.norm())
          {
            u = projected.normalized();
          }
        }
        const Eigen::Vector3d w = axis.cross(u);
        for (int k = 0; k < count; ++k)
        {
          directions.row(k) = (localDirections(k, 0) * u + localDirections(k, 1) * w +
            localDirections(k, 2) * axis)
                                .transpose();
        }
        caster.CastBundle(origins.row(p).transpose(), directions,
          std::numeric_limits<double>::infinity(), distances.data(), faces.data(), inside.data());
        rays += count;
        accepted.clear();
        for (int k = 0; k < count; ++k)
        {
          if (faces[k] >= 0 && inside[k])
          {
            accepted.emplace_back(distances[k], useWeights ? weights[k] : 1.0);
          }
        }
        if (accepted.empty())
        {
          continue;
        }
        double value;
        if (rejectOutliers)
        {
          value = RobustMean(accepted, scratch);
        }
        else
        {
          double total = 0.0, sum = 0.0;
          for (const auto& ray : accepted)
          {
            total += ray.first * ray.second;
            sum += ray.second;
          }
          value = total / sum;
        }
        result.Values[p] = value;
        result.Valid[p] = 1;
      }
    }
    if (progress && !progress(static_cast<double>(end) / numberOfPoints))
    {
      break;
    }
  }
  result.NumberOfRays = rays;
  return result;
}

void FillInvalidFromNeighbours(const Eigen::VectorXi& offsets, const Eigen::VectorXi& adjacency,
  Eigen::VectorXd& values, const Eigen::VectorXi& valid)
{
  const Eigen::Index n = values.size();
  std::vector<char> known(static_cast<size_t>(n));
  double validSum = 0.0;
  long long validCount = 0;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    known[i] = valid[i] != 0;
    if (known[i])
    {
      validSum += values[i];
      ++validCount;
    }
  }
  // Sweep by rings: each pass fills the unknown samples next to known ones from the values
  // known before the pass, so the result does not depend on the order of the samples.
  std::vector<Eigen::Index> frontier;
  for (bool changed = true; changed;)
  {
    changed = false;
    frontier.clear();
    std::vector<double> filled;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      if (known[i])
      {
        continue;
      }
      double sum = 0.0;
      int neighbours = 0;
      for (int k = offsets[i]; k < offsets[i + 1]; ++k)
      {
        if (known[adjacency[k]])
        {
          sum += values[adjacency[k]];
          ++neighbours;
        }
      }
      if (neighbours > 0)
      {
        frontier.push_back(i);
        filled.push_back(sum / neighbours);
      }
    }
    for (size_t j = 0; j < frontier.size(); ++j)
    {
      values[frontier[j]] = filled[j];
      known[frontier[j]] = 1;
      changed = true;
    }
  }
  const double fallback = validCount > 0 ? validSum / static_cast<double>(validCount) : 0.0;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    if (!known[i])
    {
      values[i] = fallback;
    }
  }
}

ShapeDiameterResult ShapeDiameterPerVertex(const VertexMatrix& V, const FaceMatrix& F,
  const ShapeDiameterOptions& options, const ProgressCallback& progress)
{
  const FaceMatrix oriented = OutwardFaces(V, F);
  RayCaster caster;
  ShapeDiameterResult result;
  if (!caster.Build(V, oriented, options.RelativeOffset))
  {
    result.Values = Eigen::VectorXd::Zero(V.rows());
    result.Valid = Eigen::VectorXi::Zero(V.rows());
    return result;
  }
  const Eigen::MatrixXd axes = -VertexNormals(V, oriented, options.Normals);
  // Reference direction of a vertex: its edge to the next corner of its first incident face.
  const VertexFaceIncidence incidence = ComputeVertexFaceIncidence(oriented, static_cast<int>(V.rows()));
  Eigen::MatrixXd references = Eigen::MatrixXd::Zero(V.rows(), 3);
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    if (incidence.Offsets[v] < incidence.Offsets[v + 1])
    {
      const int corner = incidence.FaceCorners[incidence.Offsets[v]];
      references.row(v) = V.row(oriented(corner / 3, (corner % 3 + 1) % 3)) - V.row(v);
    }
  }
  Eigen::MatrixXd local;
  Eigen::VectorXd weights;
  ConeDirections(options, local, weights);
  result = ShapeDiameterAtPoints(caster, V, axes, references, local, weights,
    options.RejectOutliers, options.UseWeights, progress);
  Eigen::VectorXi offsets, neighbours;
  VertexNeighbours(oriented, static_cast<int>(V.rows()), offsets, neighbours);
  FillInvalidFromNeighbours(offsets, neighbours, result.Values, result.Valid);
  return result;
}

ShapeDiameterResult ShapeDiameterPerFace(const VertexMatrix& V, const FaceMatrix& F,
  const ShapeDiameterOptions& options, const ProgressCallback& progress)
{
  const FaceMatrix oriented = OutwardFaces(V, F);
  RayCaster caster;
  ShapeDiameterResult result;
  if (!caster.Build(V, oriented, options.RelativeOffset))
  {
    result.Values = Eigen::VectorXd::Zero(F.rows());
    result.Valid = Eigen::VectorXi::Zero(F.rows());
    return result;
  }
  Eigen::MatrixXd centroids(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    centroids.row(f) = (V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))) / 3.0;
  }
  const Eigen::MatrixXd axes = -FaceNormals(V, oriented);
  Eigen::MatrixXd references(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    references.row(f) = V.row(oriented(f, 1)) - V.row(oriented(f, 0));
  }
  Eigen::MatrixXd local;
  Eigen::VectorXd weights;
  ConeDirections(options, local, weights);
  result = ShapeDiameterAtPoints(caster, centroids, axes, references, local, weights,
    options.RejectOutliers, options.UseWeights, progress);
  // Face neighbours across two-face edges.
  const EdgeTopology topology = ComputeEdgeTopology(oriented);
  Eigen::VectorXi offsets(F.rows() + 1), neighbours(3 * F.rows());
  int fill = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    offsets[f] = fill;
    for (int c = 0; c < 3; ++c)
    {
      if (topology.FaceAdjacency(f, c) >= 0)
      {
        neighbours[fill++] = topology.FaceAdjacency(f, c);
      }
    }
  }
  offsets[F.rows()] = fill;
  FillInvalidFromNeighbours(offsets, neighbours, result.Values, result.Valid);
  return result;
}

} // namespace selfsim
