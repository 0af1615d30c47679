// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimFreeSurfer.h"

#include "selfsimFiles.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <unordered_map>

namespace selfsim
{

namespace
{
// Whether a file holds at least bytes bytes: counts read from a corrupt header must not allocate
// more than the file could fill (a surface announcing 2^31 vertices asked for 51 GB; found by
// FuzzFreeSurfer).
bool FileHolds(const std::string& path, double bytes)
{
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  return error || static_cast<double>(size) >= bytes;
}
} // namespace
namespace
{
const unsigned char TriangleMagic[3] = { 0xFF, 0xFF, 0xFE };
const unsigned char MorphometryMagic[3] = { 0xFF, 0xFF, 0xFF };

// Big-endian int32 and float32, independent of the host's byte order.
bool ReadInt(std::istream& in, std::int32_t& value)
{
  unsigned char b[4];
  if (!in.read(reinterpret_cast<char*>(b), 4))
  {
    return false;
  }
  const std::uint32_t u = (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) |
    (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]);
  std::memcpy(&value, &u, 4);
  return true;
}

bool ReadFloat(std::istream& in, float& value)
{
  std::int32_t bits;
  if (!ReadInt(in, bits))
  {
    return false;
  }
  std::memcpy(&value, &bits, 4);
  return true;
}

void WriteInt(std::ostream& out, std::int32_t value)
{
  std::uint32_t u;
  std::memcpy(&u, &value, 4);
  const unsigned char b[4] = { static_cast<unsigned char>(u >> 24),
    static_cast<unsigned char>(u >> 16), static_cast<unsigned char>(u >> 8),
    static_cast<unsigned char>(u) };
  out.write(reinterpret_cast<const char*>(b), 4);
}

void WriteFloat(std::ostream& out, float value)
{
  std::int32_t bits;
  std::memcpy(&bits, &value, 4);
  WriteInt(out, bits);
}

bool ReadMagic(std::istream& in, unsigned char magic[3])
{
  return static_cast<bool>(in.read(reinterpret_cast<char*>(magic), 3));
}

bool Is(const unsigned char magic[3], const unsigned char expected[3])
{
  return std::memcmp(magic, expected, 3) == 0;
}

// The whole file at once, through a temporary file and a rename: never half a file.
std::string WriteAtomically(const std::string& bytes, const std::string& path)
{
  try
  {
    WriteTextAtomically(path, bytes);
  }
  catch (const std::exception& error)
  {
    return error.what();
  }
  return {};
}

std::string Trim(const std::string& text)
{
  const size_t begin = text.find_first_not_of(" \t\r");
  const size_t end = text.find_last_not_of(" \t\r");
  return begin == std::string::npos ? std::string() : text.substr(begin, end - begin + 1);
}

// The footer after the faces: the tag 2, 0, 20 (or the old single 20), then key = value lines.
std::string ReadFooter(std::istream& in, FreeSurferVolumeInfo& info)
{
  std::int32_t tag = 0;
  if (!ReadInt(in, tag))
  {
    return {}; // no footer
  }
  if (tag == 2)
  {
    std::int32_t zero = 0, twenty = 0;
    if (!ReadInt(in, zero) || !ReadInt(in, twenty) || zero != 0 || twenty != 20)
    {
      return "the volume-geometry footer does not start with the tag 2 0 20";
    }
  }
  else if (tag != 20)
  {
    return "unexpected data after the faces (not a volume-geometry footer)";
  }
  info.Present = true;
  std::string line;
  while (std::getline(in, line))
  {
    const size_t equals = line.find('=');
    if (Trim(line).empty())
    {
      continue;
    }
    if (equals == std::string::npos)
    {
      return "a volume-geometry line without '=': " + line;
    }
    info.Lines.push_back(line);
    const std::string key = Trim(line.substr(0, equals));
    std::istringstream value(line.substr(equals + 1));
    if (key == "valid")
    {
      int valid = 0;
      value >> valid;
      info.Valid = valid == 1;
    }
    else if (key == "cras" || key == "c_ras")
    {
      if (!(value >> info.CenterRAS[0] >> info.CenterRAS[1] >> info.CenterRAS[2]))
      {
        return "the footer's c_ras is not three numbers";
      }
    }
  }
  return {};
}
} // namespace

bool IsFreeSurferSurface(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[3];
  return in && ReadMagic(in, magic) && Is(magic, TriangleMagic);
}

std::string ReadFreeSurferSurface(const std::string& path, FreeSurferSurface& surface)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot open " + path;
  }
  unsigned char magic[3];
  if (!ReadMagic(in, magic))
  {
    return path + " is too short to be a FreeSurfer surface";
  }
  if (!Is(magic, TriangleMagic))
  {
    return path + " is not a FreeSurfer triangle surface (its magic is not 0xFFFFFE" +
      (Is(magic, MorphometryMagic) ? std::string("; 0xFFFFFF is a quad surface or a morphometry "
                                                 "file, not read as a surface)")
                                   : std::string(")"));
  }
  FreeSurferSurface read;
  std::string line;
  if (!std::getline(in, line))
  {
    return path + " ends in its 'created by' line";
  }
  read.CreatedBy = line;
  // The line ends with two newlines; the second is an empty line.
  if (in.peek() == '\n')
  {
    in.get();
  }
  std::int32_t vertices = 0, faces = 0;
  if (!ReadInt(in, vertices) || !ReadInt(in, faces))
  {
    return path + " ends before its vertex and face counts";
  }
  if (vertices < 0 || faces < 0)
  {
    return path + " has negative vertex or face counts";
  }
  if (!FileHolds(path, 12.0 * vertices + 12.0 * faces))
  {
    return path + " announces " + std::to_string(vertices) + " vertices and " +
      std::to_string(faces) + " faces, more than the file holds (truncated or corrupt)";
  }
  read.Vertices.resize(vertices, 3);
  for (std::int32_t v = 0; v < vertices; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (!ReadFloat(in, read.Vertices(v, c)))
      {
        return path + " is truncated: it ends in vertex " + std::to_string(v) + " of " +
          std::to_string(vertices);
      }
    }
  }
  read.Faces.resize(faces, 3);
  for (std::int32_t f = 0; f < faces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      std::int32_t index = 0;
      if (!ReadInt(in, index))
      {
        return path + " is truncated: it ends in face " + std::to_string(f) + " of " +
          std::to_string(faces);
      }
      if (index < 0 || index >= vertices)
      {
        return path + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(index) +
          ", outside 0.." + std::to_string(vertices - 1);
      }
      read.Faces(f, c) = index;
    }
  }
  const std::string footer = ReadFooter(in, read.VolumeInfo);
  if (!footer.empty())
  {
    return path + ": " + footer;
  }
  surface = std::move(read);
  return {};
}

std::string WriteFreeSurferSurface(const FreeSurferSurface& surface, const std::string& path)
{
  std::ostringstream out;
  out.write(reinterpret_cast<const char*>(TriangleMagic), 3);
  out << (surface.CreatedBy.empty() ? std::string("created by SelfSim") : surface.CreatedBy)
      << "\n\n";
  WriteInt(out, static_cast<std::int32_t>(surface.Vertices.rows()));
  WriteInt(out, static_cast<std::int32_t>(surface.Faces.rows()));
  for (Eigen::Index v = 0; v < surface.Vertices.rows(); ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      WriteFloat(out, surface.Vertices(v, c));
    }
  }
  for (Eigen::Index f = 0; f < surface.Faces.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      WriteInt(out, surface.Faces(f, c));
    }
  }
  if (surface.VolumeInfo.Present)
  {
    WriteInt(out, 2);
    WriteInt(out, 0);
    WriteInt(out, 20);
    for (const std::string& line : surface.VolumeInfo.Lines)
    {
      out << line << "\n";
    }
  }
  return WriteAtomically(out.str(), path);
}

std::string ReadFreeSurferMorphometry(const std::string& path, std::vector<float>& values)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot open " + path;
  }
  unsigned char magic[3];
  if (!ReadMagic(in, magic))
  {
    return path + " is too short to be a FreeSurfer morphometry file";
  }
  if (!Is(magic, MorphometryMagic))
  {
    return path +
      " is not a FreeSurfer morphometry file (its magic is not 0xFFFFFF; the old "
      "format with 3-byte counts is not read)";
  }
  std::int32_t vertices = 0, faces = 0, perVertex = 0;
  if (!ReadInt(in, vertices) || !ReadInt(in, faces) || !ReadInt(in, perVertex))
  {
    return path + " ends in its header";
  }
  if (vertices < 0)
  {
    return path + " has a negative vertex count";
  }
  if (!FileHolds(path, 4.0 * vertices))
  {
    return path + " announces " + std::to_string(vertices) +
      " values, more than the file holds (truncated or corrupt)";
  }
  if (perVertex != 1)
  {
    return path + " has " + std::to_string(perVertex) +
      " values per vertex; morphometry files have 1";
  }
  std::vector<float> read(static_cast<size_t>(vertices));
  for (std::int32_t v = 0; v < vertices; ++v)
  {
    if (!ReadFloat(in, read[static_cast<size_t>(v)]))
    {
      return path + " is truncated: it ends in value " + std::to_string(v) + " of " +
        std::to_string(vertices);
    }
  }
  values = std::move(read);
  return {};
}

std::string WriteFreeSurferMorphometry(
  const std::vector<float>& values, int faces, const std::string& path)
{
  std::ostringstream out;
  out.write(reinterpret_cast<const char*>(MorphometryMagic), 3);
  WriteInt(out, static_cast<std::int32_t>(values.size()));
  WriteInt(out, faces);
  WriteInt(out, 1);
  for (float value : values)
  {
    WriteFloat(out, value);
  }
  return WriteAtomically(out.str(), path);
}
namespace
{
// A length-prefixed string of an annotation's table (the length counts a trailing NUL).
bool ReadString(std::istream& in, std::string& text)
{
  std::int32_t length = 0;
  if (!ReadInt(in, length) || length < 0 || length > (1 << 20))
  {
    return false;
  }
  text.assign(static_cast<size_t>(length), '\0');
  if (length > 0 && !in.read(&text[0], length))
  {
    return false;
  }
  const size_t end = text.find('\0');
  if (end != std::string::npos)
  {
    text.resize(end);
  }
  return true;
}
} // namespace

std::string ReadFreeSurferAnnotation(const std::string& path, FreeSurferAnnotation& annotation)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot open " + path;
  }
  std::int32_t vertices = 0;
  if (!ReadInt(in, vertices) || vertices < 0)
  {
    return path + " does not start with a vertex count";
  }
  if (!FileHolds(path, 8.0 * vertices))
  {
    return path + " announces " + std::to_string(vertices) +
      " labeled vertices, more than the file holds (truncated or corrupt)";
  }
  std::vector<std::int32_t> packed(static_cast<size_t>(vertices), 0);
  for (std::int32_t k = 0; k < vertices; ++k)
  {
    std::int32_t vertex = 0, value = 0;
    if (!ReadInt(in, vertex) || !ReadInt(in, value))
    {
      return path + " is truncated in its vertex labels (" + std::to_string(k) + " of " +
        std::to_string(vertices) + ")";
    }
    if (vertex < 0 || vertex >= vertices)
    {
      return path + ": a label for vertex " + std::to_string(vertex) + ", outside 0.." +
        std::to_string(vertices - 1);
    }
    packed[static_cast<size_t>(vertex)] = value;
  }
  std::int32_t hasTable = 0, version = 0;
  if (!ReadInt(in, hasTable) || hasTable != 1)
  {
    return path + " has no colour table";
  }
  if (!ReadInt(in, version))
  {
    return path + " is truncated in its colour table header";
  }
  // Version 2 starts with −2; the old format with its (positive) entry count, and its rows are
  // the entries in order.
  const bool old = version >= 0;
  if (!old && version != -2)
  {
    return path + " has a colour table of version " +
      std::to_string(-static_cast<long long>(version)) + " (versions 1 and 2 are read)";
  }
  std::int32_t rows = old ? version : 0, entries = old ? version : 0;
  std::string original;
  if (old ? !ReadString(in, original)
          : (!ReadInt(in, rows) || rows < 0 || !ReadString(in, original) || !ReadInt(in, entries) ||
              entries < 0))
  {
    return path + " is truncated in its colour table header";
  }
  if (rows > (1 << 20) || entries > (1 << 20))
  {
    return path + " has a colour table of more than 2^20 rows (a damaged file?)";
  }
  FreeSurferAnnotation read;
  read.Names.assign(static_cast<size_t>(rows), std::string());
  read.Colours.assign(static_cast<size_t>(rows), { { 0, 0, 0, 0 } });
  std::vector<std::int32_t> rowColour(static_cast<size_t>(rows), -1);
  for (std::int32_t e = 0; e < entries; ++e)
  {
    std::int32_t row = e, r = 0, g = 0, b = 0, t = 0;
    std::string name;
    if ((!old && !ReadInt(in, row)) || !ReadString(in, name) || !ReadInt(in, r) ||
      !ReadInt(in, g) || !ReadInt(in, b) || !ReadInt(in, t))
    {
      return path + " is truncated in its colour table (entry " + std::to_string(e) + ")";
    }
    if (row < 0 || row >= rows)
    {
      return path + ": colour table entry " + std::to_string(row) + " is outside its " +
        std::to_string(rows) + " rows";
    }
    auto channel = [](std::int32_t v) { return static_cast<unsigned char>(v & 0xFF); };
    read.Names[static_cast<size_t>(row)] = name;
    read.Colours[static_cast<size_t>(row)] = { { channel(r), channel(g), channel(b),
      static_cast<unsigned char>(255 - (t & 0xFF)) } };
    // The colour code of the channels as stored (a corrupt file's r, g, b would overflow the
    // sum; found by FuzzFreeSurfer).
    rowColour[static_cast<size_t>(row)] = channel(r) + 256 * channel(g) + 65536 * channel(b);
  }
  // Colour → row, the first row of a colour winning (as a scan of the table would find it).
  std::unordered_map<std::int32_t, int> rowOf;
  for (std::int32_t row = 0; row < rows; ++row)
  {
    if (rowColour[static_cast<size_t>(row)] >= 0)
    {
      rowOf.emplace(rowColour[static_cast<size_t>(row)], row);
    }
  }
  read.Labels.assign(static_cast<size_t>(vertices), -1);
  for (std::int32_t v = 0; v < vertices; ++v)
  {
    const auto found = rowOf.find(packed[static_cast<size_t>(v)]);
    if (found != rowOf.end())
    {
      read.Labels[static_cast<size_t>(v)] = found->second;
    }
  }
  annotation = std::move(read);
  return {};
}

namespace
{
void WriteString(std::ostream& out, const std::string& text)
{
  WriteInt(out, static_cast<std::int32_t>(text.size() + 1));
  out.write(text.c_str(), static_cast<std::streamsize>(text.size() + 1));
}
} // namespace

std::string WriteFreeSurferAnnotation(
  const FreeSurferAnnotation& annotation, const std::string& path)
{
  const size_t rows = annotation.Names.size();
  if (annotation.Colours.size() != rows)
  {
    return "the annotation has " + std::to_string(rows) + " names and " +
      std::to_string(annotation.Colours.size()) + " colours";
  }
  std::vector<std::int32_t> packed(rows);
  std::unordered_map<std::int32_t, size_t> rowOf;
  for (size_t row = 0; row < rows; ++row)
  {
    const auto& c = annotation.Colours[row];
    packed[row] = c[0] + 256 * c[1] + 65536 * c[2];
    if (!rowOf.emplace(packed[row], row).second)
    {
      return "rows " + std::to_string(rowOf[packed[row]]) + " and " + std::to_string(row) +
        " of the table have the same colour (FreeSurfer tells structures apart by colour)";
    }
  }
  std::ostringstream out;
  WriteInt(out, static_cast<std::int32_t>(annotation.Labels.size()));
  for (size_t v = 0; v < annotation.Labels.size(); ++v)
  {
    const int label = annotation.Labels[v];
    if (label < -1 || label >= static_cast<int>(rows))
    {
      return "vertex " + std::to_string(v) + " has the label " + std::to_string(label) +
        ", outside the table's rows 0.." + std::to_string(static_cast<int>(rows) - 1) +
        " (and -1 for none)";
    }
    WriteInt(out, static_cast<std::int32_t>(v));
    // Unlabeled vertices get the colour 0, as FreeSurfer and nibabel write them.
    WriteInt(out, label < 0 ? 0 : packed[static_cast<size_t>(label)]);
  }
  WriteInt(out, 1);  // a colour table follows
  WriteInt(out, -2); // version 2
  WriteInt(out, static_cast<std::int32_t>(rows));
  WriteString(out, "SelfSim");
  WriteInt(out, static_cast<std::int32_t>(rows));
  for (size_t row = 0; row < rows; ++row)
  {
    const auto& c = annotation.Colours[row];
    WriteInt(out, static_cast<std::int32_t>(row));
    WriteString(out, annotation.Names[row]);
    WriteInt(out, c[0]);
    WriteInt(out, c[1]);
    WriteInt(out, c[2]);
    WriteInt(out, 255 - c[3]);
  }
  return WriteAtomically(out.str(), path);
}
} // namespace selfsim
