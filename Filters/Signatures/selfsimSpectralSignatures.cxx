// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimSpectralSignatures.h"

#include <algorithm>
#include <cmath>

namespace selfsim
{
namespace
{
/// Index of the first eigenvalue above the zero threshold (size when none).
Eigen::Index FirstNonZero(const Eigen::VectorXd& eigenvalues)
{
  const double zero = ZeroEigenvalueThreshold(eigenvalues);
  Eigen::Index i = 0;
  while (i < eigenvalues.size() && eigenvalues[i] <= zero)
  {
    ++i;
  }
  return i;
}
} // namespace

double ZeroEigenvalueThreshold(const Eigen::VectorXd& eigenvalues)
{
  return eigenvalues.size() > 0 ? 1e-8 * std::max(eigenvalues.maxCoeff(), 0.0) : 0.0;
}

Eigen::VectorXd HeatKernelTimes(const Eigen::VectorXd& eigenvalues, int count)
{
  count = std::max(1, count);
  const Eigen::Index first = FirstNonZero(eigenvalues);
  Eigen::VectorXd times(count);
  if (first >= eigenvalues.size())
  {
    times.setOnes();
    return times;
  }
  const double low = std::log(4.0 * std::log(10.0) / eigenvalues.maxCoeff());
  const double high = std::log(4.0 * std::log(10.0) / eigenvalues[first]);
  for (int i = 0; i < count; ++i)
  {
    times[i] = std::exp(count > 1 ? low + (high - low) * i / (count - 1) : low);
  }
  return times;
}

Eigen::MatrixXd HeatKernelSignature(const Eigen::VectorXd& eigenvalues,
  const Eigen::MatrixXd& eigenvectors, const Eigen::VectorXd& times, bool heatTraceScaling,
  double area)
{
  const Eigen::MatrixXd squared = eigenvectors.array().square();
  // #k×#times weights exp(−λ_k t).
  Eigen::MatrixXd weights(eigenvalues.size(), times.size());
  for (Eigen::Index k = 0; k < eigenvalues.size(); ++k)
  {
    for (Eigen::Index j = 0; j < times.size(); ++j)
    {
      weights(k, j) = std::exp(-std::max(eigenvalues[k], 0.0) * times[j]);
    }
  }
  Eigen::MatrixXd hks = squared * weights;
  if (heatTraceScaling)
  {
    for (Eigen::Index j = 0; j < times.size(); ++j)
    {
      hks.col(j) *= area / weights.col(j).sum();
    }
  }
  return hks;
}

Eigen::VectorXd WaveKernelEnergies(
  const Eigen::VectorXd& eigenvalues, int count, WaveKernelVariant variant, double& sigma)
{
  count = std::max(2, count);
  const Eigen::Index first = FirstNonZero(eigenvalues);
  Eigen::VectorXd energies(count);
  if (first >= eigenvalues.size())
  {
    sigma = 1.0;
    energies.setZero();
    return energies;
  }
  const double lowest = std::log(eigenvalues[first]);
  const double highest = std::log(eigenvalues.maxCoeff());
  double low, high;
  if (variant == WaveKernelVariant::PyFM)
  {
    sigma = 7.0 * (highest - lowest) / count;
    low = lowest + 2.0 * sigma;
    high = highest - 2.0 * sigma;
  }
  else
  {
    low = lowest;
    high = highest / 1.02;
    sigma = 6.0 * (high - low) / (count - 1);
  }
  for (int i = 0; i < count; ++i)
  {
    energies[i] = low + (high - low) * i / (count - 1);
  }
  sigma = std::max(sigma, 1e-12);
  return energies;
}

Eigen::MatrixXd WaveKernelSignature(const Eigen::VectorXd& eigenvalues,
  const Eigen::MatrixXd& eigenvectors, const Eigen::VectorXd& energies, double sigma)
{
  const Eigen::Index first = FirstNonZero(eigenvalues);
  const Eigen::Index count = eigenvalues.size() - first;
  const Eigen::MatrixXd squared = eigenvectors.rightCols(count).array().square();
  Eigen::MatrixXd weights(count, energies.size());
  for (Eigen::Index j = 0; j < energies.size(); ++j)
  {
    for (Eigen::Index k = 0; k < count; ++k)
    {
      const double d = energies[j] - std::log(eigenvalues[first + k]);
      weights(k, j) = std::exp(-d * d / (2.0 * sigma * sigma));
    }
    const double total = weights.col(j).sum();
    if (total > 0.0)
    {
      weights.col(j) /= total;
    }
  }
  return squared * weights;
}

} // namespace selfsim
