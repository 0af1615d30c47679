// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkCurvePropagation.h"

#include "selfsimCurvePropagation.h"
#include "selfsimMeshOperators.h"
#include "selfsimPolyDataConversion.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkCurvePropagation);

namespace
{
/// Appends curve as one polyline to out with its point arrays.
void AppendCurve(const selfsim::CurveSurface& surface, const selfsim::TriangleMesh& mesh,
  const Eigen::MatrixXd& faceNormals, const selfsim::SurfaceCurve& curve, vtkPolyData* out)
{
  vtkPoints* points = out->GetPoints();
  auto* faceIds = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("FaceId"));
  auto* barycentric = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("Barycentric"));
  auto* tangents = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("Tangent"));
  auto* normals = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("Normal"));
  const size_t n = curve.Points.size();
  std::vector<Eigen::Vector3d> x;
  for (const selfsim::SurfacePoint& p : curve.Points)
  {
    x.push_back(surface.Position(p));
  }
  vtkNew<vtkIdList> line;
  for (size_t i = 0; i < n; ++i)
  {
    const vtkIdType id = points->InsertNextPoint(x[i].data());
    line->InsertNextId(id);
    const selfsim::SurfacePoint& p = curve.Points[i];
    faceIds->InsertNextValue(mesh.InputCellIds[p.Face]);
    barycentric->InsertNextTuple(p.Barycentric.data());
    // Along the curve: central differences, one-sided at the ends of an open curve.
    const size_t before = i > 0 ? i - 1 : (curve.Closed ? n - 1 : 0);
    const size_t after = i + 1 < n ? i + 1 : (curve.Closed ? 0 : n - 1);
    Eigen::Vector3d t = x[after] - x[before];
    t = t.norm() > 0.0 ? Eigen::Vector3d(t.normalized()) : Eigen::Vector3d::Zero();
    tangents->InsertNextTuple(t.data());
    const Eigen::Vector3d normal = faceNormals.row(p.Face).transpose();
    normals->InsertNextTuple(normal.data());
  }
  if (curve.Closed && n > 2)
  {
    line->InsertNextId(line->GetId(0));
  }
  out->GetLines()->InsertNextCell(line);
}

vtkSmartPointer<vtkPolyData> NewCurves()
{
  vtkNew<vtkPolyData> out;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  out->SetPoints(points);
  vtkNew<vtkCellArray> lines;
  out->SetLines(lines);
  vtkNew<vtkIdTypeArray> faceIds;
  faceIds->SetName("FaceId");
  out->GetPointData()->AddArray(faceIds);
  for (const char* name : { "Barycentric", "Tangent", "Normal" })
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->SetNumberOfComponents(3);
    out->GetPointData()->AddArray(array);
  }
  return out;
}
} // namespace

vtkCurvePropagation::vtkCurvePropagation()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->SetSignatureArrayName("SSDS");
}

vtkCurvePropagation::~vtkCurvePropagation()
{
  this->SetSignatureArrayName(nullptr);
}

void vtkCurvePropagation::SetCurveData(vtkPolyData* curve)
{
  this->SetInputData(1, curve);
}

int vtkCurvePropagation::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  (void)port;
  return 1;
}

int vtkCurvePropagation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* curveInput = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* sourceOutput = vtkPolyData::GetData(outputVector, 1);
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message)
  {
    vtkErrorMacro(<< message);
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  };
  if (!curveInput || curveInput->GetNumberOfPoints() == 0)
  {
    return fail("No source curve: connect a polydata with the curve's points to port 1.");
  }
  const std::string name = this->SignatureArrayName ? this->SignatureArrayName : "";
  vtkDataArray* signature = name.empty() ? nullptr : input->GetPointData()->GetArray(name.c_str());
  if (!signature)
  {
    return fail("The mesh has no point array '" + name +
      "': compute a signature first (e.g. vtkSmoothShapeDiameterSignature) or set SignatureArrayName.");
  }
  // The component: nearest to Scale (or the similarity model's scale) in <Name>Scales.
  int component = signature->GetNumberOfComponents() / 2;
  vtkDataArray* scales = input->GetFieldData()->GetArray((name + "Scales").c_str());
  double scale = this->Scale;
  if (scale < 0.0 && input->GetFieldData()->GetArray("SimilarityScale"))
  {
    scale = input->GetFieldData()->GetArray("SimilarityScale")->GetComponent(0, 0);
  }
  if (scales && scale >= 0.0 && scales->GetNumberOfTuples() == signature->GetNumberOfComponents())
  {
    double best = std::numeric_limits<double>::infinity();
    for (vtkIdType j = 0; j < scales->GetNumberOfTuples(); ++j)
    {
      const double gap = std::abs(std::log(std::max(scales->GetComponent(j, 0), 1e-300)) -
        std::log(std::max(scale, 1e-300)));
      if (gap < best)
      {
        best = gap;
        component = static_cast<int>(j);
      }
    }
  }
  selfsim::TriangleMesh mesh;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }
  Eigen::VectorXd phi(mesh.NumberOfVertices());
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    phi[v] = signature->GetComponent(mesh.InputPointIds[v], component);
  }
  if (!phi.allFinite())
  {
    return fail("'" + name + "' holds values that are not finite.");
  }
  const selfsim::CurveSurface surface(mesh.Vertices, mesh.Faces);

  // The source curve: its polyline order (or the point order), projected or as given.
  std::vector<vtkIdType> order;
  bool closed = this->Closed != 0;
  if (curveInput->GetNumberOfLines() > 0)
  {
    vtkNew<vtkIdList> ids;
    curveInput->GetLines()->InitTraversal();
    curveInput->GetLines()->GetNextCell(ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      order.push_back(ids->GetId(i));
    }
    if (order.size() > 2 && order.front() == order.back())
    {
      order.pop_back();
      closed = true;
    }
  }
  else
  {
    for (vtkIdType i = 0; i < curveInput->GetNumberOfPoints(); ++i)
    {
      order.push_back(i);
    }
  }
  vtkDataArray* givenFaces = curveInput->GetPointData()->GetArray("FaceId");
  vtkDataArray* givenWeights = curveInput->GetPointData()->GetArray("Barycentric");
  const bool given = givenFaces && givenWeights && givenWeights->GetNumberOfComponents() == 3;
  std::vector<int> triangleOfCell;
  if (given)
  {
    triangleOfCell.assign(static_cast<size_t>(input->GetNumberOfCells()), -1);
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      int& slot = triangleOfCell[static_cast<size_t>(mesh.InputCellIds[f])];
      slot = slot == -1 ? f : -2; // −2: the cell gave several triangles
    }
  }
  selfsim::SurfaceCurve source;
  source.Closed = closed;
  for (vtkIdType id : order)
  {
    selfsim::SurfacePoint point;
    if (given)
    {
      const vtkIdType cell = static_cast<vtkIdType>(givenFaces->GetComponent(id, 0));
      if (cell < 0 || cell >= static_cast<vtkIdType>(triangleOfCell.size()) ||
        triangleOfCell[static_cast<size_t>(cell)] < 0)
      {
        return fail("Curve point " + std::to_string(id) + " names face " + std::to_string(cell) +
          ", which is not a triangle of the mesh.");
      }
      point.Face = triangleOfCell[static_cast<size_t>(cell)];
      for (int c = 0; c < 3; ++c)
      {
        point.Barycentric[c] = givenWeights->GetComponent(id, c);
      }
    }
    else
    {
      double x[3];
      curveInput->GetPoint(id, x);
      point = surface.Project(Eigen::Vector3d(x[0], x[1], x[2]));
    }
    source.Points.push_back(point);
  }
  const std::string problem = surface.Check(source);
  if (!problem.empty())
  {
    return fail("The source curve is not on the surface: " + problem + ".");
  }
  this->UpdateProgress(0.1);

  selfsim::PropagationOptions options;
  options.Suggestions = this->NumberOfSuggestions;
  options.Seeds = this->NumberOfSeeds;
  options.RandomSeed = static_cast<unsigned int>(this->RandomSeed);
  std::vector<selfsim::CurveSuggestion> suggestions;
  try
  {
    suggestions = selfsim::PropagateCurve(surface, phi, source, options);
  }
  catch (const std::exception& error)
  {
    return fail(std::string("Propagation failed: ") + error.what() + ".");
  }
  this->UpdateProgress(0.9);
  if (static_cast<int>(suggestions.size()) < this->NumberOfSuggestions)
  {
    vtkWarningMacro(<< "Found " << suggestions.size() << " placements that do not overlap the source "
                    << "or each other, fewer than the " << this->NumberOfSuggestions << " asked.");
  }
  const Eigen::MatrixXd faceNormals = selfsim::FaceNormals(mesh.Vertices, mesh.Faces);
  vtkSmartPointer<vtkPolyData> curves = NewCurves();
  vtkNew<vtkDoubleArray> energy, energies;
  energy->SetName("Energy");
  energies->SetName("Energies");
  vtkNew<vtkIntArray> rank;
  rank->SetName("Rank");
  for (size_t i = 0; i < suggestions.size(); ++i)
  {
    AppendCurve(surface, mesh, faceNormals, suggestions[i].Curve, curves);
    energy->InsertNextValue(suggestions[i].Energy);
    energies->InsertNextValue(suggestions[i].Energy);
    rank->InsertNextValue(static_cast<int>(i));
  }
  curves->GetCellData()->AddArray(energy);
  curves->GetCellData()->AddArray(rank);
  curves->GetFieldData()->AddArray(energies);
  output->ShallowCopy(curves);
  vtkSmartPointer<vtkPolyData> onSurface = NewCurves();
  AppendCurve(surface, mesh, faceNormals, source, onSurface);
  sourceOutput->ShallowCopy(onSurface);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCurvePropagation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SignatureArrayName: " << (this->SignatureArrayName ? this->SignatureArrayName : "(none)")
     << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "NumberOfSuggestions: " << this->NumberOfSuggestions << "\n";
  os << indent << "NumberOfSeeds: " << this->NumberOfSeeds << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "Closed: " << (this->Closed ? "On" : "Off") << "\n";
}
