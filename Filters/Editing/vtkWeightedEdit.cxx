// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkWeightedEdit.h"

#include "selfsimEditingInputs.h"
#include "selfsimMeshOperators.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimWeightedEdit.h"

#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPerlinNoise.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <string>

vtkStandardNewMacro(vtkWeightedEdit);

namespace
{
const char* OperationName(int operation)
{
  return operation == vtkWeightedEdit::Smooth
    ? "Smooth"
    : (operation == vtkWeightedEdit::Noise ? "Noise" : "Extrude");
}
} // namespace

vtkWeightedEdit::vtkWeightedEdit()
{
  this->SetSimilarityArrayName("SemanticWeight");
}

vtkWeightedEdit::~vtkWeightedEdit()
{
  this->SetSimilarityArrayName(nullptr);
}

int vtkWeightedEdit::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message)
  {
    vtkErrorMacro(<< "No edit: " << message << ".");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  };
  if (!input || !input->GetPoints())
  {
    return fail("no input points");
  }
  Eigen::VectorXd weights;
  std::string problem = selfsim::ReadSimilarity(input, this->SimilarityArrayName, weights);
  if (!problem.empty())
  {
    return fail(problem);
  }
  selfsim::TriangleMesh mesh;
  const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh);
  if (code != 0)
  {
    this->SetErrorCode(code);
    return 0;
  }
  const double size = std::sqrt(selfsim::FaceAreas(mesh.Vertices, mesh.Faces).sum());
  if (!(size > 0.0))
  {
    return fail("the mesh has no area");
  }
  const vtkIdType n = input->GetNumberOfPoints();
  Eigen::MatrixXd offsets = Eigen::MatrixXd::Zero(n, 3);
  try // not only selfsim::Error: nothing may escape into VTK
  {
    if (this->Operation == Smooth)
    {
      Eigen::VectorXd meshWeights(mesh.NumberOfVertices());
      for (int v = 0; v < mesh.NumberOfVertices(); ++v)
      {
        meshWeights[v] = weights[mesh.InputPointIds[v]];
      }
      const Eigen::MatrixXd smoothed = selfsim::WeightedLaplacianSmoothing(mesh.Vertices,
        mesh.Faces, meshWeights, this->Iterations, this->Relaxation,
        [this](double fraction)
        {
          this->UpdateProgress(fraction);
          return !this->GetAbortExecute();
        });
      if (this->GetAbortExecute())
      {
        return 0; // stopped on request: no output, no error
      }
      for (int v = 0; v < mesh.NumberOfVertices(); ++v)
      {
        offsets.row(mesh.InputPointIds[v]) = smoothed.row(v) - mesh.Vertices.row(v);
      }
    }
    else
    {
      // The surface's own normals, from the mesh converted above: a FanNormal array passed
      // through an earlier edit (a smoothing) would be those of the geometry before it.
      const Eigen::MatrixXd normals = selfsim::MeshPointNormals(mesh, n);
      vtkNew<vtkPerlinNoise> noise;
      const double frequency = this->NoiseFrequency / size;
      noise->SetFrequency(frequency, frequency, frequency);
      noise->SetPhase(this->NoisePhase);
      noise->SetAmplitude(1.0);
      for (vtkIdType q = 0; q < n; ++q)
      {
        double length = this->ExtrusionDistance * size;
        if (this->Operation == Noise)
        {
          double x[3];
          input->GetPoint(q, x);
          length = this->NoiseAmplitude * size * noise->EvaluateFunction(x);
        }
        offsets.row(q) = weights[q] * length * normals.row(q);
      }
    }
  }
  catch (const std::exception& error)
  {
    return fail(error.what());
  }

  selfsim::PassInputToOutput(input, output);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> moved;
  moved->SetName("SimilarityDisplacement");
  moved->SetNumberOfComponents(3);
  moved->SetNumberOfTuples(n);
  for (vtkIdType q = 0; q < n; ++q)
  {
    if (!offsets.row(q).allFinite())
    {
      offsets.row(q).setZero();
    }
    double x[3];
    input->GetPoint(q, x);
    points->SetPoint(q, x[0] + offsets(q, 0), x[1] + offsets(q, 1), x[2] + offsets(q, 2));
    moved->SetTuple3(q, offsets(q, 0), offsets(q, 1), offsets(q, 2));
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(moved);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkWeightedEdit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SimilarityArrayName: "
     << (this->SimilarityArrayName ? this->SimilarityArrayName : "(none)") << "\n";
  os << indent << "Operation: " << OperationName(this->Operation) << "\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "Relaxation: " << this->Relaxation << "\n";
  os << indent << "NoiseAmplitude: " << this->NoiseAmplitude << "\n";
  os << indent << "NoiseFrequency: " << this->NoiseFrequency << "\n";
  os << indent << "NoisePhase: " << this->NoisePhase[0] << " " << this->NoisePhase[1] << " "
     << this->NoisePhase[2] << "\n";
  os << indent << "ExtrusionDistance: " << this->ExtrusionDistance << "\n";
}
