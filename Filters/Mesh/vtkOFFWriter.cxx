// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkOFFWriter.h"

#include "selfsimFiles.h"

#include <vtkCellArray.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkOFFWriter);

vtkOFFWriter::vtkOFFWriter() = default;

vtkOFFWriter::~vtkOFFWriter()
{
  this->SetFileName(nullptr);
}

vtkPolyData* vtkOFFWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

int vtkOFFWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkOFFWriter::WriteData()
{
  vtkPolyData* input = this->GetInput();
  if (!input)
  {
    return;
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No file name: call SetFileName() first.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  // Gather faces first so that the header can state the count.
  std::vector<std::vector<vtkIdType>> faces;
  vtkIdType n;
  const vtkIdType* ids;
  vtkCellArray* polys = input->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    faces.emplace_back(ids, ids + n);
  }
  vtkCellArray* strips = input->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(n, ids);)
  {
    for (vtkIdType t = 0; t + 2 < n; ++t)
    {
      if (t % 2 == 0)
      {
        faces.push_back({ ids[t], ids[t + 1], ids[t + 2] });
      }
      else
      {
        faces.push_back({ ids[t + 1], ids[t], ids[t + 2] });
      }
    }
  }

  // Written to a temporary file next to the target, then renamed over it (as every SelfSim
  // writer): a reader never sees half a file, and a failed write leaves the old one.
  const std::string temporary = selfsim::TemporaryPath(this->FileName);
  FILE* file = std::fopen(temporary.c_str(), "w");
  if (!file)
  {
    vtkErrorMacro(<< "Cannot open " << this->FileName << " for writing.");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  std::fprintf(file, "OFF\n%lld %zu 0\n", static_cast<long long>(numberOfPoints), faces.size());
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    double x[3];
    input->GetPoint(p, x);
    std::fprintf(file, "%.17g %.17g %.17g\n", x[0], x[1], x[2]);
  }
  for (const auto& face : faces)
  {
    std::fprintf(file, "%zu", face.size());
    for (vtkIdType id : face)
    {
      std::fprintf(file, " %lld", static_cast<long long>(id));
    }
    std::fprintf(file, "\n");
  }
  // A write that failed part-way (fprintf set the error flag) must not replace a good file.
  const bool failed = std::ferror(file) != 0;
  if (std::fclose(file) != 0 || failed)
  {
    std::remove(temporary.c_str());
    vtkErrorMacro(<< "Writing " << this->FileName << " failed (disk full?).");
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
    return;
  }
  try
  {
    selfsim::ReplaceWithTemporary(temporary, this->FileName);
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro(<< error.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

void vtkOFFWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
