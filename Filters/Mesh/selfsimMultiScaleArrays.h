// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimMultiScaleArrays.h
 * @brief The VTK side of the multi-scale signature convention (Documentation/Algorithms.md
 * §1.1): writing `<Name>`, `<Name>Scales`, `<Name>ScaleKind` and reading them back, whole or as
 * one column at any scale. The names and kinds themselves are owned by SelfSim::Core
 * (selfsimMultiScaleSignature.h).
 */
#ifndef selfsimMultiScaleArrays_h
#define selfsimMultiScaleArrays_h

#include "SelfSimMeshModule.h"
#include "selfsimMultiScaleSignature.h"

#include <Eigen/Core>

#include <string>

class vtkDataArray;
class vtkPolyData;

namespace selfsim
{
/**
 * Attaches the point array `name` (#V×#scales values, float32 unless doublePrecision), the
 * field array `<name>Scales` and the field string array `<name>ScaleKind` to output.
 */
SELFSIMMESH_EXPORT void AttachMultiScaleArrays(vtkPolyData* output, const std::string& name,
  const Eigen::MatrixXd& values, const Eigen::VectorXd& scales, ScaleKind kind,
  bool doublePrecision);

/**
 * The point array `name` of input (empty name: the first point array that has a field array
 * `<Name>Scales`); nullptr when there is none.
 */
SELFSIMMESH_EXPORT vtkDataArray* FindMultiScaleArray(vtkPolyData* input, const std::string& name);

/// The arrays of one multi-scale signature of an input (owned by the input).
struct MultiScaleArrays
{
  vtkDataArray* Values = nullptr;
  /// nullptr when the input has no `<Name>Scales`.
  vtkDataArray* Scales = nullptr;
  ScaleKind Kind = ScaleKind::Linear;
  /// The largest modification time of the three arrays (a cache key for their contents).
  unsigned long long Time = 0;
};

/**
 * Finds values (see FindMultiScaleArray), its scales and its kind (linear when the input has
 * no `<Name>ScaleKind`). Returns "" or, when the kind is not one of the three or the number
 * of scales is not the number of components, what is wrong; requireScales also rejects a
 * missing `<Name>Scales`.
 */
SELFSIMMESH_EXPORT std::string GetMultiScaleArrays(
  vtkPolyData* input, const std::string& name, bool requireScales, MultiScaleArrays& arrays);

/// The scale values of arrays (a; empty without a `<Name>Scales`).
SELFSIMMESH_EXPORT Eigen::VectorXd MultiScaleScales(const MultiScaleArrays& arrays);

/// (The whole signature, #V×a, is DataArrayToMatrix(arrays.Values).)

/**
 * The signature at scale (linear in the kind's grid variable between the bracketing samples,
 * clamped at the ends): #V values, and the scale actually used. Returns "" or why not (no or
 * bad scales).
 */
SELFSIMMESH_EXPORT std::string MultiScaleColumnAt(
  const MultiScaleArrays& arrays, double scale, Eigen::VectorXd& column, double& usedScale);
} // namespace selfsim

#endif
