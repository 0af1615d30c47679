// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkFreeSurferAnnotationReader
 * @brief Attaches a FreeSurfer annotation (lh.aparc.annot, lh.aparc.a2009s.annot, …) to the
 * surface it was made for: a label per vertex and the label table.
 *
 * The format (big-endian; Documentation/Algorithms.md §12.1): the vertex count, (vertex, packed
 * colour) pairs, then a colour table of version 2 or of the old format (names, R, G, B,
 * transparency); a vertex belongs to the table row whose colour R + 256·G + 65536·B it has.
 *
 * Output: the input with
 * - point `ArrayName` (int, 1 component): the row of the table, −1 for a vertex in none;
 * - field `<ArrayName>Names` (strings, one per row; "" for a row the table skips);
 * - field `<ArrayName>Colours` (unsigned char, 4 components RGBA, one tuple per row).
 *
 * @warning The file must have one vertex per point of the input. A truncated file, a vertex out
 * of range, a missing colour table or one of another version, or a count that does not match gives
 * an error and an empty output.
 * @sa vtkFreeSurferSurfaceReader vtkFreeSurferMorphometryReader vtkFreeSurferAnnotationWriter
 */
#ifndef vtkFreeSurferAnnotationReader_h
#define vtkFreeSurferAnnotationReader_h

#include "SelfSimMeshModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMMESH_EXPORT vtkFreeSurferAnnotationReader : public vtkPolyDataAlgorithm
{
public:
  static vtkFreeSurferAnnotationReader* New();
  vtkTypeMacro(vtkFreeSurferAnnotationReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The annotation file. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The point array's name (and the prefix of the table's field arrays). Default
  /// "Annotation".
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}

protected:
  vtkFreeSurferAnnotationReader();
  ~vtkFreeSurferAnnotationReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  char* ArrayName = nullptr;

private:
  vtkFreeSurferAnnotationReader(const vtkFreeSurferAnnotationReader&) = delete;
  void operator=(const vtkFreeSurferAnnotationReader&) = delete;
};

#endif
