// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSemanticCorrespondence.h"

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
#include <vtkStringArray.h>

#include <string>
#include <vector>

vtkStandardNewMacro(vtkSemanticCorrespondence);

vtkSemanticCorrespondence::vtkSemanticCorrespondence()
{
  this->SetNumberOfInputPorts(2);
}

namespace
{
std::vector<std::string> LabelSetOf(vtkPolyData* mesh)
{
  std::vector<std::string> names;
  auto* set =
    vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray("SemanticLabelSet"));
  for (vtkIdType i = 0; set && i < set->GetNumberOfValues(); ++i)
  {
    names.push_back(set->GetValue(i));
  }
  return names;
}
} // namespace

int vtkSemanticCorrespondence::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* target = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message)
  {
    vtkErrorMacro(<< message);
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  };
  if (!input || !target)
  {
    return fail("No correspondence: give the mesh to match from (port 0) and the target (port 1, "
                "SetTargetData).");
  }
  vtkDataArray* from = input->GetPointData()->GetArray("SemanticDistance");
  vtkDataArray* to = target->GetPointData()->GetArray("SemanticDistance");
  if (!from || !to)
  {
    return fail("No correspondence: both meshes need the point array SemanticDistance (run "
                "vtkSemanticSignature on each, with the same LabelSet).");
  }
  if (LabelSetOf(input).empty() || LabelSetOf(target).empty())
  {
    return fail("No correspondence: a descriptor has no field SemanticLabelSet (the labels of its "
                "components); make both with vtkSemanticSignature.");
  }
  if (LabelSetOf(input) != LabelSetOf(target))
  {
    return fail("No correspondence: the two descriptors were made with different label sets "
                "(field SemanticLabelSet); describe both meshes with the same LabelSet.");
  }
  Eigen::VectorXi match;
  Eigen::VectorXd distance;
  try // not only selfsim::Error: nothing may escape into VTK
  {
    selfsim::SemanticCorrespondence(
      selfsim::DataArrayToMatrix(from), selfsim::DataArrayToMatrix(to), match, distance);
  }
  catch (const std::exception& error)
  {
    return fail(std::string("No correspondence: ") + error.what() + ".");
  }
  selfsim::PassInputToOutput(input, output);
  vtkNew<vtkIdTypeArray> matches;
  matches->SetName("SemanticMatch");
  vtkNew<vtkDoubleArray> distances;
  distances->SetName("SemanticMatchDistance");
  matches->SetNumberOfValues(match.size());
  distances->SetNumberOfValues(match.size());
  for (Eigen::Index p = 0; p < match.size(); ++p)
  {
    matches->SetValue(p, match[p]);
    distances->SetValue(p, distance[p]);
  }
  output->GetPointData()->AddArray(matches);
  output->GetPointData()->AddArray(distances);
  return 1;
}

void vtkSemanticCorrespondence::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
