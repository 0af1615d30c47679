// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkFreeSurferSurfaceReader
 * @brief Reads FreeSurfer's binary triangle surfaces (lh.white, lh.pial, lh.inflated,
 * lh.sphere, …).
 *
 * VTK 9.1 has no FreeSurfer reader. The format (big-endian; Documentation/Algorithms.md §12.1):
 * the magic 0xFFFFFE, a "created by" line, the counts, float32 vertices in tkregister RAS
 * millimetres, int32 triangles, and an optional volume-geometry footer whose c_ras turns
 * tkregister coordinates into scanner coordinates. With ApplyCenterRAS the points are moved by
 * c_ras (the usual trap: FreeSurfer surfaces do not line up with the MRI volume in scanner
 * space without it).
 *
 * Output: the surface (float points as stored, triangles) and the field arrays
 * - `FreeSurferCreatedBy` (string): the first line;
 * - `FreeSurferCenterRAS` (double, 3 components, mm): c_ras, when the file has a footer;
 * - `FreeSurferVolumeInfo` (strings): the footer's lines, when it has one;
 * - `FreeSurferCenterRASApplied` (int, 0 or 1).
 *
 * @warning Quad surfaces and the old formats are not read. A truncated file, another magic, a
 * face index out of range or a malformed footer gives an error, vtkErrorCode::FileFormatError
 * and an empty output. ApplyCenterRAS on a file without a valid footer is an error too.
 * @sa vtkFreeSurferMorphometryReader vtkMeshReader
 */
#ifndef vtkFreeSurferSurfaceReader_h
#define vtkFreeSurferSurfaceReader_h

#include "SelfSimMeshModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMMESH_EXPORT vtkFreeSurferSurfaceReader : public vtkPolyDataAlgorithm
{
public:
  static vtkFreeSurferSurfaceReader* New();
  vtkTypeMacro(vtkFreeSurferSurfaceReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// Move the points by the footer's c_ras (tkregister → scanner RAS). Default off.
  vtkSetMacro(ApplyCenterRAS, vtkTypeBool);
  vtkGetMacro(ApplyCenterRAS, vtkTypeBool);
  vtkBooleanMacro(ApplyCenterRAS, vtkTypeBool);
  ///@}

  /// Whether the file starts with the FreeSurfer triangle-surface magic.
  static bool CanReadFile(const char* fileName);

protected:
  vtkFreeSurferSurfaceReader();
  ~vtkFreeSurferSurfaceReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  vtkTypeBool ApplyCenterRAS = 0;

private:
  vtkFreeSurferSurfaceReader(const vtkFreeSurferSurfaceReader&) = delete;
  void operator=(const vtkFreeSurferSurfaceReader&) = delete;
};

#endif
