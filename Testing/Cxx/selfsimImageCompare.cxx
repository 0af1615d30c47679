// SPDX-License-Identifier: GPL-3.0-or-later
// Image regression check: selfsimImageCompare BASELINE.png IMAGE.png [TOLERANCE]
// Passes when at most TOLERANCE (default 0.005) of the pixels differ by more than 24 (of 255) in
// some channel, and the sizes agree. On failure it says how much differs and where the image
// is, so that a deliberate change can be accepted by copying it over the baseline.
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace
{
bool Read(const char* path, vtkImageData* image)
{
  if (!std::ifstream(path).good())
  {
    std::fprintf(stderr, "cannot read '%s'\n", path);
    return false;
  }
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path);
  reader->Update();
  image->DeepCopy(reader->GetOutput());
  return image->GetNumberOfPoints() > 0;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: %s BASELINE.png IMAGE.png [TOLERANCE]\n", argv[0]);
    return 2;
  }
  const double tolerance = argc > 3 ? std::atof(argv[3]) : 0.005;
  vtkNew<vtkImageData> baseline, image;
  if (!Read(argv[1], baseline) || !Read(argv[2], image))
  {
    std::fprintf(stderr, "to accept a new image: cp %s %s\n", argv[2], argv[1]);
    return 1;
  }
  int a[3], b[3];
  baseline->GetDimensions(a);
  image->GetDimensions(b);
  const int channels = baseline->GetNumberOfScalarComponents();
  if (a[0] != b[0] || a[1] != b[1] || channels != image->GetNumberOfScalarComponents())
  {
    std::fprintf(stderr, "size %dx%dx%d differs from the baseline's %dx%dx%d\n", b[0], b[1],
      image->GetNumberOfScalarComponents(), a[0], a[1], channels);
    return 1;
  }
  long long differing = 0;
  const long long pixels = static_cast<long long>(a[0]) * a[1];
  for (int y = 0; y < a[1]; ++y)
  {
    for (int x = 0; x < a[0]; ++x)
    {
      for (int c = 0; c < channels; ++c)
      {
        const double p = baseline->GetScalarComponentAsDouble(x, y, 0, c);
        const double q = image->GetScalarComponentAsDouble(x, y, 0, c);
        if (std::abs(p - q) > 24.0)
        {
          ++differing;
          break;
        }
      }
    }
  }
  const double fraction = static_cast<double>(differing) / static_cast<double>(pixels);
  std::printf("%lld of %lld pixels differ (%.4f%%; tolerance %.4f%%)\n", differing, pixels,
    100.0 * fraction, 100.0 * tolerance);
  if (fraction > tolerance)
  {
    std::fprintf(stderr, "the image differs from the baseline; to accept it: cp %s %s\n", argv[2],
      argv[1]);
    return 1;
  }
  return 0;
}
