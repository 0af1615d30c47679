// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDescriptorStability
 * @brief   The survey's stability study (Heider et al. 2011, §4; Algorithms.md §8.9): how much
 *          descriptors change under decimation, noise and smoothing.
 *
 * From the input mesh the filter makes variants — `decimate<P>` (vtkQuadricDecimation
 * removing P % of the faces), `noise<D>` (every vertex moved along its normal by D·B times a
 * standard normal sample clamped to [−2, 2] and halved, B the bounding-box diagonal, seeded by
 * RandomSeed) and `smooth<N>` (N iterations moving each vertex a third of the way to its
 * neighbours' mean, each followed by scaling about the centroid back to the original area) —
 * computes every requested descriptor (vtkRingDescriptors, the original's ring spacing) on the
 * original and each variant, reduces both with the transform fitted on the original
 * (vtkDescriptorReduction's PCA and percentile normalisation, all components kept), maps every
 * original vertex onto the variant (closest point, barycentric interpolation) and reports, per
 * descriptor and variant, the mean and maximum over vertices of the RMS difference per
 * normalised coordinate (0 identical, 1 opposite ends of [0, 1]).
 *
 * Output: a vtkTable with columns `Descriptor`, `Variant` (vtkStringArray), `MeanDifference`,
 * `MaxDifference` (vtkDoubleArray), one row per descriptor and variant.
 *
 * AS descriptors are reduced by KL + MDS (vtkDescriptorReduction), the others by PCA.
 *
 * @warning SDF descriptors are not supported here (the SDF would be recomputed by ray casting
 * for every variant).
 *
 * @sa vtkRingDescriptors vtkDescriptorReduction
 */
#ifndef vtkDescriptorStability_h
#define vtkDescriptorStability_h

#include "SelfSimDescriptorsModule.h"

#include <vtkTableAlgorithm.h>

class SELFSIMDESCRIPTORS_EXPORT vtkDescriptorStability : public vtkTableAlgorithm
{
public:
  static vtkDescriptorStability* New();
  vtkTypeMacro(vtkDescriptorStability, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Comma-separated descriptors. Default
  /// "ND-HIST,DP-HIST,Mean-HIST,Gauss-HIST,SI-HIST,CI-HIST,Mean-VERT,Gauss-VERT".
  vtkSetStringMacro(Descriptors);
  vtkGetStringMacro(Descriptors);
  ///@}

  ///@{
  /// Comma-separated variants. Default the survey's
  /// "decimate30,decimate60,decimate80,noise0.001,noise0.0005,noise0.00025,smooth3".
  vtkSetStringMacro(Variants);
  vtkGetStringMacro(Variants);
  ///@}

  ///@{
  /// Seed of the noise. Default 1.
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

protected:
  vtkDescriptorStability();
  ~vtkDescriptorStability() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* Descriptors = nullptr;
  char* Variants = nullptr;
  int RandomSeed = 1;

private:
  vtkDescriptorStability(const vtkDescriptorStability&) = delete;
  void operator=(const vtkDescriptorStability&) = delete;
};

#endif
