// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimSemanticSegments.h"

#include "selfsimError.h"
#include "selfsimHeatGeodesics.h"
#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"
#include "selfsimSemanticDescriptor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace selfsim
{
std::vector<std::vector<int>> SegmentsOfLabels(
  const FaceMatrix& F, const std::vector<int>& faceLabels, std::vector<int>& segmentLabels)
{
  if (static_cast<Eigen::Index>(faceLabels.size()) != F.rows())
  {
    throw Error("the labeling has " + std::to_string(faceLabels.size()) + " face labels for " +
      std::to_string(F.rows()) + " faces");
  }
  const EdgeTopology topology = ComputeEdgeTopology(F);
  std::vector<int> segmentOf(faceLabels.size(), -1);
  std::vector<std::vector<int>> segments;
  segmentLabels.clear();
  for (int seed = 0; seed < static_cast<int>(F.rows()); ++seed)
  {
    const int label = faceLabels[static_cast<size_t>(seed)];
    if (label < 0 || segmentOf[static_cast<size_t>(seed)] >= 0)
    {
      continue;
    }
    const int id = static_cast<int>(segments.size());
    segments.emplace_back();
    segmentLabels.push_back(label);
    std::vector<int> stack = { seed };
    segmentOf[static_cast<size_t>(seed)] = id;
    while (!stack.empty())
    {
      const int f = stack.back();
      stack.pop_back();
      segments.back().push_back(f);
      for (int c = 0; c < 3; ++c)
      {
        const int g = topology.FaceAdjacency(f, c);
        if (g >= 0 && segmentOf[static_cast<size_t>(g)] < 0 &&
          faceLabels[static_cast<size_t>(g)] == label)
        {
          segmentOf[static_cast<size_t>(g)] = id;
          stack.push_back(g);
        }
      }
    }
    std::sort(segments.back().begin(), segments.back().end());
  }
  return segments;
}

SegmentDistances MeasureSegments(const VertexMatrix& V, const FaceMatrix& F,
  const std::vector<std::vector<int>>& segments, const HeatGeodesicSolver& solver,
  std::uint64_t seed, bool normalize)
{
  if (segments.empty())
  {
    throw Error("there is no segment to describe");
  }
  // The segments as labels of their faces, so that they are sampled by the labels' rule.
  std::vector<int> faceSegment(static_cast<size_t>(F.rows()), -1);
  for (size_t s = 0; s < segments.size(); ++s)
  {
    for (int f : segments[s])
    {
      if (f < 0 || f >= F.rows())
      {
        throw Error("segment " + std::to_string(s) + " lists the face " + std::to_string(f) +
          " (the mesh has " + std::to_string(F.rows()) + ")");
      }
      faceSegment[static_cast<size_t>(f)] = static_cast<int>(s);
    }
  }
  const int m = static_cast<int>(segments.size());
  SegmentDistances result;
  result.Samples = SampleLabels(V, F, faceSegment, m, seed);
  const Eigen::MatrixXd fields =
    HeatSemanticDistances(solver, F, result.Samples, static_cast<int>(V.rows()));
  result.Normalization = normalize ? std::sqrt(FaceAreas(V, F).sum()) : 1.0;
  result.ToSegments.resize(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i)
  {
    const std::vector<SurfacePoint>& own = result.Samples[static_cast<size_t>(i)];
    Eigen::MatrixXd& table = result.ToSegments[static_cast<size_t>(i)];
    table.resize(static_cast<Eigen::Index>(own.size()), m);
    for (size_t k = 0; k < own.size(); ++k)
    {
      const Eigen::RowVectorXd values = InterpolateAt(F, fields, own[k]);
      table.row(static_cast<Eigen::Index>(k)) = values / result.Normalization;
    }
  }
  return result;
}

void DistanceMoments(const std::vector<double>& values, double* out)
{
  // Moments over the finite values (a sample another component's segment cannot reach has +∞
  // and is left out; none finite: NaN).
  double sum = 0.0;
  int count = 0;
  for (double x : values)
  {
    if (std::isfinite(x))
    {
      sum += x;
      ++count;
    }
  }
  if (count == 0)
  {
    std::fill(out, out + 4, std::numeric_limits<double>::quiet_NaN());
    return;
  }
  const double mean = sum / count;
  double m2 = 0.0, m3 = 0.0, m4 = 0.0;
  for (double x : values)
  {
    if (std::isfinite(x))
    {
      const double d = x - mean;
      m2 += d * d;
      m3 += d * d * d;
      m4 += d * d * d * d;
    }
  }
  m2 /= count;
  m3 /= count;
  m4 /= count;
  out[0] = mean;
  out[1] = std::sqrt(m2);
  const double tiny = 1e-24 * std::max(1.0, mean * mean);
  out[2] = m2 > tiny ? m3 / std::pow(m2, 1.5) : 0.0;
  out[3] = m2 > tiny ? m4 / (m2 * m2) - 3.0 : 0.0;
}

void SegmentFeatures(const SegmentDistances& distances, const std::vector<int>& labeling,
  int labels, int i, double* features, bool includeOwnSegment)
{
  const int m = distances.NumberOfSegments();
  if (static_cast<int>(labeling.size()) != m || i < 0 || i >= m)
  {
    throw Error("the labeling gives " + std::to_string(labeling.size()) + " labels for " +
      std::to_string(m) + " segments");
  }
  const Eigen::MatrixXd& table = distances.ToSegments[static_cast<size_t>(i)];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> values(static_cast<size_t>(table.rows()));
  for (int label = 0; label < labels; ++label)
  {
    double* out = features + 4 * label;
    bool present = false;
    std::fill(values.begin(), values.end(), std::numeric_limits<double>::infinity());
    for (int j = 0; j < m; ++j)
    {
      if (labeling[static_cast<size_t>(j)] != label || (j == i && !includeOwnSegment))
      {
        continue;
      }
      present = true;
      for (Eigen::Index k = 0; k < table.rows(); ++k)
      {
        values[static_cast<size_t>(k)] = std::min(values[static_cast<size_t>(k)], table(k, j));
      }
    }
    if (!present || values.empty())
    {
      std::fill(out, out + 4, nan);
      continue;
    }
    DistanceMoments(values, out);
  }
}

Eigen::MatrixXd SegmentSignalMoments(
  const SegmentDistances& distances, const FaceMatrix& F, const Eigen::MatrixXd& pointValues)
{
  const int m = distances.NumberOfSegments();
  Eigen::MatrixXd moments(m, 4 * pointValues.cols());
  for (Eigen::Index s = 0; s < pointValues.cols(); ++s)
  {
    const Eigen::VectorXd signal = pointValues.col(s);
    for (int i = 0; i < m; ++i)
    {
      const std::vector<SurfacePoint>& samples = distances.Samples[static_cast<size_t>(i)];
      std::vector<double> values(samples.size());
      for (size_t k = 0; k < samples.size(); ++k)
      {
        values[k] = InterpolateAt(F, signal, samples[k]);
      }
      double out[4];
      DistanceMoments(values, out);
      for (int q = 0; q < 4; ++q)
      {
        moments(i, 4 * s + q) = out[q];
      }
    }
  }
  return moments;
}
} // namespace selfsim
