// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkWeightedEdit
 * @brief Smooths, roughens with Perlin noise or extrudes a mesh as much as a per-vertex weight
 * says: the semantic-aware edits of Léon et al. 2016.
 *
 * Léon, Bonneel, Lavoué and Vandeborre, "Continuous semantic description of 3D meshes" (C&G
 * 2016), §5, as Documentation/Algorithms.md §11.7 states it. With w(q) ∈ [0, 1] the weight
 * (SimilarityArrayName: vtkSemanticWeight's `SemanticWeight`, or any similarity in [0, 1]) and
 * n(q) the unit normal:
 * - Operation Smooth: Iterations steps of umbrella (uniform Laplacian) smoothing,
 *   q ← q + Relaxation·w(q)·(mean of q's neighbours − q), each step from the previous positions;
 * - Operation Noise: q' = q + w(q)·NoiseAmplitude·√area·N(q)·n(q), N the Perlin noise of
 *   vtkPerlinNoise (values in about [−1, 1]) at NoiseFrequency periods per √area, shifted by
 *   NoisePhase;
 * - Operation Extrude: q' = q + w(q)·ExtrusionDistance·√area·n(q).
 * Lengths are fractions of √area(mesh), so one setting suits meshes of any size. Edits compose by
 * chaining filters (smooth, then add noise: the paper's Figure 13(d)).
 *
 * Output: the input with the moved points (the input is not changed) and the point array
 * `SimilarityDisplacement` (double, 3 components, mesh units): q' − q.
 *
 * @warning Triangle meshes; the normals are the area-weighted normals of the faces oriented
 * consistently (closed parts outwards; an open part keeps the orientation of its first face),
 * recomputed from the input's geometry. The weight array must have one component and one value
 * per point; values outside [0, 1] are clamped, non-finite ones count as 0.
 * @sa vtkSemanticWeight vtkSimilarityPaint vtkSimilarityFilter vtkSimilarityDeform
 */
#ifndef vtkWeightedEdit_h
#define vtkWeightedEdit_h

#include "SelfSimEditingModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMEDITING_EXPORT vtkWeightedEdit : public vtkPolyDataAlgorithm
{
public:
  static vtkWeightedEdit* New();
  vtkTypeMacro(vtkWeightedEdit, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Operations
  {
    Smooth = 0,
    Noise = 1,
    Extrude = 2
  };

  ///@{
  /// The point array holding the weight in [0, 1]. Default "SemanticWeight".
  vtkSetStringMacro(SimilarityArrayName);
  vtkGetStringMacro(SimilarityArrayName);
  ///@}

  ///@{
  /// The edit: Smooth (0), Noise (1) or Extrude (2). Default Smooth.
  vtkSetClampMacro(Operation, int, Smooth, Extrude);
  vtkGetMacro(Operation, int);
  void SetOperationToSmooth() { this->SetOperation(Smooth); }
  void SetOperationToNoise() { this->SetOperation(Noise); }
  void SetOperationToExtrude() { this->SetOperation(Extrude); }
  ///@}

  ///@{
  /// Smoothing steps. Default 20, range [1, 100000].
  vtkSetClampMacro(Iterations, int, 1, 100000);
  vtkGetMacro(Iterations, int);
  ///@}

  ///@{
  /// How far one smoothing step moves towards the neighbours' mean. Default 0.5, range [0, 1].
  vtkSetClampMacro(Relaxation, double, 0.0, 1.0);
  vtkGetMacro(Relaxation, double);
  ///@}

  ///@{
  /// The noise's largest displacement, a fraction of √area (negative: inverted noise). Default
  /// 0.005, range [−1, 1].
  vtkSetClampMacro(NoiseAmplitude, double, -1.0, 1.0);
  vtkGetMacro(NoiseAmplitude, double);
  ///@}

  ///@{
  /// Noise periods per √area. Default 30, range [1e-3, 1e6].
  vtkSetClampMacro(NoiseFrequency, double, 1e-3, 1e6);
  vtkGetMacro(NoiseFrequency, double);
  ///@}

  ///@{
  /// Shift of the noise pattern, in periods (another phase gives another pattern): any finite
  /// values. Default (0, 0, 0).
  vtkSetVector3Macro(NoisePhase, double);
  vtkGetVector3Macro(NoisePhase, double);
  ///@}

  ///@{
  /// The extrusion length where the weight is 1, a fraction of √area (negative: inwards).
  /// Default 0.02, range [−1, 1].
  vtkSetClampMacro(ExtrusionDistance, double, -1.0, 1.0);
  vtkGetMacro(ExtrusionDistance, double);
  ///@}

protected:
  vtkWeightedEdit();
  ~vtkWeightedEdit() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* SimilarityArrayName = nullptr;
  int Operation = Smooth;
  int Iterations = 20;
  double Relaxation = 0.5;
  double NoiseAmplitude = 0.005;
  double NoiseFrequency = 30.0;
  double NoisePhase[3] = { 0.0, 0.0, 0.0 };
  double ExtrusionDistance = 0.02;

private:
  vtkWeightedEdit(const vtkWeightedEdit&) = delete;
  void operator=(const vtkWeightedEdit&) = delete;
};

#endif
