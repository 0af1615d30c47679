// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMeshWriter.h"

#include "vtkOFFWriter.h"

#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkObjectFactory.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtksys/SystemTools.hxx>

#include <functional>
#include <string>

vtkStandardNewMacro(vtkMeshWriter);

namespace
{
std::string LowerExtension(const char* fileName)
{
  return vtksys::SystemTools::LowerCase(
    vtksys::SystemTools::GetFilenameLastExtension(fileName ? fileName : ""));
}
} // namespace

vtkMeshWriter::vtkMeshWriter() = default;

vtkMeshWriter::~vtkMeshWriter()
{
  this->SetFileName(nullptr);
}

vtkPolyData* vtkMeshWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

int vtkMeshWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

bool vtkMeshWriter::CanWriteFileExtension(const char* fileName)
{
  const std::string extension = LowerExtension(fileName);
  return extension == ".vtp" || extension == ".vtk" || extension == ".ply" || extension == ".obj" ||
    extension == ".stl" || extension == ".off";
}

void vtkMeshWriter::WriteData()
{
  vtkPolyData* input = this->GetInput();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No file name: call SetFileName() first.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  const std::string extension = LowerExtension(this->FileName);
  vtkSmartPointer<vtkAlgorithm> writer;
  std::function<int()> write;
  if (extension == ".vtp")
  {
    auto xml = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    xml->SetFileName(this->FileName);
    if (this->Binary)
    {
      xml->SetDataModeToAppended();
      xml->SetCompressorTypeToZLib();
    }
    else
    {
      xml->SetDataModeToAscii();
    }
    writer = xml;
    write = [xml]() { return xml->Write(); };
  }
  else if (extension == ".vtk")
  {
    auto legacy = vtkSmartPointer<vtkPolyDataWriter>::New();
    legacy->SetFileName(this->FileName);
    legacy->SetFileType(this->Binary ? VTK_BINARY : VTK_ASCII);
    writer = legacy;
    write = [legacy]() { return legacy->Write(); };
  }
  else if (extension == ".ply")
  {
    auto ply = vtkSmartPointer<vtkPLYWriter>::New();
    ply->SetFileName(this->FileName);
    ply->SetFileType(this->Binary ? VTK_BINARY : VTK_ASCII);
    writer = ply;
    write = [ply]() { return ply->Write(); };
  }
  else if (extension == ".obj")
  {
    auto obj = vtkSmartPointer<vtkOBJWriter>::New();
    obj->SetFileName(this->FileName);
    writer = obj;
    write = [obj]() { return obj->Write(); };
  }
  else if (extension == ".stl")
  {
    auto stl = vtkSmartPointer<vtkSTLWriter>::New();
    stl->SetFileName(this->FileName);
    stl->SetFileType(this->Binary ? VTK_BINARY : VTK_ASCII);
    writer = stl;
    write = [stl]() { return stl->Write(); };
  }
  else if (extension == ".off")
  {
    auto off = vtkSmartPointer<vtkOFFWriter>::New();
    off->SetFileName(this->FileName);
    writer = off;
    write = [off]() { return off->Write(); };
  }
  else
  {
    vtkErrorMacro(<< "Cannot write " << this->FileName << ": unknown extension '" << extension
                  << "' (supported: .vtp .vtk .ply .obj .stl .off).");
    this->SetErrorCode(vtkErrorCode::UnrecognizedFileTypeError);
    return;
  }
  writer->SetInputDataObject(input);
  if (write() == 0 || writer->GetErrorCode() != vtkErrorCode::NoError)
  {
    vtkErrorMacro(<< "Writing " << this->FileName << " failed.");
    this->SetErrorCode(writer->GetErrorCode() != vtkErrorCode::NoError
        ? writer->GetErrorCode()
        : vtkErrorCode::CannotOpenFileError);
  }
}

void vtkMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Binary: " << this->Binary << "\n";
}
