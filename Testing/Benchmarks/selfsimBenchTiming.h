// SPDX-License-Identifier: GPL-3.0-or-later
// Timing helpers shared by the benchmarks that keep their own loops (medians of repeated runs).
#ifndef selfsimBenchTiming_h
#define selfsimBenchTiming_h

#include <algorithm>
#include <chrono>
#include <vector>

namespace selfsim
{
namespace bench
{
/// Seconds since start.
inline double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The median (upper middle for an even count) of a non-empty list.
inline double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}
} // namespace bench
} // namespace selfsim

#endif
