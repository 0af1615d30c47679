// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkFreeSurferSurfaceWriter
 * @brief Writes a triangle mesh as a FreeSurfer binary surface (lh.white, lh.pial, …), and
 * optionally one point array as a morphometry file beside it.
 *
 * The format of Documentation/Algorithms.md §12.1: big-endian float32 vertices and int32
 * triangles after the magic 0xFFFFFE and a "created by" line. What vtkFreeSurferSurfaceReader
 * attached is written back: the field `FreeSurferCreatedBy` (else "created by SelfSim") and the
 * volume-geometry footer `FreeSurferVolumeInfo`; points read with ApplyCenterRAS
 * (`FreeSurferCenterRASApplied` 1) are moved back by c_ras, so the file stays in tkregister
 * coordinates, as its footer says. A file read and written unchanged is the same bytes.
 *
 * With MorphometryArrayName and MorphometryFileName, that one-component point array is also
 * written as a morphometry file (float32 per vertex; the format of lh.curv, lh.sulc).
 *
 * @warning Only triangles: polygons with more corners, strips, lines and vertices are an error
 * (run vtkTriangleFilter first). Coordinates are stored as float32, as FreeSurfer does.
 * @sa vtkFreeSurferSurfaceReader vtkFreeSurferMorphometryReader vtkMeshWriter
 */
#ifndef vtkFreeSurferSurfaceWriter_h
#define vtkFreeSurferSurfaceWriter_h

#include "SelfSimMeshModule.h"

#include <vtkWriter.h>

class vtkPolyData;

class SELFSIMMESH_EXPORT vtkFreeSurferSurfaceWriter : public vtkWriter
{
public:
  static vtkFreeSurferSurfaceWriter* New();
  vtkTypeMacro(vtkFreeSurferSurfaceWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The surface file to write. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// A point array to write as a morphometry file too. Default: none.
  vtkSetStringMacro(MorphometryArrayName);
  vtkGetStringMacro(MorphometryArrayName);
  ///@}

  ///@{
  /// The morphometry file to write (with MorphometryArrayName). Default: none.
  vtkSetStringMacro(MorphometryFileName);
  vtkGetStringMacro(MorphometryFileName);
  ///@}

  vtkPolyData* GetInput();

protected:
  vtkFreeSurferSurfaceWriter();
  ~vtkFreeSurferSurfaceWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  char* MorphometryArrayName = nullptr;
  char* MorphometryFileName = nullptr;

private:
  vtkFreeSurferSurfaceWriter(const vtkFreeSurferSurfaceWriter&) = delete;
  void operator=(const vtkFreeSurferSurfaceWriter&) = delete;
};

#endif
