// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkMinCutSegmentation.h"

#include "selfsimMeshTopology.h"
#include "selfsimInstanceSplit.h"
#include "selfsimMinCut.h"
#include "selfsimLabels.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimSegmentFamilies.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMinCutSegmentation);

struct vtkMinCutSegmentation::Internals
{
  // The cut graph of the first input, rebuilt when its geometry or the capacities change.
  selfsim::GeometryKey Geometry;
  double Eta = -1.0, Gamma = -1.0;
  selfsim::CutGraph Graph;
  std::vector<int> CellNode;       // per input cell: its node, −1 for cells without triangles
  std::vector<vtkIdType> NodeCell; // per node: its input cell
  Eigen::MatrixXd NodeCentroids;   // per node: the mean centroid of its triangles
};

namespace
{
/// One polydata of the given cells of input, with their points and the arrays of both: VTK's
/// polydata extraction (vtkPolyData::CopyCells). vtkExtractCells would give an unstructured grid,
/// and vtkGeometryFilter, which turns it back, leaks in VTK 9.1 (LeakSanitizer: its
/// vtkGeometryFilterHelper, every call).
vtkSmartPointer<vtkPolyData> ExtractCells(vtkPolyData* input, const std::vector<vtkIdType>& cells)
{
  vtkNew<vtkIdList> ids;
  ids->SetNumberOfIds(static_cast<vtkIdType>(cells.size()));
  std::copy(cells.begin(), cells.end(), ids->begin());
  auto piece = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints()->GetDataType());
  piece->SetPoints(points);
  piece->AllocateEstimate(static_cast<vtkIdType>(cells.size()), 3);
  piece->GetPointData()->CopyAllocate(input->GetPointData());
  piece->GetCellData()->CopyAllocate(input->GetCellData());
  piece->CopyCells(input, ids);
  piece->GetFieldData()->PassData(input->GetFieldData()); // CopyCells copies no field data
  piece->Squeeze();
  return piece;
}
} // namespace

vtkMinCutSegmentation::vtkMinCutSegmentation()
  : Internal(new Internals)
{
  this->SetNumberOfOutputPorts(2);
  this->SetSimilarArrayName("Similar");
  this->SetLabelArrayName("SimilarityLabel");
  this->SetScoreArrayName("SimilarityScore");
}

vtkMinCutSegmentation::~vtkMinCutSegmentation()
{
  this->SetSimilarArrayName(nullptr);
  this->SetLabelArrayName(nullptr);
  this->SetScoreArrayName(nullptr);
}

int vtkMinCutSegmentation::FillInputPortInformation(int port, vtkInformation* info)
{
  this->Superclass::FillInputPortInformation(port, info);
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

int vtkMinCutSegmentation::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkMultiBlockDataSet");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

vtkMultiBlockDataSet* vtkMinCutSegmentation::GetSegmentPieces()
{
  return vtkMultiBlockDataSet::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkMinCutSegmentation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkMultiBlockDataSet* pieces = vtkMultiBlockDataSet::GetData(outputVector, 1);
  const int families = inputVector[0]->GetNumberOfInformationObjects();
  if (!input || families < 1)
  {
    vtkErrorMacro(<< "No input: connect the output of a vtkSimilarityMap.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  std::vector<vtkPolyData*> inputs;
  for (int k = 0; k < families; ++k)
  {
    vtkPolyData* family = vtkPolyData::GetData(inputVector[0], k);
    if (!family || family->GetNumberOfPoints() != input->GetNumberOfPoints() ||
      family->GetNumberOfCells() != input->GetNumberOfCells())
    {
      vtkErrorMacro(<< "Input connection " << k << " is not the same mesh as connection 0 ("
                    << (family ? family->GetNumberOfPoints() : 0) << " points and "
                    << (family ? family->GetNumberOfCells() : 0) << " cells, expected "
                    << input->GetNumberOfPoints() << " and " << input->GetNumberOfCells()
                    << "): every connection must be a similarity map of the same mesh.");
      this->SetErrorCode(vtkErrorCode::UserError);
      return 0;
    }
    inputs.push_back(family);
  }

  // The cut graph, cached on the geometry and the capacity weights.
  Internals& internal = *this->Internal;
  const selfsim::GeometryKey geometry = selfsim::GeometryKeyOf(input);
  if (internal.Geometry != geometry || internal.Eta != this->DihedralWeight ||
    internal.Gamma != this->LengthWeight)
  {
    internal.Geometry = selfsim::GeometryKey();
    selfsim::TriangleMesh mesh;
    if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
    {
      this->SetErrorCode(code);
      return 0;
    }
    this->UpdateProgress(0.1);
    internal.CellNode.assign(static_cast<size_t>(input->GetNumberOfCells()), -1);
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      internal.CellNode[static_cast<size_t>(mesh.InputCellIds[f])] = 0;
    }
    internal.NodeCell.clear();
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    {
      if (internal.CellNode[static_cast<size_t>(c)] == 0)
      {
        internal.CellNode[static_cast<size_t>(c)] = static_cast<int>(internal.NodeCell.size());
        internal.NodeCell.push_back(c);
      }
    }
    Eigen::VectorXi faceNode(mesh.NumberOfFaces());
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      faceNode[f] = internal.CellNode[static_cast<size_t>(mesh.InputCellIds[f])];
    }
    internal.NodeCentroids.setZero(static_cast<Eigen::Index>(internal.NodeCell.size()), 3);
    Eigen::VectorXd triangles = Eigen::VectorXd::Zero(internal.NodeCentroids.rows());
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      const int node = faceNode[f];
      internal.NodeCentroids.row(node) +=
        (mesh.Vertices.row(mesh.Faces(f, 0)) + mesh.Vertices.row(mesh.Faces(f, 1)) +
          mesh.Vertices.row(mesh.Faces(f, 2))) /
        3.0;
      triangles[node] += 1.0;
    }
    for (Eigen::Index i = 0; i < triangles.size(); ++i)
    {
      internal.NodeCentroids.row(i) /= std::max(1.0, triangles[i]);
    }
    selfsim::DualGraphOptions options;
    options.DihedralWeight = this->DihedralWeight;
    options.LengthWeight = this->LengthWeight;
    // Convex and concave need outward normals: orient like the shape diameter does (closed
    // patches outward exactly, open ones by their swept volume).
    const selfsim::EdgeTopology topology = selfsim::ComputeEdgeTopology(mesh.Faces);
    selfsim::FaceMatrix oriented;
    selfsim::OrientFaces(mesh.Vertices, mesh.Faces, topology, oriented, true);
    this->UpdateProgress(0.2);
    internal.Graph = selfsim::BuildCutGraph(mesh.Vertices, oriented, topology, faceNode,
      static_cast<int>(internal.NodeCell.size()), options);
    internal.Geometry = geometry;
    internal.Eta = this->DihedralWeight;
    internal.Gamma = this->LengthWeight;
    if (internal.Graph.NumberOfNonManifoldEdges > 0)
    {
      vtkWarningMacro(<< internal.Graph.NumberOfNonManifoldEdges
                      << " edges are shared by more than two faces: every pair of their cells "
                         "is joined, with the dihedral taken as flat.");
    }
  }
  this->UpdateProgress(0.3);
  if (this->GetAbortExecute())
  {
    return 0;
  }

  const selfsim::CutGraph& graph = internal.Graph;
  const int nodes = graph.NumberOfNodes;
  std::vector<int> nodeSegment(static_cast<size_t>(nodes), -1),
    nodeFamily(static_cast<size_t>(nodes), -1);
  std::vector<double> cutCosts;
  std::vector<int> splitCounts;
  int segmentCount = 0;
  vtkNew<vtkIdList> points;
  selfsim::TerminalPolicy policy;
  policy.SimilarWeight = this->SimilarWeight;
  policy.OutsideWeight = this->OutsideWeight;
  selfsim::InstanceSplitOptions splitOptions;
  splitOptions.CoreFraction = this->CoreFraction;
  for (int k = 0; k < families; ++k)
  {
    vtkPolyData* family = inputs[static_cast<size_t>(k)];
    const char* similarName = this->SimilarArrayName ? this->SimilarArrayName : "";
    vtkDataArray* similar = family->GetCellData()->GetArray(similarName);
    if (!similar)
    {
      vtkErrorMacro(<< "Input connection " << k << " has no cell array '" << similarName
                    << "': segment the output of a vtkSimilarityMap (or name the cell array of "
                       "similar cells with SetSimilarArrayName).");
      this->SetErrorCode(vtkErrorCode::UserError);
      return 0;
    }
    vtkDataArray* labels =
      this->LabelArrayName ? family->GetCellData()->GetArray(this->LabelArrayName) : nullptr;
    vtkDataArray* scores =
      this->ScoreArrayName ? family->GetPointData()->GetArray(this->ScoreArrayName) : nullptr;
    if (this->OutsideWeight > 0.0 && !scores)
    {
      vtkErrorMacro(<< "Input connection " << k << " has no point array '"
                    << (this->ScoreArrayName ? this->ScoreArrayName : "")
                    << "' for the outside links: segment the output of a vtkSimilarityMap, or "
                       "set OutsideWeight to 0.");
      this->SetErrorCode(vtkErrorCode::UserError);
      return 0;
    }
    // The map, per node: its label, whether it is similar, its mean score.
    std::vector<signed char> nodeLabel(static_cast<size_t>(nodes), selfsim::Unlabeled);
    std::vector<unsigned char> nodeSimilar(static_cast<size_t>(nodes), 0);
    Eigen::VectorXd nodeScore = Eigen::VectorXd::Constant(nodes, std::nan(""));
    for (int i = 0; i < nodes; ++i)
    {
      const vtkIdType c = internal.NodeCell[static_cast<size_t>(i)];
      const long label = labels ? std::lround(labels->GetComponent(c, 0)) : 0;
      nodeLabel[static_cast<size_t>(i)] =
        label == selfsim::SimilarLabel || label == selfsim::DissimilarLabel
        ? static_cast<signed char>(label)
        : selfsim::Unlabeled;
      nodeSimilar[static_cast<size_t>(i)] = similar->GetComponent(c, 0) != 0.0;
      // Only unlabeled cells outside the similar part read their score (the outside links).
      if (scores && this->OutsideWeight > 0.0 && !nodeSimilar[static_cast<size_t>(i)] &&
        nodeLabel[static_cast<size_t>(i)] == selfsim::Unlabeled)
      {
        family->GetCellPoints(c, points);
        double mean = 0.0;
        for (vtkIdType p = 0; p < points->GetNumberOfIds(); ++p)
        {
          mean += scores->GetComponent(points->GetId(p), 0);
        }
        nodeScore[i] = mean / std::max<vtkIdType>(1, points->GetNumberOfIds());
      }
    }
    const selfsim::TerminalLinks links =
      selfsim::ComputeTerminalLinks(nodeLabel, nodeSimilar, nodeScore, policy);
    if (links.Sources == 0)
    {
      vtkErrorMacro(<< "Input connection " << k << " has no cell classified similar (cell array '"
                    << similarName
                    << "' is 0 everywhere): label a similar region in vtkSimilarityMap first.");
      this->SetErrorCode(vtkErrorCode::UserError);
      return 0;
    }
    if (links.Sources == nodes)
    {
      vtkWarningMacro(<< "Every cell of input connection " << k
                      << " is similar: each connected component is one segment.");
    }
    std::vector<unsigned char> taken(static_cast<size_t>(nodes), 0);
    for (int i = 0; i < nodes; ++i)
    {
      taken[static_cast<size_t>(i)] = nodeSegment[static_cast<size_t>(i)] >= 0;
    }
    selfsim::FamilySegments result;
    try
    {
      result = selfsim::SegmentFamily(graph, internal.NodeCentroids, links, nodeLabel, taken,
        this->SplitInstances != 0, splitOptions);
    }
    catch (const std::exception& error)
    {
      vtkErrorMacro(<< "The minimum cut failed: " << error.what() << ".");
      this->SetErrorCode(vtkErrorCode::UserError);
      return 0;
    }
    cutCosts.push_back(result.CutCost);
    splitCounts.push_back(result.SplitSegments);
    for (int i = 0; i < nodes; ++i)
    {
      if (result.Segment[i] >= 0)
      {
        nodeSegment[static_cast<size_t>(i)] = segmentCount + result.Segment[i];
        nodeFamily[static_cast<size_t>(i)] = k;
      }
    }
    segmentCount += result.Count;
    this->UpdateProgress(0.3 + 0.6 * (k + 1) / families);
    if (this->GetAbortExecute())
    {
      return 0;
    }
  }

  selfsim::PassInputToOutput(input, output);
  const vtkIdType cells = input->GetNumberOfCells();
  vtkNew<vtkIntArray> cellSegment, cellFamily, pointSegment, segmentCountArray, cellCounts;
  cellSegment->SetName("SegmentId");
  cellSegment->SetNumberOfValues(cells);
  cellFamily->SetName("SegmentFamily");
  cellFamily->SetNumberOfValues(cells);
  pointSegment->SetName("SegmentId");
  pointSegment->SetNumberOfValues(input->GetNumberOfPoints());
  pointSegment->FillValue(-1);
  std::vector<int> sizes(static_cast<size_t>(segmentCount), 0);
  std::vector<std::vector<vtkIdType>> segmentCells(
    this->GenerateSegmentPieces ? static_cast<size_t>(segmentCount) : 0);
  for (vtkIdType c = 0; c < cells; ++c)
  {
    const int node = internal.CellNode[static_cast<size_t>(c)];
    const int s = node >= 0 ? nodeSegment[static_cast<size_t>(node)] : -1;
    cellSegment->SetValue(c, s);
    cellFamily->SetValue(c, node >= 0 ? nodeFamily[static_cast<size_t>(node)] : -1);
    if (s < 0)
    {
      continue;
    }
    ++sizes[static_cast<size_t>(s)];
    if (this->GenerateSegmentPieces)
    {
      segmentCells[static_cast<size_t>(s)].push_back(c);
    }
    input->GetCellPoints(c, points);
    for (vtkIdType i = 0; i < points->GetNumberOfIds(); ++i)
    {
      const int current = pointSegment->GetValue(points->GetId(i));
      if (current < 0 || s < current)
      {
        pointSegment->SetValue(points->GetId(i), s);
      }
    }
  }
  output->GetCellData()->AddArray(cellSegment);
  output->GetCellData()->AddArray(cellFamily);
  output->GetPointData()->AddArray(pointSegment);
  segmentCountArray->SetName("SegmentCount");
  segmentCountArray->InsertNextValue(segmentCount);
  cellCounts->SetName("SegmentCellCount");
  for (int size : sizes)
  {
    cellCounts->InsertNextValue(size);
  }
  vtkNew<vtkDoubleArray> costs;
  costs->SetName("CutCost");
  for (double cost : cutCosts)
  {
    costs->InsertNextValue(cost);
  }
  vtkNew<vtkIntArray> splitArray;
  splitArray->SetName("SplitSegments");
  for (int split : splitCounts)
  {
    splitArray->InsertNextValue(split);
  }
  output->GetFieldData()->AddArray(splitArray);
  output->GetFieldData()->AddArray(segmentCountArray);
  output->GetFieldData()->AddArray(cellCounts);
  output->GetFieldData()->AddArray(costs);

  if (pieces)
  {
    pieces->Initialize();
    if (this->GenerateSegmentPieces)
    {
      pieces->SetNumberOfBlocks(static_cast<unsigned int>(segmentCount));
      for (int s = 0; s < segmentCount; ++s)
      {
        vtkSmartPointer<vtkPolyData> piece =
          ExtractCells(output, segmentCells[static_cast<size_t>(s)]);
        pieces->SetBlock(static_cast<unsigned int>(s), piece);
        pieces->GetMetaData(static_cast<unsigned int>(s))
          ->Set(vtkCompositeDataSet::NAME(), ("Segment" + std::to_string(s)).c_str());
      }
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMinCutSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DihedralWeight: " << this->DihedralWeight << "\n";
  os << indent << "LengthWeight: " << this->LengthWeight << "\n";
  os << indent << "OutsideWeight: " << this->OutsideWeight << "\n";
  os << indent << "SimilarWeight: " << this->SimilarWeight << "\n";
  os << indent
     << "SimilarArrayName: " << (this->SimilarArrayName ? this->SimilarArrayName : "(none)")
     << "\n";
  os << indent << "LabelArrayName: " << (this->LabelArrayName ? this->LabelArrayName : "(none)")
     << "\n";
  os << indent << "ScoreArrayName: " << (this->ScoreArrayName ? this->ScoreArrayName : "(none)")
     << "\n";
  os << indent << "SplitInstances: " << (this->SplitInstances ? "On" : "Off") << "\n";
  os << indent << "CoreFraction: " << this->CoreFraction << "\n";
  os << indent << "GenerateSegmentPieces: " << (this->GenerateSegmentPieces ? "On" : "Off") << "\n";
}
