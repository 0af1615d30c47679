// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimFiles.h"

#include "selfsimError.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace selfsim
{

std::string TemporaryPath(const std::string& path)
{
  // Unique across machines sharing a folder (shards in containers may share a pid) and across
  // threads of one process.
  static std::atomic<unsigned> counter{ 0 };
  char host[256] = "host";
  if (::gethostname(host, sizeof(host) - 1) != 0)
  {
    std::strcpy(host, "host");
  }
  host[sizeof(host) - 1] = '\0';
  return path + ".tmp." + host + "." + std::to_string(::getpid()) + "." + std::to_string(counter++);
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
