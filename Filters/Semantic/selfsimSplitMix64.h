// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSplitMix64.h
 * @brief SplitMix64 (Steele, Lea and Flood 2014): a small generator with the same sequence on
 * every platform (the standard library's distributions are not specified bit for bit), for the
 * label samples (Algorithms.md §11.1) and the labeling's local search (§11.6).
 */
#ifndef selfsimSplitMix64_h
#define selfsimSplitMix64_h

#include <cstdint>

namespace selfsim
{
struct SplitMix64
{
  std::uint64_t State;
  std::uint64_t Next()
  {
    std::uint64_t z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double Uniform() { return static_cast<double>(this->Next() >> 11) * 0x1.0p-53; }
  /// Uniform in [0, n), n ≥ 1 (the modulo bias is below 2⁻⁴⁰ for the n used here).
  int Below(int n) { return static_cast<int>(this->Next() % static_cast<std::uint64_t>(n)); }
};
} // namespace selfsim

#endif
