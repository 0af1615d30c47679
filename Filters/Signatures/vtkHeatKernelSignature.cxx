// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkHeatKernelSignature.h"

#include "selfsimMeshOperators.h"
#include "selfsimSignatureArrays.h"
#include "selfsimSpectralSignatures.h"

#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkHeatKernelSignature);

vtkHeatKernelSignature::vtkHeatKernelSignature() = default;
vtkHeatKernelSignature::~vtkHeatKernelSignature() = default;

void vtkHeatKernelSignature::ComputeSignature(const Spectrum& spectrum, vtkPolyData* output)
{
  Eigen::VectorXd times = spectrum.ExplicitScales;
  if (times.size() == 0)
  {
    times = selfsim::HeatKernelTimes(spectrum.Eigenvalues, this->NumberOfScales);
  }
  const Eigen::MatrixXd hks = selfsim::HeatKernelSignature(spectrum.Eigenvalues,
    spectrum.Eigenvectors, times, this->HeatTraceScaling,
    selfsim::FaceAreas(spectrum.Mesh.Vertices, spectrum.Mesh.Faces).sum());
  selfsim::AttachMultiScaleArrays(
    output, "HKS", hks, times, selfsim::ScaleKind::Log, this->OutputPrecision == DOUBLE_PRECISION);
}

void vtkHeatKernelSignature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HeatTraceScaling: " << this->HeatTraceScaling << "\n";
}
