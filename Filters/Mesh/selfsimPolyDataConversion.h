// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimPolyDataConversion.h
 * @brief The bridge between vtkPolyData and the kernel TriangleMesh, shared by all filters.
 *
 * Polygons are triangulated (vtkPolygon's ear cutting, fan fallback), triangle strips expanded,
 * vertices and lines ignored with a warning. Every input point becomes a vertex (point ids are
 * kept), so point data maps one to one.
 */
#ifndef selfsimPolyDataConversion_h
#define selfsimPolyDataConversion_h

#include "SelfSimMeshModule.h"
#include "selfsimGeometryKey.h"
#include "selfsimTriangleMesh.h"

#include <Eigen/Core>

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <string>
#include <vector>

class vtkObject;
class vtkPolyData;

class vtkDataArray;

namespace selfsim
{

enum class ConversionStatus
{
  Ok = 0,
  EmptyInput,
  NoPolygons,
  NonFiniteCoordinates,
  RepeatedPointIds,
  InvalidPointIds,
  TooLarge
};

/// The largest meshes the kernels index with 32-bit integers (sparse operators, corner ids,
/// gradients): far beyond what 24 GiB holds (Performance.md "Large meshes": 0.4 kB per vertex for
/// the lightest step), so a mesh refused here could not be processed anyway.
constexpr long long MaximumVertices = 100000000;
constexpr long long MaximumTriangles = 200000000;

struct ConversionResult
{
  ConversionStatus Status = ConversionStatus::Ok;
  /// What went wrong, phrased for the user (empty when Status is Ok).
  std::string Message;
  /// Things the user should know that did not stop the conversion.
  std::vector<std::string> Warnings;
  /// Polygon cells that repeat a point id (left out of the mesh).
  std::vector<vtkIdType> CellsWithRepeatedIds;
  vtkIdType NumberOfIgnoredVertsAndLines = 0;

  bool Ok() const { return this->Status == ConversionStatus::Ok; }
};

/**
 * Converts polys and strips of input to a triangle mesh. Polygon cells that repeat a point id
 * are an error unless allowRepeatedIds is set, in which case they are left out and listed.
 * Degenerate strip triangles (repeated ids, the usual way strips turn) are always skipped.
 */
SELFSIMMESH_EXPORT ConversionResult PolyDataToTriangleMesh(
  vtkPolyData* input, bool allowRepeatedIds, TriangleMesh& mesh);

/// A new polydata holding V as points (double) and F as triangles; no attributes.
SELFSIMMESH_EXPORT vtkSmartPointer<vtkPolyData> TriangleMeshToPolyData(
  const VertexMatrix& V, const FaceMatrix& F);

/// Copies point and cell data of input to output through the given source ids
/// (output point i takes input point pointSource[i]; likewise for cells).
SELFSIMMESH_EXPORT void CopyAttributes(vtkPolyData* input, vtkPolyData* output,
  const std::vector<vtkIdType>& pointSource, const std::vector<vtkIdType>& cellSource);

/**
 * The first step of every filter's RequestData: converts input (see PolyDataToTriangleMesh),
 * reports a failure as an error of reporter and warnings as its warnings. Returns 0 on success,
 * else the VTK error code for the filter to set (its output then stays empty).
 */
SELFSIMMESH_EXPORT unsigned long ConvertFilterInput(
  vtkObject* reporter, vtkPolyData* input, bool allowRepeatedIds, TriangleMesh& mesh);

/// The tuples of array as rows (#tuples × #components).
SELFSIMMESH_EXPORT Eigen::MatrixXd DataArrayToMatrix(vtkDataArray* array);

/// The geometry cache key of a polydata: its points and cell arrays and their modification
/// times (attribute arrays left out: painting a label keeps every cache).
SELFSIMMESH_EXPORT GeometryKey GeometryKeyOf(vtkPolyData* mesh);

/// Output = input's structure and point, cell and field data (the filters then add arrays).
SELFSIMMESH_EXPORT void PassInputToOutput(vtkPolyData* input, vtkPolyData* output);

/// The VTK error code of a failed conversion: vtkErrorCode::UserError + status, matching
/// vtkMeshValidator::InputErrorCodes.
inline unsigned long ErrorCodeFor(ConversionStatus status)
{
  return 40000ul + static_cast<unsigned long>(status); // vtkErrorCode::UserError == 40000
}

} // namespace selfsim

#endif
