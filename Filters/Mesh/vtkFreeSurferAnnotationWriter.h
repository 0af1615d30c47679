// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkFreeSurferAnnotationWriter
 * @brief Writes a point array of labels as a FreeSurfer annotation (lh.NAME.annot) with its
 * colour table.
 *
 * The format of vtkFreeSurferAnnotationReader (Documentation/Algorithms.md §12.1), with a colour
 * table of version 2, big-endian, atomically. The labels are the integer point array ArrayName
 * (default `Annotation`): a row of the table per value 0 … k−1, −1 for none (written as the
 * colour 0, as FreeSurfer does). The table is the field arrays `<ArrayName>Names` (strings) and
 * `<ArrayName>Colours` (unsigned char RGBA) that vtkFreeSurferAnnotationReader attaches; without
 * them, row i is named `label<i>` and gets a distinct colour. So an annotation read and written
 * back has the same labels, names and colours, and a segmentation (`SegmentId`, −1 background)
 * becomes an annotation FreeSurfer's tools show.
 *
 * @warning Labels below −1 or beyond the table, and two rows of one colour (FreeSurfer tells
 * structures apart by colour), are errors; nothing is written then.
 * @sa vtkFreeSurferAnnotationReader vtkFreeSurferSurfaceWriter
 */
#ifndef vtkFreeSurferAnnotationWriter_h
#define vtkFreeSurferAnnotationWriter_h

#include "SelfSimMeshModule.h"

#include <vtkWriter.h>

class vtkPolyData;

class SELFSIMMESH_EXPORT vtkFreeSurferAnnotationWriter : public vtkWriter
{
public:
  static vtkFreeSurferAnnotationWriter* New();
  vtkTypeMacro(vtkFreeSurferAnnotationWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The annotation file to write. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The integer point array of labels. Default `Annotation`.
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}

  vtkPolyData* GetInput();

protected:
  vtkFreeSurferAnnotationWriter();
  ~vtkFreeSurferAnnotationWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  char* ArrayName = nullptr;

private:
  vtkFreeSurferAnnotationWriter(const vtkFreeSurferAnnotationWriter&) = delete;
  void operator=(const vtkFreeSurferAnnotationWriter&) = delete;
};

#endif
