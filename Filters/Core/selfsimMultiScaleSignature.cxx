// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimMultiScaleSignature.h"

#include "selfsimError.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace selfsim
{
std::string ScalesArrayName(const std::string& name)
{
  return name + "Scales";
}

std::string ScaleKindArrayName(const std::string& name)
{
  return name + "ScaleKind";
}

std::string AtSimilarityScaleArrayName(const std::string& name)
{
  return name + "AtSimilarityScale";
}

bool ParseScaleKind(const std::string& name, ScaleKind& kind)
{
  if (name == "linear")
  {
    kind = ScaleKind::Linear;
  }
  else if (name == "log")
  {
    kind = ScaleKind::Log;
  }
  else if (name == "log-length")
  {
    kind = ScaleKind::LogLength;
  }
  else
  {
    return false;
  }
  return true;
}

std::string ScaleKindName(ScaleKind kind)
{
  switch (kind)
  {
    case ScaleKind::Log:
      return "log";
    case ScaleKind::LogLength:
      return "log-length";
    default:
      return "linear";
  }
}

double GridVariable(ScaleKind kind, double scale)
{
  switch (kind)
  {
    case ScaleKind::Log:
      return std::log(scale);
    case ScaleKind::LogLength:
      return 0.25 * std::log(scale / (1.0 - scale));
    default:
      return scale;
  }
}

double ScaleFromGrid(ScaleKind kind, double u)
{
  switch (kind)
  {
    case ScaleKind::Log:
      return std::exp(u);
    case ScaleKind::LogLength:
    {
      const double ratio = std::exp(4.0 * u); // t/(1−t)
      return ratio / (1.0 + ratio);
    }
    default:
      return u;
  }
}

std::string ScaleGrid(ScaleKind kind, const Eigen::VectorXd& scales, Eigen::VectorXd& grid)
{
  grid.resize(scales.size());
  for (Eigen::Index j = 0; j < scales.size(); ++j)
  {
    grid[j] = GridVariable(kind, scales[j]);
    if (!std::isfinite(grid[j]) || (j > 0 && !(grid[j] > grid[j - 1])))
    {
      return "the scales must increase and lie in the domain of their kind '" +
        ScaleKindName(kind) + "'";
    }
  }
  return {};
}

void GridSegment(const Eigen::VectorXd& grid, double u, int& j, double& weight)
{
  const int last = static_cast<int>(grid.size()) - 1;
  u = std::clamp(u, grid[0], grid[last]);
  j = static_cast<int>(std::upper_bound(grid.data(), grid.data() + last, u) - grid.data()) - 1;
  j = std::clamp(j, 0, last - 1);
  weight = (u - grid[j]) / (grid[j + 1] - grid[j]);
}

double Falloff(double p)
{
  if (p < 1.0 / 3.0)
  {
    return 1.0 - 3.0 * p * p;
  }
  if (p < 1.0)
  {
    return 1.0 - (-1.5 * p * p + 3.0 * p - 0.5);
  }
  return 0.0;
}

double FalloffDerivative(double p)
{
  if (p < 1.0 / 3.0)
  {
    return -6.0 * p;
  }
  if (p < 1.0)
  {
    return 3.0 * p - 3.0;
  }
  return 0.0;
}

std::uint64_t SignatureChecksum(const Eigen::MatrixXd& values)
{
  std::uint64_t hash = 14695981039346656037ull;
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  const size_t size = static_cast<size_t>(values.size()) * sizeof(double);
  for (size_t i = 0; i < size; ++i)
  {
    hash = (hash ^ bytes[i]) * 1099511628211ull;
  }
  return hash;
}

void MultiScaleSignature::Set(const std::string& name, const Eigen::MatrixXd& values,
  const Eigen::VectorXd& scales, ScaleKind kind)
{
  if (values.cols() < 2 || scales.size() != values.cols())
  {
    throw Error("the signature '" + name + "' has " + std::to_string(values.cols()) +
      " scales (and " + std::to_string(scales.size()) +
      " scale values); a scale search needs at least 2");
  }
  if (values.rows() < 2)
  {
    throw Error("the signature '" + name + "' has fewer than 2 vertices");
  }
  if (!values.allFinite())
  {
    throw Error("the signature '" + name + "' has NaN or infinite values");
  }
  Eigen::VectorXd grid;
  if (!ScaleGrid(kind, scales, grid).empty())
  {
    throw Error("the scales of '" + name + "' must increase and lie in the domain of their kind '" +
      ScaleKindName(kind) + "'");
  }
  // One median absolute deviation over all vertices and scales (nth_element on copies).
  std::vector<double> all(values.data(), values.data() + values.size());
  const size_t middle = all.size() / 2;
  std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(middle), all.end());
  const double median = all[middle];
  for (double& value : all)
  {
    value = std::abs(value - median);
  }
  std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(middle), all.end());
  double mad = all[middle];
  if (!(mad > 0.0))
  {
    // More than half the values equal: fall back on the mean absolute deviation.
    double sum = 0.0;
    for (double value : all)
    {
      sum += value;
    }
    mad = sum / static_cast<double>(all.size());
  }
  if (!(mad > 0.0))
  {
    throw Error("the signature '" + name + "' is constant: nothing can be told apart");
  }
  this->SignatureName = name;
  this->Hash = SignatureChecksum(values);
  this->MAD = mad;
  this->Normalized = values / mad;
  this->ScaleValues = scales;
  this->GridValues = grid;
  this->GridKind = kind;
  this->SetBumps({});
}

void MultiScaleSignature::SetBumps(std::vector<Bump> bumps)
{
  std::stable_sort(
    bumps.begin(), bumps.end(), [](const Bump& a, const Bump& b) { return a.Vertex < b.Vertex; });
  this->BumpList = std::move(bumps);
  this->BumpStart.clear();
  if (this->BumpList.empty())
  {
    return;
  }
  this->BumpStart.assign(static_cast<size_t>(this->NumberOfVertices()) + 1, 0);
  for (const Bump& bump : this->BumpList)
  {
    ++this->BumpStart[static_cast<size_t>(bump.Vertex) + 1];
  }
  for (size_t v = 1; v < this->BumpStart.size(); ++v)
  {
    this->BumpStart[v] += this->BumpStart[v - 1];
  }
}

void MultiScaleSignature::Segment(double u, int& j, double& weight) const
{
  GridSegment(this->GridValues, u, j, weight);
}

double MultiScaleSignature::BumpSum(int vertex, double u, double* derivative) const
{
  double sum = 0.0;
  if (derivative)
  {
    *derivative = 0.0;
  }
  if (this->BumpStart.empty())
  {
    return sum;
  }
  for (int b = this->BumpStart[static_cast<size_t>(vertex)];
       b < this->BumpStart[static_cast<size_t>(vertex) + 1]; ++b)
  {
    const Bump& bump = this->BumpList[static_cast<size_t>(b)];
    const double p = std::abs(u - bump.Center) / bump.Width;
    sum += bump.Offset * Falloff(p);
    if (derivative)
    {
      const double side = u >= bump.Center ? 1.0 : -1.0;
      *derivative += bump.Offset * FalloffDerivative(p) * side / bump.Width;
    }
  }
  return sum;
}

void MultiScaleSignature::Sample(const std::vector<int>& vertices, double u,
  Eigen::VectorXd& values, Eigen::VectorXd* derivatives) const
{
  int j = 0;
  double weight = 0.0;
  this->Segment(u, j, weight);
  u = std::clamp(u, this->GridValues[0], this->GridValues[this->GridValues.size() - 1]);
  const double inverseStep = 1.0 / (this->GridValues[j + 1] - this->GridValues[j]);
  const double* left = this->Normalized.col(j).data();
  const double* right = this->Normalized.col(j + 1).data();
  const Eigen::Index count = static_cast<Eigen::Index>(vertices.size());
  values.resize(count);
  if (derivatives)
  {
    derivatives->resize(count);
  }
  for (Eigen::Index i = 0; i < count; ++i)
  {
    const int v = vertices[static_cast<size_t>(i)];
    double bumpDerivative = 0.0;
    values[i] = (1.0 - weight) * left[v] + weight * right[v] +
      this->BumpSum(v, u, derivatives ? &bumpDerivative : nullptr);
    if (derivatives)
    {
      (*derivatives)[i] = (right[v] - left[v]) * inverseStep + bumpDerivative;
    }
  }
}

void MultiScaleSignature::SampleAt(
  const std::vector<int>& vertices, int j, Eigen::VectorXd& values) const
{
  const double* column = this->Normalized.col(j).data();
  const double u = this->GridValues[j];
  values.resize(static_cast<Eigen::Index>(vertices.size()));
  for (size_t i = 0; i < vertices.size(); ++i)
  {
    const int v = vertices[i];
    values[static_cast<Eigen::Index>(i)] = column[v] + this->BumpSum(v, u, nullptr);
  }
}

void MultiScaleSignature::Column(double u, Eigen::VectorXd& values) const
{
  int j = 0;
  double weight = 0.0;
  this->Segment(u, j, weight);
  u = std::clamp(u, this->GridValues[0], this->GridValues[this->GridValues.size() - 1]);
  values = (1.0 - weight) * this->Normalized.col(j) + weight * this->Normalized.col(j + 1);
  for (const Bump& bump : this->BumpList)
  {
    values[bump.Vertex] += bump.Offset * Falloff(std::abs(u - bump.Center) / bump.Width);
  }
}
} // namespace selfsim
