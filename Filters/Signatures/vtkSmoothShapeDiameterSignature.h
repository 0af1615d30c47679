// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkSmoothShapeDiameterSignature
 * @brief   Smoothed Shape Diameter Signature (SSDS): the shape diameter smoothed at many scales.
 *
 * Graus, Jacobson and Gingold, "Interacting with Self-Similarity" (CAD 2021), §3.1 and
 * Algorithm 1: for every scale t, SSDS_t minimises (1−t)∫(f − s)² + t∫‖Hess f‖², s the
 * per-point shape diameter, i.e. ((1−t)M + tQ) f = (1−t) M s with Q the Hessian energy with
 * natural boundary conditions (Stein et al. 2018) and M the mass matrix (Voronoi by default,
 * barycentric in the Paper preset). The mesh is scaled to unit area first, so the SSDS of a
 * scaled copy is the SSDS of the original times the scale; t = 1 is the limit (the M-weighted
 * projection of s onto the kernel of Q: its M-mean on a curved component, an affine function on
 * a flat one). The M-weighted mean of every column equals that of s.
 *
 * Scales: the default grid is uniform in log ℓ, the smoothing length, from the mean edge length
 * to the size of the mesh (t = ℓ⁴/(1 + ℓ⁴), unit-area units), so that no two columns are
 * near duplicates; the Paper grid is t = i/N (Algorithm 1); SetScales() takes any list.
 *
 * The shape diameter is computed internally with GetShapeDiameterFunction() (set its
 * parameters there), or read from the point array named by ShapeDiameterArrayName. Expensive
 * steps are cached: changing only the scales re-solves without recasting rays.
 *
 * Output arrays:
 * - `SSDS` (point data, one component per scale, mesh units; vtkFloatArray by default,
 *   vtkDoubleArray with OutputPrecision DOUBLE_PRECISION).
 * - `ShapeDiameter` and `ShapeDiameterValid` (point data) when computed internally.
 * - `SSDSScales` (field data, vtkDoubleArray, one value per scale): the t of every column.
 * - `SSDSScaleKind` (field data, vtkStringArray, 1 value): `log-length` or `linear`, the
 *   variable in which the scales are spaced and interpolated.
 *
 * @warning Needs a surface of polygons or strips; every scale solves a linear system of the
 * size of the mesh.
 *
 * @sa vtkShapeDiameterFunction
 */
#ifndef vtkSmoothShapeDiameterSignature_h
#define vtkSmoothShapeDiameterSignature_h

#include "SelfSimSignaturesModule.h"

#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

#include <memory>

class vtkDoubleArray;
class vtkShapeDiameterFunction;

class SELFSIMSIGNATURES_EXPORT vtkSmoothShapeDiameterSignature : public vtkPolyDataAlgorithm
{
public:
  static vtkSmoothShapeDiameterSignature* New();
  vtkTypeMacro(vtkSmoothShapeDiameterSignature, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ScaleGrids
  {
    PaperGrid = 0,
    LogLengthGrid = 1
  };
  enum MassMatrices
  {
    VoronoiMass = 0,
    BarycentricMass = 1
  };
  enum Solvers
  {
    DirectSolver = 0,
    AnchoredSolver = 1
  };

  ///@{
  /// Number of scales of the grids. Default 100, range [1, 10000].
  vtkSetClampMacro(NumberOfScales, int, 1, 10000);
  vtkGetMacro(NumberOfScales, int);
  ///@}

  ///@{
  /// LogLengthGrid (default) or PaperGrid (t = i/N).
  vtkSetClampMacro(ScaleGrid, int, PaperGrid, LogLengthGrid);
  vtkGetMacro(ScaleGrid, int);
  void SetScaleGridToPaper() { this->SetScaleGrid(PaperGrid); }
  void SetScaleGridToLogLength() { this->SetScaleGrid(LogLengthGrid); }
  ///@}

  ///@{
  /**
   * An explicit list of scales t in [0, 1] (copied; values are clamped) that replaces the grid;
   * SSDSScaleKind then follows ScaleGrid. nullptr (default) uses the grid.
   */
  void SetScales(vtkDoubleArray* scales);
  vtkDoubleArray* GetScales();
  ///@}

  ///@{
  /// VoronoiMass (default) or BarycentricMass (the published code's data term).
  vtkSetClampMacro(MassMatrix, int, VoronoiMass, BarycentricMass);
  vtkGetMacro(MassMatrix, int);
  void SetMassMatrixToVoronoi() { this->SetMassMatrix(VoronoiMass); }
  void SetMassMatrixToBarycentric() { this->SetMassMatrix(BarycentricMass); }
  ///@}

  ///@{
  /// AnchoredSolver (default, fast) or DirectSolver (one factorisation per scale).
  vtkSetClampMacro(Solver, int, DirectSolver, AnchoredSolver);
  vtkGetMacro(Solver, int);
  void SetSolverToDirect() { this->SetSolver(DirectSolver); }
  void SetSolverToAnchored() { this->SetSolver(AnchoredSolver); }
  ///@}

  ///@{
  /// Storage of `SSDS`: vtkAlgorithm::SINGLE_PRECISION (default) or DOUBLE_PRECISION.
  vtkSetClampMacro(OutputPrecision, int, SINGLE_PRECISION, DOUBLE_PRECISION);
  vtkGetMacro(OutputPrecision, int);
  void SetOutputPrecisionToSingle() { this->SetOutputPrecision(SINGLE_PRECISION); }
  void SetOutputPrecisionToDouble() { this->SetOutputPrecision(DOUBLE_PRECISION); }
  ///@}

  ///@{
  /// Point array holding the shape diameter; empty (default) computes it internally.
  vtkSetStringMacro(ShapeDiameterArrayName);
  vtkGetStringMacro(ShapeDiameterArrayName);
  ///@}

  /// The internal shape diameter filter (its parameters are this filter's SDF parameters).
  vtkShapeDiameterFunction* GetShapeDiameterFunction();

  /// The published code's choices: Paper grid, barycentric mass, the SDF Paper preset.
  void SetPresetToPaper();

  /// Factorisations and iterations of the last update (benchmarks and tests read them).
  vtkGetMacro(NumberOfFactorizations, int);
  vtkGetMacro(NumberOfIterations, vtkIdType);

  vtkMTimeType GetMTime() override;

protected:
  vtkSmoothShapeDiameterSignature();
  ~vtkSmoothShapeDiameterSignature() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfScales = 100;
  int ScaleGrid = LogLengthGrid;
  int MassMatrix = VoronoiMass;
  int Solver = AnchoredSolver;
  int OutputPrecision = SINGLE_PRECISION;
  char* ShapeDiameterArrayName = nullptr;
  int NumberOfFactorizations = 0;
  vtkIdType NumberOfIterations = 0;
  vtkSmartPointer<vtkDoubleArray> Scales;
  vtkSmartPointer<vtkShapeDiameterFunction> ShapeDiameter;
  // The shape diameter of the last input, keyed on its geometry and the SDF filter.
  struct ShapeDiameterCache;
  std::unique_ptr<ShapeDiameterCache> Cache;

private:
  vtkSmoothShapeDiameterSignature(const vtkSmoothShapeDiameterSignature&) = delete;
  void operator=(const vtkSmoothShapeDiameterSignature&) = delete;
};

#endif
