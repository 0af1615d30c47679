// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkSpectralSignature
 * @brief   Base of the signatures computed from Laplace–Beltrami eigenpairs (HKS, WKS).
 *
 * Reads the eigenpairs from the input (the output of vtkLaplaceBeltramiEigenpairs: field
 * `Eigenvalues`, point `Eigenvectors`) or computes them with GetEigenpairs() (set its
 * parameters there), and passes them to the output. Subclasses compute the signature and
 * attach it by the multi-scale array convention.
 *
 * @sa vtkHeatKernelSignature vtkWaveKernelSignature vtkLaplaceBeltramiEigenpairs
 */
#ifndef vtkSpectralSignature_h
#define vtkSpectralSignature_h

#include "SelfSimSignaturesModule.h"

#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

class vtkDoubleArray;
class vtkLaplaceBeltramiEigenpairs;

class SELFSIMSIGNATURES_EXPORT vtkSpectralSignature : public vtkPolyDataAlgorithm
{
public:
  vtkAbstractTypeMacro(vtkSpectralSignature, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Number of default scales. Default 100, range [1, 10000].
  vtkSetClampMacro(NumberOfScales, int, 1, 10000);
  vtkGetMacro(NumberOfScales, int);
  ///@}

  ///@{
  /// Explicit scales (copied); nullptr (default) uses the default grid.
  void SetScales(vtkDoubleArray* scales);
  vtkDoubleArray* GetScales();
  ///@}

  ///@{
  /// vtkAlgorithm::SINGLE_PRECISION (default) or DOUBLE_PRECISION storage of the signature.
  vtkSetClampMacro(OutputPrecision, int, SINGLE_PRECISION, DOUBLE_PRECISION);
  vtkGetMacro(OutputPrecision, int);
  void SetOutputPrecisionToSingle() { this->SetOutputPrecision(SINGLE_PRECISION); }
  void SetOutputPrecisionToDouble() { this->SetOutputPrecision(DOUBLE_PRECISION); }
  ///@}

  /// The internal eigenpair filter, used when the input carries no eigenpairs.
  vtkLaplaceBeltramiEigenpairs* GetEigenpairs();

  ///@{
  /// The internal eigenpair filter's NumberOfEigenpairs (default 200, range [1, 100000]), here
  /// for clients that set parameters by name only (ParaView's proxies).
  void SetNumberOfEigenpairs(int count);
  int GetNumberOfEigenpairs();
  ///@}

  vtkMTimeType GetMTime() override;

  /// The eigenpairs and mesh a subclass computes from (defined in a private header).
  struct Spectrum;

protected:
  vtkSpectralSignature();
  ~vtkSpectralSignature() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Computes the signature of spectrum and attaches its arrays to output.
  virtual void ComputeSignature(const Spectrum& spectrum, vtkPolyData* output) = 0;

  int NumberOfScales = 100;
  int OutputPrecision = SINGLE_PRECISION;
  vtkSmartPointer<vtkDoubleArray> Scales;
  vtkSmartPointer<vtkLaplaceBeltramiEigenpairs> Eigenpairs;

private:
  vtkSpectralSignature(const vtkSpectralSignature&) = delete;
  void operator=(const vtkSpectralSignature&) = delete;
};

#endif
