// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkGIfTIWriter
 * @brief Writes a triangle mesh and its point arrays as a GIfTI file (.surf.gii, .gii,
 * gzip-wrapped .gii.gz), or the point arrays alone (.func.gii, .shape.gii, .label.gii).
 *
 * Written with the reference gifticlib (Documentation/Algorithms.md §12.2), little-endian, every
 * array in one Encoding, atomically (a reader never sees half a file):
 * - the points as NIFTI_INTENT_POINTSET (float32, 3 columns) with the coordinate system of the
 *   field arrays `GIfTIDataSpace`, `GIfTITransformedSpace` and `GIfTITransform` that
 *   vtkGIfTIReader attaches (else NIFTI_XFORM_UNKNOWN and the identity), and the triangles as
 *   NIFTI_INTENT_TRIANGLE (int32, 3 columns), unless WriteSurface is off;
 * - with WritePointData, every numeric point array, its name as the metadata Name: integer arrays
 *   as NIFTI_INTENT_LABEL (int32; the label table from the field arrays `GIfTILabelKeys`,
 *   `GIfTILabelNames`, `GIfTILabelColours`, else one label per value, named by the value, in
 *   distinct colours), unsigned char arrays as uint8 labels the same way, floating-point arrays as
 *   float32, NIFTI_INTENT_SHAPE with one component, NIFTI_INTENT_NONE with more.
 * ExternalFileBinary puts the raw data in FILE.data beside the file. A file read by
 * vtkGIfTIReader and written back holds the same coordinates, faces and values, bit for bit.
 *
 * @warning Only triangles (run vtkTriangleFilter first); double arrays are stored as float32;
 * integer values outside int32 are an error. Nothing is written on error.
 * @sa vtkGIfTIReader vtkGIfTIDataReader vtkMeshWriter
 */
#ifndef vtkGIfTIWriter_h
#define vtkGIfTIWriter_h

#include "SelfSimMeshModule.h"

#include <vtkWriter.h>

class vtkPolyData;

class SELFSIMMESH_EXPORT vtkGIfTIWriter : public vtkWriter
{
public:
  static vtkGIfTIWriter* New();
  vtkTypeMacro(vtkGIfTIWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// GIfTI's encodings.
  enum Encodings
  {
    ASCII = 1,
    BASE64_BINARY = 2,
    GZIP_BASE64_BINARY = 3,
    EXTERNAL_FILE_BINARY = 4
  };

  ///@{
  /// The file to write (.gz: gzip-wrapped). Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The encoding of every data array. Default GZIP_BASE64_BINARY (3); range 1–4.
  vtkSetClampMacro(Encoding, int, ASCII, EXTERNAL_FILE_BINARY);
  vtkGetMacro(Encoding, int);
  void SetEncodingToASCII() { this->SetEncoding(ASCII); }
  void SetEncodingToBase64Binary() { this->SetEncoding(BASE64_BINARY); }
  void SetEncodingToGZipBase64Binary() { this->SetEncoding(GZIP_BASE64_BINARY); }
  void SetEncodingToExternalFileBinary() { this->SetEncoding(EXTERNAL_FILE_BINARY); }
  ///@}

  ///@{
  /// Write the point set and triangles. Default on; off writes the point arrays only.
  vtkSetMacro(WriteSurface, vtkTypeBool);
  vtkGetMacro(WriteSurface, vtkTypeBool);
  vtkBooleanMacro(WriteSurface, vtkTypeBool);
  ///@}

  ///@{
  /// Write the point arrays. Default on.
  vtkSetMacro(WritePointData, vtkTypeBool);
  vtkGetMacro(WritePointData, vtkTypeBool);
  vtkBooleanMacro(WritePointData, vtkTypeBool);
  ///@}

  vtkPolyData* GetInput();

protected:
  vtkGIfTIWriter();
  ~vtkGIfTIWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  int Encoding = GZIP_BASE64_BINARY;
  vtkTypeBool WriteSurface = true;
  vtkTypeBool WritePointData = true;

private:
  vtkGIfTIWriter(const vtkGIfTIWriter&) = delete;
  void operator=(const vtkGIfTIWriter&) = delete;
};

#endif
