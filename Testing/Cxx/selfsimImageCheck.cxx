// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimImageCheck.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cmath>
#include <cstdio>
#include <fstream>

namespace selfsim
{
namespace test
{
namespace
{
bool Read(const std::string& path, vtkImageData* image)
{
  if (!std::ifstream(path).good())
  {
    return false;
  }
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  image->DeepCopy(reader->GetOutput());
  return image->GetNumberOfPoints() > 0;
}
} // namespace

bool CompareImages(const std::string& baseline, const std::string& image, double tolerance,
  std::string& report)
{
  const std::string accept = "; to accept it: cp " + image + " " + baseline;
  vtkNew<vtkImageData> a, b;
  if (!Read(baseline, a) || !Read(image, b))
  {
    report = "cannot read '" + (Read(baseline, a) ? image : baseline) + "'" + accept;
    return false;
  }
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  const int channels = a->GetNumberOfScalarComponents();
  if (da[0] != db[0] || da[1] != db[1] || channels != b->GetNumberOfScalarComponents())
  {
    char text[200];
    std::snprintf(text, sizeof(text), "size %dx%dx%d differs from the baseline's %dx%dx%d", db[0], db[1],
      b->GetNumberOfScalarComponents(), da[0], da[1], channels);
    report = text + accept;
    return false;
  }
  long long differing = 0;
  const long long pixels = static_cast<long long>(da[0]) * da[1];
  for (int y = 0; y < da[1]; ++y)
  {
    for (int x = 0; x < da[0]; ++x)
    {
      for (int c = 0; c < channels; ++c)
      {
        if (std::abs(a->GetScalarComponentAsDouble(x, y, 0, c) - b->GetScalarComponentAsDouble(x, y, 0, c)) > 24.0)
        {
          ++differing;
          break;
        }
      }
    }
  }
  const double fraction = static_cast<double>(differing) / static_cast<double>(pixels);
  char text[200];
  std::snprintf(text, sizeof(text), "%lld of %lld pixels differ (%.4f%%; tolerance %.4f%%)", differing,
    pixels, 100.0 * fraction, 100.0 * tolerance);
  report = text;
  if (fraction > tolerance)
  {
    report += ": the image differs from the baseline" + accept;
    return false;
  }
  return true;
}
} // namespace test
} // namespace selfsim
