// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMeshReader.h"

#include "vtkFreeSurferSurfaceReader.h"
#include "vtkGIfTIReader.h"
#include "vtkOFFReader.h"

#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkObjectFactory.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtksys/SystemTools.hxx>

// MNI BIC surfaces need VTK's IOMINC, which ParaView's VTK (the plugin's build) does not have.
#if VTK_MODULE_ENABLE_VTK_IOMINC
#include <vtkMNIObjectReader.h>
#endif

#include <string>

vtkStandardNewMacro(vtkMeshReader);

namespace
{
std::string LowerExtension(const char* fileName)
{
  return vtksys::SystemTools::LowerCase(
    vtksys::SystemTools::GetFilenameLastExtension(fileName ? fileName : ""));
}
} // namespace

vtkMeshReader::vtkMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkMeshReader::~vtkMeshReader()
{
  this->SetFileName(nullptr);
}

const char* vtkMeshReader::GetSupportedExtensions()
{
  return ".vtp .vtk .ply .obj (Wavefront or MNI) .stl .off .gii .gii.gz, and FreeSurfer surfaces "
         "by content";
}

bool vtkMeshReader::CanReadFileExtension(const char* fileName)
{
  const std::string extension = LowerExtension(fileName);
  return extension == ".vtp" || extension == ".vtk" || extension == ".ply" || extension == ".obj" ||
    extension == ".stl" || extension == ".off" || vtkGIfTIReader::CanReadFileName(fileName);
}

int vtkMeshReader::RequestData(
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
  if (!vtksys::SystemTools::FileExists(this->FileName, true))
  {
    vtkErrorMacro(<< "Cannot read " << this->FileName << ": no such file.");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return 0;
  }
  const std::string extension = LowerExtension(this->FileName);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (vtkGIfTIReader::CanReadFileName(this->FileName))
  {
    auto gifti = vtkSmartPointer<vtkGIfTIReader>::New();
    gifti->SetFileName(this->FileName);
    reader = gifti;
  }
  else if (extension == ".vtp")
  {
    auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    xml->SetFileName(this->FileName);
    reader = xml;
  }
  else if (extension == ".vtk")
  {
    auto legacy = vtkSmartPointer<vtkPolyDataReader>::New();
    legacy->SetFileName(this->FileName);
    if (!legacy->IsFilePolyData())
    {
      vtkErrorMacro(<< this->FileName << " is not a legacy VTK polydata file.");
      this->SetErrorCode(vtkErrorCode::FileFormatError);
      return 0;
    }
    reader = legacy;
  }
  else if (extension == ".ply")
  {
    auto ply = vtkSmartPointer<vtkPLYReader>::New();
    ply->SetFileName(this->FileName);
    reader = ply;
  }
  else if (extension == ".obj")
  {
    // Two formats share the extension: MNI BIC surfaces (CIVET and the other MNI tools) are
    // recognised by content, the rest is Wavefront.
#if VTK_MODULE_ENABLE_VTK_IOMINC
    auto mni = vtkSmartPointer<vtkMNIObjectReader>::New();
    if (mni->CanReadFile(this->FileName))
    {
      mni->SetFileName(this->FileName);
      reader = mni;
    }
#endif
    if (!reader)
    {
      auto obj = vtkSmartPointer<vtkOBJReader>::New();
      obj->SetFileName(this->FileName);
      reader = obj;
    }
  }
  else if (extension == ".stl")
  {
    auto stl = vtkSmartPointer<vtkSTLReader>::New();
    stl->SetFileName(this->FileName);
    stl->MergingOn();
    reader = stl;
  }
  else if (extension == ".off")
  {
    auto off = vtkSmartPointer<vtkOFFReader>::New();
    off->SetFileName(this->FileName);
    reader = off;
  }
  else if (vtkFreeSurferSurfaceReader::CanReadFile(this->FileName))
  {
    // FreeSurfer surfaces have no extension of their own (lh.white, lh.pial): by content.
    auto freeSurfer = vtkSmartPointer<vtkFreeSurferSurfaceReader>::New();
    freeSurfer->SetFileName(this->FileName);
    reader = freeSurfer;
  }
  else
  {
    vtkErrorMacro(<< "Cannot read " << this->FileName << ": unknown extension '" << extension
                  << "' (supported: " << GetSupportedExtensions() << ").");
    this->SetErrorCode(vtkErrorCode::UnrecognizedFileTypeError);
    return 0;
  }

  reader->Update();
  vtkPolyData* result = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (reader->GetErrorCode() != vtkErrorCode::NoError || !result ||
    result->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro(<< "Could not read a mesh from " << this->FileName
                  << " (the file is empty or malformed).");
    this->SetErrorCode(reader->GetErrorCode() != vtkErrorCode::NoError
        ? reader->GetErrorCode()
        : vtkErrorCode::FileFormatError);
    return 0;
  }
  output->ShallowCopy(result);
  return 1;
}

void vtkMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
