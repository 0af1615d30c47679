// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkCurveImprint.h"

#include "selfsimCurvePolyData.h"
#include "selfsimMeshOperators.h"
#include "selfsimPolyDataConversion.h"

#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStaticPointLocator.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkCurveImprint);

namespace
{
double SegmentDistance(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::min(1.0, std::max(0.0, (x - a).dot(ab) / length2)) : 0.0;
  return (x - (a + t * ab)).norm();
}
} // namespace

vtkCurveImprint::vtkCurveImprint()
{
  this->SetNumberOfInputPorts(2);
}

int vtkCurveImprint::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkCurveImprint::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* curves = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!curves)
  {
    vtkErrorMacro(<< "No curves: connect the curves to imprint to port 1.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  selfsim::TriangleMesh mesh;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }
  const std::vector<selfsim::CurveLine> lines = selfsim::CurveLines(curves);
  // Vertex neighbours through the triangles' edges.
  const int nv = mesh.NumberOfVertices();
  std::vector<std::vector<int>> neighbours(static_cast<size_t>(nv));
  double edgeSum = 0.0;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = mesh.Faces(f, c), b = mesh.Faces(f, (c + 1) % 3);
      neighbours[static_cast<size_t>(a)].push_back(b);
      neighbours[static_cast<size_t>(b)].push_back(a);
      edgeSum += (mesh.Vertices.row(a) - mesh.Vertices.row(b)).norm();
    }
  }
  for (std::vector<int>& list : neighbours)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  const double meanEdge = mesh.NumberOfFaces() > 0 ? edgeSum / (3.0 * mesh.NumberOfFaces()) : 0.0;
  const double width = this->BandWidth > 0.0 ? this->BandWidth : 2.0 * meanEdge;
  const double depth = this->Depth > 0.0 ? this->Depth : 0.5 * width;

  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> cloudPoints;
  cloudPoints->SetDataTypeToDouble();
  for (int v = 0; v < nv; ++v)
  {
    cloudPoints->InsertNextPoint(mesh.Vertices(v, 0), mesh.Vertices(v, 1), mesh.Vertices(v, 2));
  }
  cloud->SetPoints(cloudPoints);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();

  std::vector<double> weight(static_cast<size_t>(nv), 0.0), distance(static_cast<size_t>(nv), -1.0);
  std::vector<int> owner(static_cast<size_t>(nv), -1);
  std::vector<double> curveDistance(static_cast<size_t>(nv), -1.0);
  std::vector<int> visitedBy(static_cast<size_t>(nv), -1);
  for (size_t i = 0; i < lines.size(); ++i)
  {
    const selfsim::CurveLine& line = lines[i];
    std::vector<Eigen::Vector3d> x;
    for (vtkIdType id : line.Points)
    {
      double p[3];
      curves->GetPoint(id, p);
      x.emplace_back(p[0], p[1], p[2]);
    }
    if (line.Closed && x.size() > 2)
    {
      x.push_back(x.front());
    }
    auto toCurve = [&x](const Eigen::Vector3d& point)
    {
      double best =
        x.size() == 1 ? (point - x.front()).norm() : std::numeric_limits<double>::infinity();
      for (size_t s = 0; s + 1 < x.size(); ++s)
      {
        best = std::min(best, SegmentDistance(point, x[s], x[s + 1]));
      }
      return best;
    };
    std::vector<int> stack;
    for (const Eigen::Vector3d& p : x)
    {
      const int v = static_cast<int>(locator->FindClosestPoint(p.data()));
      if (v >= 0 && visitedBy[static_cast<size_t>(v)] != static_cast<int>(i))
      {
        visitedBy[static_cast<size_t>(v)] = static_cast<int>(i);
        stack.push_back(v);
      }
    }
    while (!stack.empty())
    {
      const int v = stack.back();
      stack.pop_back();
      const double d = toCurve(mesh.Vertices.row(v).transpose());
      if (!(d < width))
      {
        continue;
      }
      const double s = d / width;
      const double w = (1.0 - s * s) * (1.0 - s * s);
      if (w > weight[static_cast<size_t>(v)] || owner[static_cast<size_t>(v)] < 0)
      {
        weight[static_cast<size_t>(v)] = w;
        distance[static_cast<size_t>(v)] = d;
        owner[static_cast<size_t>(v)] = static_cast<int>(i);
      }
      for (int u : neighbours[static_cast<size_t>(v)])
      {
        if (visitedBy[static_cast<size_t>(u)] != static_cast<int>(i))
        {
          visitedBy[static_cast<size_t>(u)] = static_cast<int>(i);
          stack.push_back(u);
        }
      }
    }
    this->UpdateProgress(0.8 * static_cast<double>(i + 1) / static_cast<double>(lines.size()));
  }

  selfsim::PassInputToOutput(input, output);
  const vtkIdType n = input->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> band, distances;
  band->SetName("CurveBand");
  band->SetNumberOfValues(n);
  band->Fill(0.0);
  distances->SetName("CurveDistance");
  distances->SetNumberOfValues(n);
  distances->Fill(-1.0);
  vtkNew<vtkIntArray> index;
  index->SetName("CurveIndex");
  index->SetNumberOfValues(n);
  index->Fill(-1);
  vtkIdType inBand = 0;
  for (int v = 0; v < nv; ++v)
  {
    const vtkIdType id = mesh.InputPointIds[v];
    band->SetValue(id, weight[static_cast<size_t>(v)]);
    distances->SetValue(id, distance[static_cast<size_t>(v)]);
    index->SetValue(id, owner[static_cast<size_t>(v)]);
    inBand += owner[static_cast<size_t>(v)] >= 0;
  }
  if (this->Mode != Attribute && inBand > 0)
  {
    const Eigen::MatrixXd normals = selfsim::VertexNormals(mesh.Vertices, mesh.Faces);
    const double sign = this->Mode == Emboss ? 1.0 : -1.0;
    vtkNew<vtkPoints> moved;
    moved->SetDataTypeToDouble();
    moved->DeepCopy(input->GetPoints());
    for (int v = 0; v < nv; ++v)
    {
      if (weight[static_cast<size_t>(v)] > 0.0)
      {
        const Eigen::Vector3d x = mesh.Vertices.row(v).transpose() +
          sign * depth * weight[static_cast<size_t>(v)] * normals.row(v).transpose();
        moved->SetPoint(mesh.InputPointIds[v], x.data());
      }
    }
    output->SetPoints(moved);
  }
  if (inBand == 0 && !lines.empty())
  {
    vtkWarningMacro(<< "No point lies within " << width << " of the curves: are they on this mesh? "
                    << "(the mean edge is " << meanEdge << ")");
  }
  output->GetPointData()->AddArray(band);
  output->GetPointData()->AddArray(distances);
  output->GetPointData()->AddArray(index);
  vtkNew<vtkIdTypeArray> count;
  count->SetName("CurveBandPoints");
  count->InsertNextValue(inBand);
  output->GetFieldData()->AddArray(count);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCurveImprint::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << this->Mode << "\n";
  os << indent << "BandWidth: " << this->BandWidth << "\n";
  os << indent << "Depth: " << this->Depth << "\n";
}
