// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSimilarityDeform.h"

#include "selfsimEditingInputs.h"
#include "selfsimPolyDataConversion.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <string>

vtkStandardNewMacro(vtkSimilarityDeform);

vtkSimilarityDeform::vtkSimilarityDeform()
{
  this->SetSimilarityArrayName("FanSimilarity");
}

vtkSimilarityDeform::~vtkSimilarityDeform()
{
  this->SetSimilarityArrayName(nullptr);
}

int vtkSimilarityDeform::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message)
  {
    vtkErrorMacro(<< "No deformation: " << message << ".");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  };
  if (!input || !input->GetPoints())
  {
    return fail("no input points");
  }
  Eigen::VectorXd similarity;
  std::string problem = selfsim::ReadSimilarity(input, this->SimilarityArrayName, similarity);
  if (!problem.empty())
  {
    return fail(problem);
  }
  const vtkIdType source = selfsim::SourceVertexOf(input, this->SourceVertex);
  if (source < 0)
  {
    return fail("no source vertex: set SourceVertex to a point id, or deform the output of "
                "vtkFanSimilarityMap (its field FanSourceVertex)");
  }
  Eigen::MatrixXd normals;
  try
  {
    problem = selfsim::PointNormals(input, normals);
  }
  catch (const std::exception& error) // not only selfsim::Error: nothing may escape into VTK
  {
    problem = error.what();
  }
  if (!problem.empty())
  {
    return fail(problem);
  }
  vtkDataArray* bases = input->GetPointData()->GetArray("FanPolarBase");
  vtkDataArray* rotations = input->GetPointData()->GetArray("FanRotation");
  if (!this->NormalOnly && (!bases || !rotations || bases->GetNumberOfComponents() != 3))
  {
    return fail("moving along the matched frames needs the point arrays FanPolarBase and "
                "FanRotation (deform the output of vtkFanSimilarityMap), or NormalOnly");
  }
  const Eigen::Vector3d delta(this->Displacement);
  const Eigen::Vector3d normalAtSource = normals.row(source).transpose();
  // Δ in the source's frame (s_p, b_p = s_p × n_p, n_p).
  Eigen::Vector3d local(0.0, 0.0, delta.dot(normalAtSource));
  if (!this->NormalOnly)
  {
    const Eigen::Vector3d base(bases->GetTuple3(source));
    local = Eigen::Vector3d(
      delta.dot(base), delta.dot(base.cross(normalAtSource)), delta.dot(normalAtSource));
  }

  selfsim::PassInputToOutput(input, output);
  const vtkIdType n = input->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> moved;
  moved->SetName("SimilarityDisplacement");
  moved->SetNumberOfComponents(3);
  moved->SetNumberOfTuples(n);
  for (vtkIdType q = 0; q < n; ++q)
  {
    const Eigen::Vector3d normal = normals.row(q).transpose();
    Eigen::Vector3d offset = local.z() * normal;
    if (!this->NormalOnly)
    {
      // q's matched direction: its polar base turned by the fan rotation about its normal.
      const Eigen::Vector3d base(bases->GetTuple3(q));
      const double angle = rotations->GetComponent(q, 0);
      const Eigen::Vector3d matched = std::cos(angle) * base + std::sin(angle) * normal.cross(base);
      offset += local.x() * matched + local.y() * matched.cross(normal);
    }
    offset *= similarity[q];
    if (!offset.allFinite())
    {
      offset.setZero();
    }
    double x[3];
    input->GetPoint(q, x);
    points->SetPoint(q, x[0] + offset.x(), x[1] + offset.y(), x[2] + offset.z());
    moved->SetTuple3(q, offset.x(), offset.y(), offset.z());
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(moved);
  return 1;
}

void vtkSimilarityDeform::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SimilarityArrayName: "
     << (this->SimilarityArrayName ? this->SimilarityArrayName : "(none)") << "\n";
  os << indent << "SourceVertex: " << this->SourceVertex << "\n";
  os << indent << "Displacement: " << this->Displacement[0] << " " << this->Displacement[1] << " "
     << this->Displacement[2] << "\n";
  os << indent << "NormalOnly: " << this->NormalOnly << "\n";
}
