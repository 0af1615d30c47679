// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkRingDescriptors.h"

#include "selfsimCurvature.h"
#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimRingDescriptors.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkRingDescriptors);

namespace
{
const std::vector<std::string>& Catalogue()
{
  static const std::vector<std::string> catalogue = selfsim::RingDescriptorCatalogue();
  return catalogue;
}
} // namespace

vtkRingDescriptors::vtkRingDescriptors()
{
  this->SetDescriptors("ND-HIST");
  this->SetShapeDiameterArrayName("ShapeDiameter");
}

vtkRingDescriptors::~vtkRingDescriptors()
{
  this->SetDescriptors(nullptr);
  this->SetShapeDiameterArrayName(nullptr);
}

int vtkRingDescriptors::GetNumberOfCatalogueEntries()
{
  return static_cast<int>(Catalogue().size());
}

const char* vtkRingDescriptors::GetCatalogueEntry(int i)
{
  return i >= 0 && i < GetNumberOfCatalogueEntries() ? Catalogue()[static_cast<size_t>(i)].c_str()
                                                     : nullptr;
}

int vtkRingDescriptors::RequestData(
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

  // The requested descriptors, validated before any work.
  std::vector<selfsim::RingDescriptorSpec> specs;
  for (const std::string& name : selfsim::SplitList(this->Descriptors ? this->Descriptors : ""))
  {
    selfsim::RingDescriptorSpec spec;
    const std::string error = selfsim::ParseRingDescriptor(name, spec);
    if (!error.empty())
    {
      return fail("No descriptors: " + error + ".");
    }
    if (std::none_of(specs.begin(), specs.end(),
          [&](const selfsim::RingDescriptorSpec& s) { return s.ArrayName() == spec.ArrayName(); }))
    {
      specs.push_back(spec);
    }
  }
  if (specs.empty())
  {
    return fail("No descriptors requested: set Descriptors, e.g. \"ND-HIST,Mean-DIST\".");
  }

  selfsim::TriangleMesh mesh;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }
  if (mesh.NumberOfVertices() < 4 || mesh.NumberOfFaces() < 2)
  {
    return fail("The mesh has " + std::to_string(mesh.NumberOfVertices()) + " vertices and " +
      std::to_string(mesh.NumberOfFaces()) +
      " triangles: too few for rings (at least 4 vertices and 2 triangles).");
  }
  const double diagonal = selfsim::PrincipalBoxDiagonal(mesh.Vertices);
  const int R = this->NumberOfRings;
  const double spacing = this->RingSpacing > 0.0 ? this->RingSpacing : 0.0375 * diagonal / R;
  if (!(spacing > 0.0) || R * spacing > diagonal)
  {
    std::ostringstream message;
    message << "The largest ring's radius " << R * spacing
            << " exceeds the mesh's bounding-box diagonal (in its principal axes) " << diagonal
            << ": lower RingSpacing or NumberOfRings (0 spacing uses 0.0375·B/R).";
    return fail(message.str());
  }
  vtkDataArray* sdf = nullptr;
  const bool needsSDF = std::any_of(specs.begin(), specs.end(),
    [](const selfsim::RingDescriptorSpec& s) { return s.Metric == selfsim::RingMetric::SDF; });
  if (needsSDF)
  {
    sdf = this->ShapeDiameterArrayName
      ? input->GetPointData()->GetArray(this->ShapeDiameterArrayName)
      : nullptr;
    if (!sdf || sdf->GetNumberOfComponents() != 1)
    {
      return fail(std::string("SDF descriptors need the point array '") +
        (this->ShapeDiameterArrayName ? this->ShapeDiameterArrayName : "") +
        "' with one component: run vtkShapeDiameterFunction first.");
    }
  }
  this->UpdateProgress(0.05);

  // Normals from outward-oriented faces, curvatures when a curvature metric is asked for.
  selfsim::FaceMatrix oriented;
  selfsim::OrientFaces(
    mesh.Vertices, mesh.Faces, selfsim::ComputeEdgeTopology(mesh.Faces), oriented, true);
  const Eigen::MatrixXd normals = selfsim::VertexNormals(mesh.Vertices, oriented);
  std::map<std::string, Eigen::VectorXd> fields;
  const bool needsCurvature = std::any_of(specs.begin(), specs.end(),
    [](const selfsim::RingDescriptorSpec& s)
    { return s.FieldMetric() && s.Metric != selfsim::RingMetric::SDF; });
  if (needsCurvature)
  {
    const selfsim::Curvatures curvatures =
      selfsim::EstimateCurvatures(mesh.Vertices, oriented, normals, this->CurvatureRings);
    fields["Mean"] = curvatures.Mean;
    fields["Gauss"] = curvatures.Gaussian;
    Eigen::VectorXd si(mesh.NumberOfVertices()), ci(mesh.NumberOfVertices());
    const double floor = 1e-3 / diagonal; // a circle a thousand times the mesh is flat
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      si[v] = selfsim::ShapeIndex(curvatures.Maximum[v], curvatures.Minimum[v]);
      ci[v] = selfsim::Curvedness(curvatures.Maximum[v], curvatures.Minimum[v], floor);
    }
    fields["SI"] = si;
    fields["CI"] = ci;
  }
  if (sdf)
  {
    Eigen::VectorXd values(mesh.NumberOfVertices());
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      values[v] = sdf->GetComponent(mesh.InputPointIds[v], 0);
    }
    fields["SDF"] = values;
  }
  this->UpdateProgress(0.15);

  selfsim::RingDescriptorOptions options;
  options.NumberOfRings = R;
  options.Spacing = spacing;
  options.SampleSpacing = 2.0 * M_PI * spacing / this->SamplesPerRing;
  options.Sampler = static_cast<selfsim::RingSampler>(this->RingSampler);
  std::vector<Eigen::MatrixXd> values;
  selfsim::RingDescriptorStatistics statistics;
  const bool finished = selfsim::ComputeRingDescriptors(mesh.Vertices, oriented, normals, fields,
    specs, options, values, statistics,
    [this](double done)
    {
      this->UpdateProgress(0.15 + 0.8 * done);
      return !this->GetAbortExecute();
    });
  if (!finished)
  {
    return 0;
  }

  selfsim::PassInputToOutput(input, output);
  for (size_t d = 0; d < specs.size(); ++d)
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(specs[d].ArrayName().c_str());
    const int components = static_cast<int>(values[d].cols());
    array->SetNumberOfComponents(components);
    const std::vector<std::string> names = selfsim::RingDescriptorComponentNames(specs[d], R);
    for (int c = 0; c < components && c < static_cast<int>(names.size()); ++c)
    {
      array->SetComponentName(c, names[static_cast<size_t>(c)].c_str());
    }
    array->SetNumberOfTuples(input->GetNumberOfPoints());
    array->Fill(0.0);
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      for (int c = 0; c < components; ++c)
      {
        array->SetComponent(mesh.InputPointIds[v], c, values[d](v, c));
      }
    }
    output->GetPointData()->AddArray(array);
  }
  vtkNew<vtkDoubleArray> spacingArray;
  spacingArray->SetName("RingSpacing");
  spacingArray->InsertNextValue(spacing);
  vtkNew<vtkIdTypeArray> partial, empty;
  partial->SetName("PartialRings");
  partial->InsertNextValue(statistics.PartialRings);
  empty->SetName("EmptyRings");
  empty->InsertNextValue(statistics.EmptyRings);
  output->GetFieldData()->AddArray(spacingArray);
  output->GetFieldData()->AddArray(partial);
  output->GetFieldData()->AddArray(empty);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRingDescriptors::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Descriptors: " << (this->Descriptors ? this->Descriptors : "(none)") << "\n";
  os << indent << "NumberOfRings: " << this->NumberOfRings << "\n";
  os << indent << "RingSpacing: " << this->RingSpacing << "\n";
  os << indent << "SamplesPerRing: " << this->SamplesPerRing << "\n";
  os << indent << "CurvatureRings: " << this->CurvatureRings << "\n";
  os << indent << "RingSampler: "
     << (this->RingSampler == SphereSampler        ? "Sphere"
            : this->RingSampler == GeodesicSampler ? "Geodesic"
                                                   : "ExponentialMap")
     << "\n";
  os << indent << "ShapeDiameterArrayName: "
     << (this->ShapeDiameterArrayName ? this->ShapeDiameterArrayName : "(none)") << "\n";
}
