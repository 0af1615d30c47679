// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSemanticDistanceMap.h"

#include "selfsimPolyDataConversion.h"
#include "selfsimSemanticMetric.h"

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

#include <string>

vtkStandardNewMacro(vtkSemanticDistanceMap);

int vtkSemanticDistanceMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  vtkDataArray* descriptor = input ? input->GetPointData()->GetArray("SemanticDistance") : nullptr;
  if (!descriptor)
  {
    vtkErrorMacro(<< "No semantic metric: the input has no point array SemanticDistance (run "
                     "vtkSemanticSignature first).");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  if (this->SourceVertex >= input->GetNumberOfPoints())
  {
    vtkErrorMacro(<< "No semantic metric: SourceVertex " << this->SourceVertex
                  << " is not a point of the input (it has " << input->GetNumberOfPoints() << ").");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  Eigen::VectorXd metric;
  try // not only selfsim::Error: nothing may escape into VTK
  {
    metric = selfsim::SemanticMetricFrom(
      selfsim::DataArrayToMatrix(descriptor), static_cast<int>(this->SourceVertex));
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro(<< "No semantic metric: " << error.what() << ".");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  selfsim::PassInputToOutput(input, output);
  vtkNew<vtkDoubleArray> array;
  array->SetName("SemanticMetric");
  array->SetNumberOfValues(metric.size());
  for (Eigen::Index q = 0; q < metric.size(); ++q)
  {
    array->SetValue(q, metric[q]);
  }
  output->GetPointData()->AddArray(array);
  vtkNew<vtkIdTypeArray> source;
  source->SetName("SemanticSourceVertex");
  source->InsertNextValue(this->SourceVertex);
  output->GetFieldData()->AddArray(source);
  return 1;
}

void vtkSemanticDistanceMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SourceVertex: " << this->SourceVertex << "\n";
}
