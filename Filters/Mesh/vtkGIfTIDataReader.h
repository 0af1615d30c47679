// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkGIfTIDataReader
 * @brief Attaches the per-vertex data arrays of a GIfTI file (.func.gii, .shape.gii, .label.gii,
 * or a surface file's data) to the surface they were made for, as point arrays.
 *
 * Read as vtkGIfTIReader reads (every encoding, gzip-wrapped .gii.gz; Documentation/
 * Algorithms.md §12.2). Output: the input with one point array per data array that is not a
 * point set or triangle array, of the stored type, one component per column, named as
 * vtkGIfTIReader names it (nilearn's fsaverage sulc → `Sulc`), or ArrayName when the file has
 * one data array; the label table, when there is one, as the field arrays `GIfTILabelKeys`,
 * `GIfTILabelNames` and `GIfTILabelColours` (see vtkGIfTIReader), which replace a table the input
 * carries. A point array of the input with the same name is replaced too.
 *
 * @warning Every data array must have one row per input point (else the file was made for
 * another surface or hemisphere): an error and an empty output, as for a file with no data
 * arrays, a malformed file or an unknown encoding.
 * @sa vtkGIfTIReader vtkFreeSurferMorphometryReader
 */
#ifndef vtkGIfTIDataReader_h
#define vtkGIfTIDataReader_h

#include "SelfSimMeshModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMMESH_EXPORT vtkGIfTIDataReader : public vtkPolyDataAlgorithm
{
public:
  static vtkGIfTIDataReader* New();
  vtkTypeMacro(vtkGIfTIDataReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The GIfTI file. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The point array's name for a file of one data array; empty (default): from the file.
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}

protected:
  vtkGIfTIDataReader();
  ~vtkGIfTIDataReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  char* ArrayName = nullptr;

private:
  vtkGIfTIDataReader(const vtkGIfTIDataReader&) = delete;
  void operator=(const vtkGIfTIDataReader&) = delete;
};

#endif
