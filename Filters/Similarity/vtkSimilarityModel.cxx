// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSimilarityModel.h"

#include "selfsimError.h"

#include "selfsimMultiScaleArrays.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimSimilarityModelInternals.h"

#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <map>

vtkStandardNewMacro(vtkSimilarityModel);

std::string vtkSimilarityModel::Internals::PrepareSignature(
  vtkPolyData* input, const std::string& requested, bool& droppedCommitted)
{
  droppedCommitted = false;
  vtkDataArray* array = selfsim::FindMultiScaleArray(input, requested);
  if (!array)
  {
    return !requested.empty()
      ? "the input has no point array '" + requested +
        "' (compute a signature first, e.g. with vtkSmoothShapeDiameterSignature)"
      : std::string("the input has no multi-scale signature (a point array <Name> with a field "
                    "array <Name>Scales); compute one first, e.g. with "
                    "vtkSmoothShapeDiameterSignature or vtkHeatKernelSignature");
  }
  const std::string name = array->GetName();
  selfsim::MultiScaleArrays arrays;
  const std::string problem = selfsim::GetMultiScaleArrays(input, name, true, arrays);
  if (!problem.empty())
  {
    return problem;
  }
  if (this->Kernel.HasSignature() && this->SourceArray == array &&
    this->SourceTime == arrays.Time && this->SourcePoints == input->GetNumberOfPoints() &&
    this->Kernel.Signature().Name() == name)
  {
    return {};
  }
  const vtkIdType n = input->GetNumberOfPoints();
  const Eigen::MatrixXd values = selfsim::DataArrayToMatrix(arrays.Values);
  const Eigen::VectorXd scales = selfsim::MultiScaleScales(arrays);
  const selfsim::MultiScaleSignature& current = this->Kernel.Signature();
  const bool same = this->Kernel.HasSignature() && current.Name() == name &&
    current.NumberOfVertices() == n && current.Checksum() == selfsim::SignatureChecksum(values) &&
    current.Scales() == scales && current.Kind() == arrays.Kind;
  if (!same)
  {
    droppedCommitted = !this->Kernel.Committed().empty();
    try
    {
      this->Kernel.SetSignature(name, values, scales, arrays.Kind);
    }
    catch (const std::exception& error) // not only selfsim::Error
    {
      return error.what();
    }
    this->HaveRelationSet = false;
    this->LatestCellLabels.clear();
  }
  this->SourceArray = array;
  this->SourceTime = arrays.Time;
  this->SourcePoints = n;
  return {};
}

vtkSimilarityModel::vtkSimilarityModel()
  : Internal(new Internals)
{
}

vtkSimilarityModel::~vtkSimilarityModel() = default;

int vtkSimilarityModel::AddRegion(vtkIdList* cells, int label)
{
  if (label != selfsim::SimilarLabel && label != selfsim::DissimilarLabel)
  {
    vtkErrorMacro(<< "A region's label is 1 (similar) or 2 (dissimilar), not " << label << ".");
    return -1;
  }
  Internals::Region region{ this->Internal->NextRegionId++, label, {} };
  if (cells)
  {
    region.Cells.assign(cells->begin(), cells->end());
  }
  this->Internal->Regions.push_back(std::move(region));
  this->Internal->HaveRelationSet = false;
  this->Modified();
  return this->Internal->Regions.back().Id;
}

int vtkSimilarityModel::RemoveRegion(int id)
{
  auto& regions = this->Internal->Regions;
  for (auto it = regions.begin(); it != regions.end(); ++it)
  {
    if (it->Id == id)
    {
      regions.erase(it);
      this->Internal->HaveRelationSet = false;
      this->Modified();
      return 1;
    }
  }
  return 0;
}

void vtkSimilarityModel::ClearRegions()
{
  if (!this->Internal->Regions.empty())
  {
    this->Internal->Regions.clear();
    this->Internal->HaveRelationSet = false;
    this->Modified();
  }
}

int vtkSimilarityModel::GetNumberOfRegions()
{
  return static_cast<int>(this->Internal->Regions.size());
}

void vtkSimilarityModel::GetRegionCells(int label, vtkIdList* cells)
{
  if (!cells)
  {
    return;
  }
  cells->Reset();
  std::map<vtkIdType, int> labels;
  for (const Internals::Region& region : this->Internal->Regions)
  {
    for (vtkIdType c : region.Cells)
    {
      labels[c] = region.Label;
    }
  }
  for (const auto& [cell, value] : labels)
  {
    if (value == label)
    {
      cells->InsertNextId(cell);
    }
  }
}

bool vtkSimilarityModel::HasRelationSet()
{
  return this->Internal->HaveRelationSet;
}

int vtkSimilarityModel::Commit()
{
  Internals& internal = *this->Internal;
  if (!internal.HaveRelationSet)
  {
    vtkErrorMacro(<< "Nothing to commit: update a vtkSimilarityMap that uses this model first "
                     "(the last update failed, or the model changed since).");
    return 0;
  }
  internal.Kernel.Commit(internal.Latest);
  internal.Regions.clear();
  internal.HaveRelationSet = false;
  this->Modified();
  return 1;
}

void vtkSimilarityModel::ClearCommitted()
{
  if (!this->Internal->Kernel.Committed().empty())
  {
    this->Internal->Kernel.ClearCommitted();
    this->Internal->HaveRelationSet = false;
    this->Modified();
  }
}

int vtkSimilarityModel::GetNumberOfCommittedSets()
{
  return static_cast<int>(this->Internal->Kernel.Committed().size());
}

int vtkSimilarityModel::Save(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    vtkErrorMacro(<< "Save needs a file name.");
    return 0;
  }
  if (this->Internal->LatestCellLabels.empty())
  {
    vtkErrorMacro(<< "Save needs a successful update of a vtkSimilarityMap that uses this model "
                     "first.");
    return 0;
  }
  try
  {
    this->Internal->Kernel.Save(fileName, this->Internal->LatestCellLabels);
  }
  catch (const std::exception& error) // not only selfsim::Error
  {
    vtkErrorMacro(<< "The model was not saved: " << error.what() << ".");
    return 0;
  }
  return 1;
}

int vtkSimilarityModel::Load(const char* fileName, vtkPolyData* mesh, const char* signatureName)
{
  if (!fileName || !*fileName)
  {
    vtkErrorMacro(<< "Load needs a file name.");
    return 0;
  }
  if (!mesh)
  {
    vtkErrorMacro(<< "Load needs the mesh (with its signature) the model was saved for.");
    return 0;
  }
  Internals& internal = *this->Internal;
  bool dropped = false;
  const std::string signatureError =
    internal.PrepareSignature(mesh, signatureName ? signatureName : "", dropped);
  if (!signatureError.empty())
  {
    vtkErrorMacro(<< "The model was not loaded: " << signatureError << ".");
    return 0;
  }
  if (dropped)
  {
    vtkWarningMacro(<< "The mesh's signature is not the model's: its committed relation sets "
                       "were forgotten before loading.");
  }
  std::vector<int> labels;
  try
  {
    internal.Kernel.Load(fileName, static_cast<int>(mesh->GetNumberOfCells()), labels);
  }
  catch (const std::exception& error) // not only selfsim::Error
  {
    vtkErrorMacro(<< error.what() << ".");
    return 0;
  }
  internal.Regions.clear();
  for (int label : { int(selfsim::SimilarLabel), int(selfsim::DissimilarLabel) })
  {
    Internals::Region region{ internal.NextRegionId++, label, {} };
    for (size_t c = 0; c < labels.size(); ++c)
    {
      if (labels[c] == label)
      {
        region.Cells.push_back(static_cast<vtkIdType>(c));
      }
    }
    if (!region.Cells.empty())
    {
      internal.Regions.push_back(std::move(region));
    }
  }
  internal.HaveRelationSet = false;
  this->Modified();
  return 1;
}

void vtkSimilarityModel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfRegions: " << this->Internal->Regions.size() << "\n";
  os << indent << "NumberOfCommittedSets: " << this->Internal->Kernel.Committed().size() << "\n";
  os << indent << "RelationSet: " << (this->Internal->HaveRelationSet ? "ready" : "none") << "\n";
  os << indent << "Signature: "
     << (this->Internal->Kernel.HasSignature() ? this->Internal->Kernel.Signature().Name()
                                               : std::string("(none)"))
     << "\n";
}
