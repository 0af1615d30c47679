// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimFanNeighbours.h
 * @brief The fans nearest to one fan without comparing it with all: a kd-tree over every
 * rotation of every fan, reduced by principal components (Documentation/Algorithms.md §10.8).
 *
 * No VTK inside. Each complete fan enters the tree S times, once per spoke rotation, as its
 * values projected onto the `components` leading principal directions of fans (and their
 * rotations); the projection is a contraction, so the tree's nearest points are candidates that
 * the exact comparison then ranks. nanoflann (Blanco, Rai) holds the tree.
 */
#ifndef selfsimFanNeighbours_h
#define selfsimFanNeighbours_h

#include "SelfSimFansModule.h"
#include "selfsimGeodesicFans.h"

#include <memory>
#include <vector>

namespace selfsim
{
class SELFSIMFANS_EXPORT FanNeighbours
{
public:
  FanNeighbours();
  ~FanNeighbours();
  FanNeighbours(const FanNeighbours&) = delete;
  FanNeighbours& operator=(const FanNeighbours&) = delete;

  /// Builds the tree over fans' complete fans (deterministic; parallel projections). Throws
  /// selfsim::Error when no fan is complete or components is outside [1, S·R·d].
  void Build(const FanView& fans, int components = 16);

  struct Neighbour
  {
    int Vertex = -1;
    FanMatch Match;
  };

  /**
   * The count fans nearest to p's by the exact D (CompareFans), best first, p itself included:
   * the tree's `candidates` nearest rotated fans (0: 4·count) ranked exactly, twice as many
   * asked while one of them might still be beaten (exact, since the projection never lengthens
   * a distance). A fan of p with an unavailable sample is compared with all instead; fans cut
   * by a boundary are in no tree. fans must be the ones built on.
   */
  std::vector<Neighbour> Query(const FanView& fans, int p, int count, int candidates = 0) const;

  int NumberOfPoints() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
} // namespace selfsim

#endif
