// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkCurvePropagation.h"

#include "selfsimCurvePolyData.h"
#include "selfsimCurvePropagation.h"
#include "selfsimMeshOperators.h"
#include "selfsimMultiScaleArrays.h"
#include "selfsimPolyDataConversion.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkCurvePropagation);

namespace
{
/**
 * φ at the input point ids (one value per point) by the rules of the class documentation;
 * "" on success, else why. usedScale: the scale read, −1 for a one-component array.
 */
std::string ReadSignature(vtkPolyData* input, const std::string& name, double scale,
  std::vector<double>& phi, double& usedScale)
{
  vtkDataArray* signature = input->GetPointData()->GetArray(name.c_str());
  if (!signature)
  {
    return "the mesh has no point array '" + name +
      "': compute a signature first (e.g. vtkSmoothShapeDiameterSignature) or set "
      "SignatureArrayName";
  }
  const vtkIdType n = input->GetNumberOfPoints();
  phi.assign(static_cast<size_t>(n), 0.0);
  const int columns = signature->GetNumberOfComponents();
  usedScale = -1.0;
  if (columns == 1)
  {
    for (vtkIdType v = 0; v < n; ++v)
    {
      phi[static_cast<size_t>(v)] = signature->GetComponent(v, 0);
    }
    return "";
  }
  vtkFieldData* field = input->GetFieldData();
  vtkDataArray* perturbed =
    input->GetPointData()->GetArray(selfsim::AtSimilarityScaleArrayName(name).c_str());
  vtkDataArray* modelScale = field->GetArray("SimilarityScale");
  if (scale < 0.0 && perturbed && perturbed->GetNumberOfComponents() == 1)
  {
    for (vtkIdType v = 0; v < n; ++v)
    {
      phi[static_cast<size_t>(v)] = perturbed->GetComponent(v, 0);
    }
    usedScale = modelScale ? modelScale->GetComponent(0, 0) : -1.0;
    return "";
  }
  if (scale < 0.0 && modelScale)
  {
    scale = modelScale->GetComponent(0, 0);
  }
  selfsim::MultiScaleArrays arrays;
  const std::string kindProblem = selfsim::GetMultiScaleArrays(input, name, false, arrays);
  const Eigen::VectorXd scales = selfsim::MultiScaleScales(arrays);
  const bool haveScales = scales.size() == columns;
  if (scale < 0.0)
  {
    const int middle = columns / 2;
    for (vtkIdType v = 0; v < n; ++v)
    {
      phi[static_cast<size_t>(v)] = signature->GetComponent(v, middle);
    }
    usedScale = haveScales ? scales[middle] : -1.0;
    return "";
  }
  if (haveScales && !kindProblem.empty())
  {
    return kindProblem;
  }
  // Linear in the grid's own variable between the bracketing samples (clamped at the ends);
  // without the scales, MultiScaleColumnAt says what is missing.
  Eigen::VectorXd column;
  const std::string problem = selfsim::MultiScaleColumnAt(arrays, scale, column, usedScale);
  if (!problem.empty())
  {
    return problem;
  }
  phi.assign(column.data(), column.data() + column.size());
  return "";
}
} // namespace

vtkCurvePropagation::vtkCurvePropagation()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  this->SetSignatureArrayName("SSDS");
}

vtkCurvePropagation::~vtkCurvePropagation()
{
  this->SetSignatureArrayName(nullptr);
  this->SetAvoidLabelArrayName(nullptr);
}

void vtkCurvePropagation::SetCurveData(vtkPolyData* curve)
{
  this->SetInputData(1, curve);
}

int vtkCurvePropagation::GetCoverFaces(int suggestion, vtkIdList* cells)
{
  return vtkCurvePropagation::CoverFaces(this->GetOutput(2), suggestion, cells);
}

int vtkCurvePropagation::CoverFaces(vtkPolyData* covers, int suggestion, vtkIdList* cells)
{
  if (!cells)
  {
    return 0;
  }
  cells->Reset();
  vtkDataArray* cover = covers ? covers->GetCellData()->GetArray("CurveCover") : nullptr;
  vtkDataArray* count = covers ? covers->GetFieldData()->GetArray("CurveCoverCount") : nullptr;
  if (!cover || !count || count->GetNumberOfTuples() < 1 || suggestion < -1 ||
    suggestion + 1 >= count->GetComponent(0, 0))
  {
    return 0;
  }
  for (vtkIdType c = 0; c < cover->GetNumberOfTuples(); ++c)
  {
    if (static_cast<int>(cover->GetComponent(c, 0)) == suggestion)
    {
      cells->InsertNextId(c);
    }
  }
  return 1;
}

int vtkCurvePropagation::GetSuggestions(vtkIdList* ranks, vtkPolyData* out)
{
  if (!ranks || !out)
  {
    vtkErrorMacro(<< "GetSuggestions needs a list of ranks and an output polydata.");
    return 0;
  }
  std::vector<int> which;
  for (vtkIdType i = 0; i < ranks->GetNumberOfIds(); ++i)
  {
    which.push_back(static_cast<int>(ranks->GetId(i)));
  }
  std::string why;
  vtkSmartPointer<vtkPolyData> picked = selfsim::ExtractCurves(this->GetOutput(0), which, &why);
  if (!picked)
  {
    vtkErrorMacro(<< "No such suggestion: " << why << ".");
    return 0;
  }
  out->ShallowCopy(picked);
  return 1;
}

int vtkCurvePropagation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkCurvePropagation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* curveInput = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* sourceOutput = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* coverOutput = vtkPolyData::GetData(outputVector, 2);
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
  std::vector<double> values;
  double usedScale = -1.0;
  std::string problem = ReadSignature(input, name, this->Scale, values, usedScale);
  if (!problem.empty())
  {
    return fail("No signature to compare: " + problem + ".");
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
    phi[v] = values[static_cast<size_t>(mesh.InputPointIds[v])];
  }
  if (!phi.allFinite())
  {
    return fail("'" + name + "' holds values that are not finite.");
  }
  const selfsim::CurveSurface surface(mesh.Vertices, mesh.Faces);
  const std::vector<int> triangleOfCell = selfsim::TriangleOfCell(mesh, input->GetNumberOfCells());

  std::vector<selfsim::CurveLine> lines = selfsim::CurveLines(curveInput);
  if (lines.size() > 1)
  {
    vtkWarningMacro(<< "The curve input has " << lines.size()
                    << " polylines; the first is the source.");
  }
  selfsim::CurveLine line = lines.front();
  line.Closed = line.Closed || this->Closed;
  if (line.Points.size() < 2)
  {
    return fail("The source curve has " + std::to_string(line.Points.size()) +
      " point: a curve needs at least 2 (a ring around a finger, a stripe).");
  }
  double bounds[6];
  input->GetBounds(bounds);
  const double diagonal = std::sqrt(std::pow(bounds[1] - bounds[0], 2) +
    std::pow(bounds[3] - bounds[2], 2) + std::pow(bounds[5] - bounds[4], 2));
  selfsim::SurfaceCurve source;
  problem = selfsim::ToSurfaceCurve(
    curveInput, line, surface, triangleOfCell, this->ProjectionTolerance * diagonal, source);
  if (!problem.empty())
  {
    return fail("The source curve is not on the surface: " + problem + ".");
  }
  this->UpdateProgress(0.1);

  selfsim::PropagationOptions options;
  options.Suggestions = this->NumberOfSuggestions;
  options.Seeds = this->NumberOfSeeds;
  options.RandomSeed = static_cast<unsigned int>(this->RandomSeed);
  if (this->AvoidLabelArrayName && *this->AvoidLabelArrayName)
  {
    if (vtkDataArray* labels = input->GetCellData()->GetArray(this->AvoidLabelArrayName))
    {
      options.Blocked.assign(static_cast<size_t>(mesh.NumberOfFaces()), 0);
      for (int f = 0; f < mesh.NumberOfFaces(); ++f)
      {
        options.Blocked[static_cast<size_t>(f)] =
          labels->GetComponent(mesh.InputCellIds[f], 0) != 0.0;
      }
    }
  }
  std::vector<selfsim::CurveSuggestion> suggestions;
  std::vector<std::vector<vtkIdType>> covers;
  try
  {
    if (options.Suggestions > 0)
    {
      suggestions = selfsim::PropagateCurve(surface, phi, source, options);
    }
    covers.push_back(selfsim::CoverCells(mesh, surface.Unroll(source)));
  }
  catch (const std::exception& error)
  {
    return fail(std::string("Propagation failed: ") + error.what() + ".");
  }
  this->UpdateProgress(0.9);
  if (static_cast<int>(suggestions.size()) < this->NumberOfSuggestions)
  {
    vtkWarningMacro(<< "Found " << suggestions.size()
                    << " placements that do not overlap the source, "
                    << "each other or labeled faces, fewer than the " << this->NumberOfSuggestions
                    << " asked.");
  }
  const Eigen::MatrixXd vertexNormals = selfsim::VertexNormals(mesh.Vertices, mesh.Faces);
  vtkSmartPointer<vtkPolyData> curves = selfsim::NewCurvePolyData();
  vtkNew<vtkDoubleArray> energy, energies, scaleArray;
  energy->SetName("Energy");
  energies->SetName("Energies");
  scaleArray->SetName("PropagationScale");
  scaleArray->InsertNextValue(usedScale);
  vtkNew<vtkIntArray> rank;
  rank->SetName("Rank");
  for (size_t i = 0; i < suggestions.size(); ++i)
  {
    selfsim::AppendSurfaceCurve(surface, mesh, vertexNormals, suggestions[i].Curve, curves);
    energy->InsertNextValue(suggestions[i].Energy);
    energies->InsertNextValue(suggestions[i].Energy);
    rank->InsertNextValue(static_cast<int>(i));
    covers.push_back(selfsim::CoverCells(mesh, suggestions[i].Cover));
  }
  curves->GetCellData()->AddArray(energy);
  curves->GetCellData()->AddArray(rank);
  curves->GetFieldData()->AddArray(energies);
  curves->GetFieldData()->AddArray(scaleArray);
  output->ShallowCopy(curves);
  vtkSmartPointer<vtkPolyData> onSurface = selfsim::NewCurvePolyData();
  selfsim::AppendSurfaceCurve(surface, mesh, vertexNormals, source, onSurface);
  sourceOutput->ShallowCopy(onSurface);
  // The covers on the mesh: −1 the source's, k the k-th suggestion's (the first cover listing a
  // cell keeps it), −2 elsewhere.
  vtkNew<vtkIntArray> cover;
  cover->SetName("CurveCover");
  cover->SetNumberOfValues(input->GetNumberOfCells());
  cover->Fill(-2);
  for (size_t k = covers.size(); k-- > 0;)
  {
    for (vtkIdType cell : covers[k])
    {
      cover->SetValue(cell, static_cast<int>(k) - 1);
    }
  }
  vtkNew<vtkIntArray> coverCount;
  coverCount->SetName("CurveCoverCount");
  coverCount->InsertNextValue(static_cast<int>(covers.size()));
  coverOutput->CopyStructure(input);
  coverOutput->GetCellData()->AddArray(cover);
  coverOutput->GetFieldData()->AddArray(coverCount);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCurvePropagation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "SignatureArrayName: " << (this->SignatureArrayName ? this->SignatureArrayName : "(none)")
     << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "NumberOfSuggestions: " << this->NumberOfSuggestions << "\n";
  os << indent << "NumberOfSeeds: " << this->NumberOfSeeds << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "Closed: " << (this->Closed ? "On" : "Off") << "\n";
  os << indent << "AvoidLabelArrayName: "
     << (this->AvoidLabelArrayName ? this->AvoidLabelArrayName : "(none)") << "\n";
  os << indent << "ProjectionTolerance: " << this->ProjectionTolerance << "\n";
}
