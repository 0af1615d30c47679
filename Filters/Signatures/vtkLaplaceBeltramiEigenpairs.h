// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkLaplaceBeltramiEigenpairs
 * @brief   The smallest eigenpairs of the Laplace–Beltrami operator, stored for reuse.
 *
 * Solves −L φ = λ M φ (cotangent Laplacian L, Voronoi mass M by default) for the k smallest
 * eigenvalues with Spectra's shift-invert Lanczos (on a unit-area copy of the mesh, sparse
 * LDLT factorisations sharing one fill-reducing order). The range holding the k smallest
 * eigenvalues is cut into slices by spectrum slicing: the inertia of K − σM (Sylvester's law)
 * counts the eigenvalues below σ exactly, so each slice is solved independently (the first
 * around pyFM's small negative shift, −0.01; the others around their centres), in parallel,
 * and a Rayleigh–Ritz step on the union makes the basis M-orthonormal across slices. Meshes of
 * at most 800 points are solved densely. Eigenvalues are in mesh units⁻², eigenvectors
 * M-orthonormal, each signed so that its largest-magnitude entry is positive. A mesh with c
 * connected components has c eigenvalues ≈ 0 (constants on each component). Spectral signatures
 * (HKS, WKS) read these arrays instead of recomputing them.
 *
 * Output arrays:
 * - `Eigenvalues` (field data, vtkDoubleArray, k values, ascending, mesh units⁻²).
 * - `Eigenvectors` (point data, vtkDoubleArray, k components; 0 on points used by no face).
 *
 * @warning k is clamped (with a warning) below the number of points with area. A solver that
 * does not converge is an error naming k, the tolerance and the iterations reached.
 *
 * @sa vtkSmoothShapeDiameterSignature
 */
#ifndef vtkLaplaceBeltramiEigenpairs_h
#define vtkLaplaceBeltramiEigenpairs_h

#include "SelfSimSignaturesModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMSIGNATURES_EXPORT vtkLaplaceBeltramiEigenpairs : public vtkPolyDataAlgorithm
{
public:
  static vtkLaplaceBeltramiEigenpairs* New();
  vtkTypeMacro(vtkLaplaceBeltramiEigenpairs, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Number of eigenpairs k. Default 200, range [1, 100000].
  vtkSetClampMacro(NumberOfEigenpairs, int, 1, 100000);
  vtkGetMacro(NumberOfEigenpairs, int);
  ///@}

  ///@{
  /// When positive, k = this fraction of the number of points instead. Default 0, range [0, 1].
  vtkSetClampMacro(EigenpairFraction, double, 0.0, 1.0);
  vtkGetMacro(EigenpairFraction, double);
  ///@}

  ///@{
  /// Shift of the shift-invert transform, unit-area units. Default −0.01, range [−10, 0).
  vtkSetClampMacro(Shift, double, -10.0, -1e-12);
  vtkGetMacro(Shift, double);
  ///@}

  ///@{
  /// Relative tolerance of the Ritz values. Default 1e-10, range [1e-14, 1e-2].
  vtkSetClampMacro(Tolerance, double, 1e-14, 1e-2);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /// Restart limit of the eigensolver. Default 1000, range [1, 1000000].
  vtkSetClampMacro(MaximumIterations, int, 1, 1000000);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /// Spectrum slices solved independently; 0 (default) picks about one per 50 eigenpairs (at
  /// least 2 from k = 30), never from the thread count, so results do not depend on it.
  /// Range [0, 64].
  vtkSetClampMacro(NumberOfSlices, int, 0, 64);
  vtkGetMacro(NumberOfSlices, int);
  ///@}

  enum MassMatrices
  {
    VoronoiMass = 0,
    BarycentricMass = 1
  };
  ///@{
  /// The mass matrix: VoronoiMass (mixed Voronoi areas, default) or BarycentricMass.
  vtkSetClampMacro(MassMatrix, int, VoronoiMass, BarycentricMass);
  vtkGetMacro(MassMatrix, int);
  void SetMassMatrixToVoronoi() { this->SetMassMatrix(VoronoiMass); }
  void SetMassMatrixToBarycentric() { this->SetMassMatrix(BarycentricMass); }
  ///@}

protected:
  vtkLaplaceBeltramiEigenpairs();
  ~vtkLaplaceBeltramiEigenpairs() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfEigenpairs = 200;
  double EigenpairFraction = 0.0;
  double Shift = -0.01;
  double Tolerance = 1e-10;
  int MaximumIterations = 1000;
  int MassMatrix = 0;
  int NumberOfSlices = 0;

private:
  vtkLaplaceBeltramiEigenpairs(const vtkLaplaceBeltramiEigenpairs&) = delete;
  void operator=(const vtkLaplaceBeltramiEigenpairs&) = delete;
};

#endif
