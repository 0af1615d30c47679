// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkFreeSurferMorphometryReader
 * @brief Attaches a FreeSurfer morphometry file (lh.curv, lh.sulc, lh.thickness, …) to the
 * surface it was made for, as a point array.
 *
 * The format (big-endian; Documentation/Algorithms.md §12.1): the magic 0xFFFFFF, the vertex
 * and face counts, one value per vertex (int32 1), then one float32 per vertex.
 *
 * Output: the input with the point array ArrayName (float, 1 component, the file's units: mm for
 * thickness, 1/mm for curvature, mm for sulcal depth), named by default after the file's
 * extension with a capital (lh.sulc → `Sulc`, lh.thickness → `Thickness`; `Morphometry` when
 * there is none).
 *
 * @warning The file must have one value per point of the input. A truncated file, another magic
 * (the old 3-byte format is not read) or a count that does not match gives an error and an empty
 * output.
 * @sa vtkFreeSurferSurfaceReader
 */
#ifndef vtkFreeSurferMorphometryReader_h
#define vtkFreeSurferMorphometryReader_h

#include "SelfSimMeshModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <string>

class SELFSIMMESH_EXPORT vtkFreeSurferMorphometryReader : public vtkPolyDataAlgorithm
{
public:
  static vtkFreeSurferMorphometryReader* New();
  vtkTypeMacro(vtkFreeSurferMorphometryReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The morphometry file. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The point array's name; empty (default) names it after the file's extension.
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}

  /// The name an empty ArrayName gives the array of fileName.
  static std::string DefaultArrayName(const char* fileName);

protected:
  vtkFreeSurferMorphometryReader();
  ~vtkFreeSurferMorphometryReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  char* ArrayName = nullptr;

private:
  vtkFreeSurferMorphometryReader(const vtkFreeSurferMorphometryReader&) = delete;
  void operator=(const vtkFreeSurferMorphometryReader&) = delete;
};

#endif
