// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimCurvePropagation.h"
#include "selfsimError.h"

#include <LBFGS.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <string>

namespace selfsim
{
namespace
{
struct Placement
{
  int Face = -1;
  Eigen::Vector3d Motion = Eigen::Vector3d::Zero(); // x, y, θ in the seed face's frame
  double Energy = std::numeric_limits<double>::infinity();
};

/// The source's shape laid down from a seed face's centroid, moved by (x, y, θ).
class PlacedShape
{
public:
  PlacedShape(const CurveSurface& surface, const Eigen::VectorXd& phi,
    const std::vector<double>& source, const std::vector<Eigen::Vector2d>& shape, bool closed,
    int face)
    : Surface(surface)
    , Phi(phi)
    , Source(source)
    , Closed(closed)
    , Start(surface.FirstFace(face))
  {
    const Eigen::Vector2d centre =
      (this->Start.Corner[0] + this->Start.Corner[1] + this->Start.Corner[2]) / 3.0;
    for (const Eigen::Vector2d& d : shape)
    {
      this->Unmoved.push_back(centre + d);
      this->Extent = std::max(this->Extent, d.norm());
    }
  }

  bool FiniteDifferences = false;

  /// Energy (and gradient) at motion; +∞ when the placement leaves the surface.
  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)
  {
    PlaneMotion motion;
    motion.Translation = x.head<2>();
    motion.Angle = x[2];
    Eigen::Vector3d g;
    const double energy = this->Evaluate(motion, this->FiniteDifferences ? nullptr : &g);
    if (this->FiniteDifferences && std::isfinite(energy))
    {
      // Steps relative to the shape's extent (translation) and one microradian (angle).
      for (int k = 0; k < 3; ++k)
      {
        const double h = k < 2 ? 1e-6 * this->Extent : 1e-6;
        PlaneMotion plus = motion, minus = motion;
        if (k < 2)
        {
          plus.Translation[k] += h;
          minus.Translation[k] -= h;
        }
        else
        {
          plus.Angle += h;
          minus.Angle -= h;
        }
        g[k] = (this->Evaluate(plus, nullptr) - this->Evaluate(minus, nullptr)) / (2.0 * h);
      }
      this->Evaluate(motion, nullptr); // leave Curve and Cover at x
    }
    gradient =
      std::isfinite(energy) && g.allFinite() ? Eigen::VectorXd(g) : Eigen::VectorXd::Zero(3);
    return energy;
  }

  double Evaluate(const PlaneMotion& motion, Eigen::Vector3d* gradient)
  {
    if (!this->Surface.Walk(this->Start, this->Unmoved.front(), MovedPoints(this->Unmoved, motion),
          this->Closed, this->Curve, this->Cover))
    {
      return std::numeric_limits<double>::infinity();
    }
    return CurveEnergy(this->Surface.GetFaces(), this->Phi, this->Source, this->Curve, this->Cover,
      this->Unmoved, motion, gradient);
  }

  SurfaceCurve Curve;
  CurveCover Cover;

private:
  const CurveSurface& Surface;
  const Eigen::VectorXd& Phi;
  const std::vector<double>& Source;
  bool Closed;
  UnrolledFace Start;
  std::vector<Eigen::Vector2d> Unmoved;
  double Extent = 0.0;
};
} // namespace

std::vector<CurveSuggestion> PropagateCurve(const CurveSurface& surface, const Eigen::VectorXd& phi,
  const SurfaceCurve& source, const PropagationOptions& options, PropagationStatistics* statistics)
{
  PropagationStatistics stats;
  const auto clock = std::chrono::steady_clock::now;
  const auto seedStart = clock();
  const CurveCover sourceCover = surface.Unroll(source);
  std::vector<Eigen::Vector2d> shape;
  for (const Eigen::Vector2d& p : sourceCover.Point2D)
  {
    shape.push_back(p - sourceCover.Point2D.front());
  }
  const std::vector<double> values = CurveValues(surface.GetFaces(), phi, source);
  // Seeds: distinct random faces, deterministic.
  std::mt19937 random(options.RandomSeed);
  std::uniform_int_distribution<int> pick(0, surface.NumberOfFaces() - 1);
  std::vector<int> seeds;
  {
    std::set<int> chosen;
    const int wanted = std::min(options.Seeds, surface.NumberOfFaces());
    while (static_cast<int>(seeds.size()) < wanted)
    {
      const int f = pick(random);
      if (chosen.insert(f).second)
      {
        seeds.push_back(f);
      }
    }
  }
  const int orientations = std::max(1, options.Orientations);
  std::vector<Placement> placements(seeds.size() * static_cast<size_t>(orientations));
#pragma omp parallel for schedule(dynamic, 4)
  for (int i = 0; i < static_cast<int>(seeds.size()); ++i)
  {
    PlacedShape placed(surface, phi, values, shape, source.Closed, seeds[static_cast<size_t>(i)]);
    for (int o = 0; o < orientations; ++o)
    {
      PlaneMotion motion;
      motion.Angle = 2.0 * M_PI * o / orientations;
      Placement& p = placements[static_cast<size_t>(i) * orientations + o];
      p.Face = seeds[static_cast<size_t>(i)];
      p.Motion = Eigen::Vector3d(0.0, 0.0, motion.Angle);
      p.Energy = placed.Evaluate(motion, nullptr);
    }
  }
  std::stable_sort(placements.begin(), placements.end(),
    [](const Placement& a, const Placement& b) { return a.Energy < b.Energy; });
  for (const Placement& p : placements)
  {
    stats.ValidSeeds += std::isfinite(p.Energy);
  }
  stats.SeedSeconds = std::chrono::duration<double>(clock() - seedStart).count();

  // Local step, in rounds: refine the best seeded placements not starting on a taken face,
  // suppress, and refine more while fewer than Suggestions survive.
  const auto optimiseStart = clock();
  std::vector<char> taken(static_cast<size_t>(surface.NumberOfFaces()), 0);
  if (!options.Blocked.empty())
  {
    if (options.Blocked.size() != taken.size())
    {
      throw Error("Blocked has " + std::to_string(options.Blocked.size()) + " entries for " +
        std::to_string(taken.size()) + " faces");
    }
    taken = options.Blocked;
  }
  for (const UnrolledFace& f : sourceCover.Faces)
  {
    taken[static_cast<size_t>(f.Face)] = 1;
  }
  const std::vector<char> fixedTaken = taken;
  const int batch = std::max(options.Refine, 4 * options.Suggestions);
  const int rounds = std::max(1, options.Rounds);
  std::vector<Placement> refined;
  std::vector<CurveSuggestion> suggestions;
  size_t next = 0;
  int failures = 0;
  for (int round = 0; round < rounds && static_cast<int>(suggestions.size()) < options.Suggestions;
       ++round)
  {
    std::vector<Placement> chosen;
    for (; next < placements.size() && static_cast<int>(chosen.size()) < batch; ++next)
    {
      const Placement& p = placements[next];
      if (std::isfinite(p.Energy) && !taken[static_cast<size_t>(p.Face)])
      {
        chosen.push_back(p);
      }
    }
    if (chosen.empty())
    {
      break;
    }
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : failures)
    for (int r = 0; r < static_cast<int>(chosen.size()); ++r)
    {
      Placement& p = chosen[static_cast<size_t>(r)];
      PlacedShape placed(surface, phi, values, shape, source.Closed, p.Face);
      placed.FiniteDifferences = options.FiniteDifferenceGradient;
      LBFGSpp::LBFGSParam<double> parameters;
      parameters.max_iterations = options.MaximumIterations;
      parameters.epsilon = 1e-8;
      parameters.epsilon_rel = 1e-8;
      parameters.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_STRONG_WOLFE;
      LBFGSpp::LBFGSSolver<double, LBFGSpp::LineSearchNocedalWright> solver(parameters);
      Eigen::VectorXd x = p.Motion;
      double energy = p.Energy;
      try
      {
        solver.minimize(placed, x, energy);
      }
      catch (const std::exception&)
      {
        ++failures; // x holds the solver's last point: kept below if it is better
      }
      PlaneMotion motion;
      motion.Translation = x.head<2>();
      motion.Angle = x[2];
      const double reached = placed.Evaluate(motion, nullptr);
      if (std::isfinite(reached) && reached <= p.Energy)
      {
        p.Motion = x;
        p.Energy = reached;
      }
    }
    stats.Optimised += static_cast<int>(chosen.size());
    refined.insert(refined.end(), chosen.begin(), chosen.end());
    std::stable_sort(refined.begin(), refined.end(),
      [](const Placement& a, const Placement& b) { return a.Energy < b.Energy; });

    // Non-maximum suppression by shared cover faces, over everything refined so far.
    taken = fixedTaken;
    suggestions.clear();
    for (const Placement& p : refined)
    {
      if (static_cast<int>(suggestions.size()) >= options.Suggestions)
      {
        break;
      }
      PlacedShape placed(surface, phi, values, shape, source.Closed, p.Face);
      PlaneMotion motion;
      motion.Translation = p.Motion.head<2>();
      motion.Angle = p.Motion[2];
      CurveSuggestion suggestion;
      suggestion.Energy = placed.Evaluate(motion, nullptr);
      if (!std::isfinite(suggestion.Energy))
      {
        continue;
      }
      bool overlaps = false;
      for (const UnrolledFace& f : placed.Cover.Faces)
      {
        overlaps = overlaps || taken[static_cast<size_t>(f.Face)];
      }
      if (overlaps)
      {
        continue;
      }
      for (const UnrolledFace& f : placed.Cover.Faces)
      {
        taken[static_cast<size_t>(f.Face)] = 1;
      }
      suggestion.Curve = placed.Curve;
      suggestion.Cover = placed.Cover;
      suggestions.push_back(std::move(suggestion));
    }
  }
  stats.LineSearchFailures = failures;
  stats.OptimiseSeconds = std::chrono::duration<double>(clock() - optimiseStart).count();
  if (statistics)
  {
    *statistics = stats;
  }
  return suggestions;
}

} // namespace selfsim
