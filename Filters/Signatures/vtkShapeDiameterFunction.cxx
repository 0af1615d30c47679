// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkShapeDiameterFunction.h"

#include "selfsimPolyDataConversion.h"
#include "selfsimShapeDiameter.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

vtkStandardNewMacro(vtkShapeDiameterFunction);

vtkShapeDiameterFunction::vtkShapeDiameterFunction() = default;
vtkShapeDiameterFunction::~vtkShapeDiameterFunction() = default;

void vtkShapeDiameterFunction::SetPresetToPaper()
{
  this->SetSampleLocation(AtPoints);
  this->SetConeAngle(180.0);
  this->SetNumberOfRays(1000);
  this->SetSampler(SolidAngleSampler);
  this->SetRejectOutliers(false);
  this->SetUseWeights(false);
  this->SetNormalWeighting(AreaWeighted);
}

void vtkShapeDiameterFunction::SetPresetToDefault()
{
  this->SetConeAngle(120.0);
  this->SetNumberOfRays(64);
  this->SetSampler(BiasedSampler);
  this->SetRejectOutliers(true);
  this->SetUseWeights(true);
  this->SetNormalWeighting(AngleWeighted);
}

int vtkShapeDiameterFunction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  this->NumberOfRaysCast = 0;

  selfsim::TriangleMesh mesh;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }
  this->UpdateProgress(0.05);

  selfsim::ShapeDiameterOptions options;
  options.ConeAngle = vtkMath::RadiansFromDegrees(this->ConeAngle);
  options.NumberOfRays = this->NumberOfRays;
  options.Sampler = static_cast<selfsim::ConeSampler>(this->Sampler);
  options.RejectOutliers = this->RejectOutliers;
  options.UseWeights = this->UseWeights;
  options.Normals = static_cast<selfsim::VertexNormalWeighting>(this->NormalWeighting);
  options.RelativeOffset = this->RelativeRayOffset;
  auto progress = [this](double fraction)
  {
    this->UpdateProgress(0.05 + 0.9 * fraction);
    return !this->GetAbortExecute();
  };
  const bool perCell = this->SampleLocation == AtCells;
  const selfsim::ShapeDiameterResult result = perCell
    ? selfsim::ShapeDiameterPerFace(mesh.Vertices, mesh.Faces, options, progress)
    : selfsim::ShapeDiameterPerVertex(mesh.Vertices, mesh.Faces, options, progress);
  if (this->GetAbortExecute())
  {
    return 1;
  }
  this->NumberOfRaysCast = static_cast<vtkIdType>(result.NumberOfRays);

  // Values per output tuple: points map one to one; cells average their triangles by area.
  const vtkIdType tuples = perCell ? input->GetNumberOfCells() : input->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> values;
  values->SetName("ShapeDiameter");
  values->SetNumberOfValues(tuples);
  vtkNew<vtkUnsignedCharArray> valid;
  valid->SetName("ShapeDiameterValid");
  valid->SetNumberOfValues(tuples);
  if (perCell)
  {
    const Eigen::VectorXd areas = selfsim::FaceAreas(mesh.Vertices, mesh.Faces);
    std::vector<double> sum(static_cast<size_t>(tuples), 0.0),
      weight(static_cast<size_t>(tuples), 0.0);
    std::vector<unsigned char> anyValid(static_cast<size_t>(tuples), 0);
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      const vtkIdType cell = mesh.InputCellIds[f];
      const double w = areas[f] > 0.0 ? areas[f] : 1e-300;
      sum[cell] += w * result.Values[f];
      weight[cell] += w;
      anyValid[cell] = static_cast<unsigned char>(anyValid[cell] | result.Valid[f]);
    }
    for (vtkIdType c = 0; c < tuples; ++c)
    {
      values->SetValue(c, weight[c] > 0.0 ? sum[c] / weight[c] : 0.0);
      valid->SetValue(c, anyValid[c]);
    }
  }
  else
  {
    for (vtkIdType p = 0; p < tuples; ++p)
    {
      values->SetValue(p, result.Values[p]);
      valid->SetValue(p, static_cast<unsigned char>(result.Valid[p]));
    }
  }

  selfsim::PassInputToOutput(input, output);
  vtkDataSetAttributes* attributes = perCell
    ? static_cast<vtkDataSetAttributes*>(output->GetCellData())
    : static_cast<vtkDataSetAttributes*>(output->GetPointData());
  attributes->AddArray(values);
  attributes->AddArray(valid);
  attributes->SetActiveScalars("ShapeDiameter");

  if (this->ComputeNormalizedValues)
  {
    double range[2];
    values->GetRange(range);
    const double span = range[1] - range[0];
    vtkNew<vtkDoubleArray> normalized;
    normalized->SetName("ShapeDiameterNormalized");
    normalized->SetNumberOfValues(tuples);
    vtkNew<vtkDoubleArray> logarithmic;
    logarithmic->SetName("ShapeDiameterLog");
    logarithmic->SetNumberOfValues(tuples);
    for (vtkIdType i = 0; i < tuples; ++i)
    {
      const double x = span > 0.0 ? (values->GetValue(i) - range[0]) / span : 0.0;
      normalized->SetValue(i, x);
      logarithmic->SetValue(i, std::log(5.0 * x + 1.0) / std::log(6.0));
    }
    attributes->AddArray(normalized);
    attributes->AddArray(logarithmic);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkShapeDiameterFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleLocation: " << (this->SampleLocation == AtCells ? "Cells" : "Points")
     << "\n";
  os << indent << "ConeAngle: " << this->ConeAngle << "\n";
  os << indent << "NumberOfRays: " << this->NumberOfRays << "\n";
  os << indent << "Sampler: " << this->Sampler << "\n";
  os << indent << "RejectOutliers: " << this->RejectOutliers << "\n";
  os << indent << "UseWeights: " << this->UseWeights << "\n";
  os << indent << "NormalWeighting: " << this->NormalWeighting << "\n";
  os << indent << "RelativeRayOffset: " << this->RelativeRayOffset << "\n";
  os << indent << "ComputeNormalizedValues: " << this->ComputeNormalizedValues << "\n";
  os << indent << "NumberOfRaysCast: " << this->NumberOfRaysCast << "\n";
}
