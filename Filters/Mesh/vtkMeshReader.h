// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkMeshReader
 * @brief   Reads a surface mesh from any format SelfSim supports, chosen by file extension.
 *
 * Extensions (case-insensitive): `.vtp` (VTK XML PolyData), `.vtk` (legacy VTK polydata),
 * `.ply`, `.obj` (Wavefront, or an MNI BIC surface as CIVET writes it, told apart by content:
 * vtkMNIObjectReader), `.stl` (ASCII or binary; coincident points merged) and `.off`
 * (vtkOFFReader), `.gii` and `.gii.gz` (GIfTI surfaces with their per-vertex arrays:
 * vtkGIfTIReader). A file with another extension is read when its content is a FreeSurfer
 * triangle surface (lh.white, lh.pial, …: vtkFreeSurferSurfaceReader, tkregister coordinates).
 * The output is whatever the format's reader produces, point and cell data included; run
 * vtkMeshValidator on it to check and repair.
 *
 * @warning PLY files that store triangle strips (element `tristrips`) are not read by
 * VTK 9.1's PLY reader: convert them first. `.vtk` files must hold polydata.
 *
 * @sa vtkMeshWriter vtkMeshValidator vtkOFFReader vtkFreeSurferSurfaceReader vtkGIfTIReader
 */
#ifndef vtkMeshReader_h
#define vtkMeshReader_h

#include "SelfSimMeshModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMMESH_EXPORT vtkMeshReader : public vtkPolyDataAlgorithm
{
public:
  static vtkMeshReader* New();
  vtkTypeMacro(vtkMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// True when the file name ends in an extension this reader handles.
  static bool CanReadFileExtension(const char* fileName);

  /// The extensions this reader handles, space-separated (".vtp .vtk .ply .obj .stl .off").
  static const char* GetSupportedExtensions();

protected:
  vtkMeshReader();
  ~vtkMeshReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkMeshReader(const vtkMeshReader&) = delete;
  void operator=(const vtkMeshReader&) = delete;
};

#endif
