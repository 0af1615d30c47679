// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkHeatKernelSignature.h"

#include "vtkLaplaceBeltramiEigenpairs.h"

#include "selfsimMeshOperators.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimSignatureArrays.h"
#include "selfsimSpectralSignatures.h"

#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>

vtkStandardNewMacro(vtkHeatKernelSignature);

vtkHeatKernelSignature::vtkHeatKernelSignature()
  : Eigenpairs(vtkSmartPointer<vtkLaplaceBeltramiEigenpairs>::New())
{
}

vtkHeatKernelSignature::~vtkHeatKernelSignature() = default;

vtkLaplaceBeltramiEigenpairs* vtkHeatKernelSignature::GetEigenpairs()
{
  return this->Eigenpairs;
}

vtkMTimeType vtkHeatKernelSignature::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Eigenpairs->GetMTime());
}

void vtkHeatKernelSignature::SetScales(vtkDoubleArray* scales)
{
  this->Scales = nullptr;
  if (scales)
  {
    this->Scales = vtkSmartPointer<vtkDoubleArray>::New();
    this->Scales->DeepCopy(scales);
  }
  this->Modified();
}

vtkDoubleArray* vtkHeatKernelSignature::GetScales()
{
  return this->Scales;
}

int vtkHeatKernelSignature::RequestData(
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
  Eigen::VectorXd eigenvalues;
  Eigen::MatrixXd eigenvectors;
  if (!selfsim::GetEigenpairs(this, input, this->Eigenpairs, eigenvalues, eigenvectors))
  {
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  this->UpdateProgress(0.8);
  Eigen::VectorXd times = selfsim::ExplicitScales(this->Scales);
  if (times.size() == 0)
  {
    times = selfsim::HeatKernelTimes(eigenvalues, this->NumberOfScales);
  }
  const Eigen::MatrixXd hks = selfsim::HeatKernelSignature(eigenvalues, eigenvectors, times,
    this->HeatTraceScaling, selfsim::FaceAreas(mesh.Vertices, mesh.Faces).sum());
  selfsim::PassInputToOutput(input, output);
  if (!input->GetPointData()->GetArray("Eigenvectors"))
  {
    output->GetPointData()->AddArray(
      this->Eigenpairs->GetOutput()->GetPointData()->GetArray("Eigenvectors"));
    output->GetFieldData()->AddArray(
      this->Eigenpairs->GetOutput()->GetFieldData()->GetArray("Eigenvalues"));
  }
  selfsim::AttachMultiScaleArrays(
    output, "HKS", hks, times, "log", this->OutputPrecision == DOUBLE_PRECISION);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkHeatKernelSignature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfScales: " << this->NumberOfScales << "\n";
  os << indent << "Scales: " << (this->Scales ? this->Scales->GetNumberOfTuples() : 0)
     << " explicit\n";
  os << indent << "HeatTraceScaling: " << this->HeatTraceScaling << "\n";
  os << indent << "OutputPrecision: " << this->OutputPrecision << "\n";
  os << indent << "Eigenpairs:\n";
  this->Eigenpairs->PrintSelf(os, indent.GetNextIndent());
}
