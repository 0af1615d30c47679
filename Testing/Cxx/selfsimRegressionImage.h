// SPDX-License-Identifier: GPL-3.0-or-later
// Image regression tests the way every VTK module runs them: vtkTesting (VTK::TestingRendering)
// compares an image with its baseline (its `-V` argument) by vtkImageDifference's thresholded
// error, and on failure writes the image, the baseline and their difference into its `-T`
// directory. SelfSim keeps every baseline in Testing/Data/Baseline.
#ifndef selfsimRegressionImage_h
#define selfsimRegressionImage_h

#include <string>

namespace selfsim
{
namespace test
{
/// The thresholded error vtkRegressionTestImage accepts (VTK's default).
constexpr double RegressionThreshold = 10.0;

/**
 * vtkTesting's regression test of the PNG image against the baseline (the path given as `-V`),
 * its files written into temporaryDirectory (`-T`). With SELFSIM_UPDATE_BASELINES=1 in the
 * environment the image replaces the baseline instead (and the test passes). Returns true when
 * the image passes; report receives vtkTesting's output.
 */
bool RegressionTestImage(const std::string& image, const std::string& baseline,
  const std::string& temporaryDirectory, double threshold, std::string& report);
} // namespace test
} // namespace selfsim

#endif
