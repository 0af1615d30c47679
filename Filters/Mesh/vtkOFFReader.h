// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkOFFReader
 * @brief   Reads ASCII Object File Format (.off) meshes: OFF, COFF, NOFF and CNOFF headers.
 *
 * VTK 9.1 has no OFF reader. This one reads the header keyword (optionally followed by the
 * counts on the same line), the vertex and face counts, the vertices and the faces (any number
 * of vertices per face); `#` starts a comment anywhere. Per-face colours are ignored.
 *
 * Output arrays:
 * - `Colors` (point data, vtkUnsignedCharArray, 4 components RGBA, 0–255): only for COFF
 *   files; float colours in [0, 1] are scaled to 0–255.
 * - `Normals` (point data, vtkDoubleArray, 3 components): only for NOFF files.
 *
 * @warning Binary OFF is not supported. Malformed files (missing header or counts, fewer
 * vertices or faces than declared, indices out of range, faces with fewer than 3 vertices,
 * non-numeric values) produce an error, vtkErrorCode::FileFormatError and an empty output.
 *
 * @sa vtkOFFWriter vtkMeshReader
 */
#ifndef vtkOFFReader_h
#define vtkOFFReader_h

#include "SelfSimMeshModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMMESH_EXPORT vtkOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkOFFReader* New();
  vtkTypeMacro(vtkOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

protected:
  vtkOFFReader();
  ~vtkOFFReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkOFFReader(const vtkOFFReader&) = delete;
  void operator=(const vtkOFFReader&) = delete;
};

#endif
