// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkCurveGeometryTransfer.h"

#include "selfsimCurvePolyData.h"

#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <Eigen/Dense>

#include <string>

vtkStandardNewMacro(vtkCurveGeometryTransfer);

namespace
{
struct CurveFrame
{
  Eigen::Vector3d Origin;
  Eigen::Matrix3d Axes; // columns e1, e2, e3
  double Length = 0.0;
};

Eigen::Vector3d Point(vtkPolyData* curves, vtkIdType id)
{
  double x[3];
  curves->GetPoint(id, x);
  return Eigen::Vector3d(x[0], x[1], x[2]);
}

/// The line's length and, when withAxes, the frame at its first point; "" or why not.
std::string FrameOf(
  vtkPolyData* curves, const selfsim::CurveLine& line, bool withAxes, CurveFrame& frame)
{
  if (line.Points.size() < 2)
  {
    return "has fewer than 2 points";
  }
  frame.Length = 0.0;
  for (size_t i = 0; i + 1 < line.Points.size(); ++i)
  {
    frame.Length += (Point(curves, line.Points[i + 1]) - Point(curves, line.Points[i])).norm();
  }
  if (line.Closed)
  {
    frame.Length += (Point(curves, line.Points.front()) - Point(curves, line.Points.back())).norm();
  }
  const vtkIdType first = line.Points.front();
  frame.Origin = Point(curves, first);
  frame.Axes.setIdentity();
  if (!withAxes)
  {
    return "";
  }
  vtkDataArray* tangents = curves->GetPointData()->GetArray("Tangent");
  vtkDataArray* normals = curves->GetPointData()->GetArray("Normal");
  if (!normals || normals->GetNumberOfComponents() != 3)
  {
    return "has no 3-component point array 'Normal' (vtkCurvePropagation's outputs have it; "
           "BestFit alignment does without)";
  }
  Eigen::Vector3d t;
  if (tangents && tangents->GetNumberOfComponents() == 3)
  {
    t = Eigen::Vector3d(tangents->GetComponent(first, 0), tangents->GetComponent(first, 1),
      tangents->GetComponent(first, 2));
  }
  else
  {
    const vtkIdType before = line.Closed ? line.Points.back() : first;
    t = Point(curves, line.Points[1]) - Point(curves, before);
  }
  const Eigen::Vector3d n(normals->GetComponent(first, 0), normals->GetComponent(first, 1),
    normals->GetComponent(first, 2));
  if (!(t.norm() > 0.0))
  {
    return "has no tangent at its first point";
  }
  t.normalize();
  Eigen::Vector3d e3 = n - n.dot(t) * t;
  if (!(e3.norm() > 1e-6 * std::max(1.0, n.norm())))
  {
    return "has a normal parallel to its tangent at its first point";
  }
  e3.normalize();
  frame.Axes.col(0) = t;
  frame.Axes.col(1) = e3.cross(t);
  frame.Axes.col(2) = e3;
  return "";
}
} // namespace

vtkCurveGeometryTransfer::vtkCurveGeometryTransfer()
{
  this->SetNumberOfInputPorts(3);
}

int vtkCurveGeometryTransfer::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkCurveGeometryTransfer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* shape = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* source = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* targets = vtkPolyData::GetData(inputVector[2]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message)
  {
    vtkErrorMacro(<< message);
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  };
  if (!shape || !source || !targets)
  {
    return fail(
      "Connect the template (port 0), the source curve (port 1) and the target curves (port 2).");
  }
  const std::vector<selfsim::CurveLine> sourceLines = selfsim::CurveLines(source);
  if (sourceLines.empty())
  {
    return fail("The source curve is empty.");
  }
  CurveFrame from;
  const bool withAxes = this->Alignment == FirstPointFrame;
  std::string problem = FrameOf(source, sourceLines.front(), withAxes, from);
  if (!problem.empty())
  {
    return fail("The source curve " + problem + ".");
  }
  const std::vector<selfsim::CurveLine> targetLines = targets->GetNumberOfLines() > 0
    ? selfsim::CurveLines(targets)
    : std::vector<selfsim::CurveLine>();
  if (targetLines.empty() || shape->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro(<< (targetLines.empty() ? "No target curves" : "An empty template")
                    << ": the output is empty.");
    return 1;
  }
  std::vector<CurveFrame> frames(targetLines.size());
  for (size_t i = 0; i < targetLines.size(); ++i)
  {
    problem = FrameOf(targets, targetLines[i], withAxes, frames[i]);
    if (!problem.empty())
    {
      return fail("Target curve " + std::to_string(i) + " " + problem + ".");
    }
  }
  if (this->ScaleByLength && !(from.Length > 0.0))
  {
    return fail("The source curve has length 0: ScaleByLength needs a length to divide by.");
  }
  // BestFit: the source's points, centred, for the Kabsch fits.
  const selfsim::CurveLine& sourceLine = sourceLines.front();
  Eigen::MatrixXd sourcePoints(static_cast<Eigen::Index>(sourceLine.Points.size()), 3);
  for (size_t k = 0; k < sourceLine.Points.size(); ++k)
  {
    sourcePoints.row(static_cast<Eigen::Index>(k)) =
      Point(source, sourceLine.Points[k]).transpose();
  }
  const Eigen::RowVector3d sourceCentre = sourcePoints.colwise().mean();
  vtkNew<vtkAppendPolyData> append;
  vtkNew<vtkDoubleArray> scales;
  scales->SetName("CurveScales");
  for (size_t i = 0; i < frames.size(); ++i)
  {
    const double s = this->ScaleByLength ? frames[i].Length / from.Length : 1.0;
    Eigen::Matrix3d linear = s * frames[i].Axes * from.Axes.transpose();
    Eigen::Vector3d offset = frames[i].Origin - linear * from.Origin;
    if (this->Alignment == BestFit)
    {
      const selfsim::CurveLine& line = targetLines[i];
      if (line.Points.size() != sourceLine.Points.size() || line.Points.size() < 3)
      {
        return fail("Target curve " + std::to_string(i) + " has " +
          std::to_string(line.Points.size()) + " points and the source " +
          std::to_string(sourceLine.Points.size()) +
          ": BestFit pairs them point by point (use FirstPointFrame).");
      }
      Eigen::MatrixXd targetPoints(sourcePoints.rows(), 3);
      for (size_t k = 0; k < line.Points.size(); ++k)
      {
        targetPoints.row(static_cast<Eigen::Index>(k)) = Point(targets, line.Points[k]).transpose();
      }
      const Eigen::RowVector3d targetCentre = targetPoints.colwise().mean();
      const Eigen::Matrix3d covariance = (targetPoints.rowwise() - targetCentre).transpose() *
        (sourcePoints.rowwise() - sourceCentre);
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
      if (svd.singularValues()[1] <= 1e-12 * std::max(1.0, svd.singularValues()[0]))
      {
        return fail("Target curve " + std::to_string(i) +
          " and the source lie on a line: BestFit cannot fix the rotation about it.");
      }
      Eigen::Matrix3d reflect = Eigen::Matrix3d::Identity();
      reflect(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
      linear = s * svd.matrixU() * reflect * svd.matrixV().transpose();
      offset = targetCentre.transpose() - linear * sourceCentre.transpose();
    }
    vtkNew<vtkMatrix4x4> matrix;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        matrix->SetElement(r, c, linear(r, c));
      }
      matrix->SetElement(r, 3, offset[r]);
    }
    vtkNew<vtkTransform> transform;
    transform->SetMatrix(matrix);
    vtkNew<vtkTransformPolyDataFilter> move;
    move->SetInputData(shape);
    move->SetTransform(transform);
    move->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    move->Update();
    vtkNew<vtkPolyData> copy;
    copy->ShallowCopy(move->GetOutput());
    vtkNew<vtkIntArray> index;
    index->SetName("CurveIndex");
    index->SetNumberOfValues(copy->GetNumberOfCells());
    index->Fill(static_cast<int>(i));
    copy->GetCellData()->AddArray(index);
    append->AddInputData(copy);
    scales->InsertNextValue(s);
    this->UpdateProgress(0.9 * static_cast<double>(i + 1) / static_cast<double>(frames.size()));
  }
  append->Update();
  output->ShallowCopy(append->GetOutput());
  output->GetFieldData()->AddArray(scales);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCurveGeometryTransfer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ScaleByLength: " << (this->ScaleByLength ? "On" : "Off") << "\n";
  os << indent << "Alignment: " << (this->Alignment == BestFit ? "BestFit" : "FirstPointFrame")
     << "\n";
}
