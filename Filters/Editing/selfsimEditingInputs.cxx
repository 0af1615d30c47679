// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimEditingInputs.h"

#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"
#include "selfsimPolyDataConversion.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

namespace selfsim
{
std::string ReadSimilarity(vtkPolyData* input, const char* name, Eigen::VectorXd& similarity)
{
  const std::string arrayName = name ? name : "";
  vtkDataArray* array = input ? input->GetPointData()->GetArray(arrayName.c_str()) : nullptr;
  if (!array || array->GetNumberOfComponents() != 1)
  {
    return "the input has no one-component point array '" + arrayName +
      "' (run vtkFanSimilarityMap or vtkSemanticWeight, or set SimilarityArrayName)";
  }
  if (array->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    return "the point array '" + arrayName + "' has " + std::to_string(array->GetNumberOfTuples()) +
      " values for " + std::to_string(input->GetNumberOfPoints()) + " points";
  }
  similarity.resize(array->GetNumberOfTuples());
  for (vtkIdType v = 0; v < array->GetNumberOfTuples(); ++v)
  {
    const double s = array->GetComponent(v, 0);
    similarity[v] = std::isfinite(s) ? std::clamp(s, 0.0, 1.0) : 0.0;
  }
  return {};
}

vtkIdType SourceVertexOf(vtkPolyData* input, vtkIdType set)
{
  vtkIdType source = set;
  if (source < 0)
  {
    vtkDataArray* field = input->GetFieldData()->GetArray("FanSourceVertex");
    source = field && field->GetNumberOfTuples() > 0
      ? static_cast<vtkIdType>(field->GetComponent(0, 0))
      : -1;
  }
  return source >= 0 && source < input->GetNumberOfPoints() ? source : -1;
}

Eigen::MatrixXd MeshPointNormals(const TriangleMesh& mesh, vtkIdType numberOfPoints)
{
  FaceMatrix oriented;
  OrientFaces(mesh.Vertices, mesh.Faces, ComputeEdgeTopology(mesh.Faces), oriented, false);
  const Eigen::MatrixXd meshNormals =
    VertexNormals(mesh.Vertices, oriented, VertexNormalWeighting::Area);
  Eigen::MatrixXd normals = Eigen::MatrixXd::Zero(numberOfPoints, 3);
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    normals.row(mesh.InputPointIds[v]) = meshNormals.row(v);
  }
  return normals;
}

std::string PointNormals(vtkPolyData* input, Eigen::MatrixXd& normals)
{
  const vtkIdType n = input->GetNumberOfPoints();
  if (vtkDataArray* fan = input->GetPointData()->GetArray("FanNormal"))
  {
    if (fan->GetNumberOfComponents() == 3 && fan->GetNumberOfTuples() == n)
    {
      normals = DataArrayToMatrix(fan);
      return {};
    }
  }
  TriangleMesh mesh;
  const ConversionResult conversion = PolyDataToTriangleMesh(input, false, mesh);
  if (conversion.Status != ConversionStatus::Ok)
  {
    return conversion.Message;
  }
  normals = MeshPointNormals(mesh, n);
  return {};
}
} // namespace selfsim
