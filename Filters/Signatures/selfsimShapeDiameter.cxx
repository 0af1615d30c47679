// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimShapeDiameter.h"

#include "selfsimMeshTopology.h"
#include "selfsimRayCaster.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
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
    median =
      0.5 * (median + *std::max_element(values.begin(), values.begin() + static_cast<long>(half)));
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
void VertexNeighbours(
  const FaceMatrix& F, int numberOfVertices, Eigen::VectorXi& offsets, Eigen::VectorXi& neighbours)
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

/// Orients the faces consistently and outward (open patches by the centroid-volume guess;
/// the edge topology does not change) and builds the ray caster on them. On failure the
/// result holds zeros for the samples and false is returned.
bool Prepare(const VertexMatrix& V, const FaceMatrix& F, const ShapeDiameterOptions& options,
  Eigen::Index samples, EdgeTopology& topology, FaceMatrix& oriented, RayCaster& caster,
  ShapeDiameterResult& result)
{
  topology = ComputeEdgeTopology(F);
  OrientFaces(V, F, topology, oriented, true);
  if (!caster.Build(V, oriented, options.RelativeOffset))
  {
    result.Values = Eigen::VectorXd::Zero(samples);
    result.Valid = Eigen::VectorXi::Zero(samples);
    return false;
  }
  return true;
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

namespace
{
/// Points in Morton (Z-curve) order of their positions: consecutive points are close, so
/// their rays along one local direction are nearly parallel and travel together.
std::vector<int> SpatialOrder(const Eigen::MatrixXd& points)
{
  const int n = static_cast<int>(points.rows());
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  if (n == 0)
  {
    return order;
  }
  const Eigen::RowVector3d low = points.colwise().minCoeff();
  const Eigen::RowVector3d span = (points.colwise().maxCoeff() - low).cwiseMax(1e-300);
  auto spread = [](std::uint64_t x)
  {
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
  };
  std::vector<std::uint64_t> codes(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    std::uint64_t code = 0;
    for (int d = 0; d < 3; ++d)
    {
      const double unit = (points(i, d) - low[d]) / span[d];
      const auto cell =
        static_cast<std::uint64_t>(std::min(2097151.0, std::max(0.0, unit * 2097151.0)));
      code |= spread(cell) << d;
    }
    codes[i] = code;
  }
  std::stable_sort(
    order.begin(), order.end(), [&codes](int a, int b) { return codes[a] < codes[b]; });
  return order;
}
} // namespace

ShapeDiameterResult ShapeDiameterAtPoints(const RayCaster& caster, const Eigen::MatrixXd& origins,
  const Eigen::MatrixXd& inwardAxes, const Eigen::MatrixXd& references,
  const Eigen::MatrixXd& localDirections, const Eigen::VectorXd& weights, bool rejectOutliers,
  bool useWeights, const ProgressCallback& progress)
{
  const int numberOfPoints = static_cast<int>(origins.rows());
  const int count = static_cast<int>(localDirections.rows());
  ShapeDiameterResult result;
  result.Values = Eigen::VectorXd::Zero(numberOfPoints);
  result.Valid = Eigen::VectorXi::Zero(numberOfPoints);
  // No chord is longer than the bounding-box diagonal (and coherent traversal wants finite
  // rays).
  const double maximumLength = 1.01 * caster.GetBoundingBoxDiagonal() + 2.0 * caster.GetOffset();

  // Samples that cast rays, in spatial order; packets take one local direction of 16
  // consecutive samples.
  std::vector<int> active;
  for (int p : SpatialOrder(origins))
  {
    if (inwardAxes.row(p).squaredNorm() > 0.5)
    {
      active.push_back(p);
    }
  }
  constexpr int PacketSize = 16;
  const int groups = static_cast<int>((active.size() + PacketSize - 1) / PacketSize);
  long long rays = 0;
  // Blocks of about 1% let the calling thread report progress between parallel sweeps.
  const int blockSize = std::max(16, groups / 100 + 1);
  for (int begin = 0; begin < groups; begin += blockSize)
  {
    const int end = std::min(groups, begin + blockSize);
#pragma omp parallel reduction(+ : rays)
    {
      // Per group: frames, then distances[lane][k].
      std::vector<Eigen::Matrix3d> frames(PacketSize);
      std::vector<double> distances(static_cast<size_t>(PacketSize * count));
      std::vector<int> faces(static_cast<size_t>(PacketSize * count));
      std::vector<char> inside(static_cast<size_t>(PacketSize * count));
      double packetOrigins[3 * PacketSize], packetDirections[3 * PacketSize];
      double packetDistances[PacketSize];
      int packetFaces[PacketSize];
      char packetInside[PacketSize];
      std::vector<std::pair<double, double>> accepted;
      std::vector<double> scratch;
#pragma omp for schedule(dynamic, 4)
      for (int group = begin; group < end; ++group)
      {
        const int first = group * PacketSize;
        const int lanes = std::min(PacketSize, static_cast<int>(active.size()) - first);
        for (int lane = 0; lane < lanes; ++lane)
        {
          const int p = active[first + lane];
          const Eigen::Vector3d axis = inwardAxes.row(p).transpose();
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
          frames[lane].col(0) = u;
          frames[lane].col(1) = axis.cross(u);
          frames[lane].col(2) = axis;
          for (int d = 0; d < 3; ++d)
          {
            packetOrigins[3 * lane + d] = origins(p, d);
          }
        }
        for (int k = 0; k < count; ++k)
        {
          const Eigen::Vector3d localDirection = localDirections.row(k).transpose();
          for (int lane = 0; lane < lanes; ++lane)
          {
            const Eigen::Vector3d direction = frames[lane] * localDirection;
            for (int d = 0; d < 3; ++d)
            {
              packetDirections[3 * lane + d] = direction[d];
            }
          }
          caster.CastPacket(lanes, packetOrigins, packetDirections, maximumLength, packetDistances,
            packetFaces, packetInside);
          for (int lane = 0; lane < lanes; ++lane)
          {
            distances[lane * count + k] = packetDistances[lane];
            faces[lane * count + k] = packetFaces[lane];
            inside[lane * count + k] = packetInside[lane];
          }
        }
        rays += static_cast<long long>(lanes) * count;
        for (int lane = 0; lane < lanes; ++lane)
        {
          const int p = active[first + lane];
          accepted.clear();
          for (int k = 0; k < count; ++k)
          {
            if (faces[lane * count + k] >= 0 && inside[lane * count + k])
            {
              accepted.emplace_back(distances[lane * count + k], useWeights ? weights[k] : 1.0);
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
    }
    if (progress && !progress(static_cast<double>(end) / groups))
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
  EdgeTopology topology;
  FaceMatrix oriented;
  RayCaster caster;
  ShapeDiameterResult result;
  if (!Prepare(V, F, options, V.rows(), topology, oriented, caster, result))
  {
    return result;
  }
  const Eigen::MatrixXd axes = -VertexNormals(V, oriented, options.Normals);
  // Reference direction of a vertex: its edge to the next corner of its first incident face.
  const VertexFaceIncidence incidence =
    ComputeVertexFaceIncidence(oriented, static_cast<int>(V.rows()));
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
  EdgeTopology topology;
  FaceMatrix oriented;
  RayCaster caster;
  ShapeDiameterResult result;
  if (!Prepare(V, F, options, F.rows(), topology, oriented, caster, result))
  {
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
