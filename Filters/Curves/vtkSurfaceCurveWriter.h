// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkSurfaceCurveWriter
 * @brief   Writes surface curves (polylines with FaceId/Barycentric/Tangent/Normal) as JSON or
 *          OBJ polylines, for other tools; vtkSurfaceCurveReader reads both back.
 *
 * The format follows the file name's extension:
 * - `.json`: `{"format": "selfsim-surface-curves", "version": 1, "curves": [...]}`, one object
 *   per polyline with `closed` (bool), optional `energy` and `rank` (from the cell arrays
 *   `Energy`, `Rank`) and `points`: objects with `position` [x, y, z] and, when the input has
 *   them, `face` (the mesh's cell id, from `FaceId`), `barycentric` [w0, w1, w2] (weights of
 *   the cell's corners 0, 1, 2), `tangent` and `normal` (unit vectors). Numbers are written
 *   with 17 significant digits, so a read-back is exact.
 * - `.obj`: `v x y z` lines and one `l` line per curve (1-based indices; a closed curve repeats
 *   its first vertex). OBJ keeps only the 3-D points: SelfSim projects them back onto the
 *   surface when they are used as a source curve.
 * Polylines repeating their first point id at the end are closed (vtkCurvePropagation's
 * output); the file is written atomically (temporary file, then rename).
 *
 * @sa vtkSurfaceCurveReader vtkCurvePropagation
 */
#ifndef vtkSurfaceCurveWriter_h
#define vtkSurfaceCurveWriter_h

#include "SelfSimCurvesModule.h"

#include <vtkWriter.h>

class vtkPolyData;

class SELFSIMCURVES_EXPORT vtkSurfaceCurveWriter : public vtkWriter
{
public:
  static vtkSurfaceCurveWriter* New();
  vtkTypeMacro(vtkSurfaceCurveWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write, ending in `.json` or `.obj`. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  vtkPolyData* GetInput();

protected:
  vtkSurfaceCurveWriter();
  ~vtkSurfaceCurveWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;

private:
  vtkSurfaceCurveWriter(const vtkSurfaceCurveWriter&) = delete;
  void operator=(const vtkSurfaceCurveWriter&) = delete;
};

#endif
