// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimFanArrays.h
 * @brief The VTK side of a fan set's parameters: the field arrays `FanSpokes`,
 * `FanSamplesPerSpoke` and `FanExtent` that vtkGeodesicFans writes and the filters after it read
 * (so that a fan is traced again exactly as it was computed).
 */
#ifndef selfsimFanArrays_h
#define selfsimFanArrays_h

#include "SelfSimFansModule.h"
#include "selfsimGeodesicFans.h"

class vtkFieldData;

namespace selfsim
{
/// The spokes, samples and extent (mesh units) of the fans whose field data this is; false
/// (options unchanged) when one of the three arrays is missing, empty, out of range or (the
/// counts) not an integer.
SELFSIMFANS_EXPORT bool ReadFanOptions(vtkFieldData* field, FanOptions& options);
} // namespace selfsim

#endif
