// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimSignatureArrays.h"

#include "vtkLaplaceBeltramiEigenpairs.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace selfsim
{

Eigen::VectorXd ExplicitScales(vtkDoubleArray* scales)
{
  Eigen::VectorXd result(scales ? scales->GetNumberOfTuples() : 0);
  for (Eigen::Index j = 0; j < result.size(); ++j)
  {
    result[j] = scales->GetValue(j);
  }
  return result;
}

bool GetEigenpairs(vtkAlgorithm* reporter, vtkPolyData* input,
  vtkLaplaceBeltramiEigenpairs* internal, Eigen::VectorXd& eigenvalues,
  Eigen::MatrixXd& eigenvectors)
{
  vtkDataArray* values = input->GetFieldData()->GetArray("Eigenvalues");
  vtkDataArray* vectors = input->GetPointData()->GetArray("Eigenvectors");
  vtkSmartPointer<vtkPolyData> computed;
  if (!values || !vectors || vectors->GetNumberOfComponents() != values->GetNumberOfTuples())
  {
    vtkNew<vtkPolyData> copy;
    copy->ShallowCopy(input);
    internal->SetInputData(copy);
    internal->Update();
    internal->SetInputData(nullptr);
    if (internal->GetErrorCode() != vtkErrorCode::NoError)
    {
      vtkErrorWithObjectMacro(reporter,
        << "The Laplace-Beltrami eigenpairs could not be computed (see the error above).");
      return false;
    }
    computed = internal->GetOutput();
    values = computed->GetFieldData()->GetArray("Eigenvalues");
    vectors = computed->GetPointData()->GetArray("Eigenvectors");
  }
  const Eigen::Index k = values->GetNumberOfTuples();
  eigenvalues.resize(k);
  for (Eigen::Index j = 0; j < k; ++j)
  {
    eigenvalues[j] = values->GetTuple1(j);
  }
  eigenvectors.resize(vectors->GetNumberOfTuples(), k);
  for (Eigen::Index v = 0; v < eigenvectors.rows(); ++v)
  {
    for (Eigen::Index j = 0; j < k; ++j)
    {
      eigenvectors(v, j) = vectors->GetComponent(v, static_cast<int>(j));
    }
  }
  return true;
}

} // namespace selfsim
