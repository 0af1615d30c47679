// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimFanNeighbours.h"

#include "selfsimError.h"

#include <Eigen/Eigenvalues>
#include <nanoflann.hpp>

#include <algorithm>
#include <string>
#include <unordered_set>

namespace selfsim
{
namespace
{
bool Complete(const FanView& fans, int v)
{
  const unsigned char* mask = fans.Mask + static_cast<size_t>(v) * fans.Spokes * fans.Samples;
  return std::all_of(
    mask, mask + fans.Spokes * fans.Samples, [](unsigned char m) { return m != 0; });
}

/// The reduced points as nanoflann reads them: Points is #points × components, row-major.
struct Cloud
{
  std::vector<float> Points;
  int Components = 0;
  size_t kdtree_get_point_count() const { return this->Points.size() / this->Components; }
  float kdtree_get_pt(size_t i, size_t d) const
  {
    return this->Points[i * static_cast<size_t>(this->Components) + d];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const
  {
    return false;
  }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud>, Cloud,
  -1, std::uint32_t>;
} // namespace

struct FanNeighbours::Internals
{
  Eigen::VectorXf Mean;
  /// (S·R·d) × components: the leading principal directions.
  Eigen::MatrixXf Directions;
  Cloud Points;
  /// Per point: its fan and its rotation (point = fan's spokes turned by the rotation).
  std::vector<int> Fan, Rotation;
  std::unique_ptr<Tree> Index;
};

FanNeighbours::FanNeighbours()
  : Impl(new Internals)
{
}

FanNeighbours::~FanNeighbours() = default;

int FanNeighbours::NumberOfPoints() const
{
  return static_cast<int>(this->Impl->Fan.size());
}

namespace
{
/// fan v's values with its spokes turned by k (spoke s takes spoke (s + k) mod S).
void Turned(const FanView& fans, int v, int k, float* out)
{
  const int S = fans.Spokes, per = fans.Samples * fans.Dimension;
  const float* values = fans.Values + static_cast<size_t>(v) * S * per;
  std::copy(values + k * per, values + S * per, out);
  std::copy(values, values + k * per, out + (S - k) * per);
}
} // namespace

void FanNeighbours::Build(const FanView& fans, int components)
{
  const int S = fans.Spokes, all = S * fans.Samples * fans.Dimension;
  if (components < 1 || components > all)
  {
    throw Error("fan neighbours need 1 to " + std::to_string(all) + " components (asked " +
      std::to_string(components) + ")");
  }
  std::vector<int> complete;
  for (int v = 0; v < fans.Count; ++v)
  {
    if (Complete(fans, v))
    {
      complete.push_back(v);
    }
  }
  if (complete.empty())
  {
    throw Error("no complete fan to index");
  }
  Internals& impl = *this->Impl;
  // Principal directions of at most 2000 fans drawn evenly, each in all its rotations.
  const size_t step = std::max<size_t>(1, complete.size() / 2000);
  std::vector<int> sample;
  for (size_t i = 0; i < complete.size(); i += step)
  {
    sample.push_back(complete[i]);
  }
  Eigen::MatrixXf training(all, static_cast<Eigen::Index>(sample.size()) * S);
  for (size_t i = 0; i < sample.size(); ++i)
  {
    for (int k = 0; k < S; ++k)
    {
      Turned(fans, sample[i], k, training.col(static_cast<Eigen::Index>(i) * S + k).data());
    }
  }
  impl.Mean = training.rowwise().mean();
  training.colwise() -= impl.Mean;
  // In double, one dot product per entry in a fixed order: the same directions (and tree)
  // whatever the thread count, which a parallel GEMM's blocking would not promise.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> centred =
    training.cast<double>(); // rows contiguous for the dot products
  Eigen::MatrixXd covariance(all, all);
#pragma omp parallel for schedule(dynamic, 4)
  for (int i = 0; i < all; ++i)
  {
    for (int j = 0; j <= i; ++j)
    {
      covariance(i, j) = covariance(j, i) = centred.row(i).dot(centred.row(j));
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(covariance);
  // Eigenvalues ascend: the last columns are the leading directions.
  impl.Directions = eigen.eigenvectors().rightCols(components).rowwise().reverse().cast<float>();

  const size_t points = complete.size() * static_cast<size_t>(S);
  impl.Points.Components = components;
  impl.Points.Points.assign(points * components, 0.0f);
  impl.Fan.resize(points);
  impl.Rotation.resize(points);
#pragma omp parallel
  {
    Eigen::VectorXf turned(all);
#pragma omp for schedule(static, 256)
    for (int i = 0; i < static_cast<int>(complete.size()); ++i)
    {
      for (int k = 0; k < S; ++k)
      {
        const size_t point = static_cast<size_t>(i) * S + k;
        Turned(fans, complete[static_cast<size_t>(i)], k, turned.data());
        Eigen::Map<Eigen::VectorXf>(impl.Points.Points.data() + point * components, components) =
          impl.Directions.transpose() * (turned - impl.Mean);
        impl.Fan[point] = complete[static_cast<size_t>(i)];
        impl.Rotation[point] = k;
      }
    }
  }
  impl.Index =
    std::make_unique<Tree>(components, impl.Points, nanoflann::KDTreeSingleIndexAdaptorParams(16));
}

std::vector<FanNeighbours::Neighbour> FanNeighbours::Query(
  const FanView& fans, int p, int count, int candidates) const
{
  const Internals& impl = *this->Impl;
  std::vector<Neighbour> found;
  std::vector<double> work;
  if (count <= 0)
  {
    return found;
  }
  if (!impl.Index || !Complete(fans, p))
  {
    // No tree, or a fan cut by a boundary (it is in no tree): compare with all.
    Eigen::VectorXd distance, rotation;
    Eigen::VectorXi shift;
    CompareToAll(fans, p, distance, shift, rotation);
    for (int q = 0; q < fans.Count; ++q)
    {
      found.push_back({ q, { distance[q], shift[q], rotation[q] } });
    }
  }
  else
  {
    const int all = fans.Spokes * fans.Samples * fans.Dimension;
    const Eigen::VectorXf query = impl.Directions.transpose() *
      (Eigen::Map<const Eigen::VectorXf>(fans.Values + static_cast<size_t>(p) * all, all) -
        impl.Mean);
    // The projection never lengthens a distance: once the farthest point retrieved projects
    // beyond the count-th exact D found, nothing left can be nearer. Until then, ask for more.
    const size_t points = impl.Fan.size();
    size_t asked = std::min(points, static_cast<size_t>(candidates > 0 ? candidates : 4 * count));
    std::vector<std::uint32_t> indices;
    std::vector<float> squared;
    std::unordered_set<int> seen;
    while (true)
    {
      indices.resize(asked);
      squared.resize(asked);
      const size_t got = impl.Index->knnSearch(query.data(), asked, indices.data(), squared.data());
      for (size_t i = 0; i < got; ++i)
      {
        const int q = impl.Fan[indices[i]];
        if (seen.insert(q).second)
        {
          found.push_back({ q, CompareFans(fans, p, q, work) });
        }
      }
      if (got < asked || asked >= points)
      {
        break; // every point retrieved
      }
      if (found.size() >= static_cast<size_t>(count))
      {
        std::vector<double> distances;
        for (const Neighbour& neighbour : found)
        {
          distances.push_back(neighbour.Match.Distance);
        }
        std::nth_element(distances.begin(), distances.begin() + (count - 1), distances.end());
        if (static_cast<double>(squared[got - 1]) >= distances[static_cast<size_t>(count - 1)])
        {
          break;
        }
      }
      asked = std::min(points, 2 * asked);
    }
  }
  const size_t kept = std::min(found.size(), static_cast<size_t>(count));
  std::partial_sort(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(kept), found.end(),
    [](const Neighbour& a, const Neighbour& b)
    {
      return a.Match.Distance < b.Match.Distance ||
        (a.Match.Distance == b.Match.Distance && a.Vertex < b.Vertex);
    });
  found.resize(kept);
  return found;
}
} // namespace selfsim
