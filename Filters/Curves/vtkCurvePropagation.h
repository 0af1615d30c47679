// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkCurvePropagation
 * @brief   The k most similar placements of a curve elsewhere on the surface (Algorithms.md §7.6).
 *
 * Input 0: the mesh with a point signature φ (SignatureArrayName), read as
 * - the array itself when it has one component;
 * - at Scale, when Scale ≥ 0: linear in the scale grid's own variable (`<Name>ScaleKind`:
 *   linear, log or log-length) between the samples of `<Name>Scales`;
 * - else `<Name>AtSimilarityScale` when the input has it (vtkSimilarityMap's output: the
 *   perturbed signature at the model's scale, exceptions included, Algorithms.md §7.5);
 * - else at the input's `SimilarityScale` field value; else at its middle sample.
 * Input 1: the source curve, one polyline (or the points in order) on or near the surface:
 * each point is projected to its closest surface point (refused farther than
 * ProjectionTolerance), unless the curve carries the point arrays `FaceId` (input cell ids) and
 * `Barycentric` (3), used as they are. A polyline repeating its first point id at the end, or
 * Closed on, makes a closed curve.
 *
 * The curve is unrolled into the tangent plane of its first face and its shape is laid down
 * from NumberOfSeeds random faces (RandomSeed) at 8 angles; the best placements are refined by
 * L-BFGS on the rigid motion (x, y, θ) with the analytic gradient of E = Σ (φ(P_i) − φ(Q_i))²,
 * and kept in order of energy when they share no face with the source, an earlier suggestion or
 * a labeled face (AvoidLabelArrayName, e.g. the covers of accepted and rejected suggestions);
 * see selfsimCurvePropagation.h (Documentation/Algorithms.md §7.6). Output 2 marks the faces
 * each placement covers, to label them when the user accepts or rejects it (vtkSimilaritySession
 * does, Algorithms.md §7.7).
 *
 * Output 0, one polyline per suggestion, best first:
 * - points on the surface; point arrays `FaceId` (vtkIdTypeArray, 1, input cell id),
 *   `Barycentric` (vtkDoubleArray, 3), `Tangent` (vtkDoubleArray, 3, unit, along the curve) and
 *   `Normal` (vtkDoubleArray, 3, unit, the interpolated vertex normal);
 * - cell arrays `Energy` (vtkDoubleArray, 1, signature units squared) and `Rank` (vtkIntArray,
 *   1, from 0); field arrays `Energies` (vtkDoubleArray, one per suggestion) and
 *   `PropagationScale` (vtkDoubleArray, 1: the scale φ was read at, −1 for a one-component
 *   array).
 * Output 1: the source curve on the surface, with the same point arrays.
 * Output 2: the covers: the input's points and cells (no input arrays) with the cell array
 * `CurveCover` (vtkIntArray, 1): −1 for the faces the source curve crosses, k for those of the
 * suggestion of rank k, −2 elsewhere (covers share no face on triangle meshes; where a polygon
 * cell holds triangles of two covers the source, then the lower rank, keeps it); field array
 * `CurveCoverCount` (vtkIntArray, 1): the number of covers, source included.
 *
 * @warning The curve needs at least 2 points on one connected component. Placements that
 * would cross the mesh boundary are dropped, never clipped; fewer suggestions than asked come
 * back (with a warning) when fewer non-overlapping placements exist.
 *
 * @sa vtkSimilarityMap vtkSmoothShapeDiameterSignature vtkCurveGeometryTransfer vtkCurveImprint
 * vtkSurfaceCurveWriter
 */
#ifndef vtkCurvePropagation_h
#define vtkCurvePropagation_h

#include "SelfSimCurvesModule.h"

#include <vtkPolyDataAlgorithm.h>

class vtkIdList;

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
  /// k, the number of suggestions; 0 only puts the source curve on the surface (outputs 1 and
  /// 2). Default 5, range [0, 1000].
  vtkSetClampMacro(NumberOfSuggestions, int, 0, 1000);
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

  ///@{
  /// A cell array whose non-zero cells no suggestion may cover (e.g. `SimilarityLabel`, the
  /// labels of accepted and rejected suggestions); none when unset or absent. Default none.
  vtkSetStringMacro(AvoidLabelArrayName);
  vtkGetStringMacro(AvoidLabelArrayName);
  ///@}

  ///@{
  /// How far a projected curve point may be from the surface, as a fraction of the mesh's
  /// bounding-box diagonal. Default 0.05, range [0, 1e6].
  vtkSetClampMacro(ProjectionTolerance, double, 0.0, 1e6);
  vtkGetMacro(ProjectionTolerance, double);
  ///@}

  /**
   * The input cell ids that suggestion i (−1: the source curve) covers in covers (output 2 of
   * an update), the faces to label when the user accepts or rejects it. Returns 1, or 0 (list
   * emptied) for a bad index or an input that is not such an output.
   */
  static int CoverFaces(vtkPolyData* covers, int suggestion, vtkIdList* cells);
  /// CoverFaces of this filter's output 2.
  int GetCoverFaces(int suggestion, vtkIdList* cells);

  /**
   * The suggestions of output 0 with the given ranks (e.g. the accepted ones), in that order, as
   * polylines with all their arrays, into out. Returns 1, or 0 (with an error, out unchanged) for a
   * rank that is not in the output.
   */
  int GetSuggestions(vtkIdList* ranks, vtkPolyData* out);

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
  char* AvoidLabelArrayName = nullptr;
  double ProjectionTolerance = 0.05;

private:
  vtkCurvePropagation(const vtkCurvePropagation&) = delete;
  void operator=(const vtkCurvePropagation&) = delete;
};

#endif
