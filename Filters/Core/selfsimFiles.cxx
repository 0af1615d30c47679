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

bool IsValidUtf8(const std::string& text)
{
  size_t i = 0;
  const size_t n = text.size();
  while (i < n)
  {
    const auto lead = static_cast<unsigned char>(text[i]);
    int length = 0;
    unsigned int code = 0;
    if (lead < 0x80)
    {
      ++i;
      continue;
    }
    if (lead >= 0xC2 && lead <= 0xDF)
    {
      length = 2;
      code = lead & 0x1Fu;
    }
    else if (lead >= 0xE0 && lead <= 0xEF)
    {
      length = 3;
      code = lead & 0x0Fu;
    }
    else if (lead >= 0xF0 && lead <= 0xF4)
    {
      length = 4;
      code = lead & 0x07u;
    }
    else
    {
      return false; // a continuation byte, an overlong two-byte lead, or beyond U+10FFFF
    }
    if (i + static_cast<size_t>(length) > n)
    {
      return false;
    }
    for (int k = 1; k < length; ++k)
    {
      const auto next = static_cast<unsigned char>(text[i + static_cast<size_t>(k)]);
      if ((next & 0xC0u) != 0x80u)
      {
        return false;
      }
      code = (code << 6) | (next & 0x3Fu);
    }
    if ((length == 3 && (code < 0x800 || (code >= 0xD800 && code <= 0xDFFF))) ||
      (length == 4 && (code < 0x10000 || code > 0x10FFFF)))
    {
      return false;
    }
    i += static_cast<size_t>(length);
  }
  return true;
}

} // namespace selfsim
