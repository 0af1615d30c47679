// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimRingDescriptors.h"
#include "selfsimError.h"

#include "selfsimCurvature.h"
#include "selfsimMeshTopology.h"
#include "selfsimRings.h"
#include "selfsimSurfacePoint.h"

#include <Eigen/Eigenvalues>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

namespace selfsim
{
namespace
{
const std::vector<std::string> RingMetrics = { "DP", "ND" };
const std::vector<std::string> FieldMetrics = { "Mean", "Gauss", "SI", "CI", "SDF" };
const std::vector<std::string> Samplings = { "VERT", "SAL", "MIN", "MAX", "AVG", "MMA", "DIST",
  "HIST", "AS" };
/// Expanding descriptors without a metric, and their values per ring.
const std::vector<std::pair<std::string, std::vector<std::string>>> Expanding = { { "LEN", { "" } },
  { "AREA", { "" } }, { "FIT", { "Mean", "Gauss" } }, { "ANCE", { "Mean", "Gauss" } },
  { "MOV", { "" } } };

/// The statistics a sampling keeps, as (label, quantile or −1 mean / −2 std / −3 min / −4 max).
std::vector<std::pair<std::string, double>> Statistics(const std::string& sampling)
{
  if (sampling == "MIN")
    return { { "Min", 0.0 } };
  if (sampling == "MAX")
    return { { "Max", 1.0 } };
  if (sampling == "AVG")
    return { { "Avg", -1.0 } };
  if (sampling == "MMA")
    return { { "Min", 0.0 }, { "Max", 1.0 }, { "Avg", -1.0 } };
  if (sampling == "DIST")
    return { { "P0", 0.0 }, { "P10", 0.1 }, { "P50", 0.5 }, { "P90", 0.9 }, { "P100", 1.0 } };
  if (sampling == "HIST")
    return { { "P0", 0.0 }, { "P10", 0.1 }, { "P30", 0.3 }, { "P50", 0.5 }, { "P70", 0.7 },
      { "P90", 0.9 }, { "P100", 1.0 } };
  if (sampling == "AS")
    return { { "Mean", -1.0 }, { "StdDev", -2.0 } };
  if (sampling == "SAL")
    return { { "Saliency", -1.0 } };
  return { { "Value", -1.0 } };
}

/// Writes the statistics of values (sorted in place) to out.
void Summarise(std::vector<double>& values,
  const std::vector<std::pair<std::string, double>>& stats, double* out)
{
  std::sort(values.begin(), values.end());
  double mean = 0.0;
  for (double x : values)
  {
    mean += x;
  }
  mean /= static_cast<double>(values.size());
  for (size_t i = 0; i < stats.size(); ++i)
  {
    const double q = stats[i].second;
    if (q >= 0.0)
    {
      out[i] = values[static_cast<size_t>(std::lround(q * static_cast<double>(values.size() - 1)))];
    }
    else if (q == -1.0)
    {
      out[i] = mean;
    }
    else
    {
      double variance = 0.0;
      for (double x : values)
      {
        variance += (x - mean) * (x - mean);
      }
      out[i] = std::sqrt(variance / static_cast<double>(values.size()));
    }
  }
}

/// exp(−t) for t in [0, 2] by linear interpolation in a table of 4097 values (relative error
/// below 3e-8): SAL evaluates it for every vertex of a large neighbourhood at every scale.
double GaussianWeight(double t)
{
  static const std::vector<double> table = []
  {
    std::vector<double> values(4097);
    for (size_t i = 0; i < values.size(); ++i)
    {
      values[i] = std::exp(-2.0 * static_cast<double>(i) / 4096.0);
    }
    return values;
  }();
  const double at = t * 2048.0;
  const size_t i = std::min<size_t>(static_cast<size_t>(at), 4095);
  const double f = at - static_cast<double>(i);
  return table[i] + f * (table[i + 1] - table[i]);
}

/**
 * Vertices bucketed in a uniform grid (cells of a given size, CSR, positions copied in cell
 * order): the vertices within a Euclidean radius of a point, streaming through a few cells
 * instead of searching the mesh.
 */
class PointGrid
{
public:
  PointGrid(const VertexMatrix& V, double cell)
    : Cell(cell)
  {
    const Eigen::Index n = V.rows();
    this->Low = V.colwise().minCoeff().transpose();
    const Eigen::Vector3d extent = V.colwise().maxCoeff().transpose() - this->Low;
    // At most a few cells per vertex: a tiny ring spacing would otherwise ask for more cells
    // than an index holds. Larger cells only make a query stream through more points.
    const double most = std::max(8.0 * static_cast<double>(n), 65536.0);
    auto cells = [&extent](double size)
    { return (extent[0] / size + 1.0) * (extent[1] / size + 1.0) * (extent[2] / size + 1.0); };
    if (!std::isfinite(cells(this->Cell)))
    {
      // A cell of 1e-300, say: the count overflows; start from a cube root of the budget.
      this->Cell = std::max(extent.maxCoeff(), 1e-300) / std::cbrt(most);
    }
    while (cells(this->Cell) > most)
    {
      this->Cell *= 1.25 * std::cbrt(cells(this->Cell) / most);
    }
    for (int a = 0; a < 3; ++a)
    {
      this->Size[a] = std::max(1, static_cast<int>(extent[a] / this->Cell) + 1);
    }
    std::vector<int> cellOf(static_cast<size_t>(n));
    this->Offsets.assign(static_cast<size_t>(this->Size[0]) * this->Size[1] * this->Size[2] + 1, 0);
    for (Eigen::Index v = 0; v < n; ++v)
    {
      cellOf[static_cast<size_t>(v)] = this->CellIndex(V.row(v).transpose());
      ++this->Offsets[static_cast<size_t>(cellOf[static_cast<size_t>(v)]) + 1];
    }
    for (size_t c = 1; c < this->Offsets.size(); ++c)
    {
      this->Offsets[c] += this->Offsets[c - 1];
    }
    std::vector<int> fill(this->Offsets.begin(), this->Offsets.end() - 1);
    this->Ids.resize(static_cast<size_t>(n));
    this->Points.resize(static_cast<size_t>(n));
    for (Eigen::Index v = 0; v < n; ++v)
    {
      const int at = fill[static_cast<size_t>(cellOf[static_cast<size_t>(v)])]++;
      this->Ids[static_cast<size_t>(at)] = static_cast<int>(v);
      this->Points[static_cast<size_t>(at)] = V.row(v).transpose();
    }
  }

  /// (vertex, distance) of every vertex with |x − p| < radius, in a fixed order.
  void Near(const Eigen::Vector3d& p, double radius, std::vector<std::pair<int, double>>& out) const
  {
    out.clear();
    int low[3], high[3];
    for (int a = 0; a < 3; ++a)
    {
      low[a] = std::clamp(static_cast<int>(std::floor((p[a] - radius - this->Low[a]) / this->Cell)),
        0, this->Size[a] - 1);
      high[a] =
        std::clamp(static_cast<int>(std::floor((p[a] + radius - this->Low[a]) / this->Cell)), 0,
          this->Size[a] - 1);
    }
    const double limit = radius * radius;
    for (int z = low[2]; z <= high[2]; ++z)
    {
      for (int y = low[1]; y <= high[1]; ++y)
      {
        const size_t row = (static_cast<size_t>(z) * this->Size[1] + y) * this->Size[0];
        for (int i = this->Offsets[row + low[0]]; i < this->Offsets[row + high[0] + 1]; ++i)
        {
          const double d2 = (this->Points[static_cast<size_t>(i)] - p).squaredNorm();
          if (d2 < limit)
          {
            out.emplace_back(this->Ids[static_cast<size_t>(i)], std::sqrt(d2));
          }
        }
      }
    }
  }

private:
  int CellIndex(const Eigen::Vector3d& x) const
  {
    int index[3];
    for (int a = 0; a < 3; ++a)
    {
      index[a] =
        std::clamp(static_cast<int>((x[a] - this->Low[a]) / this->Cell), 0, this->Size[a] - 1);
    }
    // Fits an int: the constructor keeps the cell count below 8 per vertex.
    return (index[2] * this->Size[1] + index[1]) * this->Size[0] + index[0];
  }

  double Cell;
  Eigen::Vector3d Low;
  int Size[3] = { 1, 1, 1 };
  std::vector<int> Offsets, Ids;
  std::vector<Eigen::Vector3d> Points;
};

Eigen::Vector3d SampleNormal(const FaceMatrix& F, const Eigen::MatrixXd& N, const RingSample& s)
{
  const Eigen::Vector3d n = InterpolateAt(F, N, s).transpose();
  const double length = n.norm();
  return length > 0.0 ? Eigen::Vector3d(n / length) : n;
}

/// Signed angle of b from a, in the plane of a and the direction `towards`.
double SignedAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Eigen::Vector3d towards)
{
  towards -= towards.dot(a) * a;
  const double length = towards.norm();
  if (!(length > 0.0))
  {
    return 0.0;
  }
  towards /= length;
  return std::atan2(b.dot(towards), b.dot(a));
}
} // namespace

std::string RingMetricName(RingMetric metric)
{
  static const char* const names[] = { "", "DP", "ND", "Mean", "Gauss", "SI", "CI", "SDF" };
  return names[static_cast<int>(metric)];
}

std::string RingSamplingName(RingSampling sampling)
{
  static const char* const names[] = { "VERT", "SAL", "MIN", "MAX", "AVG", "MMA", "DIST", "HIST",
    "AS", "LEN", "AREA", "FIT", "ANCE", "MOV" };
  return names[static_cast<int>(sampling)];
}

bool RingDescriptorSpec::FieldMetric() const
{
  return this->Metric == RingMetric::Mean || this->Metric == RingMetric::Gauss ||
    this->Metric == RingMetric::SI || this->Metric == RingMetric::CI ||
    this->Metric == RingMetric::SDF;
}

VertexMatrix UmbrellaSmoothingStep(const VertexMatrix& V, const std::vector<int>& offsets,
  const std::vector<int>& neighbours, double step)
{
  VertexMatrix next = V;
#pragma omp parallel for schedule(static)
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    const int first = offsets[static_cast<size_t>(v)], last = offsets[static_cast<size_t>(v) + 1];
    if (last > first)
    {
      Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
      for (int i = first; i < last; ++i)
      {
        mean += V.row(neighbours[static_cast<size_t>(i)]);
      }
      next.row(v) += step * (mean / static_cast<double>(last - first) - V.row(v));
    }
  }
  return next;
}

std::string RingDescriptorSpec::ArrayName() const
{
  const std::string sampling = RingSamplingName(this->Sampling);
  return this->Metric == RingMetric::None ? sampling
                                          : RingMetricName(this->Metric) + "_" + sampling;
}

int RingDescriptorSpec::ComponentsPerRing() const
{
  if (this->Metric == RingMetric::None)
  {
    for (const auto& entry : Expanding)
    {
      if (entry.first == RingSamplingName(this->Sampling))
      {
        return static_cast<int>(entry.second.size());
      }
    }
    return 1;
  }
  return static_cast<int>(Statistics(RingSamplingName(this->Sampling)).size()) *
    (this->Metric == RingMetric::ND ? 2 : 1);
}

std::vector<std::string> RingDescriptorCatalogue()
{
  std::vector<std::string> names;
  for (const auto* metrics : { &RingMetrics, &FieldMetrics })
  {
    for (const std::string& metric : *metrics)
    {
      for (const std::string& sampling : Samplings)
      {
        if ((sampling == "VERT" || sampling == "SAL") && metrics == &RingMetrics)
        {
          continue; // DP and ND live on rings only: no vertex value to sample or smooth
        }
        names.push_back(metric + "-" + sampling);
      }
    }
  }
  for (const auto& entry : Expanding)
  {
    names.push_back(entry.first);
  }
  return names;
}

std::vector<std::string> SplitList(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ','))
  {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty())
    {
      items.push_back(item);
    }
  }
  return items;
}

std::string ParseRingDescriptor(const std::string& name, RingDescriptorSpec& spec)
{
  const std::vector<std::string> catalogue = RingDescriptorCatalogue();
  if (std::find(catalogue.begin(), catalogue.end(), name) == catalogue.end())
  {
    return "unknown descriptor '" + name + "' (see the catalogue: `selfsim rings --list`)";
  }
  const size_t dash = name.find('-');
  const std::string metric = dash == std::string::npos ? std::string() : name.substr(0, dash);
  const std::string sampling = dash == std::string::npos ? name : name.substr(dash + 1);
  spec = RingDescriptorSpec();
  for (int m = 0; m <= static_cast<int>(RingMetric::SDF); ++m)
  {
    if (RingMetricName(static_cast<RingMetric>(m)) == metric)
    {
      spec.Metric = static_cast<RingMetric>(m);
    }
  }
  for (int s = 0; s <= static_cast<int>(RingSampling::MOV); ++s)
  {
    if (RingSamplingName(static_cast<RingSampling>(s)) == sampling)
    {
      spec.Sampling = static_cast<RingSampling>(s);
    }
  }
  return {};
}

std::vector<std::string> RingDescriptorComponentNames(const RingDescriptorSpec& spec, int rings)
{
  std::vector<std::string> names;
  if (!spec.PerRing())
  {
    return { "Value" };
  }
  for (int k = 1; k <= rings; ++k)
  {
    const std::string ring = "R" + std::to_string(k);
    if (spec.Metric == RingMetric::None)
    {
      for (const auto& entry : Expanding)
      {
        if (entry.first == RingSamplingName(spec.Sampling))
        {
          for (const std::string& value : entry.second)
          {
            names.push_back(value.empty() ? ring : ring + "_" + value);
          }
        }
      }
      continue;
    }
    for (int angle = 1; angle <= (spec.Metric == RingMetric::ND ? 2 : 1); ++angle)
    {
      const std::string prefix =
        spec.Metric == RingMetric::ND ? "ND" + std::to_string(angle) + "_" : "";
      for (const auto& stat : Statistics(RingSamplingName(spec.Sampling)))
      {
        names.push_back(prefix + ring + "_" + stat.first);
      }
    }
  }
  return names;
}

namespace
{
/// What every vertex of one ComputeRingDescriptors call reads (the phases' shared inputs).
struct RingContext
{
  const VertexMatrix& V;
  const FaceMatrix& F;
  const Eigen::MatrixXd& N;
  const std::map<std::string, Eigen::VectorXd>& Fields;
  const std::vector<RingDescriptorSpec>& Specs;
  const RingDescriptorOptions& Options;
  std::vector<std::vector<std::pair<std::string, double>>> Stats;
  // Per spec: its metric's vertex field (null for none) and its values per ring, looked up once.
  std::vector<const Eigen::VectorXd*> SpecField;
  std::vector<int> SpecComponents;
  // SAL: the fields, their slots, and the scales m·r (m ≤ 2R) with their 1/m².
  std::unique_ptr<PointGrid> Grid;
  std::vector<const Eigen::VectorXd*> SalientFields;
  std::vector<int> SalientSlot, ScaleSlot, ScaleMultiple;
  std::vector<double> InverseSquare;
  bool Saliency = false, NeedArea = false, Fitting = false;
  // MOV: the distance each vertex moved after ring k's smoothing, over the ring spacing.
  Eigen::MatrixXd Movement;
};

/// One thread's buffers.
struct RingWorkspace
{
  std::vector<Ring> Rings;
  std::vector<double> Samples, Second, Weights;
  std::vector<Eigen::Vector3d> Normals, Points;
  std::vector<std::pair<int, double>> Near;
  std::vector<int> Region;
  std::vector<unsigned char> RegionLevel;
  std::vector<double> GaussianSum, GaussianWeight;
  std::vector<double> RingRow; // one descriptor's values at one ring
};

/// SAL (Lee et al.): Gaussian-weighted means of the fields at σ = ρ_k and 2σ, each over the
/// vertices within 2σ; the scales are multiples m·r, m ≤ 2R.
void PlanSaliency(RingContext& context)
{
  const int R = context.Options.NumberOfRings;
  const std::vector<RingDescriptorSpec>& specs = context.Specs;
  context.Saliency = std::any_of(specs.begin(), specs.end(),
    [](const RingDescriptorSpec& spec) { return spec.Sampling == RingSampling::SAL; });
  // Euclidean rings: SAL sums over the vertices within the distance, as Lee et al. do (a grid
  // is several times faster than searching the mesh for so large a neighbourhood); geodesic
  // rings keep the sampler's own neighbourhood.
  if (context.Saliency && context.Options.Sampler == RingSampler::Sphere)
  {
    // Cells of an eighth of the query radius (4R·r): about 17×17 rows of cells per query.
    context.Grid =
      std::make_unique<PointGrid>(context.V, std::max(0.5 * R * context.Options.Spacing, 1e-300));
  }
  context.SalientSlot.assign(specs.size(), -1);
  for (size_t d = 0; d < specs.size(); ++d)
  {
    if (specs[d].Sampling == RingSampling::SAL)
    {
      context.SalientSlot[d] = static_cast<int>(context.SalientFields.size());
      context.SalientFields.push_back(&context.Fields.at(RingMetricName(specs[d].Metric)));
    }
  }
  context.ScaleSlot.assign(static_cast<size_t>(2 * R + 1), -1);
  for (int k = 1; k <= R; ++k)
  {
    for (int m : { k, 2 * k })
    {
      if (context.ScaleSlot[static_cast<size_t>(m)] < 0)
      {
        context.ScaleSlot[static_cast<size_t>(m)] = static_cast<int>(context.ScaleMultiple.size());
        context.ScaleMultiple.push_back(m);
        context.InverseSquare.push_back(1.0 / (static_cast<double>(m) * m));
      }
    }
  }
}

/// SAL at vertex v: every scale and every SAL field at once, in one pass over the largest
/// neighbourhood (the surround's 2σ cut-off at the last ring, 4R·r).
void SaliencySums(const RingContext& context, const SurfaceRings& sampler,
  SurfaceRings::Scratch& scratch, int v, RingWorkspace& work)
{
  const RingDescriptorOptions& options = context.Options;
  const double reach = 4.0 * options.NumberOfRings * options.Spacing;
  if (context.Grid)
  {
    context.Grid->Near(context.V.row(v).transpose(), reach, work.Near);
  }
  else
  {
    sampler.Neighbourhood(v, reach, scratch, work.Near);
  }
  const size_t scales = context.ScaleMultiple.size();
  work.GaussianSum.assign(context.SalientFields.size() * scales, 0.0);
  work.GaussianWeight.assign(scales, 0.0);
  for (const auto& [x, distance] : work.Near)
  {
    const double q = distance * distance / (2.0 * options.Spacing * options.Spacing);
    for (size_t j = 0; j < scales; ++j)
    {
      // exp(−d²/2σ²) for σ = m·r, cut off at d = 2σ (t < 2), from a table.
      const double t = q * context.InverseSquare[j];
      if (t < 2.0)
      {
        const double w = GaussianWeight(t);
        work.GaussianWeight[j] += w;
        for (size_t i = 0; i < context.SalientFields.size(); ++i)
        {
          work.GaussianSum[i * scales + j] += w * (*context.SalientFields[i])[x];
        }
      }
    }
  }
}

/// MOV: umbrella smoothing, 3 iterations per ring, step 1/3; the distance each vertex moved
/// after ring k's iterations, over the ring spacing (#V×R).
Eigen::MatrixXd RingMovement(const VertexMatrix& V, const FaceMatrix& F, int R, double spacing)
{
  const int n = static_cast<int>(V.rows());
  std::vector<int> offsets, neighbours;
  VertexNeighbours(F, n, offsets, neighbours);
  Eigen::MatrixXd movement(n, R);
  Eigen::MatrixXd X = V;
  for (int k = 0; k < R; ++k)
  {
    for (int iteration = 0; iteration < 3; ++iteration)
    {
      X = UmbrellaSmoothingStep(X, offsets, neighbours, 1.0 / 3.0);
    }
    movement.col(k) = (X - V).rowwise().norm() / spacing;
  }
  return movement;
}

/// FIT (the vertices inside ring k and its samples, weighted by exp(−(d/ρ)²), a quadratic
/// patch) or ANCE (the vertex and ring k's samples with their normals, a cubic patch): H, K.
void PatchCurvatures(const RingContext& context, RingWorkspace& work, int v, const Ring& ring,
  int k, double radius, bool fit, double* row)
{
  const Eigen::Vector3d p = context.V.row(v).transpose();
  const Eigen::Vector3d normal = context.N.row(v).transpose();
  work.Points.clear();
  work.Weights.clear();
  work.Normals.clear();
  if (fit)
  {
    for (size_t i = 0; i < work.Region.size(); ++i)
    {
      if (work.RegionLevel[i] <= k && work.Region[i] != v)
      {
        work.Points.push_back(context.V.row(work.Region[i]).transpose());
      }
    }
  }
  for (const RingSample& s : ring.Samples)
  {
    work.Points.push_back(s.Point);
    if (!fit)
    {
      work.Normals.push_back(SampleNormal(context.F, context.N, s));
    }
  }
  for (const Eigen::Vector3d& q : work.Points)
  {
    const double d = (q - p).norm() / radius;
    work.Weights.push_back(std::exp(-d * d));
  }
  double H = 0.0, K = 0.0;
  if (fit)
  {
    FitQuadraticPatch(p, normal, work.Points, work.Weights, H, K);
  }
  else
  {
    FitCubicPatch(p, normal, work.Points, work.Normals, H, K);
  }
  row[0] = H;
  row[1] = K;
}

/// ND: the angles between the normal at v and the normals along the ring, and between
/// consecutive ring normals (two summaries, one after the other in row).
void NormalDifferences(const RingContext& context, RingWorkspace& work, int v, const Ring& ring,
  const std::vector<std::pair<std::string, double>>& stats, double* row)
{
  const Eigen::Vector3d p = context.V.row(v).transpose();
  const Eigen::Vector3d normal = context.N.row(v).transpose();
  work.Normals.clear();
  work.Samples.clear();
  work.Second.clear();
  for (const RingSample& s : ring.Samples)
  {
    work.Normals.push_back(SampleNormal(context.F, context.N, s));
    work.Samples.push_back(SignedAngle(normal, work.Normals.back(), s.Point - p));
  }
  for (size_t loop = 0; loop + 1 < ring.LoopStart.size(); ++loop)
  {
    const int a = ring.LoopStart[loop], b = ring.LoopStart[loop + 1];
    for (int i = a; i < b; ++i)
    {
      int j = i + 1;
      if (j == b)
      {
        if (!ring.LoopClosed[loop] || b - a < 2)
        {
          break;
        }
        j = a;
      }
      work.Second.push_back(
        SignedAngle(work.Normals[static_cast<size_t>(i)], work.Normals[static_cast<size_t>(j)],
          ring.Samples[static_cast<size_t>(j)].Point - ring.Samples[static_cast<size_t>(i)].Point));
    }
  }
  if (work.Second.empty())
  {
    work.Second.push_back(0.0);
  }
  Summarise(work.Samples, stats, row);
  Summarise(work.Second, stats, row + stats.size());
}

/// DP: the signed distances of the ring's samples to their least-squares plane (oriented by the
/// normal at v).
void PlaneDistances(const RingContext& context, const Ring& ring, int v, std::vector<double>& out)
{
  const Eigen::Vector3d normal = context.N.row(v).transpose();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const RingSample& s : ring.Samples)
  {
    centroid += s.Point;
  }
  centroid /= static_cast<double>(ring.Samples.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const RingSample& s : ring.Samples)
  {
    covariance += (s.Point - centroid) * (s.Point - centroid).transpose();
  }
  Eigen::Vector3d plane = normal;
  if (ring.Samples.size() >= 3)
  {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    plane = eigen.eigenvectors().col(0);
    if (plane.dot(normal) < 0.0)
    {
      plane = -plane;
    }
  }
  for (const RingSample& s : ring.Samples)
  {
    out.push_back((s.Point - centroid).dot(plane));
  }
}

/// Descriptor d's values at ring k of vertex v (ComponentsPerRing of them) into row.
void RingValues(
  const RingContext& context, RingWorkspace& work, int v, size_t d, int k, double* row)
{
  const RingDescriptorSpec& spec = context.Specs[d];
  const Ring& ring = work.Rings[static_cast<size_t>(k)];
  const double radius = (k + 1) * context.Options.Spacing;
  const Eigen::VectorXd* field = context.SpecField[d];
  const double own = field ? (*field)[v] : 0.0;
  const int per = context.SpecComponents[d];
  if (spec.Sampling == RingSampling::MOV)
  {
    row[0] = context.Movement(v, k);
  }
  else if (spec.Sampling == RingSampling::LEN)
  {
    row[0] = ring.Length / radius;
  }
  else if (spec.Sampling == RingSampling::AREA)
  {
    row[0] = ring.Area / (radius * radius);
  }
  else if (spec.Sampling == RingSampling::SAL)
  {
    const size_t slot = static_cast<size_t>(context.SalientSlot[d]) * context.ScaleMultiple.size();
    auto mean = [&](int m)
    {
      const size_t j = static_cast<size_t>(context.ScaleSlot[static_cast<size_t>(m)]);
      return work.GaussianWeight[j] > 0.0 ? work.GaussianSum[slot + j] / work.GaussianWeight[j]
                                          : own;
    };
    row[0] = std::abs(mean(k + 1) - mean(2 * (k + 1)));
  }
  else if (spec.Sampling == RingSampling::FIT || spec.Sampling == RingSampling::ANCE)
  {
    PatchCurvatures(context, work, v, ring, k, radius, spec.Sampling == RingSampling::FIT, row);
  }
  else if (ring.Empty())
  {
    std::fill(
      row, row + per, spec.Metric == RingMetric::DP || spec.Metric == RingMetric::ND ? 0.0 : own);
  }
  else if (spec.Metric == RingMetric::ND)
  {
    NormalDifferences(context, work, v, ring, context.Stats[d], row);
  }
  else
  {
    work.Samples.clear();
    if (spec.Metric == RingMetric::DP)
    {
      PlaneDistances(context, ring, v, work.Samples);
    }
    else
    {
      for (const RingSample& s : ring.Samples)
      {
        work.Samples.push_back(InterpolateAt(context.F, *field, s));
      }
    }
    Summarise(work.Samples, context.Stats[d], row);
  }
}
} // namespace

bool ComputeRingDescriptors(const VertexMatrix& V, const FaceMatrix& F, const Eigen::MatrixXd& N,
  const std::map<std::string, Eigen::VectorXd>& fields,
  const std::vector<RingDescriptorSpec>& specs, const RingDescriptorOptions& options,
  std::vector<Eigen::MatrixXd>& values, RingDescriptorStatistics& statistics,
  const ProgressCallback& progress)
{
  const int n = static_cast<int>(V.rows());
  const int R = options.NumberOfRings;
  for (const RingDescriptorSpec& spec : specs)
  {
    if (spec.FieldMetric() && fields.find(RingMetricName(spec.Metric)) == fields.end())
    {
      throw Error("no vertex field for the metric " + RingMetricName(spec.Metric));
    }
  }
  // Phase 1: what every vertex reads (statistics, SAL tables, MOV smoothing).
  RingContext context{ V, F, N, fields, specs, options };
  values.clear();
  for (const RingDescriptorSpec& spec : specs)
  {
    values.emplace_back(n, spec.PerRing() ? R * spec.ComponentsPerRing() : 1);
    context.Stats.push_back(Statistics(RingSamplingName(spec.Sampling)));
    const auto field = fields.find(RingMetricName(spec.Metric));
    context.SpecField.push_back(field != fields.end() ? &field->second : nullptr);
    context.SpecComponents.push_back(spec.ComponentsPerRing());
  }
  auto uses = [&](RingSampling sampling)
  {
    return std::any_of(specs.begin(), specs.end(),
      [&](const RingDescriptorSpec& spec) { return spec.Sampling == sampling; });
  };
  PlanSaliency(context);
  context.NeedArea = uses(RingSampling::AREA);
  context.Fitting = uses(RingSampling::FIT);
  if (uses(RingSampling::MOV))
  {
    context.Movement = RingMovement(V, F, R, options.Spacing);
  }
  const SurfaceRings sampler(V, F, options.Sampler, N);

  // Phase 2: per vertex, its rings (sampler), then every descriptor's values per ring.
  const int threads = std::max(1, omp_get_max_threads());
  std::vector<std::unique_ptr<SurfaceRings::Scratch>> scratches(static_cast<size_t>(threads));
  std::vector<int> partial(static_cast<size_t>(n), 0), empty(static_cast<size_t>(n), 0);
  const int block = std::max(256, n / 100);
  for (int start = 0; start < n; start += block)
  {
    const int stop = std::min(n, start + block);
#pragma omp parallel
    {
      const int thread = omp_get_thread_num();
      if (!scratches[static_cast<size_t>(thread)])
      {
        scratches[static_cast<size_t>(thread)] =
          std::make_unique<SurfaceRings::Scratch>(sampler.MakeScratch());
      }
      SurfaceRings::Scratch& scratch = *scratches[static_cast<size_t>(thread)];
      RingWorkspace work;
#pragma omp for schedule(dynamic, 16)
      for (int v = start; v < stop; ++v)
      {
        sampler.Compute(
          v, R, options.Spacing, options.SampleSpacing, scratch, work.Rings, context.NeedArea);
        for (const Ring& ring : work.Rings)
        {
          partial[static_cast<size_t>(v)] += ring.Partial;
          empty[static_cast<size_t>(v)] += ring.Empty();
        }
        // The region inside the rings (with levels), before another search reuses the scratch.
        if (context.Fitting)
        {
          sampler.RegionOf(scratch, work.Region, work.RegionLevel);
        }
        if (context.Saliency)
        {
          SaliencySums(context, sampler, scratch, v, work);
        }
        for (size_t d = 0; d < specs.size(); ++d)
        {
          const RingDescriptorSpec& spec = specs[d];
          Eigen::MatrixXd& out = values[d];
          const Eigen::VectorXd* field = context.SpecField[d];
          if (!spec.PerRing())
          {
            out(v, 0) = field ? (*field)[v] : 0.0;
            continue;
          }
          const int per = context.SpecComponents[d];
          work.RingRow.resize(static_cast<size_t>(per));
          for (int k = 0; k < R; ++k)
          {
            RingValues(context, work, v, d, k, work.RingRow.data());
            for (int c = 0; c < per; ++c)
            {
              out(v, k * per + c) = work.RingRow[static_cast<size_t>(c)];
            }
          }
        }
      }
    }
    if (progress && !progress(static_cast<double>(stop) / n))
    {
      return false;
    }
  }
  statistics = RingDescriptorStatistics();
  for (int v = 0; v < n; ++v)
  {
    statistics.PartialRings += partial[static_cast<size_t>(v)];
    statistics.EmptyRings += empty[static_cast<size_t>(v)];
  }
  return true;
}

} // namespace selfsim
