// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimFiles.h"

#include "selfsimError.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>

namespace selfsim
{

std::string TemporaryPath(const std::string& path)
{
  return path + ".tmp." + std::to_string(::getpid());
}

void ReplaceWithTemporary(const std::string& temporary, const std::string& path)
{
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    throw Error("cannot replace '" + path + "'");
  }
}

void WriteTextAtomically(const std::string& path, const std::string& text)
{
  const std::string temporary = TemporaryPath(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
    {
      throw Error("cannot write '" + temporary + "' (check the directory exists and is writable)");
    }
    out << text;
    out.flush();
    if (!out)
    {
      std::remove(temporary.c_str());
      throw Error("writing '" + temporary + "' failed (disk full?)");
    }
  }
  ReplaceWithTemporary(temporary, path);
}

} // namespace selfsim
