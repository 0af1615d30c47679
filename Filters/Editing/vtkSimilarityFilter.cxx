// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSimilarityFilter.h"

#include "selfsimEditingInputs.h"
#include "selfsimFanArrays.h"
#include "selfsimFanSurface.h"
#include "selfsimGeodesicFans.h"
#include "selfsimMeshOperators.h"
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
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <string>
#include <vector>

vtkStandardNewMacro(vtkSimilarityFilter);

struct vtkSimilarityFilter::Internals
{
  selfsim::FanSurfaceCache Surface;
};

vtkSimilarityFilter::vtkSimilarityFilter()
  : Cache(new Internals)
{
  this->SetSimilarityArrayName("FanSimilarity");
}

vtkSimilarityFilter::~vtkSimilarityFilter()
{
  this->SetSimilarityArrayName(nullptr);
}

int vtkSimilarityFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  Eigen::VectorXd similarity;
  const std::string problem = selfsim::ReadSimilarity(input, this->SimilarityArrayName, similarity);
  if (!problem.empty())
  {
    vtkErrorMacro(<< "No filtering: " << problem << ".");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  selfsim::TriangleMesh mesh;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }
  // The fan of the vtkGeodesicFans run that made the similarity, else this filter's own.
  selfsim::FanOptions options;
  options.Spokes = this->NumberOfSpokes;
  options.Samples = this->SamplesPerSpoke;
  options.Extent = this->Extent * selfsim::PrincipalBoxDiagonal(mesh.Vertices);
  selfsim::ReadFanOptions(input->GetFieldData(), options);
  this->UpdateProgress(0.05);

  std::vector<unsigned char> selected(static_cast<size_t>(mesh.NumberOfVertices()), 0);
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    selected[static_cast<size_t>(v)] = similarity[mesh.InputPointIds[v]] > 0.0;
  }
  Eigen::MatrixXd means;
  try
  {
    const std::shared_ptr<const selfsim::FanSurface> surface =
      this->Cache->Surface.Get(selfsim::GeometryKeyOf(input), mesh.Vertices, mesh.Faces);
    selfsim::FanGaussianMeans(
      *surface->Geodesics, options, this->KernelWidth * options.Extent, selected, means);
  }
  catch (const std::exception& error) // not only selfsim::Error
  {
    vtkErrorMacro(<< "No filtering: " << error.what() << ".");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  this->UpdateProgress(0.9);

  selfsim::PassInputToOutput(input, output);
  const vtkIdType n = input->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->DeepCopy(input->GetPoints());
  vtkNew<vtkDoubleArray> moved;
  moved->SetName("SimilarityDisplacement");
  moved->SetNumberOfComponents(3);
  moved->SetNumberOfTuples(n);
  moved->Fill(0.0);
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    const vtkIdType id = mesh.InputPointIds[v];
    const Eigen::Vector3d offset =
      this->Strength * similarity[id] * (means.row(v) - mesh.Vertices.row(v)).transpose();
    const Eigen::Vector3d x = mesh.Vertices.row(v).transpose() + offset;
    points->SetPoint(id, x.data());
    moved->SetTuple3(id, offset.x(), offset.y(), offset.z());
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(moved);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSimilarityFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SimilarityArrayName: "
     << (this->SimilarityArrayName ? this->SimilarityArrayName : "(none)") << "\n";
  os << indent << "Strength: " << this->Strength << "\n";
  os << indent << "KernelWidth: " << this->KernelWidth << "\n";
  os << indent << "NumberOfSpokes: " << this->NumberOfSpokes << "\n";
  os << indent << "SamplesPerSpoke: " << this->SamplesPerSpoke << "\n";
  os << indent << "Extent: " << this->Extent << "\n";
}
