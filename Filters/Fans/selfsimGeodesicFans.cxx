// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimGeodesicFans.h"

#include "selfsimError.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace selfsim
{
namespace
{
constexpr double TwoPi = 6.283185307179586476925286766559;

/// How one output component is made from its signal: value' = (value − Offset)·Scale.
struct Component
{
  int Signal = 0, Column = 0;
  double Offset = 0.0, Scale = 0.0;
};

std::vector<double> SampleLengths(const FanOptions& options)
{
  std::vector<double> lengths(static_cast<size_t>(options.Samples));
  for (int j = 0; j < options.Samples; ++j)
  {
    lengths[static_cast<size_t>(j)] = options.Extent * (j + 1) / options.Samples;
  }
  return lengths;
}

void CheckOptions(const FanOptions& options)
{
  if (options.Spokes < 3 || options.Spokes > 256 || options.Samples < 1 || options.Samples > 256 ||
    !(options.Extent > 0.0) || !std::isfinite(options.Extent))
  {
    throw Error("fans need 3 to 256 spokes, 1 to 256 samples per spoke and an extent > 0 (have " +
      std::to_string(options.Spokes) + ", " + std::to_string(options.Samples) + ", " +
      std::to_string(options.Extent) + ")");
  }
}
} // namespace

void FanPoints(const StraightestGeodesics& geodesics, int v, const FanOptions& options,
  std::vector<SurfacePoint>& points, std::vector<unsigned char>& mask,
  std::vector<std::vector<SurfacePoint>>* paths)
{
  CheckOptions(options);
  const int S = options.Spokes, R = options.Samples;
  const std::vector<double> lengths = SampleLengths(options);
  points.assign(static_cast<size_t>(S * R), SurfacePoint());
  mask.assign(static_cast<size_t>(S * R), 0);
  if (paths)
  {
    paths->assign(static_cast<size_t>(S), {});
  }
  for (int s = 0; s < S; ++s)
  {
    const int reached = geodesics.Trace(v, TwoPi * s / S, lengths.data(), R,
      points.data() + static_cast<size_t>(s * R), nullptr,
      paths ? &(*paths)[static_cast<size_t>(s)] : nullptr);
    std::fill_n(mask.begin() + s * R, reached, 1);
  }
}

bool ComputeFans(const StraightestGeodesics& geodesics, const Eigen::MatrixXd& normals,
  const std::vector<FanSignal>& signals, const FanOptions& options, FanSet& fans,
  const ProgressCallback& progress)
{
  CheckOptions(options);
  const int n = geodesics.NumberOfVertices();
  if (signals.empty())
  {
    throw Error("fans need at least one signal (geometry or a point array)");
  }
  const VertexMatrix& V = geodesics.GetVertices();
  const FaceMatrix& F = geodesics.GetFaces();
  std::vector<Component> components;
  bool geometry = false;
  for (size_t i = 0; i < signals.size(); ++i)
  {
    const FanSignal& signal = signals[i];
    if (!(signal.Weight > 0.0) || !std::isfinite(signal.Weight))
    {
      throw Error("signal " + std::to_string(i) + " has the weight " +
        std::to_string(signal.Weight) + " (weights are > 0)");
    }
    const int k = signal.Dimension();
    if (signal.Geometry)
    {
      geometry = true;
      // Each offset lies in [−r, r]: [0, 1/√3] after the shift and the scale.
      for (int c = 0; c < 3; ++c)
      {
        components.push_back({ static_cast<int>(i), c, -options.Extent,
          signal.Weight / (2.0 * options.Extent * std::sqrt(3.0)) });
      }
      continue;
    }
    if (signal.Values.rows() != n || k < 1 || !signal.Values.allFinite())
    {
      throw Error("signal " + std::to_string(i) + " has " + std::to_string(signal.Values.rows()) +
        " rows of " + std::to_string(k) + " finite values; it needs one row per vertex (" +
        std::to_string(n) + ")");
    }
    for (int c = 0; c < k; ++c)
    {
      const double low = n > 0 ? signal.Values.col(c).minCoeff() : 0.0;
      const double range = n > 0 ? signal.Values.col(c).maxCoeff() - low : 0.0;
      components.push_back({ static_cast<int>(i), c, low,
        range > 0.0 ? signal.Weight / (range * std::sqrt(static_cast<double>(k))) : 0.0 });
    }
  }
  const bool haveNormals = normals.rows() == n && normals.cols() == 3;
  if (geometry && !haveNormals)
  {
    throw Error("the geometry signal needs one normal per vertex");
  }
  const int S = options.Spokes, R = options.Samples, d = static_cast<int>(components.size());
  fans.Spokes = S;
  fans.Samples = R;
  fans.Dimension = d;
  fans.Values.setZero(n, static_cast<Eigen::Index>(S) * R * d);
  fans.Mask.setZero(n, static_cast<Eigen::Index>(S) * R);
  fans.PolarBase.setZero(n, 3);
  fans.Normals = haveNormals ? normals : Eigen::MatrixXd::Zero(n, 3);
  const std::vector<double> lengths = SampleLengths(options);

  const int block = std::max(1024, n / 100);
  for (int begin = 0; begin < n; begin += block)
  {
    const int end = std::min(n, begin + block);
#pragma omp parallel
    {
      std::vector<SurfacePoint> points(static_cast<size_t>(R));
#pragma omp for schedule(dynamic, 64)
      for (int v = begin; v < end; ++v)
      {
        const Eigen::Vector3d centre = V.row(v).transpose();
        const Eigen::Vector3d normal =
          haveNormals ? Eigen::Vector3d(normals.row(v).transpose()) : Eigen::Vector3d::Zero();
        float* values = fans.Values.row(v).data();
        unsigned char* mask = fans.Mask.row(v).data();
        for (int s = 0; s < S; ++s)
        {
          Eigen::Vector3d start = Eigen::Vector3d::Zero();
          const int reached =
            geodesics.Trace(v, TwoPi * s / S, lengths.data(), R, points.data(), &start);
          // The spoke's frame: its start direction in the plane ⊥ n, then b = t × n.
          Eigen::Vector3d tangent = start - start.dot(normal) * normal;
          tangent = tangent.norm() > 0.0 ? Eigen::Vector3d(tangent.normalized()) : tangent;
          const Eigen::Vector3d binormal = tangent.cross(normal);
          if (s == 0)
          {
            fans.PolarBase.row(v) = tangent.transpose();
          }
          for (int j = 0; j < reached; ++j)
          {
            const SurfacePoint& point = points[static_cast<size_t>(j)];
            mask[s * R + j] = 1;
            float* out = values + (static_cast<size_t>(s) * R + j) * d;
            const Eigen::Vector3d offset = SurfacePosition(V, F, point) - centre;
            const double frame[3] = { tangent.dot(offset), binormal.dot(offset),
              normal.dot(offset) };
            for (int c = 0; c < d; ++c)
            {
              const Component& component = components[static_cast<size_t>(c)];
              const FanSignal& signal = signals[static_cast<size_t>(component.Signal)];
              double value = 0.0;
              if (signal.Geometry)
              {
                value = frame[component.Column];
              }
              else
              {
                for (int corner = 0; corner < 3; ++corner)
                {
                  value += point.Barycentric[corner] *
                    signal.Values(F(point.Face, corner), component.Column);
                }
              }
              out[c] = static_cast<float>((value - component.Offset) * component.Scale);
            }
          }
        }
      }
    }
    if (progress && !progress(static_cast<double>(end) / n))
    {
      return false;
    }
  }
  return true;
}

void FanGaussianMeans(const StraightestGeodesics& geodesics, const FanOptions& options,
  double sigma, const std::vector<unsigned char>& selected, Eigen::MatrixXd& means)
{
  CheckOptions(options);
  if (!(sigma > 0.0) || !std::isfinite(sigma))
  {
    throw Error("the Gaussian's width must be > 0 (have " + std::to_string(sigma) + ")");
  }
  const VertexMatrix& V = geodesics.GetVertices();
  const FaceMatrix& F = geodesics.GetFaces();
  const int n = geodesics.NumberOfVertices(), S = options.Spokes, R = options.Samples;
  const std::vector<double> lengths = SampleLengths(options);
  std::vector<double> weights(lengths.size());
  for (size_t j = 0; j < lengths.size(); ++j)
  {
    weights[j] = std::exp(-lengths[j] * lengths[j] / (2.0 * sigma * sigma));
  }
  means = V;
#pragma omp parallel
  {
    std::vector<SurfacePoint> points(static_cast<size_t>(R));
#pragma omp for schedule(dynamic, 64)
    for (int v = 0; v < n; ++v)
    {
      if (static_cast<size_t>(v) >= selected.size() || !selected[static_cast<size_t>(v)])
      {
        continue;
      }
      Eigen::Vector3d sum = V.row(v).transpose();
      double total = 1.0;
      for (int s = 0; s < S; ++s)
      {
        const int reached = geodesics.Trace(v, TwoPi * s / S, lengths.data(), R, points.data());
        for (int j = 0; j < reached; ++j)
        {
          sum +=
            weights[static_cast<size_t>(j)] * SurfacePosition(V, F, points[static_cast<size_t>(j)]);
          total += weights[static_cast<size_t>(j)];
        }
      }
      means.row(v) = (sum / total).transpose();
    }
  }
}

namespace
{
bool AllAvailable(const unsigned char* mask, int count)
{
  return std::all_of(mask, mask + count, [](unsigned char m) { return m != 0; });
}

/// CompareFans with p's completeness known (CompareToAll checks it once, not once per q).
FanMatch CompareWith(const FanView& fans, int p, bool pComplete, int q, std::vector<double>& work)
{
  const int S = fans.Spokes, R = fans.Samples, d = fans.Dimension, per = R * d;
  work.resize(static_cast<size_t>(S));
  const float* P = fans.Values + static_cast<size_t>(p) * S * per;
  const float* Q = fans.Values + static_cast<size_t>(q) * S * per;
  const unsigned char* maskP = fans.Mask + static_cast<size_t>(p) * S * R;
  const unsigned char* maskQ = fans.Mask + static_cast<size_t>(q) * S * R;
  using Row = Eigen::Map<const Eigen::VectorXf>;
  const bool complete = pComplete && AllAvailable(maskQ, S * R);
  if (complete)
  {
    // q's spokes turned by k are two contiguous runs, Q[k..S) then Q[0..k): two long vector
    // differences per shift (float: the values are float, and 288 terms lose < 1e-5).
    const int all = S * per;
    for (int k = 0; k < S; ++k)
    {
      const int head = (S - k) * per;
      const float sum = (Row(P, head) - Row(Q + k * per, head)).squaredNorm() +
        (Row(P + head, all - head) - Row(Q, all - head)).squaredNorm();
      work[static_cast<size_t>(k)] = sum;
    }
  }
  else
  {
    for (int k = 0; k < S; ++k)
    {
      double sum = 0.0;
      int shared = 0;
      for (int s = 0; s < S; ++s)
      {
        const int t = (s + k) % S;
        for (int j = 0; j < R; ++j)
        {
          if (maskP[s * R + j] && maskQ[t * R + j])
          {
            ++shared;
            sum += (Row(P + (s * R + j) * d, d) - Row(Q + (t * R + j) * d, d))
                     .cast<double>()
                     .squaredNorm();
          }
        }
      }
      work[static_cast<size_t>(k)] = shared > 0 ? sum * (static_cast<double>(S) * R) / shared
                                                : std::numeric_limits<double>::infinity();
    }
  }
  return BestShift(work);
}
} // namespace

FanMatch CompareFans(const FanView& fans, int p, int q, std::vector<double>& work)
{
  const int perFan = fans.Spokes * fans.Samples;
  return CompareWith(
    fans, p, AllAvailable(fans.Mask + static_cast<size_t>(p) * perFan, perFan), q, work);
}

FanMatch BestShift(const std::vector<double>& shifts)
{
  const int S = static_cast<int>(shifts.size());
  FanMatch match;
  for (int k = 0; k < S; ++k)
  {
    if (shifts[static_cast<size_t>(k)] < match.Distance)
    {
      match.Distance = shifts[static_cast<size_t>(k)];
      match.Shift = k;
    }
  }
  if (!std::isfinite(match.Distance))
  {
    return match;
  }
  // Between spokes: the vertex of the parabola through the best shift and its neighbours.
  const double before = shifts[static_cast<size_t>((match.Shift + S - 1) % S)];
  const double after = shifts[static_cast<size_t>((match.Shift + 1) % S)];
  const double curvature = before - 2.0 * match.Distance + after;
  double delta = 0.0;
  if (std::isfinite(before) && std::isfinite(after) && curvature > 0.0)
  {
    delta = std::clamp(0.5 * (before - after) / curvature, -0.5, 0.5);
  }
  match.Rotation = TwoPi * (match.Shift + delta) / S;
  match.Rotation = match.Rotation < 0.0 ? match.Rotation + TwoPi : match.Rotation;
  match.Rotation = match.Rotation >= TwoPi ? match.Rotation - TwoPi : match.Rotation;
  return match;
}

void CompareToAll(const FanView& fans, int p, Eigen::VectorXd& distance, Eigen::VectorXi& shift,
  Eigen::VectorXd& rotation)
{
  const int n = fans.Count;
  distance.resize(n);
  shift.resize(n);
  rotation.resize(n);
  const int perFan = fans.Spokes * fans.Samples;
  const bool pComplete = AllAvailable(fans.Mask + static_cast<size_t>(p) * perFan, perFan);
#pragma omp parallel
  {
    std::vector<double> work;
#pragma omp for schedule(static, 1024)
    for (int q = 0; q < n; ++q)
    {
      const FanMatch match = CompareWith(fans, p, pComplete, q, work);
      distance[q] = match.Distance;
      shift[q] = match.Shift;
      rotation[q] = match.Rotation;
    }
  }
}
} // namespace selfsim
