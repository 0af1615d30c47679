// SPDX-License-Identifier: GPL-3.0-or-later
// The image regression check shared by selfsimImageCompare and the rendering tests.
#ifndef selfsimImageCheck_h
#define selfsimImageCheck_h

#include <string>

namespace selfsim
{
namespace test
{
/**
 * True when at most tolerance of the pixels of image differ from baseline's by more than 24 (of
 * 255) in some channel and the sizes agree; report says how much differs and, on failure, the
 * `cp` that accepts the new image.
 */
bool CompareImages(const std::string& baseline, const std::string& image, double tolerance,
  std::string& report);
} // namespace test
} // namespace selfsim

#endif
