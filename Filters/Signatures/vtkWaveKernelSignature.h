// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkWaveKernelSignature
 * @brief   Wave kernel signature WKS(x, e) = C_e Σ_k φ_k(x)² exp(−(e − log λ_k)²/(2σ²)).
 *
 * Aubry, Schlickewei and Cremers, "The wave kernel signature" (ICCV workshops 2011); Algorithms.md
 * §4.4 (Graus et al. 2021 eq. 3 prints φ_k² twice: a typo). C_e = 1/Σ_k exp(…) over the non-zero
 * eigenvalues, so WKS is a weighted mean of φ_k² and Σ_x M_xx WKS(x, e) = 1. Eigenpairs as for
 * vtkWaveKernelSignature. Energies (log-eigenvalue units): AubryVariant (default) NumberOfScales
 * linearly spaced in [log λ₂, log λ_max/1.02] with σ = 6·(e₂ − e₁); PyFMVariant σ = 7·(log λ_max −
 * log λ₂)/N in [log λ₂ + 2σ, log λ_max − 2σ]. With explicit energies σ comes from the variant's
 * default grid.
 *
 * Output arrays (multi-scale convention):
 * - `WKS` (point data, one component per energy, mesh units⁻²; float32 by default).
 * - `WKSScales` (field data, vtkDoubleArray): the energies e.
 * - `WKSScaleKind` (field data, vtkStringArray): `linear`.
 * - `WKSSigma` (field data, vtkDoubleArray, 1 value); `Eigenvalues` (field data) and, when
 *   computed here, `Eigenvectors` (point data).
 *
 * @sa vtkLaplaceBeltramiEigenpairs vtkWaveKernelSignature
 */
#ifndef vtkWaveKernelSignature_h
#define vtkWaveKernelSignature_h

#include "SelfSimSignaturesModule.h"
#include "vtkSpectralSignature.h"

class SELFSIMSIGNATURES_EXPORT vtkWaveKernelSignature : public vtkSpectralSignature
{
public:
  static vtkWaveKernelSignature* New();
  vtkTypeMacro(vtkWaveKernelSignature, vtkSpectralSignature);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Variants
  {
    AubryVariant = 0,
    PyFMVariant = 1
  };

  ///@{
  /// Energy grid and σ: AubryVariant (default) or PyFMVariant.
  vtkSetClampMacro(Variant, int, AubryVariant, PyFMVariant);
  vtkGetMacro(Variant, int);
  void SetVariantToAubry() { this->SetVariant(AubryVariant); }
  void SetVariantToPyFM() { this->SetVariant(PyFMVariant); }
  ///@}

protected:
  vtkWaveKernelSignature();
  ~vtkWaveKernelSignature() override;

  void ComputeSignature(const Spectrum& spectrum, vtkPolyData* output) override;

  int Variant = AubryVariant;

private:
  vtkWaveKernelSignature(const vtkWaveKernelSignature&) = delete;
  void operator=(const vtkWaveKernelSignature&) = delete;
};

#endif
