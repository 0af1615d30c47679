// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimDescriptorReduction.h"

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
  const double y = Bend(this->Function[static_cast<size_t>(bin)], this->Count[static_cast<size_t>(bin)], x);
  return PercentileBounds[static_cast<size_t>(bin)] +
    (PercentileBounds[static_cast<size_t>(bin) + 1] - PercentileBounds[static_cast<size_t>(bin)]) * y;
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

Eigen::MatrixXd DescriptorTransform::Apply(const Eigen::MatrixXd& X) const
{
  const Eigen::MatrixXd scores = (X.rowwise() - this->Mean.transpose()) * this->Components;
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
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(covariance);
  transform.Eigenvalues = eigen.eigenvalues().reverse().cwiseMax(0.0);
  const Eigen::MatrixXd vectors = eigen.eigenvectors().rowwise().reverse();
  int keep = options.NumberOfComponents > 0 ? std::min<int>(options.NumberOfComponents, static_cast<int>(d)) : 0;
  if (keep == 0)
  {
    keep = 1;
    while (keep < d && transform.Eigenvalues[keep] >= options.KeepFraction * transform.Eigenvalues[0] &&
      transform.Eigenvalues[keep] > 0.0)
    {
      ++keep;
    }
  }
  transform.Components = vectors.leftCols(keep);
  for (int c = 0; c < keep; ++c)
  {
    double sign = 0.0;
    if (c == 0 && orientation.size() == n)
    {
      const Eigen::VectorXd scores = centred * transform.Components.col(0);
      sign = scores.dot(orientation.array().matrix() - Eigen::VectorXd::Constant(n, orientation.mean()));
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

std::string SaveDescriptorTransform(const std::string& path, const DescriptorTransform& transform)
{
  using Json = nlohmann::json;
  Json maps = Json::array();
  for (const PercentileMap& map : transform.Maps)
  {
    maps.push_back({ { "edges", map.Edges }, { "functions", map.Function }, { "counts", map.Count } });
  }
  Json components = Json::array();
  for (Eigen::Index c = 0; c < transform.Components.cols(); ++c)
  {
    components.push_back(std::vector<double>(transform.Components.col(c).data(),
      transform.Components.col(c).data() + transform.Components.rows()));
  }
  const Json file = { { "format", "selfsim-descriptor-transform" }, { "version", 1 },
    { "descriptor", transform.Descriptor }, { "inputDimension", transform.InputDimension },
    { "mean", std::vector<double>(transform.Mean.data(), transform.Mean.data() + transform.Mean.size()) },
    { "eigenvalues",
      std::vector<double>(transform.Eigenvalues.data(),
        transform.Eigenvalues.data() + transform.Eigenvalues.size()) },
    { "components", components }, { "maps", maps } };
  return WriteTextAtomically(path, file.dump(1) + "\n");
}

std::string LoadDescriptorTransform(const std::string& path, DescriptorTransform& transform)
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
    if (file.value("version", 0) != 1)
    {
      return "'" + path + "' has version " + file.at("version").dump() + " (this SelfSim reads 1)";
    }
    loaded.Descriptor = file.at("descriptor").get<std::string>();
    loaded.InputDimension = file.at("inputDimension").get<int>();
    const auto mean = file.at("mean").get<std::vector<double>>();
    const auto eigenvalues = file.at("eigenvalues").get<std::vector<double>>();
    const auto components = file.at("components").get<std::vector<std::vector<double>>>();
    const size_t d = static_cast<size_t>(loaded.InputDimension);
    if (loaded.InputDimension < 1 || mean.size() != d || eigenvalues.size() != d ||
      components.empty() || components.size() > d || file.at("maps").size() != components.size())
    {
      return "'" + path + "' is inconsistent (dimensions of mean, eigenvalues, components, maps)";
    }
    loaded.Mean = Eigen::Map<const Eigen::VectorXd>(mean.data(), static_cast<Eigen::Index>(d));
    loaded.Eigenvalues =
      Eigen::Map<const Eigen::VectorXd>(eigenvalues.data(), static_cast<Eigen::Index>(d));
    loaded.Components.resize(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(components.size()));
    for (size_t c = 0; c < components.size(); ++c)
    {
      if (components[c].size() != d)
      {
        return "'" + path + "': component " + std::to_string(c) + " has the wrong length";
      }
      for (size_t i = 0; i < d; ++i)
      {
        loaded.Components(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)) = components[c][i];
      }
    }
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

} // namespace selfsim
