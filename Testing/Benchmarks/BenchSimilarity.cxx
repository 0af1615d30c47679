// SPDX-License-Identifier: GPL-3.0-or-later
// One labeling update of the similarity model (scale search + L-BFGS-B refinement + interval +
// exceptions + classification of every vertex) on a 100k-vertex mesh with 100 scales and 5000
// labeled vertices, with its breakdown; the peer in the same run is the objective by its
// O(k²) definition (what the pair loops of a direct implementation cost).
//
// Usage: BenchSimilarity [--quick] [--vertices N]   (default 100,002; --vertices 1000000 for the
//        CT-size goal)
#include "selfsimBenchTiming.h"
#include "selfsimSimilarityModel.h"
#include "selfsimTestMeshes.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace
{
using selfsim::bench::Median;
using selfsim::bench::Seconds;

} // namespace

int main(int argc, char** argv)
{
  bool quick = false;
  int rings = 400, segments = 251;
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--quick") == 0)
    {
      quick = true;
    }
    else if (std::strcmp(argv[i], "--vertices") == 0 && i + 1 < argc)
    {
      // The default's 400 x 250 aspect, scaled to about the asked vertex count.
      const double count = std::max(1000.0, std::atof(argv[++i]));
      rings = static_cast<int>(std::lround(std::sqrt(count * 1.6)));
      segments = static_cast<int>(std::lround(count / rings)) + 1;
    }
  }
  if (quick)
  {
    rings = 60;
    segments = 40;
  }
  std::printf("threads: %d\n", omp_get_max_threads());
  const selfsim::TriangleMesh mesh = selfsim::test::UVSphere(rings, segments);
  const int n = mesh.NumberOfVertices(), a = 100;
  // A smooth multi-scale field standing in for a signature: its pattern coarsens with scale.
  Eigen::MatrixXd S(n, a);
  for (int j = 0; j < a; ++j)
  {
    const double frequency = 12.0 * std::exp(-0.03 * j);
    for (int v = 0; v < n; ++v)
    {
      const Eigen::RowVector3d p = mesh.Vertices.row(v);
      S(v, j) = std::sin(frequency * p.x()) * std::cos(0.7 * frequency * p.y()) + 0.3 * p.z();
    }
  }
  const Eigen::VectorXd scales = Eigen::VectorXd::LinSpaced(a, -6.0, 2.0).array().exp();
  selfsim::SimilarityModel model;
  model.SetSignature("S", S, scales, selfsim::ScaleKind::Log);
  // 2500 similar vertices around one pole, 2500 dissimilar spread over the rest (5000
  // labeled; many of them inside the similar interval, so the exception map has work).
  const int labeledEach = quick ? 100 : 2500;
  std::vector<int> order(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v)
  {
    order[static_cast<size_t>(v)] = v;
  }
  std::sort(order.begin(), order.end(),
    [&mesh](int x, int y) { return mesh.Vertices(x, 2) > mesh.Vertices(y, 2); });
  std::vector<signed char> labels(static_cast<size_t>(n), selfsim::Unlabeled);
  for (int i = 0; i < labeledEach; ++i)
  {
    labels[static_cast<size_t>(order[static_cast<size_t>(i)])] = selfsim::SimilarLabel;
    const size_t stride = static_cast<size_t>((n - labeledEach) / labeledEach);
    labels[static_cast<size_t>(order[static_cast<size_t>(labeledEach) + stride * i])] =
      selfsim::DissimilarLabel;
  }
  std::vector<signed char> similarOnly = labels;
  for (signed char& label : similarOnly)
  {
    label = label == selfsim::DissimilarLabel ? selfsim::Unlabeled : label;
  }

  struct Case
  {
    const char* Name;
    const std::vector<signed char>* Labels;
    selfsim::NoDissimilarRule Rule;
    selfsim::ClassificationMethod Method = selfsim::ClassificationMethod::Paper;
  };
  const Case cases[] = { { "P+N", &labels, selfsim::NoDissimilarRule::Paper },
    { "P only, paper rule", &similarOnly, selfsim::NoDissimilarRule::Paper },
    { "P only, discriminative rule", &similarOnly, selfsim::NoDissimilarRule::Discriminative },
    { "P+N, multi-scale", &labels, selfsim::NoDissimilarRule::Paper,
      selfsim::ClassificationMethod::MultiScale },
    { "P only, multi-scale", &similarOnly, selfsim::NoDissimilarRule::Paper,
      selfsim::ClassificationMethod::MultiScale } };
  for (const Case& c : cases)
  {
    selfsim::SimilarityOptions options;
    options.Rule = c.Rule;
    options.Method = c.Method;
    std::vector<double> total, search, refine, exceptions, classify;
    selfsim::SimilarityResult result;
    for (int r = 0; r < (quick ? 1 : 11); ++r)
    {
      const auto start = std::chrono::steady_clock::now();
      model.Evaluate(*c.Labels, options, result);
      total.push_back(Seconds(start));
      search.push_back(result.SearchSeconds);
      refine.push_back(result.RefineSeconds);
      exceptions.push_back(result.ExceptionSeconds);
      classify.push_back(result.ClassifySeconds);
    }
    std::printf("similarity %-28s %7d vertices %3d scales %5d labeled  update %7.2f ms (search "
                "%.2f, refine %.2f, interval+exceptions %.2f, classify %.2f ms; %d + %d pushed)\n",
      c.Name, n, a, c.Labels == &labels ? 2 * labeledEach : labeledEach, 1e3 * Median(total),
      1e3 * Median(search), 1e3 * Median(refine), 1e3 * Median(exceptions), 1e3 * Median(classify),
      result.PushedDissimilar, result.PushedUnlabeled);
    std::fflush(stdout);
  }

  // The peer: the objective at every sample by its O(k²) pair loops (timed on 5 samples).
  std::vector<int> P, N;
  for (int v = 0; v < n; ++v)
  {
    if (labels[static_cast<size_t>(v)] == selfsim::SimilarLabel)
    {
      P.push_back(v);
    }
    else if (labels[static_cast<size_t>(v)] == selfsim::DissimilarLabel)
    {
      N.push_back(v);
    }
  }
  const auto start = std::chrono::steady_clock::now();
  double sink = 0.0;
  const int timed = 5;
  for (int j = 0; j < a; j += a / timed)
  {
    const Eigen::VectorXd column = model.Signature().Values().col(j);
    double pp = 0.0, nn = 0.0, pn = 0.0;
    for (size_t x = 0; x < P.size(); ++x)
    {
      for (size_t y = x + 1; y < P.size(); ++y)
      {
        pp += std::abs(column[P[x]] - column[P[y]]);
      }
      for (int y : N)
      {
        pn += std::abs(column[P[x]] - column[y]);
      }
    }
    for (size_t x = 0; x < N.size(); ++x)
    {
      for (size_t y = x + 1; y < N.size(); ++y)
      {
        nn += std::abs(column[N[x]] - column[N[y]]);
      }
    }
    sink += (1.0 + pp + nn) / (1.0 + pn);
  }
  const double brute = Seconds(start) * a / timed;
  selfsim::SimilarityResult result;
  const auto ours = std::chrono::steady_clock::now();
  selfsim::SimilarityOptions coarse;
  coarse.Refine = false;
  model.Evaluate(labels, coarse, result);
  const double sorted = result.SearchSeconds;
  std::printf("objective at %d samples: sorted sums %.2f ms, O(k^2) pair loops %.1f ms "
              "(extrapolated from %d), ratio %.0f (check %.3g)\n",
    a, 1e3 * sorted, 1e3 * brute, timed, brute / sorted, sink);
  (void)ours;
  return 0;
}
