// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSmoothShapeDiameterSignature.h"

#include "vtkShapeDiameterFunction.h"

#include "selfsimPolyDataConversion.h"
#include "selfsimSignatureArrays.h"
#include "selfsimSmoothShapeDiameter.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSmoothShapeDiameterSignature);

struct vtkSmoothShapeDiameterSignature::ShapeDiameterCache
{
  vtkSmartPointer<vtkPolyData> ShapeDiameter;
  selfsim::GeometryKey Geometry;
  vtkMTimeType FilterTime = 0;
};

vtkSmoothShapeDiameterSignature::vtkSmoothShapeDiameterSignature()
  : ShapeDiameter(vtkSmartPointer<vtkShapeDiameterFunction>::New())
  , Cache(new ShapeDiameterCache)
{
}

vtkSmoothShapeDiameterSignature::~vtkSmoothShapeDiameterSignature()
{
  this->SetShapeDiameterArrayName(nullptr);
}

vtkShapeDiameterFunction* vtkSmoothShapeDiameterSignature::GetShapeDiameterFunction()
{
  return this->ShapeDiameter;
}

vtkMTimeType vtkSmoothShapeDiameterSignature::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->ShapeDiameter->GetMTime());
}

void vtkSmoothShapeDiameterSignature::SetScales(vtkDoubleArray* scales)
{
  if (!scales)
  {
    this->Scales = nullptr;
  }
  else
  {
    this->Scales = vtkSmartPointer<vtkDoubleArray>::New();
    this->Scales->DeepCopy(scales);
  }
  this->Modified();
}

vtkDoubleArray* vtkSmoothShapeDiameterSignature::GetScales()
{
  return this->Scales;
}

void vtkSmoothShapeDiameterSignature::SetPresetToPaper()
{
  this->SetScaleGrid(PaperGrid);
  this->SetNumberOfScales(100);
  this->SetMassMatrix(BarycentricMass);
  this->ShapeDiameter->SetPresetToPaper();
}

int vtkSmoothShapeDiameterSignature::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);

  selfsim::TriangleMesh mesh;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }

  // The signal: a named input array, or the (cached) internal shape diameter.
  const bool internal = !this->ShapeDiameterArrayName || !*this->ShapeDiameterArrayName;
  vtkDataArray* signal = nullptr;
  if (internal)
  {
    ShapeDiameterCache& cache = *this->Cache;
    const selfsim::GeometryKey geometry = selfsim::GeometryKeyOf(input);
    const bool stale = !cache.ShapeDiameter || cache.Geometry != geometry ||
      cache.FilterTime != this->ShapeDiameter->GetMTime();
    if (stale)
    {
      vtkNew<vtkPolyData> copy;
      copy->ShallowCopy(input);
      this->ShapeDiameter->SetSampleLocationToPoints();
      this->ShapeDiameter->SetInputData(copy);
      // The rays are the first half of the work: forward their progress.
      vtkNew<vtkCallbackCommand> forward;
      forward->SetClientData(this);
      forward->SetCallback(
        [](vtkObject*, unsigned long, void* self, void* fraction)
        {
          static_cast<vtkSmoothShapeDiameterSignature*>(self)->UpdateProgress(
            0.5 * *static_cast<double*>(fraction));
        });
      const unsigned long observer =
        this->ShapeDiameter->AddObserver(vtkCommand::ProgressEvent, forward);
      this->ShapeDiameter->Update();
      this->ShapeDiameter->RemoveObserver(observer);
      this->ShapeDiameter->SetInputData(nullptr);
      if (this->ShapeDiameter->GetErrorCode() != vtkErrorCode::NoError)
      {
        vtkErrorMacro(<< "The shape diameter could not be computed (see the error above).");
        this->SetErrorCode(this->ShapeDiameter->GetErrorCode());
        return 0;
      }
      cache.ShapeDiameter = vtkSmartPointer<vtkPolyData>::New();
      cache.ShapeDiameter->ShallowCopy(this->ShapeDiameter->GetOutput());
      cache.Geometry = geometry;
      cache.FilterTime = this->ShapeDiameter->GetMTime();
    }
    signal = this->Cache->ShapeDiameter->GetPointData()->GetArray("ShapeDiameter");
  }
  else
  {
    signal = input->GetPointData()->GetArray(this->ShapeDiameterArrayName);
    if (!signal || signal->GetNumberOfComponents() != 1)
    {
      vtkErrorMacro(<< "The input has no 1-component point array named '"
                    << this->ShapeDiameterArrayName
                    << "'. Name an existing array, or clear ShapeDiameterArrayName to compute "
                       "the shape diameter.");
      this->SetErrorCode(vtkErrorCode::UserError);
      return 0;
    }
  }
  this->UpdateProgress(0.5);
  if (this->GetAbortExecute())
  {
    return 1;
  }

  Eigen::VectorXd s(mesh.NumberOfVertices());
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    s[v] = signal->GetTuple1(v);
    if (!std::isfinite(s[v]))
    {
      vtkErrorMacro(<< "The shape diameter array has a non-finite value at point " << v << ".");
      this->SetErrorCode(vtkErrorCode::UserError);
      return 0;
    }
  }

  Eigen::VectorXd scales;
  if (this->Scales && this->Scales->GetNumberOfTuples() > 0)
  {
    scales.resize(this->Scales->GetNumberOfTuples());
    for (Eigen::Index j = 0; j < scales.size(); ++j)
    {
      scales[j] = std::min(1.0, std::max(0.0, this->Scales->GetValue(j)));
    }
  }
  else if (this->ScaleGrid == PaperGrid)
  {
    scales = selfsim::PaperScaleGrid(this->NumberOfScales);
  }
  else
  {
    scales = selfsim::LogLengthScaleGrid(mesh.Vertices, mesh.Faces, this->NumberOfScales);
  }

  selfsim::SmoothShapeDiameterOptions options;
  options.Mass = this->MassMatrix == BarycentricMass ? selfsim::MassMatrixType::Barycentric
                                                     : selfsim::MassMatrixType::Voronoi;
  options.Solver = this->Solver == DirectSolver ? selfsim::SmoothingSolver::Direct
                                                : selfsim::SmoothingSolver::Anchored;
  selfsim::SmoothShapeDiameterStatistics statistics;
  const Eigen::MatrixXd ssds =
    selfsim::SmoothShapeDiameter(mesh.Vertices, mesh.Faces, s, scales, options, &statistics,
      [this](double fraction)
      {
        this->UpdateProgress(0.5 + 0.5 * fraction);
        return !this->GetAbortExecute();
      });
  if (this->GetAbortExecute())
  {
    return 1;
  }
  this->NumberOfFactorizations = statistics.NumberOfFactorizations;
  this->NumberOfIterations = static_cast<vtkIdType>(statistics.NumberOfIterations);

  selfsim::PassInputToOutput(input, output);

  selfsim::AttachMultiScaleArrays(output, "SSDS", ssds, scales,
    this->ScaleGrid == PaperGrid ? selfsim::ScaleKind::Linear : selfsim::ScaleKind::LogLength,
    this->OutputPrecision == DOUBLE_PRECISION);
  if (internal)
  {
    output->GetPointData()->AddArray(signal);
    output->GetPointData()->AddArray(
      this->Cache->ShapeDiameter->GetPointData()->GetArray("ShapeDiameterValid"));
  }

  this->UpdateProgress(1.0);
  return 1;
}

void vtkSmoothShapeDiameterSignature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfScales: " << this->NumberOfScales << "\n";
  os << indent << "ScaleGrid: " << (this->ScaleGrid == PaperGrid ? "Paper" : "LogLength") << "\n";
  os << indent << "Scales: " << (this->Scales ? this->Scales->GetNumberOfTuples() : 0)
     << " explicit values\n";
  os << indent
     << "MassMatrix: " << (this->MassMatrix == BarycentricMass ? "Barycentric" : "Voronoi") << "\n";
  os << indent << "Solver: " << (this->Solver == DirectSolver ? "Direct" : "Anchored") << "\n";
  os << indent
     << "OutputPrecision: " << (this->OutputPrecision == DOUBLE_PRECISION ? "Double" : "Single")
     << "\n";
  os << indent << "ShapeDiameterArrayName: "
     << (this->ShapeDiameterArrayName ? this->ShapeDiameterArrayName : "(internal)") << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "ShapeDiameterFunction:\n";
  this->ShapeDiameter->PrintSelf(os, indent.GetNextIndent());
}
