// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimFiles.h
 * @brief Small file helpers shared by the modules that save models and transforms.
 */
#ifndef selfsimFiles_h
#define selfsimFiles_h

#include "SelfSimCoreModule.h"

#include <string>

namespace selfsim
{

/// Writes text to path atomically: a temporary file next to it (TemporaryPath), then a
/// rename over it, so a reader never sees half a file. Throws selfsim::Error with a message for
/// the user when the file cannot be written.
SELFSIMCORE_EXPORT void WriteTextAtomically(const std::string& path, const std::string& text);

/// The temporary file an atomic write of path goes through: PATH.tmp.<host>.<pid>.<n>, in path's
/// folder so that the rename stays on one file system, unique across machines, processes and
/// calls.
SELFSIMCORE_EXPORT std::string TemporaryPath(const std::string& path);

/// Renames a finished temporary file over path (atomic on POSIX). Throws selfsim::Error, after
/// removing the temporary file, when it cannot.
SELFSIMCORE_EXPORT void ReplaceWithTemporary(const std::string& temporary, const std::string& path);

/// True if text is well-formed UTF-8 (no stray continuation bytes, overlong forms, surrogates or
/// code points beyond U+10FFFF). Names read from text files are checked with it before they reach
/// JSON or XML files, which must hold UTF-8.
SELFSIMCORE_EXPORT bool IsValidUtf8(const std::string& text);

} // namespace selfsim

#endif
