// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkGIfTIReader
 * @brief Reads a GIfTI surface (.surf.gii, .gii, gzip-wrapped .gii.gz) as a triangle mesh, with
 * the per-vertex data arrays the file holds.
 *
 * GIfTI (Documentation/Algorithms.md §12.2) is read with the reference gifticlib (Debian's
 * libgiftiio): every encoding (ASCII, Base64Binary, GZipBase64Binary, ExternalFileBinary, the
 * external file relative to the GIfTI file) and both byte orders.
 *
 * Output:
 * - points: the NIFTI_INTENT_POINTSET array (float32 as stored, usually millimetres); cells: the
 *   NIFTI_INTENT_TRIANGLE array as triangles;
 * - one point array per other data array (SHAPE, LABEL, …), of the stored type (float, int,
 *   unsigned char) with one component per column, named after its metadata Name (a FreeSurfer
 *   file name such as `lh.sulc` gives `Sulc`), else `Shape`, `Label` or `Data`;
 * - field arrays `GIfTIDataSpace` and `GIfTITransformedSpace` (strings) and `GIfTITransform`
 *   (double, 16 components, row-major 4 × 4: data space → transformed space) from the point
 *   set's first coordinate system, when it has one; the points are not transformed;
 * - field arrays `GIfTILabelKeys` (int), `GIfTILabelNames` (string) and `GIfTILabelColours`
 *   (float, 4 components RGBA in [0, 1]) when the file has a label table.
 *
 * @warning The file must hold one point set of 3 float32 columns and one triangle array of 3
 * int32 columns; a file of data arrays only (.func.gii, .shape.gii) is read onto its surface with
 * vtkGIfTIDataReader. Face indices out of range, a data array whose length is not the vertex
 * count, an unknown encoding, a truncated or malformed file: an error and an empty output.
 * @sa vtkGIfTIDataReader vtkGIfTIWriter vtkMeshReader vtkFreeSurferSurfaceReader
 */
#ifndef vtkGIfTIReader_h
#define vtkGIfTIReader_h

#include "SelfSimMeshModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMMESH_EXPORT vtkGIfTIReader : public vtkPolyDataAlgorithm
{
public:
  static vtkGIfTIReader* New();
  vtkTypeMacro(vtkGIfTIReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The GIfTI file. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// Whether fileName's name is a GIfTI name (.gii or .gii.gz, any case).
  static bool CanReadFileName(const char* fileName);

protected:
  vtkGIfTIReader();
  ~vtkGIfTIReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkGIfTIReader(const vtkGIfTIReader&) = delete;
  void operator=(const vtkGIfTIReader&) = delete;
};

#endif
