// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimEditingInputs.h
 * @brief What the editing filters read from their input alike: the similarity, the source
 * vertex, per-point normals (Documentation/Algorithms.md §10.6).
 */
#ifndef selfsimEditingInputs_h
#define selfsimEditingInputs_h

#include "selfsimTriangleMesh.h"

#include <vtkType.h>

#include <Eigen/Core>

#include <string>

class vtkPolyData;

namespace selfsim
{
/**
 * The point array name of input as one similarity per point, clamped to [0, 1] (not finite: 0),
 * into similarity (#points). "" on success, else why not (for the filter's error).
 */
std::string ReadSimilarity(vtkPolyData* input, const char* name, Eigen::VectorXd& similarity);

/// The source vertex: set when ≥ 0, else the field `FanSourceVertex`; −1 when neither names a
/// point of input.
vtkIdType SourceVertexOf(vtkPolyData* input, vtkIdType set);

/**
 * Unit normals per point (#points×3): the point array `FanNormal` when the input has it, else
 * MeshPointNormals of its triangles. "" on success, else why not.
 */
std::string PointNormals(vtkPolyData* input, Eigen::MatrixXd& normals);

/**
 * The area-weighted normals of mesh's triangles oriented consistently (closed parts outwards;
 * an open part keeps the orientation of its first face), per input point (numberOfPoints×3;
 * zero rows for points in no triangle).
 */
Eigen::MatrixXd MeshPointNormals(const TriangleMesh& mesh, vtkIdType numberOfPoints);
} // namespace selfsim

#endif
