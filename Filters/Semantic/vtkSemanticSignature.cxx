// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSemanticSignature.h"

#include "selfsimExactGeodesics.h"
#include "selfsimGeometryKey.h"
#include "selfsimHeatGeodesics.h"
#include "selfsimMeshOperators.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimSemanticDescriptor.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSemanticSignature);

/// The heat-method factorisation of the last geometry.
struct vtkSemanticSignature::Internals
{
  selfsim::HeatGeodesicSolver Solver;
  selfsim::GeometryKey Geometry;
  double TimeFactor = 0.0;
  bool Intrinsic = false;
};

vtkSemanticSignature::vtkSemanticSignature()
  : Cache(new Internals)
{
  this->SetLabelArrayName("SemanticLabel");
}

vtkSemanticSignature::~vtkSemanticSignature()
{
  this->SetLabelArrayName(nullptr);
  this->SetLabelSet(nullptr);
}

namespace
{
std::vector<std::string> SplitNames(const std::string& text)
{
  std::vector<std::string> names;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    names.push_back(item);
  }
  return names;
}

/// "" when names are non-empty and unique, else why not.
std::string CheckNames(const std::vector<std::string>& names, const std::string& where)
{
  for (size_t i = 0; i < names.size(); ++i)
  {
    if (names[i].empty())
    {
      return where + " has an empty label name";
    }
    if (std::find(names.begin(), names.begin() + static_cast<long>(i), names[i]) !=
      names.begin() + static_cast<long>(i))
    {
      return where + " names the label '" + names[i] + "' twice";
    }
  }
  return {};
}
} // namespace

int vtkSemanticSignature::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message)
  {
    vtkErrorMacro(<< message);
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  };
  const std::string arrayName = this->LabelArrayName ? this->LabelArrayName : "";
  vtkDataArray* labelArray = input ? input->GetCellData()->GetArray(arrayName.c_str()) : nullptr;
  if (!labelArray || labelArray->GetNumberOfComponents() != 1)
  {
    return fail("No semantic descriptor: the input has no one-component cell array '" + arrayName +
      "' of labels (vtkSemanticLabelReader attaches one from a labels file).");
  }
  auto* nameArray =
    vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("SemanticLabelNames"));
  if (!nameArray || nameArray->GetNumberOfValues() == 0)
  {
    return fail("No semantic descriptor: the input has no field string array SemanticLabelNames "
                "(the name of every label value).");
  }
  std::vector<std::string> own;
  for (vtkIdType i = 0; i < nameArray->GetNumberOfValues(); ++i)
  {
    own.push_back(nameArray->GetValue(i));
  }
  std::string problem = CheckNames(own, "SemanticLabelNames");
  const std::vector<std::string> set =
    this->LabelSet && *this->LabelSet ? SplitNames(this->LabelSet) : own;
  if (problem.empty())
  {
    problem = CheckNames(set, "LabelSet");
  }
  if (!problem.empty())
  {
    return fail("No semantic descriptor: " + problem + ".");
  }
  selfsim::TriangleMesh mesh;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }
  // Face labels as indices into the set (−1: unlabeled, or a label the set leaves out).
  std::vector<int> toSet(own.size(), -1);
  for (size_t i = 0; i < own.size(); ++i)
  {
    const auto at = std::find(set.begin(), set.end(), own[i]);
    toSet[i] = at == set.end() ? -1 : static_cast<int>(at - set.begin());
  }
  std::vector<int> faceLabels(static_cast<size_t>(mesh.NumberOfFaces()), -1);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const double value = labelArray->GetComponent(mesh.InputCellIds[f], 0);
    if (!(value == std::floor(value)) || value < -1.0 || value >= static_cast<double>(own.size()))
    {
      std::ostringstream what;
      what << "No semantic descriptor: cell " << mesh.InputCellIds[f] << " has the label " << value
           << " (labels are -1 for none or 0.." << own.size() - 1
           << ", the indices of SemanticLabelNames).";
      return fail(what.str());
    }
    faceLabels[static_cast<size_t>(f)] = value < 0.0 ? -1 : toSet[static_cast<size_t>(value)];
  }
  if (std::all_of(faceLabels.begin(), faceLabels.end(), [](int label) { return label < 0; }))
  {
    return fail("No semantic descriptor: no face has a label of the set, so there is nothing to "
                "measure distances to.");
  }
  this->UpdateProgress(0.05);

  Eigen::MatrixXd distances;
  std::vector<std::vector<selfsim::SurfacePoint>> samples;
  double normalization = 1.0;
  try // not only selfsim::Error: nothing may escape into VTK
  {
    selfsim::RequireManifoldEdges(mesh.Faces);
    samples = selfsim::SampleLabels(mesh.Vertices, mesh.Faces, faceLabels,
      static_cast<int>(set.size()), static_cast<std::uint64_t>(this->Seed));
    if (this->Method == Exact)
    {
      distances = selfsim::ExactSemanticDistances(mesh.Vertices, mesh.Faces, samples,
        [this](double done)
        {
          this->UpdateProgress(0.05 + 0.9 * done);
          return !this->GetAbortExecute();
        });
    }
    else
    {
      const selfsim::GeometryKey geometry = selfsim::GeometryKeyOf(input);
      Internals& cache = *this->Cache;
      if (!cache.Solver.IsReady() || cache.Geometry != geometry || geometry.IsEmpty() ||
        cache.TimeFactor != this->HeatTimeFactor || cache.Intrinsic != this->IntrinsicDelaunay)
      {
        cache.Geometry = selfsim::GeometryKey();
        if (!cache.Solver.Precompute(
              mesh.Vertices, mesh.Faces, this->HeatTimeFactor, this->IntrinsicDelaunay))
        {
          return fail("No semantic descriptor: the heat-method systems could not be factorised; "
                      "the mesh is probably badly degenerate (run vtkMeshValidator with "
                      "RemoveDegenerateFaces first).");
        }
        cache.Geometry = geometry;
        cache.TimeFactor = this->HeatTimeFactor;
        cache.Intrinsic = this->IntrinsicDelaunay;
      }
      this->UpdateProgress(0.5);
      if (this->GetAbortExecute())
      {
        return 0;
      }
      distances =
        selfsim::HeatSemanticDistances(cache.Solver, mesh.Faces, samples, mesh.NumberOfVertices());
    }
    if (this->NormalizeBySize)
    {
      normalization = std::sqrt(selfsim::FaceAreas(mesh.Vertices, mesh.Faces).sum());
      distances /= normalization;
    }
  }
  catch (const std::exception& error)
  {
    if (this->GetAbortExecute())
    {
      return 0; // stopped on request: no output, no error
    }
    return fail(std::string("No semantic descriptor: ") + error.what() + ".");
  }
  this->UpdateProgress(0.95);

  selfsim::PassInputToOutput(input, output);
  const vtkIdType points = input->GetNumberOfPoints();
  const int labels = static_cast<int>(set.size());
  vtkNew<vtkDoubleArray> descriptor;
  descriptor->SetName("SemanticDistance");
  descriptor->SetNumberOfComponents(labels);
  descriptor->SetNumberOfTuples(points);
  // Every point is a vertex of the converted mesh; this fill only guards the copy below.
  descriptor->Fill(std::numeric_limits<double>::quiet_NaN());
  for (int l = 0; l < labels; ++l)
  {
    descriptor->SetComponentName(l, set[static_cast<size_t>(l)].c_str());
  }
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    for (int l = 0; l < labels; ++l)
    {
      descriptor->SetComponent(mesh.InputPointIds[v], l, distances(v, l));
    }
  }
  output->GetPointData()->AddArray(descriptor);
  vtkNew<vtkStringArray> setArray;
  setArray->SetName("SemanticLabelSet");
  vtkNew<vtkIntArray> counts;
  counts->SetName("SemanticSampleCount");
  for (int l = 0; l < labels; ++l)
  {
    setArray->InsertNextValue(set[static_cast<size_t>(l)]);
    counts->InsertNextValue(static_cast<int>(samples[static_cast<size_t>(l)].size()));
  }
  vtkNew<vtkDoubleArray> scale;
  scale->SetName("SemanticNormalization");
  scale->InsertNextValue(normalization);
  output->GetFieldData()->AddArray(setArray);
  output->GetFieldData()->AddArray(counts);
  output->GetFieldData()->AddArray(scale);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSemanticSignature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LabelArrayName: " << (this->LabelArrayName ? this->LabelArrayName : "(none)")
     << "\n";
  os << indent << "LabelSet: " << (this->LabelSet && *this->LabelSet ? this->LabelSet : "(input's)")
     << "\n";
  os << indent << "NormalizeBySize: " << this->NormalizeBySize << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Method: " << (this->Method == Exact ? "Exact" : "Heat") << "\n";
  os << indent << "HeatTimeFactor: " << this->HeatTimeFactor << "\n";
  os << indent << "IntrinsicDelaunay: " << this->IntrinsicDelaunay << "\n";
}
