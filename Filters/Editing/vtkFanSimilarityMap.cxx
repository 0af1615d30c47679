// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkFanSimilarityMap.h"

#include "selfsimFanQuantization.h"
#include "selfsimGeodesicFans.h"
#include "selfsimMeshTopology.h"
#include "selfsimPolyDataConversion.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkFanSimilarityMap);

/// The spoke codebook and codes of the last fans quantised, kept while they stay the same.
struct vtkFanSimilarityMap::Codebook
{
  selfsim::SpokeQuantizer Quantizer;
  std::vector<std::uint16_t> Codes;
  std::vector<float> Errors;
  const void* Values = nullptr;
  vtkMTimeType Time = 0;
  int Codewords = 0;
};

vtkFanSimilarityMap::vtkFanSimilarityMap() = default;
vtkFanSimilarityMap::~vtkFanSimilarityMap() = default;

namespace
{
int FieldInt(vtkPolyData* input, const char* name)
{
  vtkDataArray* array = input->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? static_cast<int>(array->GetComponent(0, 0)) : 0;
}
} // namespace

int vtkFanSimilarityMap::RequestData(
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
  if (!input)
  {
    return fail("No fan similarity: no input.");
  }
  const vtkIdType n = input->GetNumberOfPoints();
  selfsim::FanView fans;
  fans.Spokes = FieldInt(input, "FanSpokes");
  fans.Samples = FieldInt(input, "FanSamplesPerSpoke");
  fans.Dimension = FieldInt(input, "FanDimension");
  fans.Count = static_cast<int>(n);
  vtkDataArray* valueArray = input->GetPointData()->GetArray("FanValues");
  vtkDataArray* maskArray = input->GetPointData()->GetArray("FanMask");
  // Each count bounded first, so that a crafted file cannot wrap the products below.
  auto plausible = [](int count) { return count > 0 && count <= 4096; };
  const bool counted =
    plausible(fans.Spokes) && plausible(fans.Samples) && plausible(fans.Dimension);
  const int perFan = counted ? fans.Spokes * fans.Samples : 0;
  if (!valueArray || !maskArray || !counted ||
    static_cast<long long>(valueArray->GetNumberOfComponents()) !=
      static_cast<long long>(perFan) * fans.Dimension ||
    maskArray->GetNumberOfComponents() != perFan || valueArray->GetNumberOfTuples() != n ||
    maskArray->GetNumberOfTuples() != n)
  {
    return fail("No fan similarity: the input has no fans (point arrays FanValues and FanMask "
                "with the field data FanSpokes, FanSamplesPerSpoke and FanDimension): run "
                "vtkGeodesicFans first.");
  }
  if (this->SourceVertex >= n)
  {
    return fail("No fan similarity: SourceVertex " + std::to_string(this->SourceVertex) +
      " is not a point of the input (it has " + std::to_string(n) + ").");
  }
  // Compare the arrays where they are (a copy only when they are not float and unsigned char).
  std::vector<float> valueCopy;
  std::vector<unsigned char> maskCopy;
  if (auto* floats = vtkFloatArray::SafeDownCast(valueArray))
  {
    fans.Values = floats->GetPointer(0);
  }
  else
  {
    valueCopy.resize(static_cast<size_t>(n) * perFan * fans.Dimension);
    for (size_t i = 0; i < valueCopy.size(); ++i)
    {
      valueCopy[i] = static_cast<float>(
        valueArray->GetComponent(static_cast<vtkIdType>(i / (perFan * fans.Dimension)),
          static_cast<int>(i % (perFan * fans.Dimension))));
    }
    fans.Values = valueCopy.data();
  }
  if (auto* bytes = vtkUnsignedCharArray::SafeDownCast(maskArray))
  {
    fans.Mask = bytes->GetPointer(0);
  }
  else
  {
    maskCopy.resize(static_cast<size_t>(n) * perFan);
    for (size_t i = 0; i < maskCopy.size(); ++i)
    {
      maskCopy[i] = maskArray->GetComponent(
                      static_cast<vtkIdType>(i / perFan), static_cast<int>(i % perFan)) != 0.0;
    }
    fans.Mask = maskCopy.data();
  }

  Eigen::VectorXd distance, rotation;
  Eigen::VectorXi shift;
  try
  {
    if (this->NumberOfCodewords >= 2)
    {
      const vtkMTimeType time = std::max(valueArray->GetMTime(), maskArray->GetMTime());
      if (!this->Quantized || this->Quantized->Values != valueArray ||
        this->Quantized->Time != time || this->Quantized->Codewords != this->NumberOfCodewords)
      {
        auto codebook = std::make_unique<Codebook>();
        codebook->Quantizer.Train(fans, this->NumberOfCodewords);
        codebook->Quantizer.EncodeAll(fans, codebook->Codes, &codebook->Errors);
        codebook->Values = valueArray;
        codebook->Time = time;
        codebook->Codewords = this->NumberOfCodewords;
        this->Quantized = std::move(codebook);
      }
      this->Quantized->Quantizer.CompareToAll(fans, this->Quantized->Codes, this->Quantized->Errors,
        static_cast<int>(this->SourceVertex), distance, shift, rotation);
    }
    else
    {
      selfsim::CompareToAll(fans, static_cast<int>(this->SourceVertex), distance, shift, rotation);
    }
  }
  catch (const std::exception& error) // not only selfsim::Error
  {
    return fail(std::string("No fan similarity: ") + error.what() + ".");
  }
  this->UpdateProgress(0.6);

  double alpha = this->Alpha;
  if (alpha <= 0.0)
  {
    // The distance below which SimilarFraction of the other vertices lie.
    std::vector<double> finite;
    finite.reserve(static_cast<size_t>(n));
    for (vtkIdType q = 0; q < n; ++q)
    {
      if (q != this->SourceVertex && std::isfinite(distance[q]))
      {
        finite.push_back(distance[q]);
      }
    }
    if (!finite.empty())
    {
      const size_t k = std::min(finite.size() - 1,
        static_cast<size_t>(
          std::floor(this->SimilarFraction * static_cast<double>(finite.size()))));
      std::nth_element(
        finite.begin(), finite.begin() + static_cast<std::ptrdiff_t>(k), finite.end());
      alpha = finite[k];
    }
    // A mesh of identical fans: every distance 0, every vertex as similar as the source.
    alpha = alpha > 0.0 ? alpha : 1e-300;
  }
  Eigen::VectorXd similarity(n);
  for (vtkIdType q = 0; q < n; ++q)
  {
    similarity[q] = std::clamp((alpha - distance[q]) / alpha, 0.0, 1.0);
  }
  similarity[this->SourceVertex] = 1.0;
  if (this->SmoothingIterations > 0)
  {
    selfsim::TriangleMesh mesh;
    if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
    {
      this->SetErrorCode(code);
      return 0;
    }
    std::vector<int> offsets, neighbours;
    selfsim::VertexNeighbours(mesh.Faces, mesh.NumberOfVertices(), offsets, neighbours);
    Eigen::VectorXd next = similarity;
    for (int iteration = 0; iteration < this->SmoothingIterations; ++iteration)
    {
      for (int v = 0; v < mesh.NumberOfVertices(); ++v)
      {
        double sum = similarity[mesh.InputPointIds[v]];
        for (int k = offsets[static_cast<size_t>(v)]; k < offsets[static_cast<size_t>(v) + 1]; ++k)
        {
          sum += similarity[mesh.InputPointIds[neighbours[static_cast<size_t>(k)]]];
        }
        next[mesh.InputPointIds[v]] =
          sum / (1 + offsets[static_cast<size_t>(v) + 1] - offsets[static_cast<size_t>(v)]);
      }
      similarity.swap(next);
      next = similarity;
    }
  }
  // The source is itself, whatever the smoothing or the quantisation made of it.
  similarity[this->SourceVertex] = 1.0;
  distance[this->SourceVertex] = 0.0;
  shift[this->SourceVertex] = 0;
  rotation[this->SourceVertex] = 0.0;
  this->UpdateProgress(0.9);

  selfsim::PassInputToOutput(input, output);
  vtkNew<vtkDoubleArray> distanceArray, rotationArray, similarityArray;
  vtkNew<vtkIntArray> shiftArray;
  distanceArray->SetName("FanDistance");
  rotationArray->SetName("FanRotation");
  similarityArray->SetName("FanSimilarity");
  shiftArray->SetName("FanShift");
  distanceArray->SetNumberOfValues(n);
  rotationArray->SetNumberOfValues(n);
  similarityArray->SetNumberOfValues(n);
  shiftArray->SetNumberOfValues(n);
  for (vtkIdType q = 0; q < n; ++q)
  {
    distanceArray->SetValue(q, distance[q]);
    rotationArray->SetValue(q, rotation[q]);
    similarityArray->SetValue(q, similarity[q]);
    shiftArray->SetValue(q, shift[q]);
  }
  output->GetPointData()->AddArray(distanceArray);
  output->GetPointData()->AddArray(shiftArray);
  output->GetPointData()->AddArray(rotationArray);
  output->GetPointData()->AddArray(similarityArray);
  vtkNew<vtkDoubleArray> alphaArray;
  alphaArray->SetName("FanAlpha");
  alphaArray->InsertNextValue(alpha);
  output->GetFieldData()->AddArray(alphaArray);
  vtkNew<vtkIdTypeArray> source;
  source->SetName("FanSourceVertex");
  source->InsertNextValue(this->SourceVertex);
  output->GetFieldData()->AddArray(source);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkFanSimilarityMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SourceVertex: " << this->SourceVertex << "\n";
  os << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "SimilarFraction: " << this->SimilarFraction << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "NumberOfCodewords: " << this->NumberOfCodewords << "\n";
}
