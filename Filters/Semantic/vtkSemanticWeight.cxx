// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSemanticWeight.h"

#include "selfsimMeshOperators.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimSemanticMetric.h"
#include "selfsimTriangleMesh.h"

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
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkSemanticWeight);

namespace
{
const char* ModeName(int mode)
{
  return mode == vtkSemanticWeight::Label
    ? "Label"
    : (mode == vtkSemanticWeight::Point ? "Point" : "Isoline");
}
} // namespace

vtkSemanticWeight::vtkSemanticWeight() = default;

vtkSemanticWeight::~vtkSemanticWeight()
{
  this->SetLabelName(nullptr);
}

int vtkSemanticWeight::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message)
  {
    vtkErrorMacro(<< "No semantic weight: " << message << ".");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  };
  vtkDataArray* descriptor = input ? input->GetPointData()->GetArray("SemanticDistance") : nullptr;
  if (!descriptor)
  {
    return fail("the input has no point array SemanticDistance (run vtkSemanticSignature first)");
  }
  int label = -1;
  if (this->Mode == Label)
  {
    const std::string wanted = this->LabelName ? this->LabelName : "";
    std::string names;
    for (int c = 0; c < descriptor->GetNumberOfComponents(); ++c)
    {
      const char* name = descriptor->GetComponentName(c);
      if (name && wanted == name)
      {
        label = c;
      }
      names += std::string(c ? ", " : "") + (name ? name : "?");
    }
    if (label < 0)
    {
      return fail(
        "LabelName '" + wanted + "' is not a label of SemanticDistance (it has " + names + ")");
    }
  }
  else if (this->SourceVertex >= input->GetNumberOfPoints())
  {
    return fail("SourceVertex " + std::to_string(this->SourceVertex) +
      " is not a point of the input (it has " + std::to_string(input->GetNumberOfPoints()) + ")");
  }

  // The descriptor's units: per √area of the mesh it was computed on when it was normalised by
  // size (then the distances stay as they are through later edits of the mesh), else mesh units,
  // normalised here by the input's own area.
  double normalization = 1.0;
  if (vtkDataArray* stored = input->GetFieldData()->GetArray("SemanticNormalization"))
  {
    if (stored->GetNumberOfTuples() > 0 && stored->GetComponent(0, 0) > 0.0)
    {
      normalization = stored->GetComponent(0, 0);
    }
  }
  double scale = this->DistanceScale;
  if (normalization == 1.0)
  {
    selfsim::TriangleMesh mesh;
    const unsigned long code = selfsim::ConvertFilterInput(this, input, true, mesh);
    if (code != 0)
    {
      this->SetErrorCode(code);
      return 0;
    }
    const double area = selfsim::FaceAreas(mesh.Vertices, mesh.Faces).sum();
    if (!(area > 0.0))
    {
      return fail("the mesh has no area to normalise the distances by");
    }
    scale /= std::sqrt(area);
  }

  Eigen::VectorXd distances; // x, the normalised distance the weight falls with
  Eigen::VectorXd weights;
  try // not only selfsim::Error: nothing may escape into VTK
  {
    const Eigen::MatrixXd descriptors = selfsim::DataArrayToMatrix(descriptor);
    if (this->Mode == Label)
    {
      distances = scale * selfsim::SemanticLabelExcess(descriptors, label);
      weights = selfsim::GaussianFalloff(distances, this->LabelVariance, 0.0);
    }
    else
    {
      // Per label (root mean square over the labels the mesh has), so that a descriptor-space
      // distance is in the units of one geodesic distance whatever the number of labels.
      const int present = selfsim::PresentLabelCount(descriptors);
      for (Eigen::Index c = 0; c < descriptors.cols(); ++c)
      {
        const double own = descriptors(this->SourceVertex, c);
        if (std::isinf(own))
        {
          return fail("SourceVertex " + std::to_string(this->SourceVertex) +
            " is on a part of the mesh that the label " +
            (descriptor->GetComponentName(c) ? descriptor->GetComponentName(c)
                                             : std::to_string(c)) +
            " does not reach (another connected component, or a point in no triangle): pick a "
            "point on the labeled surface");
        }
      }
      const Eigen::VectorXd metric =
        selfsim::SemanticMetricFrom(descriptors, static_cast<int>(this->SourceVertex));
      distances = (scale / std::sqrt(static_cast<double>(std::max(present, 1)))) * metric;
      weights = selfsim::GaussianFalloff(
        distances, this->PointVariance, this->Mode == Isoline ? this->IsolineValue : 0.0);
    }
  }
  catch (const std::exception& error)
  {
    return fail(error.what());
  }

  selfsim::PassInputToOutput(input, output);
  vtkNew<vtkDoubleArray> array;
  array->SetName("SemanticWeight");
  array->SetNumberOfValues(weights.size());
  for (Eigen::Index q = 0; q < weights.size(); ++q)
  {
    array->SetValue(q, weights[q]);
  }
  output->GetPointData()->AddArray(array);
  vtkNew<vtkDoubleArray> distanceArray;
  distanceArray->SetName("SemanticEditDistance");
  distanceArray->SetNumberOfValues(distances.size());
  for (Eigen::Index q = 0; q < distances.size(); ++q)
  {
    distanceArray->SetValue(q, distances[q]);
  }
  output->GetPointData()->AddArray(distanceArray);
  vtkNew<vtkStringArray> mode;
  mode->SetName("SemanticWeightMode");
  mode->InsertNextValue(ModeName(this->Mode));
  output->GetFieldData()->AddArray(mode);
  if (this->Mode == Label)
  {
    output->GetFieldData()->RemoveArray("SemanticSourceVertex"); // from an earlier point pick
  }
  else
  {
    vtkNew<vtkIdTypeArray> source;
    source->SetName("SemanticSourceVertex");
    source->InsertNextValue(this->SourceVertex);
    output->GetFieldData()->AddArray(source);
  }
  return 1;
}

void vtkSemanticWeight::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << ModeName(this->Mode) << "\n";
  os << indent << "LabelName: " << (this->LabelName ? this->LabelName : "(none)") << "\n";
  os << indent << "SourceVertex: " << this->SourceVertex << "\n";
  os << indent << "IsolineValue: " << this->IsolineValue << "\n";
  os << indent << "LabelVariance: " << this->LabelVariance << "\n";
  os << indent << "PointVariance: " << this->PointVariance << "\n";
  os << indent << "DistanceScale: " << this->DistanceScale << "\n";
}
