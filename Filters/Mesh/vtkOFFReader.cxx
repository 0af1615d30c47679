// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkOFFReader.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <filesystem>
#include <system_error>
#include <vector>

vtkStandardNewMacro(vtkOFFReader);

namespace
{
/// Splits the file into whitespace-separated tokens per line, dropping comments.
class OFFTokenizer
{
public:
  explicit OFFTokenizer(std::istream& stream)
    : Stream(stream)
  {
  }

  /// Reads the next non-empty line's tokens; false at the end of the file.
  bool NextLine(std::vector<std::string>& tokens)
  {
    std::string line;
    while (std::getline(this->Stream, line))
    {
      ++this->LineNumber;
      const auto hash = line.find('#');
      if (hash != std::string::npos)
      {
        line.erase(hash);
      }
      std::istringstream words(line);
      tokens.clear();
      std::string word;
      while (words >> word)
      {
        tokens.push_back(word);
      }
      if (!tokens.empty())
      {
        return true;
      }
    }
    return false;
  }

  int GetLineNumber() const { return this->LineNumber; }

private:
  std::istream& Stream;
  int LineNumber = 0;
};

bool ParseDouble(const std::string& token, double& value)
{
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  return end != begin && *end == '\0' && errno != ERANGE;
}

bool ParseInteger(const std::string& token, long long& value)
{
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(begin, &end, 10);
  return end != begin && *end == '\0' && errno != ERANGE;
}
} // namespace

vtkOFFReader::vtkOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkOFFReader::~vtkOFFReader()
{
  this->SetFileName(nullptr);
}

int vtkOFFReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No file name: call SetFileName() first.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 0;
  }
  std::ifstream stream(this->FileName);
  if (!stream)
  {
    vtkErrorMacro(<< "Cannot open " << this->FileName << " for reading.");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return 0;
  }

  OFFTokenizer tokenizer(stream);
  std::vector<std::string> tokens;
  auto fail = [this, &tokenizer](const std::string& what)
  {
    vtkErrorMacro(<< this->FileName << ", line " << tokenizer.GetLineNumber() << ": " << what);
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 0;
  };

  if (!tokenizer.NextLine(tokens))
  {
    return fail("the file is empty (expected an OFF header).");
  }
  std::string keyword = tokens[0];
  bool hasColors = false, hasNormals = false;
  size_t first = 0;
  if (keyword.size() >= 3 && keyword.compare(keyword.size() - 3, 3, "OFF") == 0)
  {
    const std::string prefix = keyword.substr(0, keyword.size() - 3);
    for (char c : prefix)
    {
      if (c == 'C')
      {
        hasColors = true;
      }
      else if (c == 'N')
      {
        hasNormals = true;
      }
      else
      {
        return fail(
          "unsupported OFF variant '" + keyword + "' (supported: OFF, COFF, NOFF, CNOFF).");
      }
    }
    first = 1;
    if (tokens.size() > 1 && tokens[1] == "BINARY")
    {
      return fail("binary OFF is not supported; convert the file to ASCII OFF.");
    }
  }
  else
  {
    return fail("missing OFF header (the first keyword is '" + keyword + "').");
  }
  std::vector<std::string> counts(tokens.begin() + static_cast<long>(first), tokens.end());
  if (counts.empty())
  {
    if (!tokenizer.NextLine(counts))
    {
      return fail("the file ends before the vertex and face counts.");
    }
  }
  long long numberOfVertices = 0, numberOfFaces = 0;
  if (counts.size() < 2 || !ParseInteger(counts[0], numberOfVertices) ||
    !ParseInteger(counts[1], numberOfFaces) || numberOfVertices < 0 || numberOfFaces < 0)
  {
    return fail("expected the counts 'vertices faces [edges]' as non-negative integers.");
  }
  // The counts cannot exceed what the file can hold (a vertex line takes at least 6 bytes,
  // "0 0 0\n", a face 8): a corrupt header must not allocate terabytes (found by FuzzOFF).
  std::error_code sizeError;
  const auto bytes = static_cast<long long>(std::filesystem::file_size(this->FileName, sizeError));
  if (!sizeError && (numberOfVertices > bytes / 6 || numberOfFaces > bytes / 8))
  {
    return fail("the header announces " + std::to_string(numberOfVertices) + " vertices and " +
      std::to_string(numberOfFaces) + " faces, more than a file of " + std::to_string(bytes) +
      " bytes holds (truncated or corrupt).");
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numberOfVertices);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(4);
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  if (hasColors)
  {
    colors->SetNumberOfTuples(numberOfVertices);
  }
  if (hasNormals)
  {
    normals->SetNumberOfTuples(numberOfVertices);
  }
  const size_t minimum = 3 + (hasNormals ? 3 : 0) + (hasColors ? 3 : 0);
  for (long long v = 0; v < numberOfVertices; ++v)
  {
    if (!tokenizer.NextLine(tokens))
    {
      return fail("the file ends after " + std::to_string(v) + " of " +
        std::to_string(numberOfVertices) + " vertices.");
    }
    if (tokens.size() < minimum)
    {
      return fail("vertex " + std::to_string(v) + " has " + std::to_string(tokens.size()) +
        " values, expected at least " + std::to_string(minimum) + ".");
    }
    double values[10] = { 0, 0, 0, 0, 0, 0, 0, 0, 0, 1 };
    const size_t used = std::min<size_t>(tokens.size(), minimum + (hasColors ? 1 : 0));
    for (size_t k = 0; k < used; ++k)
    {
      if (!ParseDouble(tokens[k], values[k]))
      {
        return fail("vertex " + std::to_string(v) + ": '" + tokens[k] + "' is not a number.");
      }
    }
    points->SetPoint(v, values);
    size_t next = 3;
    if (hasNormals)
    {
      normals->SetTuple(v, values + 3);
      next = 6;
    }
    if (hasColors)
    {
      const bool hasAlpha = used > next + 3;
      double rgba[4] = { values[next], values[next + 1], values[next + 2],
        hasAlpha ? values[next + 3] : -1.0 };
      // Integer colours are 0–255; colours all within [0, 1] that are not all integers are floats.
      bool floats = false;
      for (size_t k = next; k < used; ++k)
      {
        floats = floats || tokens[k].find_first_of(".eE") != std::string::npos;
      }
      for (int k = 0; k < 4; ++k)
      {
        double c = rgba[k] < 0.0 ? (floats ? 1.0 : 255.0) : rgba[k];
        c = floats ? c * 255.0 : c;
        colors->SetTypedComponent(
          v, k, static_cast<unsigned char>(std::lround(std::min(255.0, std::max(0.0, c)))));
      }
    }
  }

  vtkNew<vtkCellArray> polys;
  polys->AllocateEstimate(numberOfFaces, 3);
  std::vector<vtkIdType> ids;
  for (long long f = 0; f < numberOfFaces; ++f)
  {
    if (!tokenizer.NextLine(tokens))
    {
      return fail("the file ends after " + std::to_string(f) + " of " +
        std::to_string(numberOfFaces) + " faces.");
    }
    long long size = 0;
    if (!ParseInteger(tokens[0], size) || size < 3)
    {
      return fail("face " + std::to_string(f) + " must start with its vertex count (at least 3).");
    }
    if (static_cast<long long>(tokens.size()) < size + 1)
    {
      return fail("face " + std::to_string(f) + " lists fewer than its " + std::to_string(size) +
        " vertex indices.");
    }
    ids.resize(static_cast<size_t>(size));
    for (long long k = 0; k < size; ++k)
    {
      long long index = 0;
      if (!ParseInteger(tokens[static_cast<size_t>(k + 1)], index) || index < 0 ||
        index >= numberOfVertices)
      {
        return fail("face " + std::to_string(f) + ": vertex index '" +
          tokens[static_cast<size_t>(k + 1)] + "' is not in [0, " +
          std::to_string(numberOfVertices) + ").");
      }
      ids[static_cast<size_t>(k)] = static_cast<vtkIdType>(index);
    }
    polys->InsertNextCell(static_cast<vtkIdType>(size), ids.data());
  }

  output->SetPoints(points);
  output->SetPolys(polys);
  if (hasColors)
  {
    output->GetPointData()->SetScalars(colors);
  }
  if (hasNormals)
  {
    output->GetPointData()->SetNormals(normals);
  }
  return 1;
}

void vtkOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
