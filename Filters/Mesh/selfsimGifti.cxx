// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimGifti.h"

#include "selfsimFiles.h"

#include <expat.h>
#include <nifti1_io.h>
#include <zlib.h>
// Debian's gifticlib header declares its C functions without extern "C".
extern "C"
{
#include <gifti_io.h>
}

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

namespace selfsim
{
namespace
{
// gifticlib keeps its state (verbosity, the parser's buffers) in globals: one call at a time.
std::mutex GiftiLibraryMutex;

struct ImageDeleter
{
  void operator()(gifti_image* image) const { gifti_free_image(image); }
};
using ImagePointer = std::unique_ptr<gifti_image, ImageDeleter>;

bool EndsWith(const std::string& text, const std::string& suffix)
{
  if (text.size() < suffix.size())
  {
    return false;
  }
  return std::equal(suffix.rbegin(), suffix.rend(), text.rbegin(),
    [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

std::string Folder(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string BaseName(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool FileExists(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return static_cast<bool>(in);
}

// A temporary file that is removed when it goes out of scope.
class TemporaryFile
{
public:
  TemporaryFile() = default;
  ~TemporaryFile()
  {
    if (!this->Path.empty())
    {
      std::remove(this->Path.c_str());
    }
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  std::string Path;
};

// A new temporary file in $TMPDIR (or /tmp), open for writing; nullptr when it cannot be made.
FILE* CreateTemporary(TemporaryFile& file)
{
  const char* folder = std::getenv("TMPDIR");
  std::string pattern = std::string(folder && *folder ? folder : "/tmp") + "/selfsim-gii-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int descriptor = ::mkstemp(name.data());
  if (descriptor < 0)
  {
    return nullptr;
  }
  file.Path = name.data();
  FILE* stream = ::fdopen(descriptor, "wb");
  if (!stream)
  {
    ::close(descriptor);
  }
  return stream;
}

// Inflates a gzip file into a new temporary file; "" or what is wrong.
std::string Inflate(const std::string& path, TemporaryFile& inflated)
{
  FILE* out = CreateTemporary(inflated);
  if (!out && inflated.Path.empty())
  {
    return "cannot create a temporary file to inflate " + path;
  }
  gzFile in = gzopen(path.c_str(), "rb");
  if (!in || !out)
  {
    if (out)
    {
      std::fclose(out);
    }
    if (in)
    {
      gzclose(in);
    }
    return "cannot open " + path;
  }
  std::vector<char> buffer(1 << 16);
  std::string problem;
  for (;;)
  {
    const int read = gzread(in, buffer.data(), static_cast<unsigned>(buffer.size()));
    if (read < 0)
    {
      problem = path + " is not a valid gzip file (or is truncated)";
      break;
    }
    if (read == 0)
    {
      break;
    }
    if (std::fwrite(buffer.data(), 1, static_cast<size_t>(read), out) != static_cast<size_t>(read))
    {
      problem = "cannot write the inflated copy of " + path + " (disk full?)";
      break;
    }
  }
  // gzread returns 0 without an error at a truncated end: gzclose_r reports it.
  const int closed = gzclose(in);
  if (problem.empty() && closed != Z_OK)
  {
    problem = path + " is not a valid gzip file (or is truncated)";
  }
  if (std::fclose(out) != 0 && problem.empty())
  {
    problem = "cannot write the inflated copy of " + path;
  }
  return problem;
}

// Writes text into a new temporary file; "" or what is wrong.
std::string WriteTemporary(const std::string& text, TemporaryFile& file)
{
  FILE* out = CreateTemporary(file);
  const bool written = out && std::fwrite(text.data(), 1, text.size(), out) == text.size();
  if (out)
  {
    std::fclose(out);
  }
  return written ? "" : "cannot write a temporary file (disk full?)";
}

std::string Deflate(const std::string& from, const std::string& to)
{
  std::ifstream in(from, std::ios::binary);
  gzFile out = gzopen(to.c_str(), "wb6");
  if (!in || !out)
  {
    if (out)
    {
      gzclose(out);
    }
    return "cannot write " + to + " (check the folder exists and is writable)";
  }
  std::vector<char> buffer(1 << 16);
  while (in)
  {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize count = in.gcount();
    if (count > 0 && gzwrite(out, buffer.data(), static_cast<unsigned>(count)) != count)
    {
      gzclose(out);
      return "writing " + to + " failed (disk full?)";
    }
  }
  if (gzclose(out) != Z_OK)
  {
    return "writing " + to + " failed (disk full?)";
  }
  return "";
}

std::vector<std::pair<std::string, std::string>> ToPairs(const nvpairs& pairs)
{
  std::vector<std::pair<std::string, std::string>> result;
  for (int i = 0; i < pairs.length; ++i)
  {
    result.emplace_back(pairs.name[i] ? pairs.name[i] : "", pairs.value[i] ? pairs.value[i] : "");
  }
  return result;
}

// Copies the stored values (float32, int32 or uint8) into array.Values, row-major.
std::string CopyValues(const giiDataArray& da, GiftiDataArray& array)
{
  const long long n = da.nvals;
  array.Values.resize(static_cast<size_t>(n));
  switch (da.datatype)
  {
    case NIFTI_TYPE_FLOAT32:
      array.Type = GiftiType::Float32;
      for (long long i = 0; i < n; ++i)
      {
        array.Values[static_cast<size_t>(i)] = static_cast<const float*>(da.data)[i];
      }
      break;
    case NIFTI_TYPE_INT32:
      array.Type = GiftiType::Int32;
      for (long long i = 0; i < n; ++i)
      {
        array.Values[static_cast<size_t>(i)] = static_cast<const std::int32_t*>(da.data)[i];
      }
      break;
    case NIFTI_TYPE_UINT8:
      array.Type = GiftiType::UInt8;
      for (long long i = 0; i < n; ++i)
      {
        array.Values[static_cast<size_t>(i)] = static_cast<const std::uint8_t*>(da.data)[i];
      }
      break;
    default:
      return std::string("a data array of type ") + gifti_datatype2str(da.datatype) +
        " (GIfTI allows NIFTI_TYPE_FLOAT32, NIFTI_TYPE_INT32 and NIFTI_TYPE_UINT8)";
  }
  if (da.ind_ord == GIFTI_IND_ORD_COL_MAJOR && array.Columns > 1)
  {
    std::vector<double> rowMajor(array.Values.size());
    for (long long r = 0; r < array.Rows; ++r)
    {
      for (int c = 0; c < array.Columns; ++c)
      {
        rowMajor[static_cast<size_t>(r * array.Columns + c)] =
          array.Values[static_cast<size_t>(c * array.Rows + r)];
      }
    }
    array.Values.swap(rowMajor);
  }
  return "";
}

// gifticlib 1.0.9 misreads large ASCII arrays after an earlier parse in the same process (values
// dropped where its buffers end; measured on fsaverage5 written by nibabel). The values of an
// ASCII array are therefore taken from the index-th <Data> element of the XML here; gifticlib
// has checked the structure.
std::string ParseAsciiData(const std::string& xml, int index, int indexOrder, GiftiDataArray& array)
{
  size_t at = 0;
  for (int found = -1; found < index; ++found)
  {
    at = xml.find("<Data", at);
    while (at != std::string::npos && at + 5 < xml.size() && xml[at + 5] != '>' &&
      xml[at + 5] != '/' && !std::isspace(static_cast<unsigned char>(xml[at + 5])))
    {
      at = xml.find("<Data", at + 5); // <DataArray, <DataSpace
    }
    if (at == std::string::npos)
    {
      return "an ASCII array without its <Data> element";
    }
    at += 5;
  }
  const size_t open = xml.find('>', at);
  const bool empty = open != std::string::npos && open > 0 && xml[open - 1] == '/';
  const size_t close = empty ? open : xml.find("</Data>", open);
  if (open == std::string::npos || close == std::string::npos)
  {
    return "an ASCII array without its data";
  }
  std::vector<double> values;
  values.reserve(array.Values.size());
  const char* cursor = xml.c_str() + open + 1;
  const char* end = xml.c_str() + close;
  while (cursor < end)
  {
    while (cursor < end && std::isspace(static_cast<unsigned char>(*cursor)))
    {
      ++cursor;
    }
    if (cursor >= end)
    {
      break;
    }
    char* next = nullptr;
    const double value = std::strtod(cursor, &next);
    if (next == cursor || next > end)
    {
      return "ASCII data that is not a number";
    }
    values.push_back(
      array.Type == GiftiType::Float32 ? static_cast<double>(static_cast<float>(value)) : value);
    cursor = next;
  }
  if (values.size() != array.Values.size())
  {
    return "an ASCII array of " + std::to_string(values.size()) + " values for dimensions of " +
      std::to_string(array.Values.size());
  }
  if (indexOrder == GIFTI_IND_ORD_COL_MAJOR && array.Columns > 1)
  {
    for (long long r = 0; r < array.Rows; ++r)
    {
      for (int c = 0; c < array.Columns; ++c)
      {
        array.Values[static_cast<size_t>(r * array.Columns + c)] =
          values[static_cast<size_t>(c * array.Rows + r)];
      }
    }
  }
  else
  {
    array.Values.swap(values);
  }
  return "";
}

// What is wrong with a file gifticlib could not parse, as far as its first bytes tell.
// The element structure of a GIfTI file, checked before gifticlib parses it: gifticlib 1.0.9
// dereferences missing state when an element comes where the format has none (a <Value> as the
// root crashed it; found by FuzzGIfTI). Each element may only appear under the parents the GIfTI
// DTD gives it, Data at most once per DataArray, and no text may follow a CDATA section inside
// the same element (gifticlib crashes on `<Name><![CDATA[a]]>b</Name>`, even when b is a line
// break; found by FuzzGIfTI); "" or what is wrong.
struct StructureCheck
{
  std::vector<std::string> Open;
  std::vector<int> DataCount;
  bool AfterCdata = false;
  std::string Problem;
  XML_Parser Parser = nullptr;
  size_t TextSize = 0;
  double AnnouncedValues = 0.0; // the DataArrays' values so far, gzipped ones / 1032
};

// What is wrong with a DataArray's dimensions, "" if nothing: gifticlib allocates the array its
// Dim attributes announce before it reads a value, so a file of a few bytes announcing 42 x 4.7
// million values asked for gigabytes (found by FuzzGIfTI). Every Dim must be a plain count, as
// many as Dimensionality says (1 to 6), and all arrays together no more values than the file can
// hold: one a byte for ASCII and base64 (at least one byte of data each), 1032 a byte once
// gzipped (deflate's largest ratio). External files are not bounded here.
std::string CheckDataArrayDimensions(
  const XML_Char** attributes, size_t textSize, double& announcedValues)
{
  std::string dimensionality, encoding;
  std::vector<std::pair<int, std::string>> dims;
  for (int a = 0; attributes && attributes[a]; a += 2)
  {
    const std::string name = attributes[a];
    std::string value = attributes[a + 1] ? attributes[a + 1] : "";
    value.erase(value.find_last_not_of(" \t\r\n") + 1);
    value.erase(0, value.find_first_not_of(" \t\r\n"));
    if (name == "Dimensionality")
    {
      dimensionality = value;
    }
    else if (name == "Encoding")
    {
      encoding = value;
    }
    else if (name.size() == 4 && name.compare(0, 3, "Dim") == 0 && name[3] >= '0' && name[3] <= '5')
    {
      dims.emplace_back(name[3] - '0', value);
    }
  }
  const auto isCount = [](const std::string& text)
  {
    return !text.empty() && text.size() <= 12 &&
      text.find_first_not_of("0123456789") == std::string::npos;
  };
  if (dimensionality.size() != 1 || dimensionality[0] < '1' || dimensionality[0] > '6')
  {
    return "a <DataArray> with Dimensionality \"" + dimensionality + "\" (1 to 6)";
  }
  const int count = dimensionality[0] - '0';
  double values = 1.0;
  for (int d = 0; d < count; ++d)
  {
    const auto dim = std::find_if(dims.begin(), dims.end(),
      [d](const std::pair<int, std::string>& entry) { return entry.first == d; });
    if (dim == dims.end() || !isCount(dim->second))
    {
      return "a <DataArray> of Dimensionality " + dimensionality + " whose Dim" +
        std::to_string(d) + " is " +
        (dim == dims.end() ? std::string("missing") : "\"" + dim->second + "\"") + " (a count)";
    }
    values *= std::stod(dim->second);
  }
  // The bound holds for the file's arrays together: many arrays each announcing a file's worth
  // would add up to an allocation quadratic in the file's size.
  const double ratio = encoding == "GZipBase64Binary" ? 1032.0 : 1.0;
  if (encoding != "ExternalFileBinary")
  {
    announcedValues += values / ratio;
  }
  if (announcedValues > static_cast<double>(textSize) + 1.0)
  {
    char text[160];
    std::snprintf(text, sizeof(text),
      "<DataArray>s announcing %.3g values (up to here) in a file of %zu bytes", announcedValues,
      textSize);
    return text;
  }
  return "";
}

bool AllowedUnder(const std::string& parent, const std::string& child)
{
  static const std::vector<std::pair<std::string, std::vector<std::string>>> allowed = {
    { "", { "GIFTI" } }, { "GIFTI", { "MetaData", "LabelTable", "DataArray" } },
    { "MetaData", { "MD" } }, { "MD", { "Name", "Value" } }, { "LabelTable", { "Label" } },
    { "DataArray", { "MetaData", "CoordinateSystemTransformMatrix", "Data" } },
    { "CoordinateSystemTransformMatrix", { "DataSpace", "TransformedSpace", "MatrixData" } }
  };
  for (const auto& entry : allowed)
  {
    if (entry.first == parent)
    {
      return std::find(entry.second.begin(), entry.second.end(), child) != entry.second.end();
    }
  }
  return false; // Name, Value, Label, Data, DataSpace, TransformedSpace, MatrixData: text only
}

std::string CheckGiftiStructure(const std::string& text)
{
  StructureCheck check;
  std::unique_ptr<std::remove_pointer<XML_Parser>::type, decltype(&XML_ParserFree)> parser(
    XML_ParserCreate(nullptr), &XML_ParserFree);
  if (!parser)
  {
    return "cannot create an XML parser";
  }
  check.Parser = parser.get();
  check.TextSize = text.size();
  XML_SetUserData(parser.get(), &check);
  XML_SetElementHandler(
    parser.get(),
    [](void* data, const XML_Char* name, const XML_Char** attributes)
    {
      auto& state = *static_cast<StructureCheck*>(data);
      state.AfterCdata = false;
      const std::string parent = state.Open.empty() ? "" : state.Open.back();
      const std::string element = name;
      if (state.Problem.empty() && !AllowedUnder(parent, element))
      {
        state.Problem = "<" + element + "> " +
          (parent.empty() ? std::string("is not a GIfTI root (expected <GIFTI>)")
                          : "cannot appear inside <" + parent + ">") +
          " (line " + std::to_string(XML_GetCurrentLineNumber(state.Parser)) + ")";
        XML_StopParser(state.Parser, XML_FALSE);
        return;
      }
      if (element == "DataArray")
      {
        const std::string wrong =
          CheckDataArrayDimensions(attributes, state.TextSize, state.AnnouncedValues);
        if (!wrong.empty())
        {
          state.Problem =
            wrong + " (line " + std::to_string(XML_GetCurrentLineNumber(state.Parser)) + ")";
          XML_StopParser(state.Parser, XML_FALSE);
          return;
        }
        state.DataCount.push_back(0);
      }
      else if (element == "Data" && ++state.DataCount.back() > 1)
      {
        state.Problem = "a <DataArray> with two <Data> elements (line " +
          std::to_string(XML_GetCurrentLineNumber(state.Parser)) + ")";
        XML_StopParser(state.Parser, XML_FALSE);
        return;
      }
      state.Open.push_back(element);
    },
    [](void* data, const XML_Char* name)
    {
      auto& state = *static_cast<StructureCheck*>(data);
      state.AfterCdata = false;
      if (!state.Open.empty())
      {
        if (state.Open.back() == "DataArray" && !state.DataCount.empty())
        {
          state.DataCount.pop_back();
        }
        state.Open.pop_back();
      }
      (void)name;
    });
  XML_SetCdataSectionHandler(parser.get(), nullptr,
    [](void* data) { static_cast<StructureCheck*>(data)->AfterCdata = true; });
  XML_SetCharacterDataHandler(parser.get(),
    [](void* data, const XML_Char*, int)
    {
      auto& state = *static_cast<StructureCheck*>(data);
      if (state.AfterCdata && state.Problem.empty())
      {
        state.Problem = "text after a CDATA section inside <" +
          (state.Open.empty() ? std::string("?") : state.Open.back()) + "> (line " +
          std::to_string(XML_GetCurrentLineNumber(state.Parser)) + ")";
        XML_StopParser(state.Parser, XML_FALSE);
      }
    });
  const auto status = XML_Parse(parser.get(), text.data(), static_cast<int>(text.size()), 1);
  if (!check.Problem.empty())
  {
    return check.Problem;
  }
  if (status != XML_STATUS_OK)
  {
    return std::string("not well-formed XML: ") + XML_ErrorString(XML_GetErrorCode(parser.get())) +
      " (line " + std::to_string(XML_GetCurrentLineNumber(parser.get())) + ")";
  }
  return "";
}

std::string DescribeUnparsable(const std::string& path, const std::string& xml)
{
  std::ifstream in(xml, std::ios::binary);
  std::string head(4096, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  if (head.empty())
  {
    return path + " is empty";
  }
  if (head.find("<GIFTI") == std::string::npos)
  {
    return path + " is not a GIfTI file (no <GIFTI> element)";
  }
  return path +
    " is malformed GIfTI (truncated XML, an unknown encoding or data type, or data that does "
    "not decode; gifticlib's message above says which)";
}
} // namespace

std::string GiftiIntentName(int intent)
{
  if (!gifti_intent_is_valid(intent))
  {
    return "";
  }
  const char* name = gifti_intent_to_string(intent);
  return name ? name : "";
}

bool IsGiftiFileName(const std::string& path)
{
  return EndsWith(path, ".gii") || EndsWith(path, ".gii.gz");
}

std::string GiftiMetadataValue(
  const std::vector<std::pair<std::string, std::string>>& metadata, const std::string& key)
{
  for (const auto& entry : metadata)
  {
    if (entry.first == key)
    {
      return entry.second;
    }
  }
  return "";
}

std::string ReadGifti(const std::string& path, GiftiImage& image)
{
  image = GiftiImage();
  if (!FileExists(path))
  {
    return "no such file: " + path;
  }
  TemporaryFile inflated;
  std::string xml = path;
  if (EndsWith(path, ".gz"))
  {
    const std::string problem = Inflate(path, inflated);
    if (!problem.empty())
    {
      return problem;
    }
    xml = inflated.Path;
  }
  // External data files are named relative to the GIfTI file; gifticlib opens them relative to
  // the working directory. A copy with absolute names is what gifticlib parses.
  TemporaryFile absolute;
  std::vector<std::string> externalFiles;
  std::string text;
  {
    std::ifstream in(xml, std::ios::binary);
    text.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("ExternalFileBinary") != std::string::npos)
    {
      const std::string folder =
        std::filesystem::absolute(std::filesystem::path(path)).parent_path().string() + "/";
      const std::string attribute = "ExternalFileName=\"";
      for (size_t at = text.find(attribute); at != std::string::npos;
           at = text.find(attribute, at + 1))
      {
        const size_t begin = at + attribute.size();
        if (begin < text.size() && text[begin] != '"')
        {
          if (text[begin] != '/')
          {
            text.insert(begin, folder);
          }
          externalFiles.push_back(text.substr(begin, text.find('"', begin) - begin));
        }
      }
      const std::string problem = WriteTemporary(text, absolute);
      if (!problem.empty())
      {
        return problem;
      }
      xml = absolute.Path;
    }
  }
  if (const std::string problem = CheckGiftiStructure(text); !problem.empty())
  {
    return path + " is not a GIfTI file: " + problem;
  }
  std::lock_guard<std::mutex> lock(GiftiLibraryMutex);
  ImagePointer header(gifti_read_image(xml.c_str(), 1));
  if (!header)
  {
    for (const std::string& external : externalFiles)
    {
      if (!FileExists(external))
      {
        return path + ": the external data file " + external + " does not exist";
      }
    }
    if (!externalFiles.empty())
    {
      return path +
        ": an external data file is shorter than its arrays (truncated?) or the "
        "file is malformed";
    }
    return DescribeUnparsable(path, xml);
  }
  for (int a = 0; a < header->numDA; ++a)
  {
    const giiDataArray* da = header->darray[a];
    if (!da->data && da->nvals > 0)
    {
      return path + ": data array " + std::to_string(a) + " has no data";
    }
    if (da->num_dim < 1 || da->num_dim > 2)
    {
      return path + ": data array " + std::to_string(a) + " has " + std::to_string(da->num_dim) +
        " dimensions (SelfSim reads one or two: per vertex, or per vertex × components)";
    }
    GiftiDataArray array;
    array.Intent = da->intent;
    array.Rows = da->dims[0];
    array.Columns = da->num_dim == 2 ? da->dims[1] : 1;
    array.Encoding = static_cast<GiftiEncoding>(da->encoding);
    array.Metadata = ToPairs(da->meta);
    for (int s = 0; s < da->numCS; ++s)
    {
      const giiCoordSystem* system = da->coordsys[s];
      GiftiCoordinateSystem copy;
      copy.DataSpace = system->dataspace ? system->dataspace : "";
      copy.TransformedSpace = system->xformspace ? system->xformspace : "";
      for (int r = 0; r < 4; ++r)
      {
        for (int c = 0; c < 4; ++c)
        {
          copy.Transform[static_cast<size_t>(4 * r + c)] = system->xform[r][c];
        }
      }
      array.CoordinateSystems.push_back(copy);
    }
    std::string problem;
    if (da->encoding == GIFTI_ENCODING_EXTBIN)
    {
      // gifticlib leaves zeros where an external file is short: checked here.
      const std::string external = da->ext_fname ? da->ext_fname : "";
      std::error_code error;
      const auto size = std::filesystem::file_size(external, error);
      if (error || static_cast<long long>(size) < da->ext_offset + da->nvals * da->nbyper)
      {
        return path + ": the external data file " + external +
          (error ? " does not exist" : " is shorter than its arrays (truncated?)");
      }
    }
    problem = CopyValues(*da, array);
    if (problem.empty() && da->encoding == GIFTI_ENCODING_ASCII)
    {
      problem = ParseAsciiData(text, a, da->ind_ord, array);
    }
    if (!problem.empty())
    {
      return path + ": " + problem;
    }
    image.Arrays.push_back(std::move(array));
  }
  image.Metadata = ToPairs(header->meta);
  const giiLabelTable& table = header->labeltable;
  for (int l = 0; l < table.length; ++l)
  {
    GiftiLabel label;
    label.Key = table.key ? table.key[l] : l;
    label.Name = table.label && table.label[l] ? table.label[l] : "";
    if (table.rgba)
    {
      std::copy(table.rgba + 4 * l, table.rgba + 4 * l + 4, label.Colour.begin());
    }
    image.Labels.push_back(label);
  }
  return "";
}

namespace
{
char* Duplicate(const std::string& text)
{
  return gifti_strdup(text.c_str());
}

void AddPairs(nvpairs& pairs, const std::vector<std::pair<std::string, std::string>>& entries)
{
  for (const auto& entry : entries)
  {
    gifti_add_to_meta(&pairs, entry.first.c_str(), entry.second.c_str(), 1);
  }
}

// Builds gifticlib's image from ours; external arrays get ext_fname / offsets in dataName.
ImagePointer BuildImage(const GiftiImage& image, GiftiEncoding encoding,
  const std::string& dataName, std::string& problem)
{
  ImagePointer gim(gifti_create_image(0, NIFTI_INTENT_NONE, NIFTI_TYPE_FLOAT32, 0, nullptr, 0));
  if (!gim)
  {
    problem = "gifticlib could not create an image";
    return nullptr;
  }
  AddPairs(gim->meta, image.Metadata);
  if (!image.Labels.empty())
  {
    giiLabelTable& table = gim->labeltable;
    table.length = static_cast<int>(image.Labels.size());
    table.key = static_cast<int*>(std::calloc(image.Labels.size(), sizeof(int)));
    table.label = static_cast<char**>(std::calloc(image.Labels.size(), sizeof(char*)));
    table.rgba = static_cast<float*>(std::calloc(4 * image.Labels.size(), sizeof(float)));
    for (size_t l = 0; l < image.Labels.size(); ++l)
    {
      table.key[l] = image.Labels[l].Key;
      table.label[l] = Duplicate(image.Labels[l].Name);
      std::copy(image.Labels[l].Colour.begin(), image.Labels[l].Colour.end(), table.rgba + 4 * l);
    }
  }
  long long offset = 0;
  for (const GiftiDataArray& array : image.Arrays)
  {
    if (array.Rows < 0 || array.Columns < 1 ||
      static_cast<long long>(array.Values.size()) != array.Rows * array.Columns)
    {
      problem = "a data array whose values do not fill its rows × columns";
      return nullptr;
    }
    if (gifti_add_empty_darray(gim.get(), 1) != 0)
    {
      problem = "gifticlib could not add a data array";
      return nullptr;
    }
    giiDataArray* da = gim->darray[gim->numDA - 1];
    gifti_set_DA_defaults(da);
    da->intent = array.Intent;
    da->datatype = static_cast<int>(array.Type);
    da->ind_ord = GIFTI_IND_ORD_ROW_MAJOR;
    da->num_dim = array.Columns > 1 ? 2 : 1;
    da->dims[0] = static_cast<int>(array.Rows);
    da->dims[1] = array.Columns > 1 ? array.Columns : 0;
    da->encoding = static_cast<int>(encoding);
    da->endian = GIFTI_ENDIAN_LITTLE;
    da->nvals = array.Rows * array.Columns;
    int swapSize = 0;
    gifti_datatype_sizes(da->datatype, &da->nbyper, &swapSize);
    AddPairs(da->meta, array.Metadata);
    for (const GiftiCoordinateSystem& system : array.CoordinateSystems)
    {
      gifti_add_empty_CS(da);
      giiCoordSystem* copy = da->coordsys[da->numCS - 1];
      copy->dataspace = Duplicate(system.DataSpace);
      copy->xformspace = Duplicate(system.TransformedSpace);
      for (int r = 0; r < 4; ++r)
      {
        for (int c = 0; c < 4; ++c)
        {
          copy->xform[r][c] = system.Transform[static_cast<size_t>(4 * r + c)];
        }
      }
    }
    da->data = std::calloc(
      static_cast<size_t>(std::max<long long>(da->nvals, 1)), static_cast<size_t>(da->nbyper));
    if (!da->data)
    {
      problem = "cannot allocate a data array";
      return nullptr;
    }
    for (long long i = 0; i < da->nvals; ++i)
    {
      const double value = array.Values[static_cast<size_t>(i)];
      switch (array.Type)
      {
        case GiftiType::Float32:
          static_cast<float*>(da->data)[i] = static_cast<float>(value);
          break;
        case GiftiType::Int32:
          static_cast<std::int32_t*>(da->data)[i] = static_cast<std::int32_t>(value);
          break;
        case GiftiType::UInt8:
          static_cast<std::uint8_t*>(da->data)[i] = static_cast<std::uint8_t>(value);
          break;
      }
    }
    if (encoding == GiftiEncoding::ExternalFileBinary)
    {
      da->ext_fname = Duplicate(dataName);
      da->ext_offset = offset;
      offset += da->nvals * da->nbyper;
    }
  }
  return gim;
}

// gifticlib writes ASCII floats with %f (six decimals: 1e-7 becomes 0). The <Data> elements of
// an ASCII file are written again here, with the nine significant digits that bring every
// float32 back exactly.
std::string RewriteAsciiData(const GiftiImage& image, const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  std::string result;
  size_t position = 0;
  for (const GiftiDataArray& array : image.Arrays)
  {
    const size_t open = xml.find("<Data>", position);
    const size_t close = open == std::string::npos ? open : xml.find("</Data>", open);
    if (close == std::string::npos)
    {
      return "gifticlib wrote an ASCII file without its data";
    }
    result.append(xml, position, open + 6 - position);
    std::ostringstream text;
    text.precision(9);
    text << "\n";
    for (long long r = 0; r < array.Rows; ++r)
    {
      for (int c = 0; c < array.Columns; ++c)
      {
        const double value = array.Values[static_cast<size_t>(r * array.Columns + c)];
        if (array.Type == GiftiType::Float32)
        {
          text << static_cast<float>(value);
        }
        else
        {
          text << static_cast<long long>(value);
        }
        text << (c + 1 < array.Columns ? " " : "\n");
      }
    }
    result += text.str();
    position = close;
  }
  result.append(xml, position, std::string::npos);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << result;
  out.flush();
  return out ? "" : "writing " + path + " failed (disk full?)";
}

// The raw little-endian data of every array, one after the other (what ExternalFileBinary
// arrays point into).
std::string WriteExternalData(const gifti_image& gim, const std::string& path)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
  {
    return "cannot write " + path + " (check the folder exists and is writable)";
  }
  const bool swap = gifti_get_this_endian() != GIFTI_ENDIAN_LITTLE;
  for (int a = 0; a < gim.numDA; ++a)
  {
    const giiDataArray* da = gim.darray[a];
    std::vector<char> bytes(static_cast<const char*>(da->data),
      static_cast<const char*>(da->data) + da->nvals * da->nbyper);
    if (swap && da->nbyper > 1)
    {
      gifti_swap_Nbytes(bytes.data(), da->nvals, da->nbyper);
    }
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  out.flush();
  return out ? "" : "writing " + path + " failed (disk full?)";
}
} // namespace

std::string WriteGifti(const GiftiImage& image, GiftiEncoding encoding, const std::string& path)
{
  std::lock_guard<std::mutex> lock(GiftiLibraryMutex);
  const std::string dataPath = path + ".data";
  std::string problem;
  ImagePointer gim = BuildImage(image, encoding, BaseName(dataPath), problem);
  if (!gim)
  {
    return problem;
  }
  const bool zipped = EndsWith(path, ".gz");
  const std::string temporary = TemporaryPath(path);
  const std::string xml = zipped ? temporary + ".xml" : temporary;
  const std::string dataTemporary = TemporaryPath(dataPath);
  const bool external = encoding == GiftiEncoding::ExternalFileBinary;
  auto cleanUp = [&]()
  {
    std::remove(temporary.c_str());
    std::remove(xml.c_str());
    std::remove(dataTemporary.c_str());
  };
  if (external)
  {
    problem = WriteExternalData(*gim, dataTemporary);
    if (!problem.empty())
    {
      cleanUp();
      return problem;
    }
  }
  // External data is written above, relative to the file; gifticlib writes the XML only.
  if (gifti_write_image(gim.get(), xml.c_str(), external ? 0 : 1) != 0 || !FileExists(xml))
  {
    cleanUp();
    return "cannot write " + path + " (check the folder exists and is writable)";
  }
  if (encoding == GiftiEncoding::Ascii)
  {
    problem = RewriteAsciiData(image, xml);
    if (!problem.empty())
    {
      cleanUp();
      return problem;
    }
  }
  if (zipped)
  {
    problem = Deflate(xml, temporary);
    std::remove(xml.c_str());
    if (!problem.empty())
    {
      cleanUp();
      return problem;
    }
  }
  try
  {
    if (external)
    {
      ReplaceWithTemporary(dataTemporary, dataPath);
    }
    ReplaceWithTemporary(temporary, path);
  }
  catch (const std::exception& error)
  {
    cleanUp();
    return error.what();
  }
  return "";
}
} // namespace selfsim
