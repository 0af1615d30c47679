// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkCurvePropagation
 * @brief   The k most similar placements of a curve elsewhere on the surface (paper 000 §5).
 *
 * Input 0: the mesh with a point signature (SignatureArrayName; a multi-scale array is read at
 * the component nearest Scale in its `<Name>Scales` field array, or at the input's
 * `SimilarityScale` field value when Scale is negative, or at its middle component when there
 * is neither). Input 1: the source curve as a polydata whose points lie on or near the surface
 * (one polyline, or the points in order): each point is projected to its closest surface
 * point, unless the curve carries the point arrays `FaceId` (1 component) and `Barycentric`
 * (3), which are used as they are. The curve is closed when its polyline repeats its first
 * point id at the end, or when Closed is on.
 *
 * The curve is unrolled into the tangent plane of its first face and its shape is laid down
 * from NumberOfSeeds random faces (RandomSeed) at 8 angles; the best placements are refined by
 * L-BFGS on the rigid motion (x, y, θ) with the analytic gradient of E = Σ (φ(P_i) − φ(Q_i))²,
 * and kept in order of energy when they share no face with the source or an earlier one (see
 * selfsimCurvePropagation.h).
 *
 * Output 0, one polyline per suggestion, best first:
 * - points on the surface; point arrays `FaceId` (vtkIdTypeArray, 1), `Barycentric`
 *   (vtkDoubleArray, 3), `Tangent` (vtkDoubleArray, 3, unit, along the curve) and `Normal`
 *   (vtkDoubleArray, 3, unit, the face normal);
 * - cell array `Energy` (vtkDoubleArray, 1, signature units squared) and `Rank` (vtkIntArray, 1,
 *   from 0); field array `Energies` (vtkDoubleArray, one per suggestion).
 * Output 1: the source curve on the surface, with the same point arrays.
 *
 * @warning The curve must lie on one connected component and stay away from the boundary when
 * moved; fewer suggestions than asked come back when fewer non-overlapping placements exist.
 *
 * @sa vtkSimilarityMap vtkSmoothShapeDiameterSignature
 */
#ifndef vtkCurvePropagation_h
#define vtkCurvePropagation_h

#include "SelfSimCurvesModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMCURVES_EXPORT vtkCurvePropagation : public vtkPolyDataAlgorithm
{
public:
  static vtkCurvePropagation* New();
  vtkTypeMacro(vtkCurvePropagation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The signature point array. Default `SSDS`.
  vtkSetStringMacro(SignatureArrayName);
  vtkGetStringMacro(SignatureArrayName);
  ///@}

  ///@{
  /// The scale to read a multi-scale signature at; negative: the input's SimilarityScale, or
  /// the middle sample. Default −1.
  vtkSetMacro(Scale, double);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /// k, the number of suggestions. Default 5, range [1, 1000].
  vtkSetClampMacro(NumberOfSuggestions, int, 1, 1000);
  vtkGetMacro(NumberOfSuggestions, int);
  ///@}

  ///@{
  /// Random faces the curve is laid down from. Default 500, range [1, 1000000].
  vtkSetClampMacro(NumberOfSeeds, int, 1, 1000000);
  vtkGetMacro(NumberOfSeeds, int);
  ///@}

  ///@{
  /// Seed of the random faces. Default 1.
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Treat the curve as closed even when its polyline does not repeat its first point. Default
  /// off.
  vtkSetMacro(Closed, vtkTypeBool);
  vtkGetMacro(Closed, vtkTypeBool);
  vtkBooleanMacro(Closed, vtkTypeBool);
  ///@}

  /// The source curve (port 1).
  void SetCurveData(vtkPolyData* curve);
  void SetCurveConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkCurvePropagation();
  ~vtkCurvePropagation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* SignatureArrayName = nullptr;
  double Scale = -1.0;
  int NumberOfSuggestions = 5;
  int NumberOfSeeds = 500;
  int RandomSeed = 1;
  vtkTypeBool Closed = 0;

private:
  vtkCurvePropagation(const vtkCurvePropagation&) = delete;
  void operator=(const vtkCurvePropagation&) = delete;
};

#endif
