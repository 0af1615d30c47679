// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimDescriptorReduction.h"

#include "selfsimError.h"

#include "selfsimFiles.h"

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

namespace selfsim
{

const std::array<double, 6> PercentileBounds = { 0.0, 0.1, 0.3, 0.7, 0.9, 1.0 };

namespace
{
double Bend(int function, int count, double x)
{
  static const double e1 = std::exp(1.0) - 1.0;
  for (int i = 0; i < count; ++i)
  {
    x = function == 1 ? (std::exp(x * x) - 1.0) / e1
                      : 1.0 - (std::exp((1.0 - x) * (1.0 - x)) - 1.0) / e1;
  }
  return x;
}
} // namespace

double PercentileMap::Apply(double value) const
{
  if (!(value > this->Edges[0]))
  {
    return 0.0;
  }
  if (!(value < this->Edges[5]))
  {
    return 1.0;
  }
  int bin = 0;
  while (bin < 4 && value >= this->Edges[static_cast<size_t>(bin) + 1])
  {
    ++bin;
  }
  const double low = this->Edges[static_cast<size_t>(bin)];
  const double high = this->Edges[static_cast<size_t>(bin) + 1];
  const double x = high > low ? (value - low) / (high - low) : 0.5;
  const double y =
    Bend(this->Function[static_cast<size_t>(bin)], this->Count[static_cast<size_t>(bin)], x);
  return PercentileBounds[static_cast<size_t>(bin)] +
    (PercentileBounds[static_cast<size_t>(bin) + 1] - PercentileBounds[static_cast<size_t>(bin)]) *
    y;
}

PercentileMap FitPercentileMap(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  PercentileMap map;
  std::array<size_t, 6> rank{};
  for (size_t i = 0; i < 6; ++i)
  {
    rank[i] = static_cast<size_t>(std::lround(PercentileBounds[i] * static_cast<double>(n - 1)));
    map.Edges[i] = values[rank[i]];
  }
  for (size_t bin = 0; bin < 5; ++bin)
  {
    const double low = map.Edges[bin], high = map.Edges[bin + 1];
    const size_t first = rank[bin], last = rank[bin + 1];
    const size_t count = last - first + 1;
    double best = -1.0;
    for (int function = 0; function <= 2; ++function)
    {
      for (int times = function == 0 ? 0 : 1; times <= (function == 0 ? 0 : 3); ++times)
      {
        double error = 0.0;
        for (size_t j = first; j <= last; ++j)
        {
          const double x = high > low ? (values[j] - low) / (high - low) : 0.5;
          const double line = (static_cast<double>(j - first) + 0.5) / static_cast<double>(count);
          error += std::abs(Bend(function, times, x) - line);
        }
        if (best < 0.0 || error < best - 1e-12)
        {
          best = error;
          map.Function[bin] = function;
          map.Count[bin] = times;
        }
      }
    }
  }
  return map;
}

double SymmetricDivergence(const double* x, const double* y, const Eigen::VectorXd& floors)
{
  double sum = 0.0;
  for (Eigen::Index i = 0; i < floors.size(); ++i)
  {
    const double mx = x[2 * i], my = y[2 * i];
    const double vx = x[2 * i + 1] * x[2 * i + 1] + floors[i];
    const double vy = y[2 * i + 1] * y[2 * i + 1] + floors[i];
    const double dm = mx - my, dv = vx - vy;
    sum += (dv * dv + dm * dm * (vx + vy)) / (2.0 * vx * vy);
  }
  return sum;
}

Eigen::MatrixXd DescriptorTransform::Divergences(const Eigen::MatrixXd& X) const
{
  const Eigen::Index n = X.rows(), L = this->Landmarks.rows();
  // Row-major copies: each row's pairs contiguous.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = X;
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> marks =
    this->Landmarks;
  Eigen::MatrixXd delta(n, L);
#pragma omp parallel for schedule(static)
  for (Eigen::Index v = 0; v < n; ++v)
  {
    for (Eigen::Index l = 0; l < L; ++l)
    {
      delta(v, l) =
        SymmetricDivergence(rows.row(v).data(), marks.row(l).data(), this->VarianceFloors);
    }
  }
  return delta;
}

std::string ReductionMethodName(ReductionMethod method)
{
  return method == ReductionMethod::KLMDS ? "kl-mds" : "pca";
}

Eigen::MatrixXd DescriptorTransform::Apply(const Eigen::MatrixXd& X) const
{
  const Eigen::MatrixXd scores = this->Method == ReductionMethod::KLMDS
    ? Eigen::MatrixXd((this->Divergences(X).rowwise() - this->LandmarkMean.transpose()) *
        this->Projection.transpose())
    : Eigen::MatrixXd((X.rowwise() - this->Mean.transpose()) * this->Components);
  Eigen::MatrixXd out(scores.rows(), scores.cols());
  for (Eigen::Index c = 0; c < scores.cols(); ++c)
  {
    for (Eigen::Index v = 0; v < scores.rows(); ++v)
    {
      out(v, c) = this->Maps[static_cast<size_t>(c)].Apply(scores(v, c));
    }
  }
  return out;
}

namespace
{
/// The number of leading eigenvalues kept: a fixed count, or while ≥ fraction of the first.
int KeptCount(const Eigen::VectorXd& eigenvalues, const ReductionOptions& options)
{
  const int available = static_cast<int>(eigenvalues.size());
  if (options.NumberOfComponents > 0)
  {
    int keep = std::min(options.NumberOfComponents, available);
    while (keep > 1 && !(eigenvalues[keep - 1] > 0.0))
    {
      --keep;
    }
    return keep;
  }
  int keep = 1;
  while (keep < available && eigenvalues[keep] >= options.KeepFraction * eigenvalues[0] &&
    eigenvalues[keep] > 0.0)
  {
    ++keep;
  }
  return keep;
}
// The covariance's eigenvalues (largest first, into transform) and the components the options
// keep (unsigned, into transform.Components); returns how many.
int KeepPrincipalComponents(const Eigen::MatrixXd& covariance, const ReductionOptions& options,
  DescriptorTransform& transform)
{
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(covariance);
  transform.Eigenvalues = eigen.eigenvalues().reverse().cwiseMax(0.0);
  const Eigen::MatrixXd vectors = eigen.eigenvectors().rowwise().reverse();
  const int keep = options.NumberOfComponents > 0
    ? std::min<int>(options.NumberOfComponents, static_cast<int>(covariance.rows()))
    : KeptCount(transform.Eigenvalues, options);
  transform.Components = vectors.leftCols(keep);
  return keep;
}
} // namespace

DescriptorTransform FitDescriptorTransform(const std::string& descriptor, const Eigen::MatrixXd& X,
  const Eigen::VectorXd& orientation, const ReductionOptions& options)
{
  DescriptorTransform transform;
  transform.Descriptor = descriptor;
  const Eigen::Index n = X.rows(), d = X.cols();
  transform.InputDimension = static_cast<int>(d);
  transform.Mean = X.colwise().mean().transpose();
  const Eigen::MatrixXd centred = X.rowwise() - transform.Mean.transpose();
  const Eigen::MatrixXd covariance = centred.transpose() * centred / static_cast<double>(n);
  const int keep = KeepPrincipalComponents(covariance, options, transform);
  for (int c = 0; c < keep; ++c)
  {
    double sign = 0.0;
    if (c == 0 && orientation.size() == n)
    {
      const Eigen::VectorXd scores = centred * transform.Components.col(0);
      sign =
        scores.dot(orientation.array().matrix() - Eigen::VectorXd::Constant(n, orientation.mean()));
    }
    if (sign == 0.0)
    {
      Eigen::Index largest = 0;
      transform.Components.col(c).cwiseAbs().maxCoeff(&largest);
      sign = transform.Components(largest, c);
    }
    if (sign < 0.0)
    {
      transform.Components.col(c) *= -1.0;
    }
  }
  const Eigen::MatrixXd scores = centred * transform.Components;
  for (int c = 0; c < keep; ++c)
  {
    transform.Maps.push_back(FitPercentileMap(
      std::vector<double>(scores.col(c).data(), scores.col(c).data() + scores.rows())));
  }
  return transform;
}

void DescriptorMoments::Add(const Eigen::MatrixXd& X)
{
  if (this->Count == 0 && this->Sum.size() == 0)
  {
    this->Sum = Eigen::VectorXd::Zero(X.cols());
    this->Products = Eigen::MatrixXd::Zero(X.cols(), X.cols());
  }
  if (X.cols() != this->Sum.size())
  {
    throw Error("descriptor moments of dimension " + std::to_string(X.cols()) +
      " added to moments of dimension " + std::to_string(this->Sum.size()));
  }
  // Row by row, in order: Eigen's matrix product would split the sum over OpenMP threads, and
  // the moments must be the same bits whatever the thread count (MPI ranks run fewer threads).
  const Eigen::Index d = X.cols();
  for (Eigen::Index r = 0; r < X.rows(); ++r)
  {
    for (Eigen::Index i = 0; i < d; ++i)
    {
      const double xi = X(r, i);
      this->Sum[i] += xi;
      for (Eigen::Index j = i; j < d; ++j)
      {
        this->Products(i, j) += xi * X(r, j);
      }
    }
  }
  for (Eigen::Index i = 0; i < d; ++i)
  {
    for (Eigen::Index j = 0; j < i; ++j)
    {
      this->Products(i, j) = this->Products(j, i);
    }
  }
  this->Count += X.rows();
}

void DescriptorMoments::Add(const DescriptorMoments& other)
{
  if (other.Sum.size() == 0)
  {
    return;
  }
  if (this->Sum.size() == 0)
  {
    *this = other;
    return;
  }
  if (other.Sum.size() != this->Sum.size())
  {
    throw Error("descriptor moments of dimension " + std::to_string(other.Sum.size()) +
      " added to moments of dimension " + std::to_string(this->Sum.size()));
  }
  this->Count += other.Count;
  this->Sum += other.Sum;
  this->Products += other.Products;
}

DescriptorTransform FitTransformFromMoments(
  const std::string& descriptor, const DescriptorMoments& moments, const ReductionOptions& options)
{
  if (moments.Count < 2 || moments.Sum.size() == 0)
  {
    throw Error("a reduction needs at least two rows of the descriptor");
  }
  DescriptorTransform transform;
  transform.Descriptor = descriptor;
  const Eigen::Index d = moments.Sum.size();
  const double n = static_cast<double>(moments.Count);
  transform.InputDimension = static_cast<int>(d);
  transform.Mean = moments.Sum / n;
  const Eigen::MatrixXd covariance =
    moments.Products / n - transform.Mean * transform.Mean.transpose();
  const int keep = KeepPrincipalComponents(covariance, options, transform);
  // The normal distribution's quantiles at the percentile bounds (±3σ for 0 and 100 %).
  const std::array<double, 6> quantiles{ { -3.0, -1.2815515655446004, -0.52440051270804067,
    0.52440051270804067, 1.2815515655446004, 3.0 } };
  for (int c = 0; c < keep; ++c)
  {
    Eigen::Index largest = 0;
    transform.Components.col(c).cwiseAbs().maxCoeff(&largest);
    if (transform.Components(largest, c) < 0.0)
    {
      transform.Components.col(c) *= -1.0;
    }
    const double deviation = std::sqrt(transform.Eigenvalues[c]);
    PercentileMap map;
    for (size_t e = 0; e < 6; ++e)
    {
      map.Edges[e] = quantiles[e] * deviation;
    }
    transform.Maps.push_back(map);
  }
  return transform;
}

DescriptorTransform FitDivergenceTransform(const std::string& descriptor, const Eigen::MatrixXd& X,
  const Eigen::VectorXd& orientation, int landmarks, const ReductionOptions& options)
{
  DescriptorTransform transform;
  transform.Method = ReductionMethod::KLMDS;
  transform.Descriptor = descriptor;
  const Eigen::Index n = X.rows(), d = X.cols(), pairs = d / 2;
  transform.InputDimension = static_cast<int>(d);
  transform.Mean = X.colwise().mean().transpose();
  // Variance floors: 1% of each pair's median positive variance (1e-12 if none).
  transform.VarianceFloors.resize(pairs);
  for (Eigen::Index i = 0; i < pairs; ++i)
  {
    std::vector<double> variances;
    for (Eigen::Index v = 0; v < n; ++v)
    {
      const double s2 = X(v, 2 * i + 1) * X(v, 2 * i + 1);
      if (s2 > 0.0)
      {
        variances.push_back(s2);
      }
    }
    double floor = 1e-12;
    if (!variances.empty())
    {
      std::nth_element(variances.begin(),
        variances.begin() + static_cast<long>(variances.size() / 2), variances.end());
      floor = std::max(floor, 0.01 * variances[variances.size() / 2]);
    }
    transform.VarianceFloors[i] = floor;
  }
  // Farthest-point landmarks in KL.
  const int L = static_cast<int>(std::clamp<Eigen::Index>(landmarks, 2, n));
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = X;
  std::vector<Eigen::Index> chosen;
  Eigen::VectorXd nearest(n);
  auto farthestFrom = [&](Eigen::Index from, bool first)
  {
#pragma omp parallel for schedule(static)
    for (Eigen::Index v = 0; v < n; ++v)
    {
      const double divergence =
        SymmetricDivergence(rows.row(v).data(), rows.row(from).data(), transform.VarianceFloors);
      nearest[v] = first ? divergence : std::min(nearest[v], divergence);
    }
    Eigen::Index far = 0;
    nearest.maxCoeff(&far); // the lowest index among ties
    return far;
  };
  Eigen::Index next = farthestFrom(0, true);
  while (static_cast<int>(chosen.size()) < L)
  {
    chosen.push_back(next);
    next = farthestFrom(next, chosen.size() == 1);
  }
  transform.Landmarks.resize(L, d);
  for (int l = 0; l < L; ++l)
  {
    transform.Landmarks.row(l) = X.row(chosen[static_cast<size_t>(l)]);
  }
  // Classical MDS on the landmarks.
  const Eigen::MatrixXd D = transform.Divergences(transform.Landmarks);
  const Eigen::MatrixXd symmetric = 0.5 * (D + D.transpose());
  transform.LandmarkMean = symmetric.colwise().mean().transpose();
  const Eigen::MatrixXd J =
    Eigen::MatrixXd::Identity(L, L) - Eigen::MatrixXd::Constant(L, L, 1.0 / L);
  const Eigen::MatrixXd B = -0.5 * J * symmetric * J;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(B);
  transform.Eigenvalues = eigen.eigenvalues().reverse().cwiseMax(0.0);
  const Eigen::MatrixXd vectors = eigen.eigenvectors().rowwise().reverse();
  const int keep = KeptCount(transform.Eigenvalues, options);
  transform.Projection.resize(keep, L);
  for (int c = 0; c < keep; ++c)
  {
    const double lambda = std::max(transform.Eigenvalues[c], 1e-300);
    transform.Projection.row(c) = -0.5 * vectors.col(c).transpose() / std::sqrt(lambda);
  }
  // Orientation: as PCA's first component; the others by their largest landmark coordinate.
  const Eigen::MatrixXd landmarkScores =
    (D.rowwise() - transform.LandmarkMean.transpose()) * transform.Projection.transpose();
  Eigen::MatrixXd scores =
    (transform.Divergences(X).rowwise() - transform.LandmarkMean.transpose()) *
    transform.Projection.transpose();
  for (int c = 0; c < keep; ++c)
  {
    double sign = 0.0;
    if (c == 0 && orientation.size() == n)
    {
      sign = (scores.col(0).array() - scores.col(0).mean())
               .matrix()
               .dot((orientation.array() - orientation.mean()).matrix());
    }
    if (sign == 0.0)
    {
      Eigen::Index largest = 0;
      landmarkScores.col(c).cwiseAbs().maxCoeff(&largest);
      sign = landmarkScores(largest, c);
    }
    if (sign < 0.0)
    {
      transform.Projection.row(c) *= -1.0;
      scores.col(c) *= -1.0;
    }
  }
  for (int c = 0; c < keep; ++c)
  {
    transform.Maps.push_back(FitPercentileMap(
      std::vector<double>(scores.col(c).data(), scores.col(c).data() + scores.rows())));
  }
  return transform;
}

bool IsDivergenceDescriptor(const std::string& arrayName)
{
  return arrayName.size() >= 3 && arrayName.compare(arrayName.size() - 3, 3, "_AS") == 0;
}

DescriptorTransform FitSurveyTransform(const std::string& arrayName, const Eigen::MatrixXd& X,
  const Eigen::VectorXd& orientation, const ReductionOptions& options)
{
  if (!IsDivergenceDescriptor(arrayName))
  {
    return FitDescriptorTransform(arrayName, X, orientation, options);
  }
  const int d = static_cast<int>(X.cols());
  const int rings = arrayName == "ND_AS" ? d / 4 : d / 2;
  return FitDivergenceTransform(arrayName, X, orientation, 5 * std::max(rings, 1), options);
}

namespace
{
using Json = nlohmann::json;

Json MatrixRows(const Eigen::MatrixXd& M)
{
  Json rows = Json::array();
  for (Eigen::Index r = 0; r < M.rows(); ++r)
  {
    std::vector<double> row(static_cast<size_t>(M.cols()));
    for (Eigen::Index c = 0; c < M.cols(); ++c)
    {
      row[static_cast<size_t>(c)] = M(r, c);
    }
    rows.push_back(row);
  }
  return rows;
}

std::vector<double> Values(const Eigen::VectorXd& v)
{
  return std::vector<double>(v.data(), v.data() + v.size());
}

/// Rows × columns from a JSON array of equal-length arrays; false if ragged or not that size.
bool ReadRows(const Json& json, Eigen::Index columns, Eigen::MatrixXd& M)
{
  const auto rows = json.get<std::vector<std::vector<double>>>();
  M.resize(static_cast<Eigen::Index>(rows.size()), columns);
  for (size_t r = 0; r < rows.size(); ++r)
  {
    if (static_cast<Eigen::Index>(rows[r].size()) != columns)
    {
      return false;
    }
    for (Eigen::Index c = 0; c < columns; ++c)
    {
      M(static_cast<Eigen::Index>(r), c) = rows[r][static_cast<size_t>(c)];
    }
  }
  return true;
}

Eigen::VectorXd ReadVector(const Json& json)
{
  const auto values = json.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}
} // namespace

void SaveDescriptorTransform(const std::string& path, const DescriptorTransform& transform)
{
  Json maps = Json::array();
  for (const PercentileMap& map : transform.Maps)
  {
    maps.push_back(
      { { "edges", map.Edges }, { "functions", map.Function }, { "counts", map.Count } });
  }
  Json file = { { "format", "selfsim-descriptor-transform" }, { "version", 2 },
    { "method", ReductionMethodName(transform.Method) }, { "descriptor", transform.Descriptor },
    { "inputDimension", transform.InputDimension }, { "mean", Values(transform.Mean) },
    { "eigenvalues", Values(transform.Eigenvalues) }, { "maps", maps } };
  if (transform.Method == ReductionMethod::KLMDS)
  {
    file["landmarks"] = MatrixRows(transform.Landmarks);
    file["varianceFloors"] = Values(transform.VarianceFloors);
    file["landmarkMean"] = Values(transform.LandmarkMean);
    file["projection"] = MatrixRows(transform.Projection);
  }
  else
  {
    file["components"] = MatrixRows(transform.Components.transpose());
  }
  WriteTextAtomically(path, file.dump(1) + "\n");
}

namespace
{
/// The transform in path, or why not (empty when it was read).
std::string ReadDescriptorTransform(const std::string& path, DescriptorTransform& transform)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot read '" + path + "'";
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  DescriptorTransform loaded;
  try
  {
    const nlohmann::json file = nlohmann::json::parse(buffer.str());
    if (file.value("format", std::string()) != "selfsim-descriptor-transform")
    {
      return "'" + path + "' is not a selfsim descriptor transform";
    }
    const int version = file.value("version", 0);
    if (version != 1 && version != 2)
    {
      return "'" + path + "' has version " + file.at("version").dump() +
        " (this SelfSim reads 1 and 2)";
    }
    const std::string method = version == 1 ? "pca" : file.at("method").get<std::string>();
    if (method != ReductionMethodName(ReductionMethod::PCA) &&
      method != ReductionMethodName(ReductionMethod::KLMDS))
    {
      return "'" + path + "' uses the unknown method '" + method + "'";
    }
    loaded.Method = method == "pca" ? ReductionMethod::PCA : ReductionMethod::KLMDS;
    loaded.Descriptor = file.at("descriptor").get<std::string>();
    loaded.InputDimension = file.at("inputDimension").get<int>();
    const auto mean = file.at("mean").get<std::vector<double>>();
    const auto eigenvalues = file.at("eigenvalues").get<std::vector<double>>();
    const size_t d = static_cast<size_t>(loaded.InputDimension);
    const auto D = static_cast<Eigen::Index>(d);
    size_t kept = 0;
    if (loaded.Method == ReductionMethod::PCA)
    {
      Eigen::MatrixXd rows;
      if (loaded.InputDimension < 1 || mean.size() != d || eigenvalues.size() != d ||
        !ReadRows(file.at("components"), D, rows) || rows.rows() == 0 || rows.rows() > D)
      {
        return "'" + path + "' is inconsistent (dimensions of mean, eigenvalues, components)";
      }
      loaded.Components = rows.transpose();
      kept = static_cast<size_t>(rows.rows());
    }
    else
    {
      loaded.VarianceFloors = ReadVector(file.at("varianceFloors"));
      loaded.LandmarkMean = ReadVector(file.at("landmarkMean"));
      const Eigen::Index L = loaded.LandmarkMean.size();
      if (loaded.InputDimension < 2 || d % 2 != 0 || mean.size() != d ||
        loaded.VarianceFloors.size() != D / 2 || !(loaded.VarianceFloors.array() > 0.0).all() ||
        !ReadRows(file.at("landmarks"), D, loaded.Landmarks) || loaded.Landmarks.rows() != L ||
        L < 2 || static_cast<Eigen::Index>(eigenvalues.size()) != L ||
        !ReadRows(file.at("projection"), L, loaded.Projection) || loaded.Projection.rows() == 0)
      {
        return "'" + path +
          "' is inconsistent (dimensions of landmarks, floors, landmark mean, projection)";
      }
      kept = static_cast<size_t>(loaded.Projection.rows());
    }
    if (file.at("maps").size() != kept)
    {
      return "'" + path + "' is inconsistent (one normalisation map per kept coordinate)";
    }
    loaded.Mean = Eigen::Map<const Eigen::VectorXd>(mean.data(), D);
    loaded.Eigenvalues = Eigen::Map<const Eigen::VectorXd>(
      eigenvalues.data(), static_cast<Eigen::Index>(eigenvalues.size()));
    for (const auto& entry : file.at("maps"))
    {
      PercentileMap map;
      map.Edges = entry.at("edges").get<std::array<double, 6>>();
      map.Function = entry.at("functions").get<std::array<int, 5>>();
      map.Count = entry.at("counts").get<std::array<int, 5>>();
      for (size_t b = 0; b < 5; ++b)
      {
        if (map.Function[b] < 0 || map.Function[b] > 2 || map.Count[b] < 0 || map.Count[b] > 3 ||
          !(map.Edges[b] <= map.Edges[b + 1]))
        {
          return "'" + path + "' holds an invalid normalisation map";
        }
      }
      loaded.Maps.push_back(map);
    }
  }
  catch (const std::exception& error)
  {
    return "'" + path + "' is not valid: " + error.what();
  }
  transform = std::move(loaded);
  return {};
}
} // namespace

void LoadDescriptorTransform(const std::string& path, DescriptorTransform& transform)
{
  const std::string why = ReadDescriptorTransform(path, transform);
  if (!why.empty())
  {
    throw Error(why);
  }
}

} // namespace selfsim
