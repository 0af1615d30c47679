// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimCurvePolyData.h
 * @brief Surface curves to and from vtkPolyData polylines, shared by the curve filters, reader
 * and writer (private: VTK on one side, the kernel's SurfaceCurve on the other).
 *
 * A curve polydata holds one polyline per curve; a polyline that repeats its first point id at
 * the end is closed. Point arrays: `FaceId` (vtkIdTypeArray, input cell id), `Barycentric`
 * (vtkDoubleArray, 3, weights of the triangle's corners), `Tangent` and `Normal`
 * (vtkDoubleArray, 3, unit).
 */
#ifndef selfsimCurvePolyData_h
#define selfsimCurvePolyData_h

#include "SelfSimCurvesModule.h"
#include "selfsimSurfaceCurve.h"
#include "selfsimTriangleMesh.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace selfsim
{
/// One polyline of a curve polydata: its point ids in order, and whether it closes.
struct CurveLine
{
  std::vector<vtkIdType> Points;
  bool Closed = false;
};

/// The polylines of curves, or all its points in order as one open curve when it has no lines.
SELFSIMCURVES_EXPORT std::vector<CurveLine> CurveLines(vtkPolyData* curves);

/// An empty curve polydata: double points, a line array and the four point arrays.
SELFSIMCURVES_EXPORT vtkSmartPointer<vtkPolyData> NewCurvePolyData();

/**
 * Appends curve as one polyline to out (from NewCurvePolyData): 3-D points, FaceId as input
 * cell ids, Barycentric, Tangent (central differences, one-sided at an open curve's ends) and
 * Normal (the mesh's vertex normals, #V×3, interpolated and normalised).
 */
SELFSIMCURVES_EXPORT void AppendSurfaceCurve(const CurveSurface& surface, const TriangleMesh& mesh,
  const Eigen::MatrixXd& vertexNormals, const SurfaceCurve& curve, vtkPolyData* out);

/// For every input cell: the triangle of mesh it became, −1 when none, −2 when several.
SELFSIMCURVES_EXPORT std::vector<int> TriangleOfCell(
  const TriangleMesh& mesh, vtkIdType numberOfCells);

/**
 * The line of curves as surface points: its FaceId (input cell ids, through triangleOfCell)
 * and Barycentric arrays when both are present, else each point projected to the closest
 * surface point, refused when farther than tolerance. "" on success, else why.
 */
SELFSIMCURVES_EXPORT std::string ToSurfaceCurve(vtkPolyData* curves, const CurveLine& line,
  const CurveSurface& surface, const std::vector<int>& triangleOfCell, double tolerance,
  SurfaceCurve& out);

/**
 * The polylines `which` (indices into CurveLines(curves)) of curves, in that order, with their
 * point arrays and cell arrays; returns null, with the bad index in why, when one is out of range.
 */
SELFSIMCURVES_EXPORT vtkSmartPointer<vtkPolyData> ExtractCurves(
  vtkPolyData* curves, const std::vector<int>& which, std::string* why = nullptr);

/// The input cell ids of the faces of cover, each once, in order of first appearance.
SELFSIMCURVES_EXPORT std::vector<vtkIdType> CoverCells(
  const TriangleMesh& mesh, const CurveCover& cover);
} // namespace selfsim

#endif
