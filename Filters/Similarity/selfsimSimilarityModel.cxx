// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimSimilarityModel.h"

#include "selfsimError.h"

#include <LBFGSB.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <utility>

namespace selfsim
{
namespace
{
/// Floor of the discriminative ratio's terms (MAD units).
constexpr double DiscriminativeFloor = 1e-3;
/// Unlabeled vertices sampled for the discriminative rule.
constexpr int UnlabeledSample = 4096;
/// Classification tolerance (MAD units): exactly symmetric vertices are not lost to roundoff.
constexpr double IntervalTolerance = 1e-9;
/// The ε of the exception offsets (MAD units).
constexpr double ExceptionGap = 1e-7;
/// Signature curves compared on at most this many scale samples, against at most this many
/// labeled vertices of each kind (DissimilarReach).
constexpr int CurveScales = 16;
constexpr int CurveSamples = 64;
/// Below this width (MAD units) a sample's interval counts as a point (MultiScale margin).
constexpr double MinimumWidth = 1e-6;
/// The multi-scale score reads about this many of the scale samples.
constexpr int ScoreScales = 25;
/// Farthest-point sampling picks the CurveSamples from at most this many evenly spaced ones.
constexpr int CurveCandidates = 4096;
/// The multi-scale method's scale search reads at most this many vertices of each label.
constexpr int SearchSamples = 1024;

/// At most count evenly spaced entries of all (all itself when it is short enough).
std::vector<int> Spaced(const std::vector<int>& all, int count)
{
  if (all.size() <= static_cast<size_t>(count) || count < 2)
  {
    return all;
  }
  std::vector<int> some(static_cast<size_t>(count));
  for (size_t i = 0; i < some.size(); ++i)
  {
    some[i] = all[i * (all.size() - 1) / (some.size() - 1)];
  }
  return some;
}

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Values (and derivatives) sorted by value.
struct SortedSample
{
  std::vector<std::pair<double, double>> Items;

  void Assign(const Eigen::VectorXd& values, const Eigen::VectorXd* derivatives)
  {
    this->Items.resize(static_cast<size_t>(values.size()));
    for (Eigen::Index i = 0; i < values.size(); ++i)
    {
      this->Items[static_cast<size_t>(i)] = { values[i], derivatives ? (*derivatives)[i] : 0.0 };
    }
    std::sort(this->Items.begin(), this->Items.end(),
      [](const std::pair<double, double>& a, const std::pair<double, double>& b)
      { return a.first < b.first; });
  }
  size_t Size() const { return this->Items.size(); }
};

/// Σ_{i<j} |x_i − x_j| = Σ_i (2i − k + 1) x_(i) on sorted values, and its derivative.
void PairSum(const SortedSample& x, double& sum, double& derivative)
{
  sum = derivative = 0.0;
  const double k = static_cast<double>(x.Size());
  for (size_t i = 0; i < x.Size(); ++i)
  {
    const double weight = 2.0 * static_cast<double>(i) - k + 1.0;
    sum += weight * x.Items[i].first;
    derivative += weight * x.Items[i].second;
  }
}

/// Σ_{x∈X, y∈Y} |x − y| by a merge of the sorted sets, and its derivative.
void CrossSum(const SortedSample& x, const SortedSample& y, double& sum, double& derivative)
{
  sum = derivative = 0.0;
  double totalY = 0.0;
  for (const auto& item : y.Items)
  {
    totalY += item.first;
  }
  // For each x: the y below it (count, sum) give Σ_y |x − y|; sign counts give d/du.
  size_t below = 0;
  double sumBelow = 0.0;
  const double b = static_cast<double>(y.Size());
  for (const auto& item : x.Items)
  {
    while (below < y.Size() && y.Items[below].first < item.first)
    {
      sumBelow += y.Items[below].first;
      ++below;
    }
    const double c = static_cast<double>(below);
    sum += c * item.first - sumBelow + (totalY - sumBelow) - (b - c) * item.first;
    derivative += item.second * (c - (b - c));
  }
  size_t xBelow = 0;
  const double a = static_cast<double>(x.Size());
  for (const auto& item : y.Items)
  {
    while (xBelow < x.Size() && x.Items[xBelow].first < item.first)
    {
      ++xBelow;
    }
    const double c = static_cast<double>(xBelow);
    derivative += item.second * (c - (a - c));
  }
}

/// The objective of Algorithms.md §5.3 on sorted samples of P, N and (discriminative) U.
double Objective(const SortedSample& P, const SortedSample& N, const SortedSample& U,
  NoDissimilarRule rule, double* derivative)
{
  double pp = 0.0, dpp = 0.0;
  PairSum(P, pp, dpp);
  double value = 0.0, slope = 0.0;
  if (N.Size() > 0)
  {
    double nn = 0.0, dnn = 0.0, pn = 0.0, dpn = 0.0;
    PairSum(N, nn, dnn);
    CrossSum(P, N, pn, dpn);
    value = (1.0 + pp + nn) / (1.0 + pn);
    slope = (dpp + dnn) / (1.0 + pn) - (1.0 + pp + nn) * dpn / ((1.0 + pn) * (1.0 + pn));
  }
  else if (rule == NoDissimilarRule::Paper || U.Size() == 0)
  {
    value = 1.0 + pp;
    slope = dpp;
  }
  else
  {
    const double n = static_cast<double>(P.Size());
    const double pairs = n > 1.0 ? 0.5 * n * (n - 1.0) : 1.0;
    double pu = 0.0, dpu = 0.0;
    CrossSum(P, U, pu, dpu);
    const double cross = n * static_cast<double>(U.Size());
    const double top = DiscriminativeFloor + pp / pairs, bottom = DiscriminativeFloor + pu / cross;
    value = top / bottom;
    slope = (dpp / pairs) / bottom - top * (dpu / cross) / (bottom * bottom);
  }
  if (derivative)
  {
    *derivative = slope;
  }
  return value;
}

/// The 1-D objective for LBFGSpp, remembering the best point it was evaluated at.
class ScaleObjective
{
public:
  ScaleObjective(const MultiScaleSignature& signature, const std::vector<int>& similar,
    const std::vector<int>& dissimilar, const std::vector<int>& unlabeled, NoDissimilarRule rule)
    : Signature(signature)
    , SimilarVertices(similar)
    , DissimilarVertices(dissimilar)
    , UnlabeledVertices(unlabeled)
    , Rule(rule)
  {
  }

  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)
  {
    const double u = x[0];
    double slope = 0.0;
    const double value = this->Evaluate(u, &slope);
    gradient.resize(1);
    gradient[0] = slope;
    if (std::isfinite(value) && value < this->BestValue)
    {
      this->BestValue = value;
      this->BestU = u;
    }
    return value;
  }

  double Evaluate(double u, double* slope)
  {
    this->Sorted(this->SimilarVertices, u, this->P);
    this->Sorted(this->DissimilarVertices, u, this->N);
    this->Sorted(this->UnlabeledVertices, u, this->U);
    return Objective(this->P, this->N, this->U, this->Rule, slope);
  }

  double BestValue = std::numeric_limits<double>::infinity();
  double BestU = 0.0;

private:
  void Sorted(const std::vector<int>& vertices, double u, SortedSample& out)
  {
    this->Signature.Sample(vertices, u, this->Values, &this->Derivatives);
    out.Assign(this->Values, &this->Derivatives);
  }

  const MultiScaleSignature& Signature;
  const std::vector<int>& SimilarVertices;
  const std::vector<int>& DissimilarVertices;
  const std::vector<int>& UnlabeledVertices;
  NoDissimilarRule Rule;
  SortedSample P, N, U;
  Eigen::VectorXd Values, Derivatives;
};
} // namespace

void SimilarityModel::SetSignature(const std::string& name, const Eigen::MatrixXd& values,
  const Eigen::VectorXd& scales, ScaleKind kind)
{
  MultiScaleSignature signature;
  signature.Set(name, values, scales, kind);
  this->Perturbed = std::move(signature);
  this->Sets.clear();
}

void SimilarityModel::VertexLabels(const FaceMatrix& F, int numberOfVertices,
  const std::vector<int>& faceLabels, std::vector<signed char>& vertexLabels, int& conflicts,
  bool similarWins)
{
  if (faceLabels.size() != static_cast<size_t>(F.rows()))
  {
    throw Error("there are " + std::to_string(faceLabels.size()) + " face labels for " +
      std::to_string(F.rows()) + " faces");
  }
  std::vector<unsigned char> seen(static_cast<size_t>(numberOfVertices), 0); // bit 1, bit 2
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    const int label = faceLabels[static_cast<size_t>(f)];
    if (label < 0 || label > 2)
    {
      throw Error("face " + std::to_string(f) + " has label " + std::to_string(label) +
        " (0 none, 1 similar, 2 dissimilar)");
    }
    if (label > 0)
    {
      for (int c = 0; c < 3; ++c)
      {
        seen[static_cast<size_t>(F(f, c))] |= static_cast<unsigned char>(label);
      }
    }
  }
  vertexLabels.assign(static_cast<size_t>(numberOfVertices), Unlabeled);
  conflicts = 0;
  for (size_t v = 0; v < seen.size(); ++v)
  {
    if (seen[v] == 3)
    {
      ++conflicts; // adjacent strokes: the shared vertex is left unlabeled (or similar)
      if (similarWins)
      {
        vertexLabels[v] = SimilarLabel;
      }
    }
    else
    {
      vertexLabels[v] = static_cast<signed char>(seen[v]);
    }
  }
}

void SimilarityModel::Evaluate(const std::vector<signed char>& vertexLabels,
  const SimilarityOptions& options, SimilarityResult& result) const
{
  const MultiScaleSignature& S = this->Perturbed;
  if (!this->HasSignature())
  {
    throw Error("no signature: give the mesh a multi-scale signature array first");
  }
  const int n = S.NumberOfVertices();
  if (vertexLabels.size() != static_cast<size_t>(n))
  {
    throw Error("there are " + std::to_string(vertexLabels.size()) + " vertex labels for " +
      std::to_string(n) + " vertices");
  }
  std::vector<int> similar, dissimilar, unlabeled;
  for (int v = 0; v < n; ++v)
  {
    switch (vertexLabels[static_cast<size_t>(v)])
    {
      case SimilarLabel:
        similar.push_back(v);
        break;
      case DissimilarLabel:
        dissimilar.push_back(v);
        break;
      case Unlabeled:
        unlabeled.push_back(v);
        break;
      default:
        throw Error("vertex " + std::to_string(v) + " has a label out of range");
    }
  }
  if (similar.empty())
  {
    throw Error("no similar label: mark at least one face similar");
  }
  if (options.Method == ClassificationMethod::MultiScale &&
    !(options.ScaleFraction > 0.0 && options.ScaleFraction <= 1.0 &&
      options.IntervalMargin >= 0.0 && std::isfinite(options.IntervalMargin) &&
      options.IntervalQuantile >= 0.0 && options.IntervalQuantile < 0.5 &&
      options.DissimilarReach >= 0.0 && std::isfinite(options.DissimilarReach)))
  {
    throw Error("the multi-scale options are out of range (ScaleFraction in (0, 1], IntervalMargin "
                "and DissimilarReach finite and >= 0, IntervalQuantile in [0, 0.5))");
  }
  if (unlabeled.empty())
  {
    throw Error("every vertex is labeled: nothing is left to classify");
  }
  const double chosen = this->SearchScale(similar, dissimilar, unlabeled, options, result);
  this->IntervalAndExceptions(similar, dissimilar, unlabeled, chosen, result);
  const double start = Now();
  result.Similar.assign(static_cast<size_t>(n), 0);
  result.Score.resize(n);
  if (options.Method == ClassificationMethod::MultiScale)
  {
    this->ClassifyOverScales(vertexLabels, similar, options, result);
  }
  else
  {
    ClassifyAtScale(vertexLabels, result);
  }
  result.ClassifySeconds = Now() - start;
}

double SimilarityModel::SearchScale(const std::vector<int>& similar,
  const std::vector<int>& dissimilar, const std::vector<int>& unlabeled,
  const SimilarityOptions& options, SimilarityResult& result) const
{
  // The multi-scale classification needs t_s only for its outputs at one scale: its search
  // reads at most SearchSamples evenly spaced vertices of each label and of the unlabeled
  // sample (the paper's reads all labeled vertices and UnlabeledSample unlabeled ones).
  const bool multiScale = options.Method == ClassificationMethod::MultiScale;
  const std::vector<int> searchSimilar = multiScale ? Spaced(similar, SearchSamples) : similar;
  const std::vector<int> searchDissimilar =
    multiScale ? Spaced(dissimilar, SearchSamples) : dissimilar;
  // The multi-scale classification reads t_s only for the exception map and the outputs at
  // t_s; the flattest scale (the paper's m = 0 rule) would be a poor one for them.
  const NoDissimilarRule rule = options.Method == ClassificationMethod::MultiScale
    ? NoDissimilarRule::Discriminative
    : options.Rule;
  std::vector<int> sample;
  if (dissimilar.empty() && rule == NoDissimilarRule::Discriminative)
  {
    const size_t cap = multiScale ? SearchSamples : UnlabeledSample;
    const size_t stride = std::max<size_t>(1, (unlabeled.size() + cap - 1) / cap);
    for (size_t i = 0; i < unlabeled.size(); i += stride)
    {
      sample.push_back(unlabeled[i]);
    }
  }

  // Coarse search over the samples (each independent, so any thread count gives the same).
  const MultiScaleSignature& S = this->Perturbed;
  double start = Now();
  const int a = S.NumberOfScales();
  const Eigen::VectorXd& grid = S.Grid();
  result.Objective.resize(a);
#pragma omp parallel
  {
    SortedSample P, N, U;
    Eigen::VectorXd values;
#pragma omp for schedule(static)
    for (int j = 0; j < a; ++j)
    {
      S.SampleAt(searchSimilar, j, values);
      P.Assign(values, nullptr);
      S.SampleAt(searchDissimilar, j, values);
      N.Assign(values, nullptr);
      S.SampleAt(sample, j, values);
      U.Assign(values, nullptr);
      result.Objective[j] = Objective(P, N, U, rule, nullptr);
    }
  }
  Eigen::Index best = 0;
  result.Objective.minCoeff(&best);
  result.CoarseObjective = result.Objective[best];
  double chosen = grid[best];
  result.ChosenObjective = result.CoarseObjective;
  result.SearchSeconds = Now() - start;

  // L-BFGS-B within [first sample, last sample], from the best sample; the best point
  // evaluated is kept (line searches may throw on this piecewise-smooth objective).
  start = Now();
  if (options.Refine)
  {
    ScaleObjective objective(S, searchSimilar, searchDissimilar, sample, rule);
    LBFGSpp::LBFGSBParam<double> parameters;
    parameters.m = 5;
    parameters.epsilon = 1e-10;
    parameters.max_iterations = options.MaximumRefinementIterations;
    parameters.max_linesearch = 30;
    LBFGSpp::LBFGSBSolver<double> solver(parameters);
    Eigen::VectorXd x(1), lower(1), upper(1);
    x[0] = grid[best];
    lower[0] = grid[0];
    upper[0] = grid[a - 1];
    double fx = 0.0;
    try
    {
      solver.minimize(objective, x, fx, lower, upper);
    }
    catch (const std::exception&)
    {
      // keep the best point evaluated so far
    }
    if (objective.BestValue < result.ChosenObjective)
    {
      result.ChosenObjective = objective.BestValue;
      chosen = objective.BestU;
    }
  }
  result.RefineSeconds = Now() - start;

  return chosen;
}

void SimilarityModel::IntervalAndExceptions(const std::vector<int>& similar,
  const std::vector<int>& dissimilar, const std::vector<int>& unlabeled, double chosen,
  SimilarityResult& result) const
{
  // Interval at t_s.
  const MultiScaleSignature& S = this->Perturbed;
  const Eigen::VectorXd& grid = S.Grid();
  const int a = S.NumberOfScales();
  const double start = Now();
  RelationSet& set = result.Set;
  set = RelationSet();
  set.GridScale = chosen;
  set.Scale = ScaleFromGrid(S.Kind(), chosen);
  set.Similar = similar;
  set.Dissimilar = dissimilar;
  Eigen::VectorXd column, similarValues, dissimilarValues;
  S.Column(chosen, column);
  similarValues.resize(static_cast<Eigen::Index>(similar.size()));
  for (size_t i = 0; i < similar.size(); ++i)
  {
    similarValues[static_cast<Eigen::Index>(i)] = column[similar[i]];
  }
  dissimilarValues.resize(static_cast<Eigen::Index>(dissimilar.size()));
  for (size_t i = 0; i < dissimilar.size(); ++i)
  {
    dissimilarValues[static_cast<Eigen::Index>(i)] = column[dissimilar[i]];
  }
  if (similar.size() == 1)
  {
    const double s0 = similarValues[0];
    double d0 = column.minCoeff(), d1 = column.maxCoeff();
    bool below = false, above = false;
    for (Eigen::Index i = 0; i < dissimilarValues.size(); ++i)
    {
      const double d = dissimilarValues[i];
      if (d < s0 && (!below || d > d0))
      {
        d0 = d;
        below = true;
      }
      if (d > s0 && (!above || d < d1))
      {
        d1 = d;
        above = true;
      }
    }
    set.IntervalMin = 0.5 * (s0 + d0);
    set.IntervalMax = 0.5 * (s0 + d1);
  }
  else
  {
    set.IntervalMin = similarValues.minCoeff();
    set.IntervalMax = similarValues.maxCoeff();
  }
  const double low = set.IntervalMin, high = set.IntervalMax;

  // Exceptions: dissimilar values inside the interval leave it through the nearer end; the
  // unlabeled vertices whose nearest labeled value is one of theirs follow them.
  std::vector<double> offsets(dissimilar.size(), 0.0);
  result.PushedDissimilar = result.PushedUnlabeled = 0;
  if (!dissimilar.empty())
  {
    std::vector<double> sortedSimilar(similarValues.data(), similarValues.data() + similar.size());
    std::sort(sortedSimilar.begin(), sortedSimilar.end());
    auto nearestSimilar = [&sortedSimilar](double value)
    {
      const auto it = std::lower_bound(sortedSimilar.begin(), sortedSimilar.end(), value);
      double distance = std::numeric_limits<double>::infinity();
      if (it != sortedSimilar.end())
      {
        distance = *it - value;
      }
      if (it != sortedSimilar.begin())
      {
        distance = std::min(distance, value - *(it - 1));
      }
      return distance;
    };
    // The bump width: the distance to the closest earlier scale or scale bound.
    std::vector<double> neighbours = { grid[0], grid[a - 1] };
    for (const RelationSet& earlier : this->Sets)
    {
      neighbours.push_back(earlier.GridScale);
    }
    const double range = grid[a - 1] - grid[0];
    double width = std::numeric_limits<double>::infinity();
    for (double u : neighbours)
    {
      const double distance = std::abs(u - chosen);
      if (distance > 1e-12 * range)
      {
        width = std::min(width, distance);
      }
    }
    if (!std::isfinite(width))
    {
      width = range;
    }
    for (size_t i = 0; i < dissimilar.size(); ++i)
    {
      const double value = dissimilarValues[static_cast<Eigen::Index>(i)];
      if (value < low || value > high)
      {
        continue;
      }
      const double toLow = value - low, toHigh = high - value;
      const double push = std::min(toLow, toHigh) + 0.5 * nearestSimilar(value) + ExceptionGap;
      offsets[i] = toLow < toHigh ? -push : push;
      set.Bumps.push_back({ dissimilar[i], chosen, offsets[i], width });
      ++result.PushedDissimilar;
    }
    if (result.PushedDissimilar > 0)
    {
      // Labeled values sorted; ties prefer similar values (nothing is pushed), then the lower
      // vertex, so the rule is deterministic.
      struct LabeledValue
      {
        double Value;
        int Kind; // 0 similar, 1 dissimilar
        int Index;
      };
      std::vector<LabeledValue> labeled;
      labeled.reserve(similar.size() + dissimilar.size());
      for (size_t i = 0; i < similar.size(); ++i)
      {
        labeled.push_back({ similarValues[static_cast<Eigen::Index>(i)], 0, static_cast<int>(i) });
      }
      for (size_t i = 0; i < dissimilar.size(); ++i)
      {
        labeled.push_back(
          { dissimilarValues[static_cast<Eigen::Index>(i)], 1, static_cast<int>(i) });
      }
      std::sort(labeled.begin(), labeled.end(),
        [](const LabeledValue& x, const LabeledValue& y)
        {
          return x.Value < y.Value ||
            (x.Value == y.Value && (x.Kind < y.Kind || (x.Kind == y.Kind && x.Index < y.Index)));
        });
      std::vector<double> keys(labeled.size());
      for (size_t i = 0; i < labeled.size(); ++i)
      {
        keys[i] = labeled[i].Value;
      }
      for (int v : unlabeled)
      {
        const double value = column[v];
        if (value < low || value > high)
        {
          continue;
        }
        const size_t at =
          static_cast<size_t>(std::lower_bound(keys.begin(), keys.end(), value) - keys.begin());
        // Candidates: the first labeled value at or above, the last one below (and its ties).
        const LabeledValue* nearest = nullptr;
        double distance = std::numeric_limits<double>::infinity();
        auto consider = [&](size_t i)
        {
          const double d = std::abs(labeled[i].Value - value);
          if (d < distance ||
            (d == distance && nearest &&
              (labeled[i].Kind < nearest->Kind ||
                (labeled[i].Kind == nearest->Kind && labeled[i].Index < nearest->Index))))
          {
            distance = d;
            nearest = &labeled[i];
          }
        };
        if (at < labeled.size())
        {
          consider(at);
        }
        if (at > 0)
        {
          size_t i = at - 1;
          consider(i);
          while (i > 0 && labeled[i - 1].Value == labeled[at - 1].Value)
          {
            consider(--i);
          }
        }
        if (nearest && nearest->Kind == 1 && offsets[static_cast<size_t>(nearest->Index)] != 0.0)
        {
          set.Bumps.push_back({ v, chosen, offsets[static_cast<size_t>(nearest->Index)], width });
          ++result.PushedUnlabeled;
        }
      }
    }
  }
  // S'(x, t_s) with this set's own bumps (f(0) = 1 at t_s): the outputs at the chosen scale.
  result.AtScale = std::move(column);
  for (const Bump& bump : set.Bumps)
  {
    result.AtScale[bump.Vertex] += bump.Offset;
  }
  result.ExceptionSeconds = Now() - start;
}

void SimilarityModel::ClassifyAtScale(
  const std::vector<signed char>& vertexLabels, SimilarityResult& result)
{
  const double low = result.Set.IntervalMin, high = result.Set.IntervalMax;
  for (Eigen::Index v = 0; v < result.AtScale.size(); ++v)
  {
    const double value = result.AtScale[v];
    result.Score[v] = std::min(value - low, high - value);
    const signed char label = vertexLabels[static_cast<size_t>(v)];
    result.Similar[static_cast<size_t>(v)] = label == SimilarLabel ||
      (label == Unlabeled && value >= low - IntervalTolerance && value <= high + IntervalTolerance);
  }
}

void SimilarityModel::ClassifyOverScales(const std::vector<signed char>& vertexLabels,
  const std::vector<int>& similar, const SimilarityOptions& options, SimilarityResult& result) const
{
  const MultiScaleSignature& S = this->Perturbed;
  const int n = S.NumberOfVertices(), a = S.NumberOfScales();
  // Each sample's interval of the similar vertices (committed exceptions included), widened.
  Eigen::VectorXd low(a), high(a);
  Eigen::VectorXd values;
  for (int j = 0; j < a; ++j)
  {
    S.SampleAt(similar, j, values);
    double lo = values.minCoeff(), hi = values.maxCoeff();
    if (options.IntervalQuantile > 0.0 && values.size() > 1)
    {
      // The interval between the q and 1 − q quantiles (linear between order statistics).
      auto quantile = [&values](double q)
      {
        double* data = values.data();
        const Eigen::Index size = values.size();
        const double at = q * static_cast<double>(size - 1);
        const Eigen::Index below = static_cast<Eigen::Index>(std::floor(at));
        std::nth_element(data, data + below, data + size);
        const double value = data[below];
        if (below + 1 >= size)
        {
          return value;
        }
        const double next = *std::min_element(data + below + 1, data + size);
        return value + (at - static_cast<double>(below)) * (next - value);
      };
      lo = quantile(options.IntervalQuantile);
      hi = quantile(1.0 - options.IntervalQuantile);
    }
    // One similar vertex (or equal values) has no width: the margin is then taken of one MAD
    // unit, so that the copies of that vertex are not held to round-off.
    const double width = hi - lo > MinimumWidth ? hi - lo : 1.0;
    const double margin = options.IntervalMargin * width;
    low[j] = lo - margin - IntervalTolerance;
    high[j] = hi + margin + IntervalTolerance;
  }
  // A vertex is similar when it is inside at no fewer than k of the a samples. Its score: the
  // k'-th largest of its signed distances at every stride-th sample (k' = ⌈q·m⌉ of the m
  // read), with its sign set by the classification: the exact k-th largest of all a is a
  // selection per vertex that cost more than the rest of the update at 100k vertices, and the
  // thinned one differs from it only near the interval's ends.
  const int k = std::clamp(static_cast<int>(std::ceil(options.ScaleFraction * a - 1e-9)), 1, a);
  // Blocks of vertices: each sample's column is read contiguously, every block independently
  // (the same result for any thread count).
  constexpr int Block = 256;
  const int blocks = (n + Block - 1) / Block;
  const bool bumps = !S.Bumps().empty();
  const int stride = (a + ScoreScales - 1) / ScoreScales;
  const int m = (a + stride - 1) / stride;
  const int kScore =
    std::clamp(static_cast<int>(std::ceil(options.ScaleFraction * m - 1e-9)), 1, m);
#pragma omp parallel
  {
    std::vector<int> vertices;
    Eigen::VectorXd column;
    std::vector<int> inside(static_cast<size_t>(Block));
    std::vector<double> thinned(static_cast<size_t>(Block) * static_cast<size_t>(m));
#pragma omp for schedule(static)
    for (int b = 0; b < blocks; ++b)
    {
      const int first = b * Block, count = std::min(Block, n - first);
      vertices.resize(static_cast<size_t>(count));
      std::iota(vertices.begin(), vertices.end(), first);
      std::fill(inside.begin(), inside.end(), 0);
      for (int j = 0; j < a; ++j)
      {
        // Without exceptions the values are the signature's column itself (no per-vertex call).
        const double* values = S.Values().col(j).data() + first;
        if (bumps)
        {
          S.SampleAt(vertices, j, column);
          values = column.data();
        }
        for (int i = 0; i < count; ++i)
        {
          const double distance = std::min(values[i] - low[j], high[j] - values[i]);
          inside[static_cast<size_t>(i)] += distance >= 0.0;
          if (j % stride == 0)
          {
            thinned[static_cast<size_t>(i) * static_cast<size_t>(m) +
              static_cast<size_t>(j / stride)] = distance;
          }
        }
      }
      for (int i = 0; i < count; ++i)
      {
        const int v = first + i;
        const bool isInside = inside[static_cast<size_t>(i)] >= k;
        const auto begin = thinned.begin() + static_cast<std::ptrdiff_t>(i) * m;
        std::nth_element(begin, begin + (kScore - 1), begin + m, std::greater<double>());
        const double score = *(begin + (kScore - 1));
        const signed char label = vertexLabels[static_cast<size_t>(v)];
        // Labels win over the intervals, and the score's sign follows the result.
        const bool isSimilar = label == SimilarLabel || (label == Unlabeled && isInside);
        result.Similar[static_cast<size_t>(v)] = isSimilar;
        result.Score[v] = isSimilar ? std::max(score, 0.0) : std::min(score, -IntervalTolerance);
      }
    }
  }
  if (options.DissimilarReach > 0.0)
  {
    this->RemoveNearDissimilar(vertexLabels, similar, options.DissimilarReach, result);
  }
}

void SimilarityModel::RemoveNearDissimilar(const std::vector<signed char>& vertexLabels,
  const std::vector<int>& similar, double reach, SimilarityResult& result) const
{
  const MultiScaleSignature& S = this->Perturbed;
  const int n = S.NumberOfVertices(), a = S.NumberOfScales();
  // The dissimilar vertices of this labeling and of every committed set (a committed relation
  // keeps its dissimilar parts out of later queries, as its exceptions do for the paper's).
  std::vector<unsigned char> remembered(static_cast<size_t>(n), 0);
  for (const RelationSet& set : this->Sets)
  {
    for (int v : set.Dissimilar)
    {
      if (v >= 0 && v < n)
      {
        remembered[static_cast<size_t>(v)] = 1;
      }
    }
  }
  std::vector<int> dissimilar, candidates;
  for (int v = 0; v < n; ++v)
  {
    const signed char label = vertexLabels[static_cast<size_t>(v)];
    if (label == DissimilarLabel || (label == Unlabeled && remembered[static_cast<size_t>(v)]))
    {
      dissimilar.push_back(v);
    }
    if (label == Unlabeled && result.Similar[static_cast<size_t>(v)])
    {
      candidates.push_back(v);
    }
  }
  if (dissimilar.empty() || candidates.empty())
  {
    return;
  }
  // Curves compared on at most CurveScales samples, against at most CurveSamples labeled
  // vertices of each kind (deterministic, fast enough for every stroke).
  const int stride = (a + CurveScales - 1) / CurveScales;
  std::vector<int> columns;
  for (int j = 0; j < a; j += stride)
  {
    columns.push_back(j);
  }
  auto curves = [&](const std::vector<int>& vertices)
  {
    Eigen::MatrixXd out(
      static_cast<Eigen::Index>(columns.size()), static_cast<Eigen::Index>(vertices.size()));
    Eigen::VectorXd values;
    for (size_t c = 0; c < columns.size(); ++c)
    {
      S.SampleAt(vertices, columns[c], values);
      out.row(static_cast<Eigen::Index>(c)) = values.transpose();
    }
    return out;
  };
  // The labeled curves thinned by farthest-point sampling (from the first vertex), so that a
  // few of them cover every kind of curve the labels hold.
  auto farthest = [](const Eigen::MatrixXd& all)
  {
    const Eigen::Index m = all.cols();
    if (m <= CurveSamples)
    {
      return all;
    }
    Eigen::MatrixXd some(all.rows(), CurveSamples);
    Eigen::VectorXd distance =
      Eigen::VectorXd::Constant(m, std::numeric_limits<double>::infinity());
    Eigen::Index next = 0;
    for (int i = 0; i < CurveSamples; ++i)
    {
      some.col(i) = all.col(next);
      distance =
        distance.cwiseMin((all.colwise() - all.col(next)).colwise().squaredNorm().transpose());
      distance.maxCoeff(&next); // the first of equal maxima: deterministic
    }
    return some;
  };
  const Eigen::MatrixXd P = farthest(curves(Spaced(similar, CurveCandidates))),
                        N = farthest(curves(Spaced(dissimilar, CurveCandidates)));
  const Eigen::MatrixXd X = curves(candidates);
  // Squared distances by products: |x|² − 2x·y + |y|² (the minimum over each kind).
  auto nearest = [&X](const Eigen::MatrixXd& Y)
  {
    const Eigen::RowVectorXd y2 = Y.colwise().squaredNorm();
    Eigen::VectorXd best(X.cols());
    constexpr Eigen::Index Block = 1024;
    const Eigen::Index blocks = (X.cols() + Block - 1) / Block;
#pragma omp parallel for schedule(static)
    for (Eigen::Index b = 0; b < blocks; ++b)
    {
      const Eigen::Index first = b * Block, count = std::min(Block, X.cols() - first);
      const Eigen::MatrixXd cross = X.middleCols(first, count).transpose() * Y;
      for (Eigen::Index i = 0; i < count; ++i)
      {
        best[first + i] =
          std::max(0.0, (y2 - 2.0 * cross.row(i)).minCoeff() + X.col(first + i).squaredNorm());
      }
    }
    return best;
  };
  const Eigen::VectorXd toSimilar = nearest(P), toDissimilar = nearest(N);
  const double reach2 = reach * reach;
  for (Eigen::Index i = 0; i < X.cols(); ++i)
  {
    if (toDissimilar[i] < reach2 * toSimilar[i])
    {
      const int v = candidates[static_cast<size_t>(i)];
      result.Similar[static_cast<size_t>(v)] = 0;
      // removed: as far outside as it was deep inside (strictly negative)
      result.Score[v] = std::min(-result.Score[v], -IntervalTolerance);
    }
  }
}

void SimilarityModel::Commit(const RelationSet& set)
{
  this->Sets.push_back(set);
  this->ApplyCommittedBumps();
}

void SimilarityModel::ClearCommitted()
{
  this->Sets.clear();
  this->ApplyCommittedBumps();
}

void SimilarityModel::ApplyCommittedBumps()
{
  std::vector<Bump> all;
  for (const RelationSet& set : this->Sets)
  {
    all.insert(all.end(), set.Bumps.begin(), set.Bumps.end());
  }
  this->Perturbed.SetBumps(std::move(all));
}
} // namespace selfsim
