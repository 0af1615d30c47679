// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkLaplaceBeltramiEigenpairs.h"

#include "selfsimLaplaceBeltrami.h"
#include "selfsimPolyDataConversion.h"

#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkLaplaceBeltramiEigenpairs);

vtkLaplaceBeltramiEigenpairs::vtkLaplaceBeltramiEigenpairs() = default;
vtkLaplaceBeltramiEigenpairs::~vtkLaplaceBeltramiEigenpairs() = default;

int vtkLaplaceBeltramiEigenpairs::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  selfsim::TriangleMesh mesh;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }
  this->UpdateProgress(0.05);

  selfsim::EigenpairOptions options;
  options.Count = this->EigenpairFraction > 0.0
    ? std::max(1, static_cast<int>(std::lround(this->EigenpairFraction * mesh.NumberOfVertices())))
    : this->NumberOfEigenpairs;
  options.Shift = this->Shift;
  options.Tolerance = this->Tolerance;
  options.MaximumIterations = this->MaximumIterations;
  options.Slices = this->NumberOfSlices;
  options.Mass =
    this->MassMatrix == 1 ? selfsim::MassMatrixType::Barycentric : selfsim::MassMatrixType::Voronoi;
  const selfsim::EigenpairResult result =
    selfsim::LaplaceBeltramiEigenpairs(mesh.Vertices, mesh.Faces, options);
  if (!result.Converged)
  {
    vtkErrorMacro(<< "No eigenpairs: " << result.Message << ".");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  if (!result.Message.empty())
  {
    vtkWarningMacro(<< result.Message << ".");
  }

  selfsim::PassInputToOutput(input, output);
  const Eigen::Index k = result.Values.size();
  vtkNew<vtkDoubleArray> values;
  values->SetName("Eigenvalues");
  values->SetNumberOfValues(k);
  for (Eigen::Index j = 0; j < k; ++j)
  {
    values->SetValue(j, result.Values[j]);
  }
  output->GetFieldData()->AddArray(values);
  vtkNew<vtkDoubleArray> vectors;
  vectors->SetName("Eigenvectors");
  vectors->SetNumberOfComponents(static_cast<int>(k));
  vectors->SetNumberOfTuples(mesh.NumberOfVertices());
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    for (Eigen::Index j = 0; j < k; ++j)
    {
      vectors->SetTypedComponent(v, static_cast<int>(j), result.Vectors(v, j));
    }
  }
  output->GetPointData()->AddArray(vectors);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkLaplaceBeltramiEigenpairs::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfEigenpairs: " << this->NumberOfEigenpairs << "\n";
  os << indent << "EigenpairFraction: " << this->EigenpairFraction << "\n";
  os << indent << "Shift: " << this->Shift << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "NumberOfSlices: " << this->NumberOfSlices << "\n";
  os << indent << "MassMatrix: " << (this->MassMatrix == 1 ? "Barycentric" : "Voronoi") << "\n";
}
