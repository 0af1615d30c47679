// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkWaveKernelSignature.h"

#include "selfsimSignatureArrays.h"
#include "selfsimSpectralSignatures.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkWaveKernelSignature);

vtkWaveKernelSignature::vtkWaveKernelSignature() = default;
vtkWaveKernelSignature::~vtkWaveKernelSignature() = default;

void vtkWaveKernelSignature::ComputeSignature(const Spectrum& spectrum, vtkPolyData* output)
{
  const selfsim::WaveKernelVariant variant = this->Variant == PyFMVariant
    ? selfsim::WaveKernelVariant::PyFM
    : selfsim::WaveKernelVariant::Aubry;
  double sigma = 1.0;
  Eigen::VectorXd energies =
    selfsim::WaveKernelEnergies(spectrum.Eigenvalues, this->NumberOfScales, variant, sigma);
  if (spectrum.ExplicitScales.size() > 0)
  {
    energies = spectrum.ExplicitScales; // σ stays that of the variant's default grid
  }
  const Eigen::MatrixXd wks =
    selfsim::WaveKernelSignature(spectrum.Eigenvalues, spectrum.Eigenvectors, energies, sigma);
  selfsim::AttachMultiScaleArrays(output, "WKS", wks, energies, selfsim::ScaleKind::Linear,
    this->OutputPrecision == DOUBLE_PRECISION);
  vtkNew<vtkDoubleArray> sigmaArray;
  sigmaArray->SetName("WKSSigma");
  sigmaArray->InsertNextValue(sigma);
  output->GetFieldData()->AddArray(sigmaArray);
}

void vtkWaveKernelSignature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Variant: " << (this->Variant == PyFMVariant ? "pyFM" : "Aubry") << "\n";
}
