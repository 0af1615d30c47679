// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkWaveKernelSignature.h"

#include "vtkLaplaceBeltramiEigenpairs.h"

#include "selfsimPolyDataConversion.h"
#include "selfsimSignatureArrays.h"
#include "selfsimSpectralSignatures.h"

#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>

vtkStandardNewMacro(vtkWaveKernelSignature);

vtkWaveKernelSignature::vtkWaveKernelSignature()
  : Eigenpairs(vtkSmartPointer<vtkLaplaceBeltramiEigenpairs>::New())
{
}

vtkWaveKernelSignature::~vtkWaveKernelSignature() = default;

vtkLaplaceBeltramiEigenpairs* vtkWaveKernelSignature::GetEigenpairs()
{
  return this->Eigenpairs;
}

vtkMTimeType vtkWaveKernelSignature::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Eigenpairs->GetMTime());
}

void vtkWaveKernelSignature::SetScales(vtkDoubleArray* scales)
{
  this->Scales = nullptr;
  if (scales)
  {
    this->Scales = vtkSmartPointer<vtkDoubleArray>::New();
    this->Scales->DeepCopy(scales);
  }
  this->Modified();
}

vtkDoubleArray* vtkWaveKernelSignature::GetScales()
{
  return this->Scales;
}

int vtkWaveKernelSignature::RequestData(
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
  const selfsim::WaveKernelVariant variant =
    this->Variant == PYFM ? selfsim::WaveKernelVariant::PyFM : selfsim::WaveKernelVariant::Aubry;
  double sigma = 1.0;
  Eigen::VectorXd energies =
    selfsim::WaveKernelEnergies(eigenvalues, this->NumberOfScales, variant, sigma);
  const Eigen::VectorXd explicitEnergies = selfsim::ExplicitScales(this->Scales);
  if (explicitEnergies.size() > 0)
  {
    energies = explicitEnergies;
  }
  const Eigen::MatrixXd wks =
    selfsim::WaveKernelSignature(eigenvalues, eigenvectors, energies, sigma);
  selfsim::PassInputToOutput(input, output);
  if (!input->GetPointData()->GetArray("Eigenvectors"))
  {
    output->GetPointData()->AddArray(
      this->Eigenpairs->GetOutput()->GetPointData()->GetArray("Eigenvectors"));
    output->GetFieldData()->AddArray(
      this->Eigenpairs->GetOutput()->GetFieldData()->GetArray("Eigenvalues"));
  }
  selfsim::AttachMultiScaleArrays(
    output, "WKS", wks, energies, "linear", this->OutputPrecision == DOUBLE_PRECISION);
  vtkNew<vtkDoubleArray> sigmaArray;
  sigmaArray->SetName("WKSSigma");
  sigmaArray->InsertNextValue(sigma);
  output->GetFieldData()->AddArray(sigmaArray);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkWaveKernelSignature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfScales: " << this->NumberOfScales << "\n";
  os << indent << "Scales: " << (this->Scales ? this->Scales->GetNumberOfTuples() : 0)
     << " explicit\n";
  os << indent << "Variant: " << (this->Variant == PYFM ? "pyFM" : "Aubry") << "\n";
  os << indent << "OutputPrecision: " << this->OutputPrecision << "\n";
  os << indent << "Eigenpairs:\n";
  this->Eigenpairs->PrintSelf(os, indent.GetNextIndent());
}
