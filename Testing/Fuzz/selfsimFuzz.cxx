// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimFuzz.h"

#include "vtkOFFReader.h"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPolyData.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <unistd.h>

namespace selfsim
{
namespace fuzz
{

InputFile::InputFile(const std::uint8_t* data, std::size_t size, const std::string& suffix)
{
  static std::atomic<unsigned long> counter{ 0 };
  const char* folder = std::getenv("TMPDIR");
  this->Name = std::string(folder && *folder ? folder : "/tmp") + "/selfsim-fuzz-" +
    std::to_string(::getpid()) + "-" + std::to_string(counter++) + suffix;
  std::ofstream(this->Name, std::ios::binary)
    .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

InputFile::~InputFile()
{
  std::remove(this->Name.c_str());
}

void Quiet()
{
  vtkObject::GlobalWarningDisplayOff();
}

namespace
{
[[noreturn]] void Finding(const std::string& what)
{
  std::cerr << "selfsim fuzz finding: " << what << "\n";
  std::abort();
}
} // namespace

void CheckReaderOutput(vtkPolyData* output, unsigned long errorCode, bool allowNaN)
{
  if (!output)
  {
    Finding("no output object");
  }
  const vtkIdType points = output->GetNumberOfPoints();
  if (errorCode != 0)
  {
    if (points != 0 || output->GetNumberOfCells() != 0)
    {
      Finding("an error, but " + std::to_string(points) + " points in the output");
    }
    return;
  }
  for (vtkIdType p = 0; p < points; ++p)
  {
    double x[3];
    output->GetPoint(p, x);
    if (!allowNaN && !(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])))
    {
      Finding("point " + std::to_string(p) + " is not finite");
    }
  }
  vtkCellArray* arrays[] = { output->GetVerts(), output->GetLines(), output->GetPolys(),
    output->GetStrips() };
  vtkNew<vtkIdList> ids;
  for (vtkCellArray* cells : arrays)
  {
    for (vtkIdType c = 0; cells && c < cells->GetNumberOfCells(); ++c)
    {
      cells->GetCellAtId(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        if (ids->GetId(k) < 0 || ids->GetId(k) >= points)
        {
          Finding("cell " + std::to_string(c) + " names point " + std::to_string(ids->GetId(k)) +
            " of " + std::to_string(points));
        }
      }
    }
  }
}

vtkPolyData* SmallMesh()
{
  // The file make_corpus.py wrote the seeds for (a model or labels file is made for one mesh).
  static vtkSmartPointer<vtkPolyData> mesh = []
  {
    vtkNew<vtkOFFReader> reader;
    reader->SetFileName(SELFSIM_FUZZ_MESH);
    reader->Update();
    if (reader->GetErrorCode() != 0 || reader->GetOutput()->GetNumberOfCells() != 80)
    {
      Finding("cannot read " SELFSIM_FUZZ_MESH);
    }
    return vtkSmartPointer<vtkPolyData>(reader->GetOutput());
  }();
  return mesh;
}

std::uint8_t Bytes::Byte()
{
  return this->Offset < this->Size ? this->Data[this->Offset++] : 0;
}

std::uint32_t Bytes::Word()
{
  std::uint32_t value = 0;
  for (int k = 0; k < 4; ++k)
  {
    value |= static_cast<std::uint32_t>(this->Byte()) << (8 * k);
  }
  return value;
}

double Bytes::Double()
{
  std::uint64_t bits = 0;
  for (int k = 0; k < 8; ++k)
  {
    bits |= static_cast<std::uint64_t>(this->Byte()) << (8 * k);
  }
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::string Bytes::Rest()
{
  const std::size_t start = std::min(this->Offset, this->Size);
  this->Offset = this->Size;
  return std::string(reinterpret_cast<const char*>(this->Data) + start, this->Size - start);
}

} // namespace fuzz
} // namespace selfsim
