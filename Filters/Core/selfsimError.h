// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimError.h
 * @brief The one error type of SelfSim's kernels.
 *
 * One rule for kernels: a kernel that cannot do what it was asked (bad arguments, a file it
 * cannot read or write, unreachable faces, a solver that fails) throws selfsim::Error with a
 * message a user can act on; the vtk filter catching it reports the message with vtkErrorMacro,
 * sets its error code and returns 0. Two other answers are not errors and keep their own form:
 * a function whose job is to check or parse something returns the reason it is not valid (empty
 * when it is: CurveSurface::Check, ParseRingDescriptor, CheckSurfacePoint), and a kernel that a
 * progress callback may stop returns false when it was stopped (ComputeRingDescriptors).
 */
#ifndef selfsimError_h
#define selfsimError_h

#include "SelfSimCoreModule.h"

#include <stdexcept>
#include <string>

namespace selfsim
{
class SELFSIMCORE_EXPORT Error : public std::runtime_error
{
public:
  explicit Error(const std::string& message)
    : std::runtime_error(message)
  {
  }
};
} // namespace selfsim

#endif
