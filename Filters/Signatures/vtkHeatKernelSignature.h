// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkHeatKernelSignature
 * @brief   Heat kernel signature HKS(x, t) = Σ_k exp(−λ_k t) φ_k(x)² at many times.
 *
 * Sun, Ovsjanikov and Guibas, "A concise and provably informative multi-scale signature
 * based on heat diffusion" (SGP 2009); paper 000 eq. 1. The eigenpairs are read from the input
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

#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

class vtkDoubleArray;
class vtkLaplaceBeltramiEigenpairs;

class SELFSIMSIGNATURES_EXPORT vtkHeatKernelSignature : public vtkPolyDataAlgorithm
{
public:
  static vtkHeatKernelSignature* New();
  vtkTypeMacro(vtkHeatKernelSignature, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Number of default times. Default 100, range [1, 10000].
  vtkSetClampMacro(NumberOfScales, int, 1, 10000);
  vtkGetMacro(NumberOfScales, int);
  ///@}

  ///@{
  /// Explicit times (copied); nullptr (default) uses the default range.
  void SetScales(vtkDoubleArray* scales);
  vtkDoubleArray* GetScales();
  ///@}

  ///@{
  /// Divide by the heat trace (times the area). Default off.
  vtkSetMacro(HeatTraceScaling, bool);
  vtkGetMacro(HeatTraceScaling, bool);
  vtkBooleanMacro(HeatTraceScaling, bool);
  ///@}

  ///@{
  /// vtkAlgorithm::SINGLE_PRECISION (default) or DOUBLE_PRECISION storage of `HKS`.
  vtkSetClampMacro(OutputPrecision, int, SINGLE_PRECISION, DOUBLE_PRECISION);
  vtkGetMacro(OutputPrecision, int);
  ///@}

  /// The internal eigenpair filter, used when the input carries no eigenpairs.
  vtkLaplaceBeltramiEigenpairs* GetEigenpairs();

  vtkMTimeType GetMTime() override;

protected:
  vtkHeatKernelSignature();
  ~vtkHeatKernelSignature() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfScales = 100;
  bool HeatTraceScaling = false;
  int OutputPrecision = SINGLE_PRECISION;
  vtkSmartPointer<vtkDoubleArray> Scales;
  vtkSmartPointer<vtkLaplaceBeltramiEigenpairs> Eigenpairs;

private:
  vtkHeatKernelSignature(const vtkHeatKernelSignature&) = delete;
  void operator=(const vtkHeatKernelSignature&) = delete;
};

#endif
