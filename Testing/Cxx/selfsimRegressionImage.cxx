// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimRegressionImage.h"

#include <vtkNew.h>
#include <vtkTesting.h>
#include <vtksys/SystemTools.hxx>

#include <cstdlib>
#include <sstream>

namespace selfsim
{
namespace test
{
bool RegressionTestImage(const std::string& image, const std::string& baseline,
  const std::string& temporaryDirectory, double threshold, std::string& report)
{
  const char* update = std::getenv("SELFSIM_UPDATE_BASELINES");
  if (update && std::string(update) == "1")
  {
    const bool copied = vtksys::SystemTools::CopyFileAlways(image, baseline).IsSuccess();
    report = (copied ? "baseline written: " : "could not write the baseline ") + baseline;
    return copied;
  }
  // vtkTesting (VTK 9.1) writes a missing baseline from the image and passes: refuse instead.
  if (!vtksys::SystemTools::FileExists(baseline, true))
  {
    report = "no baseline " + baseline + " (to create it: cp " + image + " " + baseline +
      ", or run with SELFSIM_UPDATE_BASELINES=1)";
    return false;
  }
  if (!vtksys::SystemTools::FileExists(image, true))
  {
    report = "no image " + image + " to compare with " + baseline;
    return false;
  }
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(baseline.c_str());
  testing->AddArgument("-T");
  testing->AddArgument(temporaryDirectory.c_str());
  std::ostringstream output;
  const int result = testing->RegressionTest(image, threshold, output);
  report = output.str();
  if (result != vtkTesting::PASSED)
  {
    report += "\nto accept the new image: cp " + image + " " + baseline +
      " (or run with SELFSIM_UPDATE_BASELINES=1)";
  }
  return result == vtkTesting::PASSED;
}
} // namespace test
} // namespace selfsim
