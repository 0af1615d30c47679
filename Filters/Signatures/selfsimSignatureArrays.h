// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSignatureArrays.h
 * @brief The VTK side shared by the signature filters: explicit scales and reading or
 * computing Laplace–Beltrami eigenpairs (the multi-scale arrays are written with
 * selfsimMultiScaleArrays.h of SelfSim::Mesh).
 */
#ifndef selfsimSignatureArrays_h
#define selfsimSignatureArrays_h

#include "SelfSimSignaturesModule.h"

#include "selfsimMultiScaleArrays.h"
#include "selfsimTriangleMesh.h"
#include "vtkSpectralSignature.h"

#include <Eigen/Core>

#include <string>

class vtkAlgorithm;
class vtkDoubleArray;
class vtkLaplaceBeltramiEigenpairs;
class vtkPolyData;

/// What vtkSpectralSignature hands its subclasses.
struct vtkSpectralSignature::Spectrum
{
  selfsim::TriangleMesh Mesh;
  /// k eigenvalues, ascending (mesh units⁻²), and the #V×k M-orthonormal eigenvectors.
  Eigen::VectorXd Eigenvalues;
  Eigen::MatrixXd Eigenvectors;
  /// The filter's explicit scales (empty: use the default grid).
  Eigen::VectorXd ExplicitScales;
};

namespace selfsim
{
/// The explicit scales of a filter (nullptr or empty: none).
SELFSIMSIGNATURES_EXPORT Eigen::VectorXd ExplicitScales(vtkDoubleArray* scales);

/**
 * Eigenpairs for a spectral filter: the input's `Eigenvalues` (field) and `Eigenvectors`
 * (point) arrays when present (the output of vtkLaplaceBeltramiEigenpairs), else computed by
 * internal on a copy of input. Returns false (after reporting an error on reporter) on failure.
 */
SELFSIMSIGNATURES_EXPORT bool GetEigenpairs(vtkAlgorithm* reporter, vtkPolyData* input,
  vtkLaplaceBeltramiEigenpairs* internal, Eigen::VectorXd& eigenvalues,
  Eigen::MatrixXd& eigenvectors);
} // namespace selfsim

#endif
