// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkCurveImprint
 * @brief   Imprints curves into a surface: a band around each curve, as a point array and,
 *          optionally, embossed or engraved into the geometry (Algorithms.md §7.9, pattern
 *          duplication).
 *
 * Input 0: the mesh (polygons and strips are triangulated for the neighbourhoods; the output
 * keeps the input's cells). Input 1: the curves (polylines on the surface, e.g. accepted
 * suggestions from vtkCurvePropagation; a polyline repeating its first point id is closed).
 * The band of a curve is the set of vertices reached from the vertices nearest its points
 * through mesh edges while the Euclidean distance d to the curve's segments stays below
 * BandWidth (so a band does not jump to a nearby finger across a gap). Its profile is the C¹
 * bump w = (1 − (d/BandWidth)²)²; overlapping bands take the larger w. With Mode Emboss
 * (Engrave) every point moves by +w·Depth (−w·Depth) along its vertex normal.
 *
 * Output: the mesh (input arrays passed) with point arrays
 * - `CurveBand` (vtkDoubleArray, 1): w in [0, 1], 0 outside every band;
 * - `CurveDistance` (vtkDoubleArray, 1): d to the nearest curve (world units), −1 outside;
 * - `CurveIndex` (vtkIntArray, 1): the polyline whose band it is in (from 0), −1 outside;
 * and field `CurveBandPoints` (vtkIdTypeArray, 1): points in some band.
 *
 * @warning A band needs several vertices across it: when BandWidth is close to the edge length,
 * subdivide first (vtkLoopSubdivisionFilter). Normals follow the faces' winding (orient them
 * first, e.g. vtkPolyDataNormals with AutoOrientNormals, for outward embossing).
 *
 * @sa vtkCurvePropagation vtkCurveGeometryTransfer
 */
#ifndef vtkCurveImprint_h
#define vtkCurveImprint_h

#include "SelfSimCurvesModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMCURVES_EXPORT vtkCurveImprint : public vtkPolyDataAlgorithm
{
public:
  static vtkCurveImprint* New();
  vtkTypeMacro(vtkCurveImprint, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ModeType
  {
    Attribute = 0, ///< only the point arrays
    Emboss = 1,    ///< raise the band along the normals
    Engrave = 2    ///< sink it
  };

  ///@{
  /// What the imprint does: 0 Attribute, 1 Emboss, 2 Engrave. Default Emboss.
  vtkSetClampMacro(Mode, int, Attribute, Engrave);
  vtkGetMacro(Mode, int);
  void SetModeToAttribute() { this->SetMode(Attribute); }
  void SetModeToEmboss() { this->SetMode(Emboss); }
  void SetModeToEngrave() { this->SetMode(Engrave); }
  ///@}

  ///@{
  /// Half-width of the band (world units); ≤ 0: twice the mesh's mean edge length. Default −1.
  vtkSetMacro(BandWidth, double);
  vtkGetMacro(BandWidth, double);
  ///@}

  ///@{
  /// Height of the emboss or depth of the engraving at the curve (world units); ≤ 0: half the
  /// band width. Default −1.
  vtkSetMacro(Depth, double);
  vtkGetMacro(Depth, double);
  ///@}

  /// The curves (port 1).
  void SetCurvesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetCurvesData(vtkPolyData* curves) { this->SetInputData(1, curves); }

protected:
  vtkCurveImprint();
  ~vtkCurveImprint() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = Emboss;
  double BandWidth = -1.0;
  double Depth = -1.0;

private:
  vtkCurveImprint(const vtkCurveImprint&) = delete;
  void operator=(const vtkCurveImprint&) = delete;
};

#endif
