// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkCurveGeometryTransfer
 * @brief   Places a copy of a template geometry on every target curve, as it sits on the source
 *          curve (Algorithms.md §7.8; the rings on fingers of Graus et al. 2021, Figure 2).
 *
 * Input 0: the template, any polydata authored in place relative to the source curve (e.g. a
 * ring modelled around the finger the source curve circles). Input 1: the source curve, and
 * input 2: the target curves (vtkCurvePropagation's outputs 1 and 0: polylines whose points
 * carry `Tangent` and `Normal`; curves without them get the tangent from their points and the
 * normal is then required). Each curve's frame is taken at its first point: origin the point,
 * e₁ the tangent, e₃ the normal made orthogonal to e₁, e₂ = e₃ × e₁. A copy is mapped by
 * x ↦ o_t + s R_t R_sᵀ (x − o_s) (R = [e₁ e₂ e₃]), with s = 1 or, with ScaleByLength, the target
 * curve's length over the source's (closing segments included). With Alignment BestFit the
 * rotation and translation are instead the least-squares rigid motion (Kabsch) taking the
 * source's points onto the target's, point i onto point i (suggestions keep the source's point
 * order), which does not hang on one point's normal. Point normals and vectors of the template
 * are rotated with it (vtkTransformPolyDataFilter).
 *
 * Output: all copies appended, the template's arrays passed, plus the cell array `CurveIndex`
 * (vtkIntArray, 1: the target polyline the copy belongs to, from 0) and the field array
 * `CurveScales` (vtkDoubleArray, one s per target).
 *
 * @warning The source and target curves need at least 2 points and a normal at their first
 * point that is not parallel to their tangent; BestFit needs the same number of points on each
 * and at least 3 not on one line.
 *
 * @sa vtkCurvePropagation vtkCurveImprint
 */
#ifndef vtkCurveGeometryTransfer_h
#define vtkCurveGeometryTransfer_h

#include "SelfSimCurvesModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMCURVES_EXPORT vtkCurveGeometryTransfer : public vtkPolyDataAlgorithm
{
public:
  static vtkCurveGeometryTransfer* New();
  vtkTypeMacro(vtkCurveGeometryTransfer, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum AlignmentType
  {
    FirstPointFrame = 0, ///< the frame (tangent, normal) at each curve's first point
    BestFit = 1          ///< least-squares rigid motion over all corresponding points
  };
  ///@{
  /// How a copy is aligned with its curve: 0 FirstPointFrame, 1 BestFit (needs as many points
  /// on the target as on the source, as suggestions have). Default BestFit: one point's normal
  /// tilts copies visibly on fingers (Documentation/Architecture.md, "Curves").
  vtkSetClampMacro(Alignment, int, FirstPointFrame, BestFit);
  vtkGetMacro(Alignment, int);
  void SetAlignmentToFirstPointFrame() { this->SetAlignment(FirstPointFrame); }
  void SetAlignmentToBestFit() { this->SetAlignment(BestFit); }
  ///@}

  ///@{
  /// Scale each copy by the target curve's length over the source curve's. Default off.
  vtkSetMacro(ScaleByLength, vtkTypeBool);
  vtkGetMacro(ScaleByLength, vtkTypeBool);
  vtkBooleanMacro(ScaleByLength, vtkTypeBool);
  ///@}

  /// The template (port 0), the source curve (port 1) and the target curves (port 2).
  void SetTemplateConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetSourceCurveConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTargetCurvesConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(2, output);
  }
  void SetTemplateData(vtkPolyData* data) { this->SetInputData(0, data); }
  void SetSourceCurveData(vtkPolyData* data) { this->SetInputData(1, data); }
  void SetTargetCurvesData(vtkPolyData* data) { this->SetInputData(2, data); }

protected:
  vtkCurveGeometryTransfer();
  ~vtkCurveGeometryTransfer() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkTypeBool ScaleByLength = 0;
  int Alignment = BestFit;

private:
  vtkCurveGeometryTransfer(const vtkCurveGeometryTransfer&) = delete;
  void operator=(const vtkCurveGeometryTransfer&) = delete;
};

#endif
