// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkSurfaceCurveReader
 * @brief   Reads surface curves written by vtkSurfaceCurveWriter (JSON or OBJ polylines).
 *
 * Output: one polyline per curve (a closed curve repeats its first point id at the end), with
 * the point arrays the file has: `FaceId` (vtkIdTypeArray, 1), `Barycentric`, `Tangent`,
 * `Normal` (vtkDoubleArray, 3) when every point of a JSON file has them, and the cell arrays
 * `Energy` (vtkDoubleArray) and `Rank` (vtkIntArray) when every curve has them. OBJ files give
 * points and lines only; `f` lines (a mesh, not curves) are refused. The format follows the
 * extension (`.json`, `.obj`).
 *
 * @warning Errors (missing file, wrong format name, newer version, bad numbers or indices)
 * leave the output empty, with a message naming the problem.
 *
 * @sa vtkSurfaceCurveWriter vtkCurvePropagation
 */
#ifndef vtkSurfaceCurveReader_h
#define vtkSurfaceCurveReader_h

#include "SelfSimCurvesModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMCURVES_EXPORT vtkSurfaceCurveReader : public vtkPolyDataAlgorithm
{
public:
  static vtkSurfaceCurveReader* New();
  vtkTypeMacro(vtkSurfaceCurveReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read (`.json` or `.obj`). Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// The version of the JSON format written and the newest read.
  static int GetFormatVersion() { return 1; }

protected:
  vtkSurfaceCurveReader();
  ~vtkSurfaceCurveReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkSurfaceCurveReader(const vtkSurfaceCurveReader&) = delete;
  void operator=(const vtkSurfaceCurveReader&) = delete;
};

#endif
