// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimFiles.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>

namespace selfsim
{

std::string WriteTextAtomically(const std::string& path, const std::string& text)
{
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
    {
      return "cannot write '" + temporary + "' (check the directory exists and is writable)";
    }
    out << text;
    out.flush();
    if (!out)
    {
      std::remove(temporary.c_str());
      return "writing '" + temporary + "' failed (disk full?)";
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    return "cannot replace '" + path + "'";
  }
  return {};
}

} // namespace selfsim
