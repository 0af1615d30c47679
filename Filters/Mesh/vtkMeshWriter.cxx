// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMeshWriter.h"

#include "vtkFreeSurferSurfaceWriter.h"
#include "vtkGIfTIWriter.h"
#include "vtkOFFWriter.h"

#include "selfsimFiles.h"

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

bool IsGiftiName(const char* fileName)
{
  const std::string name = vtksys::SystemTools::LowerCase(fileName ? fileName : "");
  auto endsWith = [&name](const std::string& suffix)
  {
    return name.size() >= suffix.size() &&
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return endsWith(".gii") || endsWith(".gii.gz");
}

bool IsVtkExtension(const std::string& extension)
{
  return extension == ".vtp" || extension == ".vtk" || extension == ".ply" || extension == ".obj" ||
    extension == ".stl" || extension == ".off";
}

// FreeSurfer surfaces are named after the surface (lh.white, rh.pial.T1, lh.sphere.reg); a name
// that ends in a VTK format's extension (lh.white.vtp) is that format.
bool IsFreeSurferName(const char* fileName)
{
  const std::string name =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameName(fileName ? fileName : ""));
  if ((name.rfind("lh.", 0) != 0 && name.rfind("rh.", 0) != 0) ||
    IsVtkExtension(LowerExtension(fileName)))
  {
    return false;
  }
  for (const std::string surface : { "white", "pial", "inflated", "sphere", "orig", "smoothwm" })
  {
    if (name.compare(3, surface.size(), surface) == 0 &&
      (name.size() == 3 + surface.size() || name[3 + surface.size()] == '.'))
    {
      return true;
    }
  }
  return false;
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
  return IsVtkExtension(extension) || IsGiftiName(fileName) || IsFreeSurferName(fileName);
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
  // VTK's writers write into a temporary file that replaces the file when complete; the GIfTI
  // and FreeSurfer writers are atomic themselves.
  // (It keeps the extension: VTK's PLY writer appends .ply to a name without it.)
  const std::string temporary = selfsim::TemporaryPath(this->FileName) + extension;
  vtkSmartPointer<vtkAlgorithm> writer;
  std::function<int()> write;
  bool atomicAlready = false;
  if (IsGiftiName(this->FileName))
  {
    auto gifti = vtkSmartPointer<vtkGIfTIWriter>::New();
    gifti->SetFileName(this->FileName);
    gifti->SetEncoding(this->Binary ? vtkGIfTIWriter::GZIP_BASE64_BINARY : vtkGIfTIWriter::ASCII);
    writer = gifti;
    write = [gifti]() { return gifti->Write(); };
    atomicAlready = true;
  }
  else if (IsFreeSurferName(this->FileName))
  {
    auto freeSurfer = vtkSmartPointer<vtkFreeSurferSurfaceWriter>::New();
    freeSurfer->SetFileName(this->FileName);
    writer = freeSurfer;
    write = [freeSurfer]() { return freeSurfer->Write(); };
    atomicAlready = true;
  }
  else if (extension == ".vtp")
  {
    auto xml = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    xml->SetFileName(temporary.c_str());
    if (this->Binary)
    {
      xml->SetDataModeToAppended();
      // LZ4: on a 2.1M-vertex mesh with a 100-scale SSDS, 5.5 s to write against 29.7 s with
      // zlib, for a file 33% larger (signatures are noise to a compressor); VTK reads it since 8.2.
      xml->SetCompressorTypeToLZ4();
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
    legacy->SetFileName(temporary.c_str());
    legacy->SetFileType(this->Binary ? VTK_BINARY : VTK_ASCII);
    writer = legacy;
    write = [legacy]() { return legacy->Write(); };
  }
  else if (extension == ".ply")
  {
    auto ply = vtkSmartPointer<vtkPLYWriter>::New();
    ply->SetFileName(temporary.c_str());
    ply->SetFileType(this->Binary ? VTK_BINARY : VTK_ASCII);
    writer = ply;
    write = [ply]() { return ply->Write(); };
  }
  else if (extension == ".obj")
  {
    auto obj = vtkSmartPointer<vtkOBJWriter>::New();
    obj->SetFileName(temporary.c_str());
    writer = obj;
    write = [obj]() { return obj->Write(); };
  }
  else if (extension == ".stl")
  {
    auto stl = vtkSmartPointer<vtkSTLWriter>::New();
    stl->SetFileName(temporary.c_str());
    stl->SetFileType(this->Binary ? VTK_BINARY : VTK_ASCII);
    writer = stl;
    write = [stl]() { return stl->Write(); };
  }
  else if (extension == ".off")
  {
    auto off = vtkSmartPointer<vtkOFFWriter>::New();
    off->SetFileName(temporary.c_str());
    writer = off;
    write = [off]() { return off->Write(); };
  }
  else
  {
    vtkErrorMacro(<< "Cannot write " << this->FileName << ": unknown extension '" << extension
                  << "' (supported: " << GetSupportedExtensions() << ").");
    this->SetErrorCode(vtkErrorCode::UnrecognizedFileTypeError);
    return;
  }
  writer->SetInputDataObject(input);
  if (write() == 0 || writer->GetErrorCode() != vtkErrorCode::NoError)
  {
    if (!atomicAlready)
    {
      vtksys::SystemTools::RemoveFile(temporary);
    }
    vtkErrorMacro(<< "Writing " << this->FileName << " failed.");
    this->SetErrorCode(writer->GetErrorCode() != vtkErrorCode::NoError
        ? writer->GetErrorCode()
        : vtkErrorCode::CannotOpenFileError);
    return;
  }
  if (!atomicAlready)
  {
    try
    {
      selfsim::ReplaceWithTemporary(temporary, this->FileName);
    }
    catch (const std::exception& error)
    {
      vtkErrorMacro(<< "Writing " << this->FileName << " failed: " << error.what() << ".");
      this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    }
  }
}

const char* vtkMeshWriter::GetSupportedExtensions()
{
  return ".vtp .vtk .ply .obj .stl .off .gii .gii.gz, and FreeSurfer surfaces named lh.white, "
         "rh.pial, lh.inflated, lh.sphere, lh.orig, lh.smoothwm";
}

void vtkMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Binary: " << this->Binary << "\n";
}
