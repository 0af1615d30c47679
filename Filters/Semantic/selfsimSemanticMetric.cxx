// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimSemanticMetric.h"

#include "selfsimError.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace selfsim
{
namespace
{
/// The columns of descriptors with no NaN (the labels the mesh has).
std::vector<int> PresentLabels(const Eigen::MatrixXd& descriptors)
{
  std::vector<int> present;
  for (Eigen::Index c = 0; c < descriptors.cols(); ++c)
  {
    if (!descriptors.col(c).array().isNaN().any())
    {
      present.push_back(static_cast<int>(c));
    }
  }
  return present;
}

/// The points of to, in the shared columns, as nanoflann reads them.
struct Cloud
{
  std::vector<double> Points; // row-major, Dimension per point
  std::vector<int> Rows;      // the row of to each point is
  size_t Dimension = 0;

  size_t kdtree_get_point_count() const { return this->Rows.size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return this->Points[i * this->Dimension + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const
  {
    return false;
  }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud,
  -1, size_t>;
} // namespace

Eigen::VectorXd SemanticMetricFrom(const Eigen::MatrixXd& descriptors, int source)
{
  if (source < 0 || source >= descriptors.rows())
  {
    throw Error("the source " + std::to_string(source) + " is not one of the " +
      std::to_string(descriptors.rows()) + " points");
  }
  const std::vector<int> present = PresentLabels(descriptors);
  if (present.empty())
  {
    throw Error("the descriptor has no label present on the mesh");
  }
  const double infinity = std::numeric_limits<double>::infinity();
  Eigen::VectorXd metric(descriptors.rows());
  for (Eigen::Index q = 0; q < descriptors.rows(); ++q)
  {
    double sum = 0.0;
    for (int c : present)
    {
      const double a = descriptors(q, c), b = descriptors(source, c);
      if (!std::isfinite(a) || !std::isfinite(b))
      {
        sum = infinity;
        break;
      }
      sum += (a - b) * (a - b);
    }
    metric[q] = std::sqrt(sum);
  }
  return metric;
}

void SemanticCorrespondence(const Eigen::MatrixXd& from, const Eigen::MatrixXd& to,
  Eigen::VectorXi& match, Eigen::VectorXd& distance)
{
  if (from.cols() != to.cols())
  {
    throw Error("the two descriptors have " + std::to_string(from.cols()) + " and " +
      std::to_string(to.cols()) + " labels (describe both meshes with the same label set)");
  }
  std::vector<int> shared;
  const std::vector<int> inFrom = PresentLabels(from), inTo = PresentLabels(to);
  for (int c : inFrom)
  {
    if (std::find(inTo.begin(), inTo.end(), c) != inTo.end())
    {
      shared.push_back(c);
    }
  }
  if (shared.empty())
  {
    throw Error("no label is present on both meshes");
  }
  Cloud cloud;
  cloud.Dimension = shared.size();
  for (Eigen::Index r = 0; r < to.rows(); ++r)
  {
    bool finite = true;
    for (int c : shared)
    {
      finite = finite && std::isfinite(to(r, c));
    }
    if (!finite)
    {
      continue;
    }
    cloud.Rows.push_back(static_cast<int>(r));
    for (int c : shared)
    {
      cloud.Points.push_back(to(r, c));
    }
  }
  match = Eigen::VectorXi::Constant(from.rows(), -1);
  distance = Eigen::VectorXd::Constant(from.rows(), std::numeric_limits<double>::infinity());
  if (cloud.Rows.empty())
  {
    return;
  }
  Tree tree(
    static_cast<int>(cloud.Dimension), cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
#pragma omp parallel for schedule(static, 256)
  for (Eigen::Index r = 0; r < from.rows(); ++r)
  {
    std::vector<double> query(cloud.Dimension);
    bool finite = true;
    for (size_t k = 0; k < shared.size(); ++k)
    {
      query[k] = from(r, shared[k]);
      finite = finite && std::isfinite(query[k]);
    }
    if (!finite)
    {
      continue;
    }
    size_t index = 0;
    double squared = 0.0;
    if (tree.knnSearch(query.data(), 1, &index, &squared) == 0)
    {
      continue;
    }
    match[r] = cloud.Rows[index];
    distance[r] = std::sqrt(squared);
  }
}
Eigen::VectorXd SemanticLabelExcess(const Eigen::MatrixXd& descriptors, int label)
{
  if (label < 0 || label >= descriptors.cols())
  {
    throw Error("the label " + std::to_string(label) + " is not one of the " +
      std::to_string(descriptors.cols()) + " components");
  }
  const std::vector<int> present = PresentLabels(descriptors);
  if (std::find(present.begin(), present.end(), label) == present.end())
  {
    throw Error("the mesh has no region of the picked label (its distances are NaN)");
  }
  Eigen::VectorXd excess(descriptors.rows());
  for (Eigen::Index q = 0; q < descriptors.rows(); ++q)
  {
    const double own = descriptors(q, label);
    double smallest = own;
    for (int c : present)
    {
      smallest = std::min(smallest, descriptors(q, c));
    }
    excess[q] = std::isfinite(own) ? own - smallest : std::numeric_limits<double>::infinity();
  }
  return excess;
}

int PresentLabelCount(const Eigen::MatrixXd& descriptors)
{
  return static_cast<int>(PresentLabels(descriptors).size());
}

Eigen::VectorXd GaussianFalloff(const Eigen::VectorXd& x, double variance, double plateau)
{
  if (!(variance > 0.0) || !(plateau >= 0.0))
  {
    throw Error("the variance must be positive and the plateau not negative");
  }
  Eigen::VectorXd weights(x.size());
  for (Eigen::Index q = 0; q < x.size(); ++q)
  {
    const double beyond = std::max(0.0, x[q] - plateau);
    weights[q] = std::isfinite(x[q]) ? std::exp(-beyond * beyond / (2.0 * variance)) : 0.0;
  }
  return weights;
}
} // namespace selfsim
