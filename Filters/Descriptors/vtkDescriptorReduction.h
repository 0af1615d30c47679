// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDescriptorReduction
 * @brief   PCA reduction and percentile normalisation of a descriptor array, fitted or applied.
 *
 * The survey's step 2–3 (Algorithms.md §8.6–8.8): PCA over all vertices of a
 * descriptor point array (e.g. `ND_HIST` from vtkRingDescriptors), keeping components while
 * their eigenvalue is at least KeepFraction of the first (or NumberOfComponents), the first
 * signed to correlate positively with the mean curvature (Gaussian curvature for `Gauss_*`
 * descriptors); then each coordinate mapped onto [0, 1] by the percentile bins 0, 10, 30, 70,
 * 90, 100 % with the bend (0–3 applications of the normalised eq. 1) closest to a line.
 * AS descriptors (`*_AS`: mean and standard deviation per ring) are embedded instead as the
 * survey prescribes: symmetrised Kullback–Leibler divergences of the per-ring normal
 * distributions, classical MDS on 5R landmarks chosen by farthest-point sampling, landmark MDS
 * (de Silva & Tenenbaum) for every vertex, the same keep rule, orientation and normalisation.
 * In Fit mode the transform is computed from this mesh and, if TransformFileName is set,
 * written there (JSON, atomically); in Apply mode it is read from TransformFileName and applied,
 * so that a cohort of meshes is compared in one coordinate system (values beyond the fitted
 * range are clamped to [0, 1]).
 *
 * Output arrays (the input's arrays passed through):
 * - `<Descriptor>_Reduced` (point, vtkDoubleArray, k components `C1` … `Ck`, in [0, 1]).
 * - `<Descriptor>_Eigenvalues` (field, vtkDoubleArray, largest first): PCA's d eigenvalues,
 *   or for AS the 5R eigenvalues of the landmarks' doubly centred divergence matrix.
 *
 * @warning An AS array must have an even number of components ((mean, deviation) pairs).
 *
 * @sa vtkRingDescriptors
 */
#ifndef vtkDescriptorReduction_h
#define vtkDescriptorReduction_h

#include "SelfSimDescriptorsModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMDESCRIPTORS_EXPORT vtkDescriptorReduction : public vtkPolyDataAlgorithm
{
public:
  static vtkDescriptorReduction* New();
  vtkTypeMacro(vtkDescriptorReduction, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The descriptor point array. Default none (required).
  vtkSetStringMacro(DescriptorArrayName);
  vtkGetStringMacro(DescriptorArrayName);
  ///@}

  enum
  {
    Fit = 0,
    Apply = 1
  };
  ///@{
  /// Fit (0) a transform to this mesh or Apply (1) the one in TransformFileName. Default Fit.
  vtkSetClampMacro(Mode, int, Fit, Apply);
  vtkGetMacro(Mode, int);
  void SetModeToFit() { this->SetMode(Fit); }
  void SetModeToApply() { this->SetMode(Apply); }
  ///@}

  ///@{
  /// The transform file (JSON): written in Fit mode when set, read in Apply mode. Default none.
  vtkSetStringMacro(TransformFileName);
  vtkGetStringMacro(TransformFileName);
  ///@}

  ///@{
  /// Keep components whose eigenvalue is at least this fraction of the first. Default 0.1
  /// (the survey), range [0, 1].
  vtkSetClampMacro(KeepFraction, double, 0.0, 1.0);
  vtkGetMacro(KeepFraction, double);
  ///@}

  ///@{
  /// A fixed number of components instead; 0 uses KeepFraction. Default 0, range [0, 10000].
  vtkSetClampMacro(NumberOfComponents, int, 0, 10000);
  vtkGetMacro(NumberOfComponents, int);
  ///@}

protected:
  vtkDescriptorReduction();
  ~vtkDescriptorReduction() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* DescriptorArrayName = nullptr;
  int Mode = Fit;
  char* TransformFileName = nullptr;
  double KeepFraction = 0.1;
  int NumberOfComponents = 0;

private:
  vtkDescriptorReduction(const vtkDescriptorReduction&) = delete;
  void operator=(const vtkDescriptorReduction&) = delete;
};

#endif
