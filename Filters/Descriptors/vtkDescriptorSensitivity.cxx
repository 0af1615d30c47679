// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDescriptorSensitivity.h"

#include "selfsimCurvature.h"
#include "selfsimDescriptorReduction.h"
#include "selfsimDescriptorStudy.h"
#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimRingDescriptors.h"
#include "vtkRingDescriptors.h"

#include <vtkAbstractArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkDescriptorSensitivity);

vtkDescriptorSensitivity::vtkDescriptorSensitivity()
{
  this->SetNumberOfInputPorts(2);
  this->SetDescriptors("ND-HIST,DP-HIST,Mean-HIST,Gauss-HIST,SI-HIST,CI-HIST,Mean-VERT,Gauss-VERT");
}

vtkDescriptorSensitivity::~vtkDescriptorSensitivity()
{
  this->SetDescriptors(nullptr);
}

void vtkDescriptorSensitivity::SetPointsData(vtkTable* points)
{
  this->SetInputData(1, points);
}

int vtkDescriptorSensitivity::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  }
  return 1;
}

int vtkDescriptorSensitivity::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* output = vtkTable::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message)
  {
    vtkErrorMacro(<< message);
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  };
  const int meshes = inputVector[0]->GetNumberOfInformationObjects();
  vtkTable* table = vtkTable::GetData(inputVector[1]);
  const std::vector<std::string> descriptors =
    selfsim::SplitList(this->Descriptors ? this->Descriptors : "");
  if (descriptors.empty())
  {
    return fail("Set Descriptors (e.g. \"ND-HIST,Mean-HIST\").");
  }
  // The points, validated before any work.
  vtkAbstractArray* meshColumn = table ? table->GetColumnByName("Mesh") : nullptr;
  vtkAbstractArray* vertexColumn = table ? table->GetColumnByName("Vertex") : nullptr;
  vtkAbstractArray* setColumn = table ? table->GetColumnByName("Set") : nullptr;
  if (!meshColumn || !vertexColumn || !setColumn)
  {
    return fail("The points table (port 1) needs the columns Mesh, Vertex and Set.");
  }
  struct Point
  {
    int Mesh;
    vtkIdType Vertex;
    int Set;
  };
  std::vector<Point> points;
  for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
  {
    bool ok[3] = { false, false, false };
    Point point{ meshColumn->GetVariantValue(row).ToInt(&ok[0]),
      vertexColumn->GetVariantValue(row).ToTypeInt64(&ok[1]),
      setColumn->GetVariantValue(row).ToInt(&ok[2]) };
    if (!ok[0] || !ok[1] || !ok[2])
    {
      return fail("Row " + std::to_string(row) + " of the points table is not three integers.");
    }
    if (point.Mesh < 0 || point.Mesh >= meshes)
    {
      return fail("Row " + std::to_string(row) + " names mesh " + std::to_string(point.Mesh) +
        ", but there are " + std::to_string(meshes) + " meshes (numbered from 0).");
    }
    vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0], point.Mesh);
    if (point.Vertex < 0 || point.Vertex >= mesh->GetNumberOfPoints())
    {
      return fail("Row " + std::to_string(row) + ": vertex " + std::to_string(point.Vertex) +
        " is not a point of mesh " + std::to_string(point.Mesh) + " (" +
        std::to_string(mesh->GetNumberOfPoints()) + " points).");
    }
    points.push_back(point);
  }
  std::vector<int> sets;
  for (const Point& point : points)
  {
    sets.push_back(point.Set);
  }
  {
    std::vector<int> sorted = sets;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end())
    {
      return fail("No set has two points: the study compares corresponding points of a set.");
    }
  }

  // Every mesh converted (and scaled to unit area); one ring spacing for all of them.
  std::vector<vtkSmartPointer<vtkPolyData>> inputs;
  std::vector<selfsim::TriangleMesh> triangleMeshes;
  std::vector<double> diagonals;
  for (int i = 0; i < meshes; ++i)
  {
    vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::GetData(inputVector[0], i);
    selfsim::TriangleMesh triangles;
    if (const unsigned long code = selfsim::ConvertFilterInput(this, mesh, false, triangles))
    {
      this->SetErrorCode(code);
      return 0;
    }
    const double area = selfsim::FaceAreas(triangles.Vertices, triangles.Faces).sum();
    if (this->NormalizeScale && area > 0.0)
    {
      // A copy scaled about its centroid to unit area (ids and attributes unchanged). Area, not
      // the bounding box: the box of a shape with equal principal moments (a cube, a jack)
      // depends on how it is turned.
      const double scale = 1.0 / std::sqrt(area);
      const Eigen::RowVector3d centroid = triangles.Vertices.colwise().mean();
      triangles.Vertices = (triangles.Vertices.rowwise() - centroid) * scale;
      vtkNew<vtkPoints> scaled;
      scaled->SetDataTypeToDouble();
      scaled->SetNumberOfPoints(mesh->GetNumberOfPoints());
      for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
      {
        double x[3];
        mesh->GetPoint(v, x);
        scaled->SetPoint(v, (x[0] - centroid[0]) * scale, (x[1] - centroid[1]) * scale,
          (x[2] - centroid[2]) * scale);
      }
      vtkNew<vtkPolyData> copy;
      copy->ShallowCopy(mesh);
      copy->SetPoints(scaled);
      mesh = copy;
    }
    inputs.push_back(mesh);
    diagonals.push_back(selfsim::PrincipalBoxDiagonal(triangles.Vertices));
    triangleMeshes.push_back(std::move(triangles));
  }
  std::nth_element(diagonals.begin(), diagonals.begin() + static_cast<long>(diagonals.size() / 2),
    diagonals.end());
  const double spacing = 0.0375 * diagonals[diagonals.size() / 2] / this->NumberOfRings;

  // Descriptors of every mesh, and the orientation fields for the reduction.
  std::vector<vtkSmartPointer<vtkPolyData>> described;
  std::vector<Eigen::VectorXd> meanCurvature, gaussCurvature;
  for (int i = 0; i < meshes; ++i)
  {
    vtkPolyData* mesh = inputs[static_cast<size_t>(i)];
    const selfsim::TriangleMesh& triangles = triangleMeshes[static_cast<size_t>(i)];
    vtkNew<vtkRingDescriptors> rings;
    rings->SetInputData(mesh);
    rings->SetDescriptors(this->Descriptors);
    rings->SetNumberOfRings(this->NumberOfRings);
    rings->SetRingSampler(this->RingSampler);
    rings->SetRingSpacing(spacing);
    rings->Update();
    if (rings->GetErrorCode() != 0)
    {
      return fail(
        "The descriptors of mesh " + std::to_string(i) + " failed (see the error above).");
    }
    described.push_back(rings->GetOutput());
    selfsim::FaceMatrix oriented;
    selfsim::OrientFaces(triangles.Vertices, triangles.Faces,
      selfsim::ComputeEdgeTopology(triangles.Faces), oriented, true);
    const selfsim::Curvatures curvatures = selfsim::EstimateCurvatures(
      triangles.Vertices, oriented, selfsim::VertexNormals(triangles.Vertices, oriented));
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(mesh->GetNumberOfPoints());
    Eigen::VectorXd gauss = mean;
    for (int v = 0; v < triangles.NumberOfVertices(); ++v)
    {
      mean[triangles.InputPointIds[v]] = curvatures.Mean[v];
      gauss[triangles.InputPointIds[v]] = curvatures.Gaussian[v];
    }
    meanCurvature.push_back(mean);
    gaussCurvature.push_back(gauss);
    this->UpdateProgress(0.8 * (i + 1) / meshes);
    if (this->GetAbortExecute())
    {
      return 0;
    }
  }

  vtkNew<vtkStringArray> names;
  names->SetName("Descriptor");
  vtkNew<vtkDoubleArray> spread, rank, spreadRelative, rankRelative;
  spread->SetName("Spread");
  rank->SetName("Rank");
  spreadRelative->SetName("SpreadRelative");
  rankRelative->SetName("RankRelative");
  for (const std::string& descriptor : descriptors)
  {
    std::string array = descriptor;
    std::replace(array.begin(), array.end(), '-', '_');
    // Pool every mesh's vertices; fit once; apply to the picked points.
    std::vector<Eigen::MatrixXd> blocks;
    Eigen::Index rows = 0;
    for (const auto& mesh : described)
    {
      blocks.push_back(selfsim::DataArrayToMatrix(mesh->GetPointData()->GetArray(array.c_str())));
      rows += blocks.back().rows();
    }
    Eigen::MatrixXd pooled(rows, blocks.front().cols());
    Eigen::VectorXd orientation(rows);
    const bool gaussian = array.rfind("Gauss", 0) == 0;
    Eigen::Index at = 0;
    std::vector<Eigen::Index> start;
    for (size_t i = 0; i < blocks.size(); ++i)
    {
      start.push_back(at);
      pooled.middleRows(at, blocks[i].rows()) = blocks[i];
      orientation.segment(at, blocks[i].rows()) = gaussian ? gaussCurvature[i] : meanCurvature[i];
      at += blocks[i].rows();
    }
    if (!pooled.allFinite())
    {
      return fail("'" + array + "' holds values that are not finite.");
    }
    const selfsim::DescriptorTransform transform =
      selfsim::FitSurveyTransform(array, pooled, orientation, selfsim::ReductionOptions());
    Eigen::MatrixXd picked(static_cast<Eigen::Index>(points.size()), pooled.cols());
    for (size_t p = 0; p < points.size(); ++p)
    {
      picked.row(static_cast<Eigen::Index>(p)) =
        pooled.row(start[static_cast<size_t>(points[p].Mesh)] + points[p].Vertex);
    }
    const selfsim::SensitivityScores scores =
      selfsim::SensitivityMeasures(transform.Apply(picked), sets);
    names->InsertNextValue(descriptor);
    spread->InsertNextValue(scores.Spread);
    rank->InsertNextValue(scores.Rank);
  }
  auto relative = [](vtkDoubleArray* values, vtkDoubleArray* out)
  {
    double mean = 0.0;
    for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
    {
      mean += values->GetValue(i) / static_cast<double>(values->GetNumberOfTuples());
    }
    for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
    {
      out->InsertNextValue(mean > 0.0 ? values->GetValue(i) / mean : 0.0);
    }
  };
  relative(spread, spreadRelative);
  relative(rank, rankRelative);
  output->AddColumn(names);
  output->AddColumn(spread);
  output->AddColumn(rank);
  output->AddColumn(spreadRelative);
  output->AddColumn(rankRelative);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDescriptorSensitivity::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Descriptors: " << (this->Descriptors ? this->Descriptors : "(none)") << "\n";
  os << indent << "NumberOfRings: " << this->NumberOfRings << "\n";
  os << indent << "RingSampler: " << this->RingSampler << "\n";
  os << indent << "NormalizeScale: " << (this->NormalizeScale ? "On" : "Off") << "\n";
}
