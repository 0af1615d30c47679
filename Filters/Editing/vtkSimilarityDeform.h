// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkSimilarityDeform
 * @brief Moves every similar place as one vertex is moved: a displacement at the source vertex
 * carried to each similar vertex in its matched frame and scaled by its similarity.
 *
 * Zelinka and Garland, "Similarity-based surface modelling using geodesic fans" (SGP 2004),
 * eq. 4, as Documentation/Algorithms.md §10.6 states it: the Displacement Δ at the source p is
 * written in p's frame (polar base s_p, b_p = s_p × n_p, normal n_p) and re-written at every q
 * in its matched frame (m_q = q's polar base turned by FanRotation(q) about n_q, b_q = m_q × n_q,
 * n_q), times q's similarity s(q) ∈ [0, 1]:
 * q' = q + s(q)·[m_q b_q n_q]·[s_p b_p n_p]ᵀ·Δ. With NormalOnly (the default, as the paper
 * applies it: matched directions of neighbouring vertices may disagree) only the normal part
 * moves: q' = q + s(q)·(Δ·n_p)·n_q.
 *
 * Input: a mesh with a similarity point array (SimilarityArrayName, any values in [0, 1]: from
 * vtkFanSimilarityMap, vtkSimilarityMap or elsewhere). The full transport also needs the fan
 * frames vtkFanSimilarityMap passes on (`FanPolarBase`, `FanNormal`, `FanRotation`); NormalOnly
 * uses `FanNormal` when present, else the mesh's area-weighted normals (faces oriented first).
 *
 * Output: the input with moved points (the input is not changed) and the point array
 * `SimilarityDisplacement` (3 components, mesh units): q' − q.
 *
 * @warning The source vertex is SourceVertex, or with −1 the field `FanSourceVertex`.
 * @sa vtkFanSimilarityMap vtkSimilarityPaint vtkSimilarityFilter
 */
#ifndef vtkSimilarityDeform_h
#define vtkSimilarityDeform_h

#include "SelfSimEditingModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMEDITING_EXPORT vtkSimilarityDeform : public vtkPolyDataAlgorithm
{
public:
  static vtkSimilarityDeform* New();
  vtkTypeMacro(vtkSimilarityDeform, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The point array holding the similarity in [0, 1]. Default "FanSimilarity".
  vtkSetStringMacro(SimilarityArrayName);
  vtkGetStringMacro(SimilarityArrayName);
  ///@}

  ///@{
  /// The source vertex p (a point id); −1 reads the field `FanSourceVertex`. Default −1.
  vtkSetClampMacro(SourceVertex, vtkIdType, -1, VTK_ID_MAX);
  vtkGetMacro(SourceVertex, vtkIdType);
  ///@}

  ///@{
  /// The displacement Δ of the source vertex (mesh units). Default (0, 0, 0).
  vtkSetVector3Macro(Displacement, double);
  vtkGetVector3Macro(Displacement, double);
  ///@}

  ///@{
  /// Move along the normals only (the paper's choice). Default on.
  vtkSetMacro(NormalOnly, vtkTypeBool);
  vtkGetMacro(NormalOnly, vtkTypeBool);
  vtkBooleanMacro(NormalOnly, vtkTypeBool);
  ///@}

protected:
  vtkSimilarityDeform();
  ~vtkSimilarityDeform() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* SimilarityArrayName = nullptr;
  vtkIdType SourceVertex = -1;
  double Displacement[3] = { 0.0, 0.0, 0.0 };
  vtkTypeBool NormalOnly = 1;

private:
  vtkSimilarityDeform(const vtkSimilarityDeform&) = delete;
  void operator=(const vtkSimilarityDeform&) = delete;
};

#endif
