// SPDX-License-Identifier: GPL-3.0-or-later
// selfsimImageRegression IMAGE.png -V BASELINE.png -T DIRECTORY [THRESHOLD]: the image
// regression test of the rendering tests that write a PNG (apps, examples), with vtkTesting's
// comparison and threshold (default: vtkRegressionTestImage's, 10).
#include "selfsimRegressionImage.h"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
  std::string image, baseline, directory = ".";
  double threshold = selfsim::test::RegressionThreshold;
  int positional = 0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "-V" && i + 1 < argc)
    {
      baseline = argv[++i];
    }
    else if (argument == "-T" && i + 1 < argc)
    {
      directory = argv[++i];
    }
    else if (positional == 0)
    {
      image = argument;
      ++positional;
    }
    else
    {
      threshold = std::atof(argument.c_str());
    }
  }
  if (image.empty() || baseline.empty())
  {
    std::fprintf(
      stderr, "usage: %s IMAGE.png -V BASELINE.png [-T DIRECTORY] [THRESHOLD]\n", argv[0]);
    return 2;
  }
  std::string report;
  const bool passed =
    selfsim::test::RegressionTestImage(image, baseline, directory, threshold, report);
  std::fprintf(passed ? stdout : stderr, "%s\n", report.c_str());
  return passed ? 0 : 1;
}
