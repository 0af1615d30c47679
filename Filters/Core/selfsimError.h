// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimError.h
 * @brief The one error type of SelfSim's kernels.
 *
 * A kernel that cannot do what it was asked (bad arguments, unreachable faces, a solver that
 * fails) throws selfsim::Error with a message a user can act on; the vtk filter catching it
 * reports the message with vtkErrorMacro, sets its error code and returns 0. Kernels that can
 * only fail on invalid input check it first and say why through the same type.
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
