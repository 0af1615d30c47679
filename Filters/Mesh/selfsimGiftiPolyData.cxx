// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimGiftiPolyData.h"

#include "vtkFreeSurferMorphometryReader.h"

#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

namespace selfsim
{
bool IsGiftiVertexData(const GiftiDataArray& array)
{
  return array.Intent != GiftiIntentPointSet && array.Intent != GiftiIntentTriangle;
}

std::string GiftiPointArrayName(const GiftiDataArray& array, vtkPointData* pointData)
{
  std::string name = GiftiMetadataValue(array.Metadata, "Name");
  const size_t slash = name.find_last_of("/\\");
  if (slash != std::string::npos)
  {
    name = name.substr(slash + 1);
  }
  // A FreeSurfer file name (lh.sulc, rh.thickness) names the array by its extension; any other
  // name (SDF_0.5) is kept.
  if ((name.rfind("lh.", 0) == 0 || name.rfind("rh.", 0) == 0) && name.size() > 3)
  {
    name = vtkFreeSurferMorphometryReader::DefaultArrayName(name.c_str());
  }
  std::string cleaned;
  for (char c : name)
  {
    if (c != ' ' && c != '\t')
    {
      cleaned += c;
    }
  }
  if (cleaned.empty())
  {
    cleaned = array.Intent == GiftiIntentShape ? "Shape"
      : array.Intent == GiftiIntentLabel       ? "Label"
                                               : "Data";
  }
  std::string unique = cleaned;
  for (int n = 2; pointData && pointData->HasArray(unique.c_str()); ++n)
  {
    unique = cleaned + std::to_string(n);
  }
  return unique;
}

vtkSmartPointer<vtkDataArray> ToVtkArray(const GiftiDataArray& array, const std::string& name)
{
  vtkSmartPointer<vtkDataArray> result;
  switch (array.Type)
  {
    case GiftiType::Float32:
      result = vtkSmartPointer<vtkFloatArray>::New();
      break;
    case GiftiType::Int32:
      result = vtkSmartPointer<vtkIntArray>::New();
      break;
    case GiftiType::UInt8:
      result = vtkSmartPointer<vtkUnsignedCharArray>::New();
      break;
  }
  result->SetName(name.c_str());
  result->SetNumberOfComponents(array.Columns);
  result->SetNumberOfTuples(static_cast<vtkIdType>(array.Rows));
  // Through the double interface: one virtual call per value, no vtkVariant (large cortices).
  for (vtkIdType t = 0; t < static_cast<vtkIdType>(array.Rows); ++t)
  {
    for (int c = 0; c < array.Columns; ++c)
    {
      result->SetComponent(t, c, array.Values[static_cast<size_t>(t * array.Columns + c)]);
    }
  }
  return result;
}

void AddGiftiLabelTable(const GiftiImage& image, vtkFieldData* fieldData)
{
  if (image.Labels.empty())
  {
    return;
  }
  vtkNew<vtkIntArray> keys;
  keys->SetName("GIfTILabelKeys");
  vtkNew<vtkStringArray> names;
  names->SetName("GIfTILabelNames");
  vtkNew<vtkFloatArray> colours;
  colours->SetName("GIfTILabelColours");
  colours->SetNumberOfComponents(4);
  for (const GiftiLabel& label : image.Labels)
  {
    keys->InsertNextValue(label.Key);
    names->InsertNextValue(label.Name);
    colours->InsertNextTypedTuple(label.Colour.data());
  }
  fieldData->AddArray(keys);
  fieldData->AddArray(names);
  fieldData->AddArray(colours);
}

std::vector<GiftiLabel> GiftiLabelTableFromFieldData(vtkFieldData* fieldData)
{
  std::vector<GiftiLabel> labels;
  auto* keys =
    fieldData ? vtkIntArray::SafeDownCast(fieldData->GetArray("GIfTILabelKeys")) : nullptr;
  auto* names = fieldData
    ? vtkStringArray::SafeDownCast(fieldData->GetAbstractArray("GIfTILabelNames"))
    : nullptr;
  auto* colours =
    fieldData ? vtkFloatArray::SafeDownCast(fieldData->GetArray("GIfTILabelColours")) : nullptr;
  if (!keys || !names || names->GetNumberOfValues() != keys->GetNumberOfValues() ||
    (colours &&
      (colours->GetNumberOfComponents() != 4 ||
        colours->GetNumberOfTuples() != keys->GetNumberOfValues())))
  {
    return labels;
  }
  for (vtkIdType l = 0; l < keys->GetNumberOfValues(); ++l)
  {
    GiftiLabel label;
    label.Key = keys->GetValue(l);
    label.Name = names->GetValue(l);
    if (colours)
    {
      colours->GetTypedTuple(l, label.Colour.data());
    }
    labels.push_back(label);
  }
  return labels;
}
} // namespace selfsim
