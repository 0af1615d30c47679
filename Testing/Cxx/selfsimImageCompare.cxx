// SPDX-License-Identifier: GPL-3.0-or-later
// Image regression check: selfsimImageCompare BASELINE.png IMAGE.png [TOLERANCE]
// Passes when at most TOLERANCE (default 0.005) of the pixels differ by more than 24 (of 255) in
// some channel, and the sizes agree. On failure it says how much differs and where the image
// is, so that a deliberate change can be accepted by copying it over the baseline.
#include "selfsimImageCheck.h"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: %s BASELINE.png IMAGE.png [TOLERANCE]\n", argv[0]);
    return 2;
  }
  const double tolerance = argc > 3 ? std::atof(argv[3]) : 0.005;
  std::string report;
  const bool same = selfsim::test::CompareImages(argv[1], argv[2], tolerance, report);
  std::fprintf(same ? stdout : stderr, "%s\n", report.c_str());
  return same ? 0 : 1;
}
