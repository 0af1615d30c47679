// SPDX-License-Identifier: GPL-3.0-or-later
// vtkSemanticClassifier::Read on any bytes: a classifier, or 0 and not ready.
#include "selfsimFuzz.h"

#include "vtkSemanticClassifier.h"

#include <vtkNew.h>

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  selfsim::fuzz::Quiet();
  selfsim::fuzz::InputFile file(data, size, ".json");
  vtkNew<vtkSemanticClassifier> classifier;
  const int read = classifier->Read(file.Path());
  if (read != (classifier->IsReady() ? 1 : 0))
  {
    std::abort(); // a failed read must leave no classifier behind, a good one a ready one
  }
  return 0;
}
