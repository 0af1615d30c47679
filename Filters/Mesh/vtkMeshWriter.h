// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMeshWriter
 * @brief   Writes a surface mesh in the format given by the file extension.
 *
 * Extensions (case-insensitive): `.vtp` (VTK XML PolyData, LZ4-compressed, all arrays),
 * `.vtk` (legacy VTK, all arrays), `.ply`, `.obj`, `.stl` and `.off` (geometry; PLY keeps
 * point colours named by the input's active scalars when they are unsigned char), `.gii` and
 * `.gii.gz` (GIfTI with the point arrays: vtkGIfTIWriter, GZipBase64Binary, or ASCII when Binary
 * is off), and FreeSurfer surfaces, recognised by their names (`lh.` or `rh.` followed by white,
 * pial, inflated, sphere, orig or smoothwm: vtkFreeSurferSurfaceWriter). Every file is written
 * atomically: into a temporary file beside it (FILE.tmp.<pid>) that replaces it when complete, so
 * a reader, or a crash, never leaves half a file.
 *
 * @warning `.stl` and `.off` keep polygons and strips only; `.obj` and `.ply` drop cell data;
 * GIfTI and FreeSurfer store triangles only and drop cell data.
 *
 * @sa vtkMeshReader vtkOFFWriter vtkGIfTIWriter vtkFreeSurferSurfaceWriter
 */
#ifndef vtkMeshWriter_h
#define vtkMeshWriter_h

#include "SelfSimMeshModule.h"

#include <vtkWriter.h>

class vtkPolyData;

class SELFSIMMESH_EXPORT vtkMeshWriter : public vtkWriter
{
public:
  static vtkMeshWriter* New();
  vtkTypeMacro(vtkMeshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// Binary output for formats that offer both (.vtp, .vtk, .ply, .stl; GIfTI: GZipBase64Binary,
  /// else ASCII). Default on.
  vtkSetMacro(Binary, vtkTypeBool);
  vtkGetMacro(Binary, vtkTypeBool);
  vtkBooleanMacro(Binary, vtkTypeBool);
  ///@}

  /// True when the file name ends in an extension this writer handles.
  static bool CanWriteFileExtension(const char* fileName);

  /// The formats, for messages.
  static const char* GetSupportedExtensions();

  vtkPolyData* GetInput();

protected:
  vtkMeshWriter();
  ~vtkMeshWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  vtkTypeBool Binary = true;

private:
  vtkMeshWriter(const vtkMeshWriter&) = delete;
  void operator=(const vtkMeshWriter&) = delete;
};

#endif
