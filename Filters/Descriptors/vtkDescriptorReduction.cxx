// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDescriptorReduction.h"

#include "selfsimError.h"

#include "selfsimCurvature.h"
#include "selfsimDescriptorReduction.h"
#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"
#include "selfsimPolyDataConversion.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <string>

vtkStandardNewMacro(vtkDescriptorReduction);

vtkDescriptorReduction::vtkDescriptorReduction() = default;

vtkDescriptorReduction::~vtkDescriptorReduction()
{
  this->SetDescriptorArrayName(nullptr);
  this->SetTransformFileName(nullptr);
}

int vtkDescriptorReduction::RequestData(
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
  const std::string name = this->DescriptorArrayName ? this->DescriptorArrayName : "";
  vtkDataArray* array = name.empty() ? nullptr : input->GetPointData()->GetArray(name.c_str());
  if (!array)
  {
    return fail(name.empty()
        ? std::string("No descriptor: set DescriptorArrayName (e.g. ND_HIST).")
        : "The input has no point array '" + name + "': compute it first with vtkRingDescriptors.");
  }
  const bool divergence = selfsim::IsDivergenceDescriptor(name);
  const vtkIdType n = input->GetNumberOfPoints();
  const int d = array->GetNumberOfComponents();
  if (divergence && d % 2 != 0)
  {
    return fail("'" + name + "' has " + std::to_string(d) +
      " components: an AS descriptor holds (mean, standard deviation) pairs.");
  }
  const Eigen::MatrixXd X = selfsim::DataArrayToMatrix(array);
  if (!X.allFinite())
  {
    return fail("'" + name + "' holds values that are not finite.");
  }
  selfsim::DescriptorTransform transform;
  if (this->Mode == Apply)
  {
    if (!this->TransformFileName || !*this->TransformFileName)
    {
      return fail("Apply mode needs TransformFileName (a transform saved in Fit mode).");
    }
    try
    {
      selfsim::LoadDescriptorTransform(this->TransformFileName, transform);
    }
    catch (const std::exception& error) // not only selfsim::Error
    {
      return fail(std::string("Cannot apply the transform: ") + error.what() + ".");
    }
    if (transform.Descriptor != name || transform.InputDimension != d)
    {
      return fail("The transform in '" + std::string(this->TransformFileName) + "' is for '" +
        transform.Descriptor + "' with " + std::to_string(transform.InputDimension) +
        " components, not '" + name + "' with " + std::to_string(d) + ".");
    }
  }
  else
  {
    if (n < 2)
    {
      return fail("Fitting needs at least 2 points.");
    }
    // The orientation of the first component: mean curvature (Gaussian for Gauss_*).
    Eigen::VectorXd orientation;
    selfsim::TriangleMesh mesh;
    if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
    {
      this->SetErrorCode(code);
      return 0;
    }
    selfsim::FaceMatrix oriented;
    selfsim::OrientFaces(
      mesh.Vertices, mesh.Faces, selfsim::ComputeEdgeTopology(mesh.Faces), oriented, true);
    const selfsim::Curvatures curvatures = selfsim::EstimateCurvatures(
      mesh.Vertices, oriented, selfsim::VertexNormals(mesh.Vertices, oriented));
    const bool gaussian = name.rfind("Gauss", 0) == 0;
    orientation = Eigen::VectorXd::Zero(n);
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      orientation[mesh.InputPointIds[v]] = gaussian ? curvatures.Gaussian[v] : curvatures.Mean[v];
    }
    this->UpdateProgress(0.4);
    selfsim::ReductionOptions options;
    options.KeepFraction = this->KeepFraction;
    options.NumberOfComponents = this->NumberOfComponents;
    transform = selfsim::FitSurveyTransform(name, X, orientation, options);
    if (this->TransformFileName && *this->TransformFileName)
    {
      try
      {
        selfsim::SaveDescriptorTransform(this->TransformFileName, transform);
      }
      catch (const std::exception& error) // not only selfsim::Error
      {
        return fail(std::string("Cannot save the transform: ") + error.what() + ".");
      }
    }
  }
  this->UpdateProgress(0.7);
  const Eigen::MatrixXd reduced = transform.Apply(X);

  selfsim::PassInputToOutput(input, output);
  vtkNew<vtkDoubleArray> out;
  out->SetName((name + "_Reduced").c_str());
  out->SetNumberOfComponents(static_cast<int>(reduced.cols()));
  for (int c = 0; c < reduced.cols(); ++c)
  {
    out->SetComponentName(c, ("C" + std::to_string(c + 1)).c_str());
  }
  out->SetNumberOfTuples(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    for (int c = 0; c < reduced.cols(); ++c)
    {
      out->SetComponent(v, c, reduced(v, c));
    }
  }
  output->GetPointData()->AddArray(out);
  vtkNew<vtkDoubleArray> eigenvalues;
  eigenvalues->SetName((name + "_Eigenvalues").c_str());
  for (Eigen::Index i = 0; i < transform.Eigenvalues.size(); ++i)
  {
    eigenvalues->InsertNextValue(transform.Eigenvalues[i]);
  }
  output->GetFieldData()->AddArray(eigenvalues);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDescriptorReduction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DescriptorArrayName: "
     << (this->DescriptorArrayName ? this->DescriptorArrayName : "(none)") << "\n";
  os << indent << "Mode: " << (this->Mode == Fit ? "Fit" : "Apply") << "\n";
  os << indent
     << "TransformFileName: " << (this->TransformFileName ? this->TransformFileName : "(none)")
     << "\n";
  os << indent << "KeepFraction: " << this->KeepFraction << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
}
