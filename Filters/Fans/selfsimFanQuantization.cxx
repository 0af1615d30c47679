// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimFanQuantization.h"

#include "selfsimError.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <string>
#include <utility>

namespace selfsim
{
namespace
{
using Vector = Eigen::VectorXf;
using Spoke = Eigen::Map<const Eigen::VectorXf>;

/// A leaf being grown: its node, its members (rows of the training set), their distortion.
struct Cell
{
  int Node = -1;
  std::vector<int> Members;
  double Distortion = 0.0;
  bool operator<(const Cell& other) const
  {
    // The largest distortion first; on ties the older node, so growth is deterministic.
    return this->Distortion < other.Distortion ||
      (this->Distortion == other.Distortion && this->Node > other.Node);
  }
};

Vector Mean(const Eigen::MatrixXf& data, const std::vector<int>& members)
{
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(data.rows());
  for (int m : members)
  {
    sum += data.col(m).cast<double>();
  }
  return (sum / std::max<size_t>(1, members.size())).cast<float>();
}

double Distortion(const Eigen::MatrixXf& data, const std::vector<int>& members, const Vector& c)
{
  double sum = 0.0;
  for (int m : members)
  {
    sum += (data.col(m) - c).squaredNorm();
  }
  return sum;
}
} // namespace

void SpokeQuantizer::Train(const FanView& fans, int codewords, int maximumTraining)
{
  if (codewords < 2 || codewords > 65535)
  {
    throw Error(
      "a spoke codebook has 2 to 65535 codewords (asked " + std::to_string(codewords) + ")");
  }
  const int S = fans.Spokes, R = fans.Samples, per = R * fans.Dimension;
  // The complete spokes, drawn evenly up to maximumTraining.
  std::vector<std::pair<int, int>> complete;
  for (int v = 0; v < fans.Count; ++v)
  {
    const unsigned char* mask = fans.Mask + static_cast<size_t>(v) * S * R;
    for (int s = 0; s < S; ++s)
    {
      if (std::all_of(mask + s * R, mask + (s + 1) * R, [](unsigned char m) { return m != 0; }))
      {
        complete.emplace_back(v, s);
      }
    }
  }
  if (complete.empty())
  {
    throw Error("no complete spoke to train a codebook on");
  }
  const size_t step =
    std::max<size_t>(1, (complete.size() + maximumTraining - 1) / std::max(1, maximumTraining));
  Eigen::MatrixXf data(per, static_cast<Eigen::Index>((complete.size() + step - 1) / step));
  for (Eigen::Index i = 0; i < data.cols(); ++i)
  {
    const auto [v, s] = complete[static_cast<size_t>(i) * step];
    data.col(i) = Spoke(fans.Values + (static_cast<size_t>(v) * S + s) * per, per);
  }

  this->Nodes.clear();
  std::priority_queue<Cell> cells;
  {
    Cell root;
    root.Node = 0;
    root.Members.resize(static_cast<size_t>(data.cols()));
    for (Eigen::Index i = 0; i < data.cols(); ++i)
    {
      root.Members[static_cast<size_t>(i)] = static_cast<int>(i);
    }
    Node node;
    node.Centroid = Mean(data, root.Members);
    root.Distortion = Distortion(data, root.Members, node.Centroid);
    this->Nodes.push_back(node);
    cells.push(std::move(root));
  }
  std::vector<Cell> leaves;
  while (!cells.empty() && static_cast<int>(cells.size() + leaves.size()) < codewords)
  {
    Cell cell = cells.top();
    cells.pop();
    const Vector centre = this->Nodes[static_cast<size_t>(cell.Node)].Centroid;
    // 2-means from the member farthest from the centre and the one farthest from that.
    int far = cell.Members.front();
    for (int m : cell.Members)
    {
      if ((data.col(m) - centre).squaredNorm() > (data.col(far) - centre).squaredNorm())
      {
        far = m;
      }
    }
    int other = cell.Members.front();
    for (int m : cell.Members)
    {
      if ((data.col(m) - data.col(far)).squaredNorm() >
        (data.col(other) - data.col(far)).squaredNorm())
      {
        other = m;
      }
    }
    Vector c[2] = { data.col(other), data.col(far) };
    std::vector<int> part[2];
    for (int iteration = 0; iteration < 6; ++iteration)
    {
      part[0].clear();
      part[1].clear();
      for (int m : cell.Members)
      {
        part[(data.col(m) - c[1]).squaredNorm() < (data.col(m) - c[0]).squaredNorm()].push_back(m);
      }
      if (part[0].empty() || part[1].empty())
      {
        break;
      }
      c[0] = Mean(data, part[0]);
      c[1] = Mean(data, part[1]);
    }
    if (part[0].empty() || part[1].empty())
    {
      leaves.push_back(std::move(cell)); // all members alike: it cannot be split
      continue;
    }
    for (int k = 0; k < 2; ++k)
    {
      Node child;
      child.Centroid = c[k];
      this->Nodes[static_cast<size_t>(cell.Node)].Children[k] =
        static_cast<int>(this->Nodes.size());
      Cell grown;
      grown.Node = static_cast<int>(this->Nodes.size());
      grown.Distortion = Distortion(data, part[k], c[k]);
      grown.Members = std::move(part[k]);
      this->Nodes.push_back(child);
      cells.push(std::move(grown));
    }
  }
  while (!cells.empty())
  {
    leaves.push_back(cells.top());
    cells.pop();
  }
  // Leaves in node order, so that codes do not depend on the queue's order.
  std::sort(
    leaves.begin(), leaves.end(), [](const Cell& a, const Cell& b) { return a.Node < b.Node; });
  this->Codewords.resize(static_cast<Eigen::Index>(leaves.size()), per);
  for (size_t i = 0; i < leaves.size(); ++i)
  {
    Node& node = this->Nodes[static_cast<size_t>(leaves[i].Node)];
    node.Leaf = static_cast<int>(i);
    this->Codewords.row(static_cast<Eigen::Index>(i)) = node.Centroid.transpose();
  }
  // The paper's code-pair table, for the symmetric comparison (K² floats: only up to 4096).
  const Eigen::Index K = this->Codewords.rows() <= 4096 ? this->Codewords.rows() : 0;
  this->Table.resize(K, K);
  for (Eigen::Index a = 0; a < K; ++a)
  {
    for (Eigen::Index b = 0; b < K; ++b)
    {
      this->Table(a, b) = (this->Codewords.row(a) - this->Codewords.row(b)).squaredNorm();
    }
  }
}

std::uint16_t SpokeQuantizer::Encode(const float* spoke) const
{
  const Spoke x(spoke, this->Dimension());
  int node = 0;
  while (this->Nodes[static_cast<size_t>(node)].Leaf < 0)
  {
    const Node& n = this->Nodes[static_cast<size_t>(node)];
    const Node& left = this->Nodes[static_cast<size_t>(n.Children[0])];
    const Node& right = this->Nodes[static_cast<size_t>(n.Children[1])];
    node = (x - right.Centroid).squaredNorm() < (x - left.Centroid).squaredNorm() ? n.Children[1]
                                                                                  : n.Children[0];
  }
  return static_cast<std::uint16_t>(this->Nodes[static_cast<size_t>(node)].Leaf);
}

void SpokeQuantizer::EncodeAll(
  const FanView& fans, std::vector<std::uint16_t>& codes, std::vector<float>* errors) const
{
  const int S = fans.Spokes, R = fans.Samples, per = R * fans.Dimension;
  if (per != this->Dimension())
  {
    throw Error("the codebook's spokes have " + std::to_string(this->Dimension()) +
      " values, these fans' " + std::to_string(per));
  }
  codes.assign(static_cast<size_t>(fans.Count) * S, NoCode);
  if (errors)
  {
    errors->assign(static_cast<size_t>(fans.Count), 0.0f);
  }
#pragma omp parallel for schedule(static, 1024)
  for (int v = 0; v < fans.Count; ++v)
  {
    const unsigned char* mask = fans.Mask + static_cast<size_t>(v) * S * R;
    float error = 0.0f;
    for (int s = 0; s < S; ++s)
    {
      if (std::all_of(mask + s * R, mask + (s + 1) * R, [](unsigned char m) { return m != 0; }))
      {
        const float* spoke = fans.Values + (static_cast<size_t>(v) * S + s) * per;
        const std::uint16_t code = this->Encode(spoke);
        codes[static_cast<size_t>(v) * S + s] = code;
        error += (Spoke(spoke, per) - this->Codewords.row(code).transpose()).squaredNorm();
      }
    }
    if (errors)
    {
      (*errors)[static_cast<size_t>(v)] = error;
    }
  }
}

void SpokeQuantizer::CompareToAll(const FanView& fans, const std::vector<std::uint16_t>& codes,
  const std::vector<float>& errors, int p, Eigen::VectorXd& distance, Eigen::VectorXi& shift,
  Eigen::VectorXd& rotation, bool symmetric) const
{
  const int per = fans.Samples * fans.Dimension;
  const int S = fans.Spokes, n = fans.Count, K = this->NumberOfCodewords();
  distance.resize(n);
  shift.resize(n);
  rotation.resize(n);
  if (symmetric && this->Table.rows() != K)
  {
    throw Error("the symmetric comparison needs the code-pair table (at most 4096 codewords)");
  }
  const std::uint16_t* own = codes.data() + static_cast<size_t>(p) * S;
  const bool coded = std::none_of(own, own + S, [](std::uint16_t c) { return c == NoCode; });
  // p's rows (S × K): the table's rows of p's codes, or p's exact spokes against every
  // codeword; every lookup of the scan then stays in a few dozen kilobytes.
  std::vector<float> rows(coded ? static_cast<size_t>(S) * K : 0);
  for (int s = 0; coded && s < S; ++s)
  {
    float* row = rows.data() + static_cast<size_t>(s) * K;
    if (symmetric)
    {
      std::copy_n(this->Table.row(own[s]).data(), K, row);
      continue;
    }
    const Spoke spoke(fans.Values + (static_cast<size_t>(p) * S + s) * per, per);
    for (int c = 0; c < K; ++c)
    {
      row[c] = (this->Codewords.row(c).transpose() - spoke).squaredNorm();
    }
  }
#pragma omp parallel
  {
    std::vector<double> work(static_cast<size_t>(S));
    std::vector<std::uint16_t> twice(static_cast<size_t>(2 * S));
#pragma omp for schedule(static, 1024)
    for (int q = 0; q < n; ++q)
    {
      const std::uint16_t* theirs = codes.data() + static_cast<size_t>(q) * S;
      FanMatch match;
      if (coded && std::none_of(theirs, theirs + S, [](std::uint16_t c) { return c == NoCode; }))
      {
        // q's codes twice over, so that a shift reads a contiguous run.
        for (int s = 0; s < S; ++s)
        {
          twice[static_cast<size_t>(s)] = twice[static_cast<size_t>(s + S)] = theirs[s];
        }
        for (int k = 0; k < S; ++k)
        {
          float sum = 0.0f;
          const std::uint16_t* turned = twice.data() + k;
          for (int s = 0; s < S; ++s)
          {
            sum += rows[static_cast<size_t>(s) * K + turned[s]];
          }
          // Unclamped, so that shifts below q's own error stay ordered for the best shift.
          work[static_cast<size_t>(k)] = symmetric ? sum : sum - errors[static_cast<size_t>(q)];
        }
        match = BestShift(work);
        match.Distance = std::max(0.0, match.Distance);
      }
      else
      {
        match = CompareFans(fans, p, q, work);
      }
      distance[q] = match.Distance;
      shift[q] = match.Shift;
      rotation[q] = match.Rotation;
    }
  }
}
} // namespace selfsim
