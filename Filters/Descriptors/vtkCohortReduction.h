// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkCohortReduction
 * @brief   Fits one PCA reduction of a descriptor over a whole cohort from per-mesh moments, for
 * vtkDescriptorReduction to apply to every subject.
 *
 * A cohort is compared in one coordinate system when its descriptor (SSDS, HKS, a ring
 * descriptor, …) is reduced by one transform fitted on all subjects. Fitting it on the stacked
 * vertices of every mesh would need every mesh in one process; the PCA only needs the moments
 * n, Σx and Σxxᵀ (Documentation/Algorithms.md §12.4), which are summed mesh by mesh (AddMesh),
 * or computed where the meshes are (ComputeMoments) and added later (AddMoments), e.g. across
 * MPI ranks by `selfsim batch`. Each mesh's moments are summed alone, row by row, and added in
 * call order, so the fit is the same bits whatever process (or thread count) computed them.
 *
 * The transform (WriteTransform: the JSON of vtkDescriptorReduction, atomically) keeps
 * NumberOfComponents components (or those down to KeepFraction of the first eigenvalue), each
 * signed so that its largest loading is positive, and normalises each coordinate onto [0, 1] by
 * the percentile bins of a normal distribution with its variance (the vertices' values are not
 * kept to rank them). vtkDescriptorReduction in Apply mode then writes `<Descriptor>_Reduced`.
 *
 * @warning Every mesh must carry the descriptor with the same number of components; at least two
 * rows in all are needed to fit.
 * @sa vtkDescriptorReduction
 */
#ifndef vtkCohortReduction_h
#define vtkCohortReduction_h

#include "SelfSimDescriptorsModule.h"

#include <vtkObject.h>

#include <memory>

class vtkDoubleArray;
class vtkPolyData;

class SELFSIMDESCRIPTORS_EXPORT vtkCohortReduction : public vtkObject
{
public:
  static vtkCohortReduction* New();
  vtkTypeMacro(vtkCohortReduction, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The descriptor point array. Default none (required).
  vtkSetStringMacro(DescriptorArrayName);
  vtkGetStringMacro(DescriptorArrayName);
  ///@}

  ///@{
  /// Components to keep; 0 (default) keeps those down to KeepFraction of the first. Range
  /// 0–10000.
  vtkSetClampMacro(NumberOfComponents, int, 0, 10000);
  vtkGetMacro(NumberOfComponents, int);
  ///@}

  ///@{
  /// Eigenvalue fraction of the first below which components are dropped. Default 0.1, range
  /// [0, 1].
  vtkSetClampMacro(KeepFraction, double, 0.0, 1.0);
  vtkGetMacro(KeepFraction, double);
  ///@}

  /// Forgets the moments added so far.
  void Initialize();

  /// Adds the moments of mesh's descriptor array. Returns 0 (with an error) when the array is
  /// missing, has NaN or infinite values, or its component count differs from the meshes
  /// before.
  int AddMesh(vtkPolyData* mesh);

  /**
   * The moments of mesh's array arrayName: sum gets d values Σx, products d×d values Σxxᵀ (row
   * by row). Returns the row count, or −1 (with a warning: it is static) when the array is
   * missing or has NaN or infinite values.
   */
  static vtkIdType ComputeMoments(
    vtkPolyData* mesh, const char* arrayName, vtkDoubleArray* sum, vtkDoubleArray* products);

  /// Adds moments computed elsewhere (count rows, sum d values, products d×d). Returns 0 (with
  /// an error) when their sizes do not agree.
  int AddMoments(vtkIdType count, vtkDoubleArray* sum, vtkDoubleArray* products);

  /// The rows added so far.
  vtkIdType GetNumberOfRows() const;

  /// Fits the transform and writes it (atomically). Returns 0 (with an error) when there are
  /// fewer than two rows or the file cannot be written.
  int WriteTransform(const char* fileName);

protected:
  vtkCohortReduction();
  ~vtkCohortReduction() override;

  char* DescriptorArrayName = nullptr;
  int NumberOfComponents = 0;
  double KeepFraction = 0.1;

private:
  vtkCohortReduction(const vtkCohortReduction&) = delete;
  void operator=(const vtkCohortReduction&) = delete;
  struct Moments;
  std::unique_ptr<Moments> Accumulated;
};

#endif
