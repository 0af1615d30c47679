// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimSemanticLabeling.h"

#include "selfsimError.h"
#include "selfsimSplitMix64.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace selfsim
{
namespace
{
using Box = TreeEnsemble::FeatureBox;
const double Infinity = std::numeric_limits<double>::infinity();

// log p_c <= high_c - log(exp(high_c) + sum_{c' != c} exp(low_c')): increasing in c's margin,
// decreasing in the others'; the exact log-softmax when low == high.
double LogProbabilityBound(const double* low, const double* high, int classes, int c)
{
  double top = high[c];
  for (int k = 0; k < classes; ++k)
  {
    if (k != c)
    {
      top = std::max(top, low[k]);
    }
  }
  double sum = std::exp(high[c] - top);
  for (int k = 0; k < classes; ++k)
  {
    if (k != c)
    {
      sum += std::exp(low[k] - top);
    }
  }
  return high[c] - top - std::log(sum);
}

void Validate(const LabelingProblem& problem)
{
  if (!problem.Distances || !problem.Trees || problem.Labels < 1)
  {
    throw Error("a labeling problem needs segment distances, a classifier and labels");
  }
  const int m = problem.Distances->NumberOfSegments();
  if (m < 1)
  {
    throw Error("a labeling problem needs at least one segment");
  }
  if (problem.Distances->ToSegments.size() != static_cast<size_t>(m))
  {
    throw Error("the segment distances have no table for every segment");
  }
  for (const Eigen::MatrixXd& table : problem.Distances->ToSegments)
  {
    if (table.cols() != m)
    {
      throw Error("a segment's distance table does not have a column per segment");
    }
  }
  if (problem.Geometric.cols() > 0 && problem.Geometric.rows() != m)
  {
    throw Error("the geometric features have " + std::to_string(problem.Geometric.rows()) +
      " rows for " + std::to_string(m) + " segments");
  }
  if (problem.Trees->NumberOfClasses() != problem.Labels ||
    problem.Trees->NumberOfFeatures() != 4 * problem.Labels + problem.Geometric.cols())
  {
    throw Error("the classifier has " + std::to_string(problem.Trees->NumberOfClasses()) +
      " labels and " + std::to_string(problem.Trees->NumberOfFeatures()) +
      " features, the segments " + std::to_string(problem.Labels) + " and " +
      std::to_string(4 * problem.Labels + problem.Geometric.cols()));
  }
}

int FeatureCount(const LabelingProblem& problem)
{
  return 4 * problem.Labels + static_cast<int>(problem.Geometric.cols());
}

bool SameBox(const Box& a, const Box& b)
{
  return a.Presence == b.Presence && a.Low == b.Low && a.High == b.High;
}

// The branch and bound of SearchLabeling (see the header).
class BranchAndBound
{
public:
  BranchAndBound(const LabelingProblem& problem, long long limit)
    : Problem(problem)
    , M(problem.Distances->NumberOfSegments())
    , L(problem.Labels)
    , Features(FeatureCount(problem))
    , Limit(limit)
  {
    this->OrderSegments();
    this->PrepareNearestOfAll();
    this->Nearest.assign(static_cast<size_t>(this->M), {});
    this->Present.assign(static_cast<size_t>(this->M), std::vector<int>(this->L, 0));
    for (int i = 0; i < this->M; ++i)
    {
      this->Nearest[i].assign(
        static_cast<size_t>(this->L), std::vector<double>(this->Rows(i), Infinity));
    }
    this->Boxes.assign(static_cast<size_t>(this->M + 1),
      std::vector<std::vector<Box>>(this->M, std::vector<Box>(this->Features)));
    this->Low.assign(static_cast<size_t>(this->M + 1),
      std::vector<std::vector<double>>(this->M, std::vector<double>(this->L)));
    this->High = this->Low;
    this->Terms = this->Low;
    this->Term.assign(static_cast<size_t>(this->M), 0.0);
    this->HypothesisLow.assign(static_cast<size_t>(this->L), 0.0);
    this->HypothesisHigh.assign(static_cast<size_t>(this->L), 0.0);
    this->Labeling.assign(static_cast<size_t>(this->M), -1);
  }

  /// Labels the first segments of the search order must take (a greedy descent from there).
  void SetForced(const std::vector<int>& labels) { this->Forced = labels; }

  /// The segment the search labels first.
  int First() const { return this->Order.front(); }

  /// A labeling to beat from the start (its exact score).
  void SetIncumbent(const std::vector<int>& labeling, double score)
  {
    this->BestLabeling = labeling;
    this->Best = score;
  }

  LabelingResult Run()
  {
    this->Visit(0);
    LabelingResult result;
    result.Labels = this->BestLabeling;
    result.LogScore = this->Best;
    result.Work = this->Nodes;
    result.Complete = !this->Stopped;
    return result;
  }

private:
  int Rows(int i) const
  {
    return static_cast<int>(this->Problem.Distances->ToSegments[static_cast<size_t>(i)].rows());
  }
  const Eigen::MatrixXd& Table(int i) const
  {
    return this->Problem.Distances->ToSegments[static_cast<size_t>(i)];
  }
  bool Counts(int i, int j) const { return j != i || this->Problem.IncludeOwnSegment; }

  // Neighbours together: start at the segment with the most samples (the largest), then take
  // the segment nearest to those taken, so a segment's surroundings are labeled soon after it
  // and its features become exact early.
  void OrderSegments()
  {
    std::vector<char> taken(static_cast<size_t>(this->M), 0);
    int first = 0;
    for (int i = 1; i < this->M; ++i)
    {
      if (this->Rows(i) > this->Rows(first))
      {
        first = i;
      }
    }
    std::vector<double> gap(static_cast<size_t>(this->M), Infinity);
    int next = first;
    for (int step = 0; step < this->M; ++step)
    {
      this->Order.push_back(next);
      taken[next] = 1;
      for (int i = 0; i < this->M; ++i)
      {
        if (!taken[i])
        {
          const double d = this->Rows(i) > 0 ? this->Table(i).col(next).minCoeff() : Infinity;
          gap[i] = std::min(gap[i], d);
        }
      }
      next = -1;
      for (int i = 0; i < this->M; ++i)
      {
        if (!taken[i] &&
          (next < 0 || gap[i] < gap[next] ||
            (gap[i] == gap[next] && this->Rows(i) > this->Rows(next))))
        {
          next = i;
        }
      }
    }
    this->Position.assign(static_cast<size_t>(this->M), 0);
    for (int k = 0; k < this->M; ++k)
    {
      this->Position[this->Order[k]] = k;
    }
  }

  // Nearest[i]: per sample of i, the distance to the nearest of all segments (i itself counted
  // as Counts says); NearestOther[i]: i never counted, for a hypothesis on i's label. Lower
  // values for every depth (the fallback boxes of DescriptorBoxes).
  void PrepareNearestOfAll()
  {
    this->NearestAll.assign(static_cast<size_t>(this->M), {});
    this->NearestOther.assign(static_cast<size_t>(this->M), {});
    for (int i = 0; i < this->M; ++i)
    {
      this->NearestAll[i].assign(static_cast<size_t>(this->Rows(i)), Infinity);
      this->NearestOther[i].assign(static_cast<size_t>(this->Rows(i)), Infinity);
      for (int j = 0; j < this->M; ++j)
      {
        if (!this->Counts(i, j))
        {
          continue;
        }
        for (int r = 0; r < this->Rows(i); ++r)
        {
          this->NearestAll[i][r] = std::min(this->NearestAll[i][r], this->Table(i)(r, j));
          if (j != i)
          {
            this->NearestOther[i][r] = std::min(this->NearestOther[i][r], this->Table(i)(r, j));
          }
        }
      }
    }
  }

  // Boxes of segment i's descriptor features at depth k (Order[0..k-1] labeled); own ≥ 0: i is
  // unlabeled and supposed to take label own.
  void DescriptorBoxes(int i, int k, int own, Box* boxes)
  {
    const bool hypothesis = own >= 0;
    const std::vector<double>& everywhere =
      hypothesis ? this->NearestOther[i] : this->NearestAll[i];
    std::vector<double>& lower = this->Scratch;
    lower.resize(everywhere.size());
    for (int l = 0; l < this->L; ++l)
    {
      Box* out = boxes + 4 * l;
      bool present = this->Present[i][l] > 0;
      if (hypothesis && l == own)
      {
        this->OwnNearest = this->Nearest[i][l];
        for (int r = 0; r < this->Rows(i); ++r)
        {
          this->OwnNearest[r] = std::min(this->OwnNearest[r], this->Table(i)(r, i));
        }
        present = true;
      }
      const std::vector<double>& nearest =
        hypothesis && l == own ? this->OwnNearest : this->Nearest[i][l];
      // Exact when no unlabeled segment can come nearer than the labeled ones, tight when few
      // can: every subset of them taking label l.
      if (this->SubsetBox(i, k, nearest, present, hypothesis, out))
      {
        continue;
      }
      // Many can: the values to come lie in [lower, nearest], lower taken over every segment
      // (not only the unlabeled ones) so that the box stays the same from depth to depth and
      // the parent's margins can be reused. Only finite values count.
      for (size_t r = 0; r < lower.size(); ++r)
      {
        lower[r] = std::min(nearest[r], everywhere[r]);
      }
      double lowerSum = 0.0, upperSum = 0.0, lowerMinimum = Infinity;
      int lowerCount = 0, upperCount = 0;
      bool sameFinite = true;
      for (size_t r = 0; r < lower.size(); ++r)
      {
        const bool finiteLower = std::isfinite(lower[r]);
        const bool finiteUpper = std::isfinite(nearest[r]);
        sameFinite = sameFinite && finiteLower == finiteUpper;
        if (finiteLower)
        {
          lowerSum += lower[r];
          ++lowerCount;
          lowerMinimum = std::min(lowerMinimum, lower[r]);
        }
        if (finiteUpper)
        {
          upperSum += nearest[r];
          ++upperCount;
        }
      }
      if (lowerCount == 0)
      {
        // No segment reaches any sample: every completion has no finite value.
        std::fill(out, out + 4, Box{ 0.0, 0.0, Box::Missing });
        continue;
      }
      const Box::State presence = upperCount > 0 ? Box::Present : Box::MaybeMissing;
      out[0] = sameFinite ? Box{ lowerSum / lowerCount, upperSum / upperCount, presence }
                          : Box{ lowerMinimum, Infinity, presence };
      out[1] = Box{ 0.0, Infinity, presence };
      out[2] = Box{ -Infinity, Infinity, presence };
      out[3] = Box{ -Infinity, Infinity, presence };
    }
  }

  // The boxes of label l's moments for segment i at depth k from every subset of the unlabeled
  // segments that come nearer than the labeled ones somewhere (false when there are more than
  // MaximumRelevant of them).
  bool SubsetBox(
    int i, int k, const std::vector<double>& nearest, bool present, bool skipSelf, Box* out)
  {
    static constexpr int MaximumRelevant = 5;
    int relevant[MaximumRelevant];
    int count = 0;
    for (int p = k; p < this->M; ++p)
    {
      const int j = this->Order[p];
      if (!this->Counts(i, j) || (skipSelf && j == i))
      {
        continue;
      }
      bool nearer = false;
      for (int r = 0; r < this->Rows(i) && !nearer; ++r)
      {
        nearer = this->Table(i)(r, j) < nearest[r];
      }
      if (!nearer)
      {
        continue; // it cannot change a single distance
      }
      if (count == MaximumRelevant)
      {
        return false;
      }
      relevant[count++] = j;
    }
    double low[4], high[4];
    std::fill(low, low + 4, Infinity);
    std::fill(high, high + 4, -Infinity);
    bool anyMissing = false, anyPresent = false;
    std::vector<double>& values = this->Scratch2;
    for (int subset = 0; subset < (1 << count); ++subset)
    {
      if (subset == 0 && !present)
      {
        anyMissing = true; // no segment takes l
        continue;
      }
      values = nearest;
      for (int q = 0; q < count; ++q)
      {
        if (subset & (1 << q))
        {
          for (int r = 0; r < this->Rows(i); ++r)
          {
            values[r] = std::min(values[r], this->Table(i)(r, relevant[q]));
          }
        }
      }
      double moments[4];
      DistanceMoments(values, moments);
      if (std::isnan(moments[0]))
      {
        anyMissing = true;
        continue;
      }
      anyPresent = true;
      for (int q = 0; q < 4; ++q)
      {
        low[q] = std::min(low[q], moments[q]);
        high[q] = std::max(high[q], moments[q]);
      }
    }
    for (int q = 0; q < 4; ++q)
    {
      out[q] = !anyPresent ? Box{ 0.0, 0.0, Box::Missing }
                           : Box{ low[q], high[q], anyMissing ? Box::MaybeMissing : Box::Present };
    }
    return true;
  }

  void FillGeometric(int i, Box* boxes) const
  {
    for (Eigen::Index g = 0; g < this->Problem.Geometric.cols(); ++g)
    {
      const double x = this->Problem.Geometric(i, g);
      boxes[4 * this->L + g] =
        std::isnan(x) ? Box{ 0.0, 0.0, Box::Missing } : Box{ x, x, Box::Present };
    }
  }

  // The bound of unlabeled segment i's term when it takes label c, every c, into terms; returns
  // the largest.
  double HypothesisTerms(int i, int k, double* terms)
  {
    std::vector<Box>& boxes = this->HypothesisBoxes;
    boxes.resize(static_cast<size_t>(this->Features));
    FillGeometric(i, boxes.data());
    double term = -Infinity;
    for (int c = 0; c < this->L; ++c)
    {
      this->DescriptorBoxes(i, k, c, boxes.data());
      // Scratch margins: Low[k][i] and High[k][i] belong to Boxes[k][i], which the children
      // compare their boxes with to reuse them.
      this->Problem.Trees->MarginBounds(
        boxes.data(), this->HypothesisLow.data(), this->HypothesisHigh.data());
      terms[c] =
        LogProbabilityBound(this->HypothesisLow.data(), this->HypothesisHigh.data(), this->L, c);
      term = std::max(term, terms[c]);
    }
    return term;
  }

  // Fills the boxes, margin bounds and per-label terms of every segment at depth k; returns the
  // score bound, or early a bound that already does not beat the best labeling. First every
  // segment with one box (an unlabeled one counting itself as a candidate of every label, which
  // bounds all its labels at once); then, while the bound still beats the best, the unlabeled
  // segments' own labels one at a time (each label's box with the segment's own label fixed),
  // the next segment to label first since its terms order the children.
  double Bound(int k)
  {
    double bound = 0.0;
    for (int i = 0; i < this->M; ++i)
    {
      std::vector<double>& terms = this->Terms[k][i];
      const bool labeled = this->Position[i] < k;
      std::vector<Box>& boxes = this->Boxes[k][i];
      boxes.resize(static_cast<size_t>(this->Features));
      this->DescriptorBoxes(i, k, -1, boxes.data());
      FillGeometric(i, boxes.data());
      const std::vector<Box>& before = this->Boxes[k > 0 ? k - 1 : 0][i];
      const bool unchanged = k > 0 && before.size() == boxes.size() &&
        std::equal(boxes.begin(), boxes.end(), before.begin(), SameBox);
      if (unchanged)
      {
        this->Low[k][i] = this->Low[k - 1][i];
        this->High[k][i] = this->High[k - 1][i];
      }
      else
      {
        this->Problem.Trees->MarginBounds(
          boxes.data(), this->Low[k][i].data(), this->High[k][i].data());
      }
      const double* low = this->Low[k][i].data();
      const double* high = this->High[k][i].data();
      if (labeled)
      {
        this->Term[i] = LogProbabilityBound(low, high, this->L, this->Labeling[i]);
      }
      else
      {
        this->Term[i] = -Infinity;
        for (int c = 0; c < this->L; ++c)
        {
          terms[c] = LogProbabilityBound(low, high, this->L, c);
          this->Term[i] = std::max(this->Term[i], terms[c]);
        }
      }
      bound += this->Term[i];
    }
    if (!this->Problem.IncludeOwnSegment || k == this->M)
    {
      return bound;
    }
    for (int p = k; p < this->M && !this->Cut(bound); ++p)
    {
      const int i = this->Order[p];
      const double refined = this->HypothesisTerms(i, k, this->Terms[k][i].data());
      bound += refined - this->Term[i];
      this->Term[i] = refined;
    }
    // Summed afresh: the running updates above may drift by a few ulps.
    return std::accumulate(this->Term.begin(), this->Term.end(), 0.0);
  }

  // A bound cuts its branch when it is below the best score found by more than rounding can
  // explain (the bounds are sums of logarithms in another order than the scores): the slack
  // only costs visits, it never cuts the maximum.
  bool Cut(double bound) const
  {
    return bound < this->Best - 1e-12 * std::max(1.0, std::abs(this->Best));
  }

  void Visit(int k)
  {
    if (this->Limit > 0 && this->Nodes >= this->Limit)
    {
      this->Stopped = true;
      return;
    }
    ++this->Nodes;
    const double bound = this->Bound(k);
    if (this->Cut(bound))
    {
      return;
    }
    if (k == this->M)
    {
      // Every feature is exact here: the bound is the labeling's score.
      if (bound > this->Best)
      {
        this->Best = bound;
        this->BestLabeling = this->Labeling;
      }
      return;
    }
    const int s = this->Order[k];
    // Children best first, by the bound of s's own term: the first descent is a greedy
    // labeling, which gives the cuts something to beat.
    std::vector<std::pair<double, int>> children;
    for (int c = 0; c < this->L; ++c)
    {
      children.emplace_back(-this->Terms[k][s][c], c);
    }
    std::sort(children.begin(), children.end());
    std::vector<std::vector<double>> saved(static_cast<size_t>(this->M));
    for (const auto& child : children)
    {
      const int c = child.second;
      if (k < static_cast<int>(this->Forced.size()) && c != this->Forced[static_cast<size_t>(k)])
      {
        continue;
      }
      for (int i = 0; i < this->M; ++i)
      {
        if (!this->Counts(i, s))
        {
          continue;
        }
        saved[i] = this->Nearest[i][c];
        std::vector<double>& nearest = this->Nearest[i][c];
        for (int r = 0; r < this->Rows(i); ++r)
        {
          nearest[r] = std::min(nearest[r], this->Table(i)(r, s));
        }
        ++this->Present[i][c];
      }
      this->Labeling[s] = c;
      this->Visit(k + 1);
      this->Labeling[s] = -1;
      for (int i = 0; i < this->M; ++i)
      {
        if (this->Counts(i, s))
        {
          this->Nearest[i][c].swap(saved[i]);
          --this->Present[i][c];
        }
      }
      if (this->Stopped)
      {
        return;
      }
    }
  }

  const LabelingProblem& Problem;
  const int M, L, Features;
  const long long Limit;
  std::vector<int> Order, Position;
  std::vector<std::vector<double>> NearestAll, NearestOther; // [segment][sample]
  std::vector<std::vector<std::vector<double>>> Terms;       // [depth][segment][label]
  std::vector<Box> HypothesisBoxes;
  std::vector<double> HypothesisLow, HypothesisHigh;
  std::vector<double> Term; // per segment, its term in the current bound
  std::vector<double> OwnNearest;
  std::vector<std::vector<std::vector<double>>> Nearest;   // [segment][label][sample]
  std::vector<std::vector<int>> Present;                   // [segment][label]: segments counted
  std::vector<std::vector<std::vector<Box>>> Boxes;        // [depth][segment][feature]
  std::vector<std::vector<std::vector<double>>> Low, High; // [depth][segment][class]
  std::vector<int> Labeling;
  std::vector<int> Forced;
  std::vector<double> Scratch, Scratch2;
  double Best = -Infinity;
  std::vector<int> BestLabeling;
  long long Nodes = 0;
  bool Stopped = false;
};
} // namespace

LabelingProblem MakeLabelingProblem(
  const SemanticMeshProblem& mesh, const SemanticClassifier& classifier)
{
  const SemanticFeatureLayout& layout = classifier.Layout();
  if (!layout.Geometric.empty() &&
    mesh.Geometric.cols() != static_cast<Eigen::Index>(layout.Geometric.size()))
  {
    throw Error("the classifier uses geometric features the mesh was not measured with");
  }
  LabelingProblem problem;
  problem.Distances = &mesh.Distances;
  problem.Trees = &classifier.Trees();
  problem.Labels = static_cast<int>(layout.Labels.size());
  problem.IncludeOwnSegment = layout.IncludeOwnSegment;
  if (!layout.Geometric.empty())
  {
    problem.Geometric = mesh.Geometric;
  }
  return problem;
}

void LabelingFeatures(
  const LabelingProblem& problem, const std::vector<int>& labeling, int i, double* features)
{
  SegmentFeatures(
    *problem.Distances, labeling, problem.Labels, i, features, problem.IncludeOwnSegment);
  for (Eigen::Index g = 0; g < problem.Geometric.cols(); ++g)
  {
    features[4 * problem.Labels + g] = problem.Geometric(i, g);
  }
}

double LabelingLogScore(const LabelingProblem& problem, const std::vector<int>& labeling)
{
  Validate(problem);
  const int m = problem.Distances->NumberOfSegments();
  if (static_cast<int>(labeling.size()) != m)
  {
    throw Error("the labeling does not have a label per segment");
  }
  std::vector<double> features(static_cast<size_t>(FeatureCount(problem)));
  std::vector<double> margins(static_cast<size_t>(problem.Labels));
  double score = 0.0;
  for (int i = 0; i < m; ++i)
  {
    if (labeling[static_cast<size_t>(i)] < 0 || labeling[static_cast<size_t>(i)] >= problem.Labels)
    {
      throw Error("a labeling gives a segment a label out of range");
    }
    LabelingFeatures(problem, labeling, i, features.data());
    problem.Trees->Margins(features.data(), margins.data());
    score += LogProbabilityBound(
      margins.data(), margins.data(), problem.Labels, labeling[static_cast<size_t>(i)]);
  }
  return score;
}

Eigen::MatrixXd LabelingProbabilities(
  const LabelingProblem& problem, const std::vector<int>& labeling)
{
  Validate(problem);
  const int m = problem.Distances->NumberOfSegments();
  if (static_cast<int>(labeling.size()) != m)
  {
    throw Error("the labeling does not have a label per segment");
  }
  Eigen::MatrixXd probabilities(m, problem.Labels);
  std::vector<double> features(static_cast<size_t>(FeatureCount(problem)));
  std::vector<double> p(static_cast<size_t>(problem.Labels));
  for (int i = 0; i < m; ++i)
  {
    LabelingFeatures(problem, labeling, i, features.data());
    problem.Trees->Probabilities(features.data(), p.data());
    for (int c = 0; c < problem.Labels; ++c)
    {
      probabilities(i, c) = p[static_cast<size_t>(c)];
    }
  }
  return probabilities;
}

LabelingResult ExhaustiveLabeling(const LabelingProblem& problem, long long limit)
{
  Validate(problem);
  const int m = problem.Distances->NumberOfSegments();
  std::vector<int> labeling(static_cast<size_t>(m), 0);
  LabelingResult result;
  result.LogScore = -Infinity;
  while (true)
  {
    if (limit > 0 && result.Work >= limit)
    {
      result.Complete = false;
      break;
    }
    ++result.Work;
    const double score = LabelingLogScore(problem, labeling);
    if (score > result.LogScore)
    {
      result.LogScore = score;
      result.Labels = labeling;
    }
    int digit = m - 1;
    while (digit >= 0 && ++labeling[static_cast<size_t>(digit)] == problem.Labels)
    {
      labeling[static_cast<size_t>(digit)] = 0;
      --digit;
    }
    if (digit < 0)
    {
      break;
    }
  }
  return result;
}

namespace
{
// Scores labelings as LabelingLogScore does, bit for bit, but runs a segment's trees only when
// its features changed since the last labeling scored: a change of one segment's label moves
// the features of the segments near it, rarely of all (the local search's case).
class CachedScore
{
public:
  explicit CachedScore(const LabelingProblem& problem)
    : Problem(problem)
    , M(problem.Distances->NumberOfSegments())
    , F(FeatureCount(problem))
    , L(problem.Labels)
    , Features(static_cast<size_t>(M) * static_cast<size_t>(F), 0.0)
    , Margins(static_cast<size_t>(M) * static_cast<size_t>(L), 0.0)
    , Known(static_cast<size_t>(M), 0)
    , Scratch(static_cast<size_t>(F), 0.0)
  {
  }

  double operator()(const std::vector<int>& labeling)
  {
    double score = 0.0;
    for (int i = 0; i < this->M; ++i)
    {
      LabelingFeatures(this->Problem, labeling, i, this->Scratch.data());
      double* cached = this->Features.data() + static_cast<size_t>(i) * this->F;
      double* margins = this->Margins.data() + static_cast<size_t>(i) * this->L;
      bool same = this->Known[i] != 0;
      for (int f = 0; same && f < this->F; ++f)
      {
        same =
          cached[f] == this->Scratch[f] || (std::isnan(cached[f]) && std::isnan(this->Scratch[f]));
      }
      if (!same)
      {
        std::copy(this->Scratch.begin(), this->Scratch.end(), cached);
        this->Problem.Trees->Margins(cached, margins);
        this->Known[i] = 1;
      }
      score += LogProbabilityBound(margins, margins, this->L, labeling[static_cast<size_t>(i)]);
    }
    return score;
  }

private:
  const LabelingProblem& Problem;
  const int M, F, L;
  std::vector<double> Features, Margins; // [segment][feature], [segment][class]
  std::vector<char> Known;
  std::vector<double> Scratch;
};

// Iterated conditional modes: one segment's label at a time, the first change that raises the
// score kept, until none does. Counts the labelings scored in work.
void ImproveOneAtATime(const LabelingProblem& problem, CachedScore& scorer,
  std::vector<int>& labeling, double& score, long long& work)
{
  const int m = static_cast<int>(labeling.size());
  bool improved = true;
  while (improved)
  {
    improved = false;
    for (int i = 0; i < m; ++i)
    {
      const int kept = labeling[static_cast<size_t>(i)];
      for (int c = 0; c < problem.Labels; ++c)
      {
        if (c == kept)
        {
          continue;
        }
        labeling[static_cast<size_t>(i)] = c;
        const double changed = scorer(labeling);
        ++work;
        if (changed > score)
        {
          score = changed;
          improved = true;
          break;
        }
        labeling[static_cast<size_t>(i)] = kept;
      }
    }
  }
}

// Each segment's nearest other segments (by the smallest distance from its samples), nearest
// first, at most count of them.
std::vector<std::vector<int>> NearestSegments(const LabelingProblem& problem, int count)
{
  const int m = problem.Distances->NumberOfSegments();
  std::vector<std::vector<int>> nearest(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i)
  {
    const Eigen::MatrixXd& table = problem.Distances->ToSegments[static_cast<size_t>(i)];
    std::vector<std::pair<double, int>> gaps;
    for (int j = 0; j < m; ++j)
    {
      if (j != i)
      {
        gaps.emplace_back(table.rows() > 0 ? table.col(j).minCoeff() : Infinity, j);
      }
    }
    std::sort(gaps.begin(), gaps.end());
    for (size_t n = 0; n < gaps.size() && n < static_cast<size_t>(count); ++n)
    {
      nearest[static_cast<size_t>(i)].push_back(gaps[n].second);
    }
  }
  return nearest;
}

// Iterated local search from the best labeling: a random kick (a segment and its nearest
// neighbour relabeled at random, three segments anywhere, or two segments' labels exchanged:
// moves that single changes cannot make), then ICM over all segments; the result
// replaces the best when it scores higher. A fixed number of kicks with a fixed seed: the same
// incumbent on every run.
void ImproveByKicks(const LabelingProblem& problem, CachedScore& scorer, int kicks,
  std::vector<int>& best, double& bestScore, long long& work)
{
  const int m = static_cast<int>(best.size());
  if (m < 2 || problem.Labels < 2)
  {
    return;
  }
  const std::vector<std::vector<int>> nearest = NearestSegments(problem, 2);
  SplitMix64 random{ 0x5E3A47ull + static_cast<std::uint64_t>(m) };
  for (int kick = 0; kick < kicks; ++kick)
  {
    std::vector<int> labeling = best;
    const int i = random.Below(m);
    switch (kick % 4)
    {
      case 0: // a segment and its nearest neighbours
        labeling[static_cast<size_t>(i)] = random.Below(problem.Labels);
        for (int j : nearest[static_cast<size_t>(i)])
        {
          labeling[static_cast<size_t>(j)] = random.Below(problem.Labels);
        }
        break;
      case 1: // three segments anywhere
        for (int n = 0; n < 3; ++n)
        {
          labeling[static_cast<size_t>(random.Below(m))] = random.Below(problem.Labels);
        }
        break;
      case 2: // two segments' labels exchanged
        std::swap(labeling[static_cast<size_t>(i)],
          labeling[static_cast<size_t>((i + 1 + random.Below(m - 1)) % m)]);
        break;
      default: // two labels exchanged everywhere (parts taken for each other)
      {
        const int a = labeling[static_cast<size_t>(i)];
        const int b = (a + 1 + random.Below(problem.Labels - 1)) % problem.Labels;
        for (int& label : labeling)
        {
          label = label == a ? b : (label == b ? a : label);
        }
        break;
      }
    }
    double score = scorer(labeling);
    ++work;
    ImproveOneAtATime(problem, scorer, labeling, score, work);
    if (score > bestScore)
    {
      bestScore = score;
      best = labeling;
    }
  }
}
} // namespace

LabelingResult SearchLabeling(
  const LabelingProblem& problem, long long nodeLimit, double localSearchAbove)
{
  Validate(problem);
  const int m = problem.Distances->NumberOfSegments();
  // An incumbent first: the search's own greedy descent, improved one segment at a time
  // (iterated conditional modes) until no single change raises the score. The better it is,
  // the more the branch and bound cuts; it does not change the result.
  BranchAndBound greedy(problem, m + 1);
  LabelingResult start = greedy.Run();
  long long work = start.Work;
  std::vector<int> labeling = start.Labels;
  double score = start.LogScore;
  if (!labeling.empty())
  {
    CachedScore scorer(problem);
    ImproveOneAtATime(problem, scorer, labeling, score, work);
    if (std::pow(static_cast<double>(problem.Labels), m) > localSearchAbove)
    {
      // Greedy descents from every label of the first segment, each improved by ICM: the first
      // choice is the one the bounds know least about.
      // The greedy descent's own first label is not tried again.
      const int greedyFirst = start.Labels[static_cast<size_t>(greedy.First())];
      for (int c = 0; c < problem.Labels; ++c)
      {
        if (c == greedyFirst)
        {
          continue;
        }
        BranchAndBound descent(problem, m + 1);
        descent.SetForced({ c });
        LabelingResult forced = descent.Run();
        work += forced.Work;
        if (forced.Labels.empty())
        {
          continue;
        }
        double forcedScore = forced.LogScore;
        ImproveOneAtATime(problem, scorer, forced.Labels, forcedScore, work);
        if (forcedScore > score)
        {
          score = forcedScore;
          labeling = forced.Labels;
        }
      }
      ImproveByKicks(problem, scorer, 4 * m, labeling, score, work);
    }
  }
  BranchAndBound search(problem, nodeLimit > 0 ? nodeLimit : 0);
  if (!labeling.empty())
  {
    search.SetIncumbent(labeling, score);
  }
  LabelingResult result = search.Run();
  result.Work += work;
  return result;
}
} // namespace selfsim
