// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimFanArrays.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>

#include <cmath>

namespace selfsim
{
bool ReadFanOptions(vtkFieldData* field, FanOptions& options)
{
  if (!field)
  {
    return false;
  }
  vtkDataArray* spokes = field->GetArray("FanSpokes");
  vtkDataArray* samples = field->GetArray("FanSamplesPerSpoke");
  vtkDataArray* extent = field->GetArray("FanExtent");
  for (vtkDataArray* array : { spokes, samples, extent })
  {
    if (!array || array->GetNumberOfTuples() < 1 || array->GetNumberOfComponents() < 1)
    {
      return false;
    }
  }
  const double S = spokes->GetComponent(0, 0), R = samples->GetComponent(0, 0);
  const double r = extent->GetComponent(0, 0);
  // The ranges vtkGeodesicFans allows.
  if (!(S >= 3 && S <= 64 && R >= 1 && R <= 64 && S == std::floor(S) && R == std::floor(R) &&
        r > 0.0 && std::isfinite(r)))
  {
    return false;
  }
  options.Spokes = static_cast<int>(S);
  options.Samples = static_cast<int>(R);
  options.Extent = r;
  return true;
}
} // namespace selfsim
