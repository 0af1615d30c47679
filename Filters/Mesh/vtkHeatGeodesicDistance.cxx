// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkHeatGeodesicDistance.h"

#include "selfsimHeatGeodesics.h"
#include "selfsimPolyDataConversion.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkHeatGeodesicDistance);

struct vtkHeatGeodesicDistance::Cache
{
  selfsim::HeatGeodesicSolver Solver;
  selfsim::GeometryKey Geometry;
  double TimeFactor = 0.0;
};

vtkHeatGeodesicDistance::vtkHeatGeodesicDistance()
  : SourcePointIds(vtkIdList::New())
  , SolverCache(new Cache)
{
}

vtkHeatGeodesicDistance::~vtkHeatGeodesicDistance()
{
  this->SourcePointIds->Delete();
}

void vtkHeatGeodesicDistance::SetSourcePointIds(vtkIdList* ids)
{
  this->SourcePointIds->Reset();
  if (ids)
  {
    this->SourcePointIds->DeepCopy(ids);
  }
  this->Modified();
}

vtkIdList* vtkHeatGeodesicDistance::GetSourcePointIds()
{
  return this->SourcePointIds;
}

void vtkHeatGeodesicDistance::AddSourcePointId(vtkIdType id)
{
  this->SourcePointIds->InsertNextId(id);
  this->Modified();
}

void vtkHeatGeodesicDistance::RemoveAllSourcePointIds()
{
  this->SourcePointIds->Reset();
  this->Modified();
}

int vtkHeatGeodesicDistance::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);

  const vtkIdType numberOfPoints = input ? input->GetNumberOfPoints() : 0;
  std::vector<int> sources;
  for (vtkIdType i = 0; i < this->SourcePointIds->GetNumberOfIds(); ++i)
  {
    const vtkIdType id = this->SourcePointIds->GetId(i);
    if (id < 0 || id >= numberOfPoints)
    {
      vtkErrorMacro(<< "Source point id " << id << " is outside [0, " << numberOfPoints
                    << "): pass ids of points of the input.");
      this->SetErrorCode(vtkErrorCode::UserError);
      return 0;
    }
    sources.push_back(static_cast<int>(id));
  }
  if (sources.empty())
  {
    vtkErrorMacro(<< "No source points: call AddSourcePointId() or SetSourcePointIds() first.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }

  Cache& cache = *this->SolverCache;
  const selfsim::GeometryKey geometry = selfsim::GeometryKeyOf(input);
  const bool stale =
    !cache.Solver.IsReady() || cache.Geometry != geometry || cache.TimeFactor != this->TimeFactor;
  if (stale)
  {
    selfsim::TriangleMesh mesh;
    if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
    {
      this->SetErrorCode(code);
      return 0;
    }
    this->UpdateProgress(0.1);
    if (!cache.Solver.Precompute(mesh.Vertices, mesh.Faces, this->TimeFactor))
    {
      vtkErrorMacro(<< "The heat-method systems could not be factorised; the mesh is probably "
                       "badly degenerate. Run vtkMeshValidator with RemoveDegenerateFaces first.");
      this->SetErrorCode(vtkErrorCode::UserError);
      return 0;
    }
    ++this->NumberOfFactorizations;
    cache.Geometry = geometry;
    cache.TimeFactor = this->TimeFactor;
  }
  this->UpdateProgress(0.8);

  const Eigen::VectorXd distance = cache.Solver.Compute(sources);
  selfsim::PassInputToOutput(input, output);
  vtkNew<vtkDoubleArray> array;
  array->SetName("GeodesicDistance");
  array->SetNumberOfValues(numberOfPoints);
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    array->SetValue(p, std::isfinite(distance[p]) ? distance[p] : -1.0);
  }
  output->GetPointData()->AddArray(array);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkHeatGeodesicDistance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TimeFactor: " << this->TimeFactor << "\n";
  os << indent << "NumberOfSourcePointIds: " << this->SourcePointIds->GetNumberOfIds() << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
}
