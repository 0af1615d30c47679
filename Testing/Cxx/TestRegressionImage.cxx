// SPDX-License-Identifier: GPL-3.0-or-later
// The image regression test itself (vtkTesting): a copy of a baseline passes, a few changed
// pixels pass, a changed region fails and leaves the difference image for the reader.
#include "selfsimRegressionImage.h"
#include "selfsimTestMeshes.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtksys/SystemTools.hxx>

#include <string>

namespace
{
std::string Baseline()
{
  return std::string(SELFSIM_BASELINE_DIR) + "/widgets_jack.png";
}

/// The baseline with a square of side `size` pixels at (x, y) inverted, written to path.
void WriteChanged(const std::string& path, int x, int y, int size)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(Baseline().c_str());
  reader->Update();
  vtkNew<vtkImageData> image;
  image->DeepCopy(reader->GetOutput());
  for (int j = y; j < y + size; ++j)
  {
    for (int i = x; i < x + size; ++i)
    {
      for (int c = 0; c < std::min(3, image->GetNumberOfScalarComponents()); ++c)
      {
        auto* value = static_cast<unsigned char*>(image->GetScalarPointer(i, j, 0)) + c;
        *value = static_cast<unsigned char>(255 - *value);
      }
    }
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
}
} // namespace

TEST(RegressionImage, PassesTheSameFailsAChange)
{
  const std::string directory = selfsim::test::ScratchFile("regression");
  vtksys::SystemTools::MakeDirectory(directory);
  std::string report;
  const std::string same = directory + "/same.png";
  WriteChanged(same, 0, 0, 0);
  EXPECT_TRUE(selfsim::test::RegressionTestImage(
    same, Baseline(), directory, selfsim::test::RegressionThreshold, report))
    << report;
  const std::string speck = directory + "/speck.png";
  WriteChanged(speck, 200, 200, 2);
  EXPECT_TRUE(selfsim::test::RegressionTestImage(
    speck, Baseline(), directory, selfsim::test::RegressionThreshold, report))
    << report;
  const std::string block = directory + "/block.png";
  WriteChanged(block, 150, 150, 120);
  EXPECT_FALSE(selfsim::test::RegressionTestImage(
    block, Baseline(), directory, selfsim::test::RegressionThreshold, report));
  EXPECT_NE(report.find("cp " + block), std::string::npos) << report;
  // vtkTesting names what it leaves after the baseline.
  EXPECT_TRUE(vtksys::SystemTools::FileExists(directory + "/widgets_jack.diff.png", true))
    << report;
  // A missing baseline or a missing image fails (never passes by default).
  EXPECT_FALSE(selfsim::test::RegressionTestImage(same, directory + "/no_such_baseline.png",
    directory, selfsim::test::RegressionThreshold, report));
  EXPECT_FALSE(selfsim::test::RegressionTestImage(directory + "/no_such_image.png", Baseline(),
    directory, selfsim::test::RegressionThreshold, report));
}
