// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimDescriptorStudy.h"

#include <limits>
#include <map>

namespace selfsim
{

SensitivityScores SensitivityMeasures(const Eigen::MatrixXd& features, const std::vector<int>& sets)
{
  SensitivityScores scores;
  const Eigen::Index m = features.rows();
  std::map<int, std::vector<Eigen::Index>> members;
  for (Eigen::Index i = 0; i < m; ++i)
  {
    members[sets[static_cast<size_t>(i)]].push_back(i);
  }
  scores.Sets = static_cast<int>(members.size());
  for (const auto& [set, points] : members)
  {
    Eigen::RowVectorXd mean = Eigen::RowVectorXd::Zero(features.cols());
    for (Eigen::Index i : points)
    {
      mean += features.row(i);
    }
    mean /= static_cast<double>(points.size());
    double spread = 0.0;
    for (Eigen::Index i : points)
    {
      spread += (features.row(i) - mean).norm();
    }
    scores.Spread += spread / static_cast<double>(points.size());
  }
  double rankSum = 0.0;
  for (Eigen::Index i = 0; i < m; ++i)
  {
    const int own = sets[static_cast<size_t>(i)];
    if (members[own].size() < 2)
    {
      continue;
    }
    double nearestOwn = std::numeric_limits<double>::infinity();
    for (Eigen::Index j : members[own])
    {
      if (j != i)
      {
        nearestOwn = std::min(nearestOwn, (features.row(i) - features.row(j)).squaredNorm());
      }
    }
    int closer = 0;
    for (Eigen::Index j = 0; j < m; ++j)
    {
      if (sets[static_cast<size_t>(j)] != own &&
        (features.row(i) - features.row(j)).squaredNorm() < nearestOwn)
      {
        ++closer;
      }
    }
    rankSum += closer;
    ++scores.RankedPoints;
  }
  scores.Rank = scores.RankedPoints > 0 ? rankSum / scores.RankedPoints : 0.0;
  return scores;
}

} // namespace selfsim
