// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSpectralSignature.h"

#include "vtkLaplaceBeltramiEigenpairs.h"

#include "selfsimPolyDataConversion.h"
#include "selfsimSignatureArrays.h"

#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>

vtkSpectralSignature::vtkSpectralSignature()
  : Eigenpairs(vtkSmartPointer<vtkLaplaceBeltramiEigenpairs>::New())
{
}

vtkSpectralSignature::~vtkSpectralSignature() = default;

vtkLaplaceBeltramiEigenpairs* vtkSpectralSignature::GetEigenpairs()
{
  return this->Eigenpairs;
}

void vtkSpectralSignature::SetNumberOfEigenpairs(int count)
{
  this->GetEigenpairs()->SetNumberOfEigenpairs(count);
}

int vtkSpectralSignature::GetNumberOfEigenpairs()
{
  return this->GetEigenpairs()->GetNumberOfEigenpairs();
}

vtkMTimeType vtkSpectralSignature::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Eigenpairs->GetMTime());
}

void vtkSpectralSignature::SetScales(vtkDoubleArray* scales)
{
  this->Scales = nullptr;
  if (scales)
  {
    this->Scales = vtkSmartPointer<vtkDoubleArray>::New();
    this->Scales->DeepCopy(scales);
  }
  this->Modified();
}

vtkDoubleArray* vtkSpectralSignature::GetScales()
{
  return this->Scales;
}

int vtkSpectralSignature::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  Spectrum spectrum;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, spectrum.Mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }
  if (!selfsim::GetEigenpairs(
        this, input, this->Eigenpairs, spectrum.Eigenvalues, spectrum.Eigenvectors))
  {
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  this->UpdateProgress(0.8);
  spectrum.ExplicitScales = selfsim::ExplicitScales(this->Scales);
  selfsim::PassInputToOutput(input, output);
  if (!input->GetPointData()->GetArray("Eigenvectors"))
  {
    vtkPolyData* computed = this->Eigenpairs->GetOutput();
    output->GetPointData()->AddArray(computed->GetPointData()->GetArray("Eigenvectors"));
    output->GetFieldData()->AddArray(computed->GetFieldData()->GetArray("Eigenvalues"));
  }
  this->ComputeSignature(spectrum, output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSpectralSignature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfScales: " << this->NumberOfScales << "\n";
  os << indent << "Scales: " << (this->Scales ? this->Scales->GetNumberOfTuples() : 0)
     << " explicit\n";
  os << indent << "OutputPrecision: " << this->OutputPrecision << "\n";
  os << indent << "Eigenpairs:\n";
  this->Eigenpairs->PrintSelf(os, indent.GetNextIndent());
}
