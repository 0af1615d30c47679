// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDescriptorStability.h"

#include "selfsimCurvature.h"
#include "selfsimDescriptorReduction.h"
#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimRingDescriptors.h"
#include "vtkRingDescriptors.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>
#include <vtkStaticCellLocator.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkDescriptorStability);

namespace
{
double TotalArea(const selfsim::VertexMatrix& V, const selfsim::FaceMatrix& F)
{
  return selfsim::FaceAreas(V, F).sum();
}
} // namespace

vtkDescriptorStability::vtkDescriptorStability()
{
  this->SetDescriptors("ND-HIST,DP-HIST,Mean-HIST,Gauss-HIST,SI-HIST,CI-HIST,Mean-VERT,Gauss-VERT");
  this->SetVariants("decimate30,decimate60,decimate80,noise0.001,noise0.0005,noise0.00025,smooth3");
}

vtkDescriptorStability::~vtkDescriptorStability()
{
  this->SetDescriptors(nullptr);
  this->SetVariants(nullptr);
}

int vtkDescriptorStability::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkDescriptorStability::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkTable* output = vtkTable::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message)
  {
    vtkErrorMacro(<< message);
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  };
  const std::vector<std::string> descriptors =
    selfsim::SplitList(this->Descriptors ? this->Descriptors : "");
  const std::vector<std::string> variants =
    selfsim::SplitList(this->Variants ? this->Variants : "");
  if (descriptors.empty() || variants.empty())
  {
    return fail("Set Descriptors and Variants (e.g. \"ND-HIST\" and \"decimate30,noise0.001\").");
  }
  for (const std::string& name : descriptors)
  {
    if (name.rfind("SDF", 0) == 0)
    {
      return fail("The stability study does not take SDF descriptors ('" + name + "').");
    }
  }
  // Variants: kind and amount, validated before any work.
  struct Variant
  {
    std::string Name, Kind;
    double Amount;
  };
  std::vector<Variant> plan;
  for (const std::string& name : variants)
  {
    Variant variant{ name, "", 0.0 };
    for (const char* kind : { "decimate", "noise", "smooth" })
    {
      if (name.rfind(kind, 0) == 0)
      {
        variant.Kind = kind;
        char* end = nullptr;
        const std::string amount = name.substr(std::string(kind).size());
        variant.Amount = std::strtod(amount.c_str(), &end);
        if (amount.empty() || *end != '\0')
        {
          variant.Kind.clear();
        }
      }
    }
    const bool valid = (variant.Kind == "decimate" && variant.Amount > 0 && variant.Amount < 100) ||
      (variant.Kind == "noise" && variant.Amount > 0 && variant.Amount < 1) ||
      (variant.Kind == "smooth" && variant.Amount >= 1 && variant.Amount <= 1000 &&
        variant.Amount == std::floor(variant.Amount));
    if (!valid)
    {
      return fail("Unknown variant '" + name +
        "': use decimate<P> (0 < P < 100 %), noise<D> (0 < D < 1, of the diagonal) or "
        "smooth<N> (N iterations).");
    }
    plan.push_back(variant);
  }

  selfsim::TriangleMesh mesh;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }
  selfsim::FaceMatrix oriented;
  selfsim::OrientFaces(
    mesh.Vertices, mesh.Faces, selfsim::ComputeEdgeTopology(mesh.Faces), oriented, true);
  const Eigen::MatrixXd normals = selfsim::VertexNormals(mesh.Vertices, oriented);
  vtkSmartPointer<vtkPolyData> original = selfsim::TriangleMeshToPolyData(mesh.Vertices, oriented);

  std::string list;
  for (const std::string& name : descriptors)
  {
    list += (list.empty() ? "" : ",") + name;
  }
  // Descriptors of the original, its spacing, and the fitted transforms.
  vtkNew<vtkRingDescriptors> rings;
  rings->SetDescriptors(list.c_str());
  rings->SetInputData(original);
  rings->Update();
  if (rings->GetErrorCode() != 0)
  {
    return fail("The descriptors of the original failed (see the error above).");
  }
  const double spacing =
    rings->GetOutput()->GetFieldData()->GetArray("RingSpacing")->GetComponent(0, 0);
  const selfsim::Curvatures curvatures =
    selfsim::EstimateCurvatures(mesh.Vertices, oriented, normals);
  std::vector<std::string> arrays;
  std::vector<selfsim::DescriptorTransform> transforms;
  std::vector<Eigen::MatrixXd> reference;
  for (const std::string& name : descriptors)
  {
    std::string array = name;
    std::replace(array.begin(), array.end(), '-', '_');
    const Eigen::MatrixXd X =
      selfsim::DataArrayToMatrix(rings->GetOutput()->GetPointData()->GetArray(array.c_str()));
    selfsim::ReductionOptions options; // the survey's keep rule: λ ≥ 0.1 λ₁
    transforms.push_back(selfsim::FitSurveyTransform(
      array, X, name.rfind("Gauss", 0) == 0 ? curvatures.Gaussian : curvatures.Mean, options));
    reference.push_back(transforms.back().Apply(X));
    arrays.push_back(array);
  }
  this->UpdateProgress(0.1);

  vtkNew<vtkStringArray> descriptorColumn, variantColumn;
  descriptorColumn->SetName("Descriptor");
  variantColumn->SetName("Variant");
  vtkNew<vtkDoubleArray> meanColumn, maxColumn;
  meanColumn->SetName("MeanDifference");
  maxColumn->SetName("MaxDifference");
  const double diagonal = selfsim::BoundingBoxDiagonal(mesh.Vertices);
  for (size_t i = 0; i < plan.size(); ++i)
  {
    const Variant& variant = plan[i];
    vtkSmartPointer<vtkPolyData> changed;
    if (variant.Kind == "decimate")
    {
      vtkNew<vtkQuadricDecimation> decimation;
      decimation->SetInputData(original);
      decimation->SetTargetReduction(variant.Amount / 100.0);
      decimation->Update();
      changed = decimation->GetOutput();
    }
    else
    {
      selfsim::VertexMatrix V = mesh.Vertices;
      if (variant.Kind == "noise")
      {
        std::mt19937 random(static_cast<unsigned int>(this->RandomSeed));
        std::normal_distribution<double> normal(0.0, 1.0);
        for (Eigen::Index v = 0; v < V.rows(); ++v)
        {
          const double amount = 0.5 * std::clamp(normal(random), -2.0, 2.0);
          V.row(v) += variant.Amount * diagonal * amount * normals.row(v);
        }
      }
      else
      {
        std::vector<int> offsets, neighbours;
        selfsim::VertexNeighbours(oriented, static_cast<int>(V.rows()), offsets, neighbours);
        const double area = TotalArea(mesh.Vertices, oriented);
        for (int iteration = 0; iteration < static_cast<int>(variant.Amount); ++iteration)
        {
          const selfsim::VertexMatrix next =
            selfsim::UmbrellaSmoothingStep(V, offsets, neighbours, 1.0 / 3.0);
          // Area-normalised: scaled about the centroid back to the original area.
          const Eigen::RowVector3d centroid = next.colwise().mean();
          const double scale = std::sqrt(area / std::max(TotalArea(next, oriented), 1e-300));
          V = (next.rowwise() - centroid) * scale;
          V.rowwise() += centroid;
        }
      }
      changed = selfsim::TriangleMeshToPolyData(V, oriented);
    }
    vtkNew<vtkRingDescriptors> variantRings;
    variantRings->SetDescriptors(list.c_str());
    variantRings->SetRingSpacing(spacing);
    variantRings->SetInputData(changed);
    variantRings->Update();
    if (variantRings->GetErrorCode() != 0)
    {
      return fail("The descriptors of the variant '" + variant.Name + "' failed (see above).");
    }
    vtkPolyData* described = variantRings->GetOutput();
    // Every original vertex on the variant: its closest point, by barycentric coordinates.
    vtkNew<vtkStaticCellLocator> locator;
    locator->SetDataSet(described);
    locator->BuildLocator();
    const Eigen::Index n = mesh.Vertices.rows();
    std::vector<std::array<vtkIdType, 3>> corners(static_cast<size_t>(n));
    std::vector<Eigen::Vector3d> weights(static_cast<size_t>(n));
    vtkNew<vtkIdList> points;
    for (Eigen::Index v = 0; v < n; ++v)
    {
      double x[3] = { mesh.Vertices(v, 0), mesh.Vertices(v, 1), mesh.Vertices(v, 2) };
      double closest[3];
      vtkIdType cell = -1;
      int sub = 0;
      double distance2 = 0.0;
      locator->FindClosestPoint(x, closest, cell, sub, distance2);
      described->GetCellPoints(cell, points);
      Eigen::Vector3d p[3];
      for (int c = 0; c < 3; ++c)
      {
        corners[static_cast<size_t>(v)][static_cast<size_t>(c)] = points->GetId(c);
        double y[3];
        described->GetPoint(points->GetId(c), y);
        p[c] = Eigen::Vector3d(y[0], y[1], y[2]);
      }
      weights[static_cast<size_t>(v)] = selfsim::BarycentricCoordinates(
        p[0], p[1], p[2], Eigen::Vector3d(closest[0], closest[1], closest[2]));
    }
    for (size_t d = 0; d < descriptors.size(); ++d)
    {
      const Eigen::MatrixXd reduced = transforms[d].Apply(
        selfsim::DataArrayToMatrix(described->GetPointData()->GetArray(arrays[d].c_str())));
      const double dimensions = static_cast<double>(reduced.cols());
      double sum = 0.0, worst = 0.0;
      for (Eigen::Index v = 0; v < n; ++v)
      {
        Eigen::RowVectorXd mapped = Eigen::RowVectorXd::Zero(reduced.cols());
        for (int c = 0; c < 3; ++c)
        {
          mapped += weights[static_cast<size_t>(v)][c] *
            reduced.row(corners[static_cast<size_t>(v)][static_cast<size_t>(c)]);
        }
        const double difference = (reference[d].row(v) - mapped).norm() / std::sqrt(dimensions);
        sum += difference;
        worst = std::max(worst, difference);
      }
      descriptorColumn->InsertNextValue(descriptors[d]);
      variantColumn->InsertNextValue(variant.Name);
      meanColumn->InsertNextValue(sum / static_cast<double>(n));
      maxColumn->InsertNextValue(worst);
    }
    this->UpdateProgress(0.1 + 0.9 * static_cast<double>(i + 1) / static_cast<double>(plan.size()));
    if (this->GetAbortExecute())
    {
      return 0;
    }
  }
  output->AddColumn(descriptorColumn);
  output->AddColumn(variantColumn);
  output->AddColumn(meanColumn);
  output->AddColumn(maxColumn);
  return 1;
}

void vtkDescriptorStability::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Descriptors: " << (this->Descriptors ? this->Descriptors : "(none)") << "\n";
  os << indent << "Variants: " << (this->Variants ? this->Variants : "(none)") << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
}
