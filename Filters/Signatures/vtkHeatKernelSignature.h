// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkHeatKernelSignature
 * @brief   Heat kernel signature HKS(x, t) = Σ_k exp(−λ_k t) φ_k(x)² at many times.
 *
 * Sun, Ovsjanikov and Guibas, "A concise and provably informative multi-scale signature
 * based on heat diffusion" (SGP 2009); Algorithms.md §4.3. The eigenpairs are read from the input
 * (the output of vtkLaplaceBeltramiEigenpairs: field `Eigenvalues`, point `Eigenvectors`) or
 * computed with GetEigenpairs() (set its parameters there). Default times: NumberOfScales
 * log-spaced in [4 ln 10/λ_max, 4 ln 10/λ₂], λ₂ the first non-zero eigenvalue; SetScales()
 * takes explicit times. With HeatTraceScaling every column is divided by the heat trace
 * Σ_k exp(−λ_k t) and multiplied by the mesh area (area-weighted mean 1, scale-invariant).
 *
 * Output arrays (multi-scale convention):
 * - `HKS` (point data, one component per time, mesh units⁻², or dimensionless with
 *   HeatTraceScaling; vtkFloatArray, vtkDoubleArray with OutputPrecision DOUBLE_PRECISION).
 * - `HKSScales` (field data, vtkDoubleArray): the times (mesh units²).
 * - `HKSScaleKind` (field data, vtkStringArray): `log`.
 * - `Eigenvalues` (field data) and, when computed here, `Eigenvectors` (point data).
 *
 * @sa vtkLaplaceBeltramiEigenpairs vtkWaveKernelSignature vtkSmoothShapeDiameterSignature
 */
#ifndef vtkHeatKernelSignature_h
#define vtkHeatKernelSignature_h

#include "SelfSimSignaturesModule.h"
#include "vtkSpectralSignature.h"

class SELFSIMSIGNATURES_EXPORT vtkHeatKernelSignature : public vtkSpectralSignature
{
public:
  static vtkHeatKernelSignature* New();
  vtkTypeMacro(vtkHeatKernelSignature, vtkSpectralSignature);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Divide by the heat trace (times the area). Default off.
  vtkSetMacro(HeatTraceScaling, vtkTypeBool);
  vtkGetMacro(HeatTraceScaling, vtkTypeBool);
  vtkBooleanMacro(HeatTraceScaling, vtkTypeBool);
  ///@}

protected:
  vtkHeatKernelSignature();
  ~vtkHeatKernelSignature() override;

  void ComputeSignature(const Spectrum& spectrum, vtkPolyData* output) override;

  vtkTypeBool HeatTraceScaling = false;

private:
  vtkHeatKernelSignature(const vtkHeatKernelSignature&) = delete;
  void operator=(const vtkHeatKernelSignature&) = delete;
};

#endif
