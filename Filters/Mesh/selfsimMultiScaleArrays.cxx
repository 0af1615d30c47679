// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimMultiScaleArrays.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <algorithm>

namespace selfsim
{
void AttachMultiScaleArrays(vtkPolyData* output, const std::string& name,
  const Eigen::MatrixXd& values, const Eigen::VectorXd& scales, ScaleKind kind,
  bool doublePrecision)
{
  vtkSmartPointer<vtkDataArray> array;
  if (doublePrecision)
  {
    array = vtkSmartPointer<vtkDoubleArray>::New();
  }
  else
  {
    array = vtkSmartPointer<vtkFloatArray>::New();
  }
  array->SetName(name.c_str());
  array->SetNumberOfComponents(static_cast<int>(values.cols()));
  array->SetNumberOfTuples(values.rows());
  for (Eigen::Index v = 0; v < values.rows(); ++v)
  {
    for (Eigen::Index j = 0; j < values.cols(); ++j)
    {
      array->SetComponent(v, static_cast<int>(j), values(v, j));
    }
  }
  output->GetPointData()->AddArray(array);
  vtkNew<vtkDoubleArray> scaleArray;
  scaleArray->SetName(ScalesArrayName(name).c_str());
  scaleArray->SetNumberOfValues(scales.size());
  for (Eigen::Index j = 0; j < scales.size(); ++j)
  {
    scaleArray->SetValue(j, scales[j]);
  }
  output->GetFieldData()->AddArray(scaleArray);
  vtkNew<vtkStringArray> kindArray;
  kindArray->SetName(ScaleKindArrayName(name).c_str());
  kindArray->InsertNextValue(ScaleKindName(kind));
  output->GetFieldData()->AddArray(kindArray);
}

vtkDataArray* FindMultiScaleArray(vtkPolyData* input, const std::string& name)
{
  vtkPointData* pd = input->GetPointData();
  if (!name.empty())
  {
    return pd->GetArray(name.c_str());
  }
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = pd->GetArray(i);
    if (array && array->GetName() &&
      input->GetFieldData()->GetArray(ScalesArrayName(array->GetName()).c_str()))
    {
      return array;
    }
  }
  return nullptr;
}

std::string GetMultiScaleArrays(
  vtkPolyData* input, const std::string& name, bool requireScales, MultiScaleArrays& arrays)
{
  arrays = MultiScaleArrays();
  arrays.Values = FindMultiScaleArray(input, name);
  if (!arrays.Values)
  {
    return name.empty() ? "the input has no multi-scale signature (a point array <Name> with a "
                          "field array <Name>Scales)"
                        : "the input has no point array '" + name + "'";
  }
  const std::string found = arrays.Values->GetName();
  vtkFieldData* field = input->GetFieldData();
  arrays.Scales = field->GetArray(ScalesArrayName(found).c_str());
  arrays.Time = arrays.Values->GetMTime();
  if (!arrays.Scales)
  {
    if (requireScales)
    {
      return "the signature '" + found + "' has no field array '" + ScalesArrayName(found) +
        "' (the multi-scale array convention)";
    }
    return {};
  }
  arrays.Time = std::max<unsigned long long>(arrays.Time, arrays.Scales->GetMTime());
  vtkAbstractArray* kindArray = field->GetAbstractArray(ScaleKindArrayName(found).c_str());
  if (kindArray)
  {
    arrays.Time = std::max<unsigned long long>(arrays.Time, kindArray->GetMTime());
  }
  auto* kindStrings = vtkStringArray::SafeDownCast(kindArray);
  if (kindStrings && kindStrings->GetNumberOfValues() > 0 &&
    !ParseScaleKind(kindStrings->GetValue(0), arrays.Kind))
  {
    return "the signature '" + found + "' has the unknown scale kind '" + kindStrings->GetValue(0) +
      "' (linear, log or log-length)";
  }
  const vtkIdType scaleCount =
    arrays.Scales->GetNumberOfTuples() * arrays.Scales->GetNumberOfComponents();
  if (scaleCount != arrays.Values->GetNumberOfComponents())
  {
    return "the signature '" + found + "' has " +
      std::to_string(arrays.Values->GetNumberOfComponents()) + " components but " +
      std::to_string(scaleCount) + " scales";
  }
  return {};
}

Eigen::VectorXd MultiScaleScales(const MultiScaleArrays& arrays)
{
  if (!arrays.Scales)
  {
    return {};
  }
  const int components = arrays.Scales->GetNumberOfComponents();
  Eigen::VectorXd scales(arrays.Scales->GetNumberOfTuples() * components);
  for (Eigen::Index j = 0; j < scales.size(); ++j)
  {
    scales[j] = arrays.Scales->GetComponent(j / components, static_cast<int>(j % components));
  }
  return scales;
}

std::string MultiScaleColumnAt(
  const MultiScaleArrays& arrays, double scale, Eigen::VectorXd& column, double& usedScale)
{
  const std::string name = arrays.Values->GetName() ? arrays.Values->GetName() : "";
  const Eigen::VectorXd scales = MultiScaleScales(arrays);
  const int a = arrays.Values->GetNumberOfComponents();
  if (scales.size() != a || a < 1)
  {
    return "'" + name + "' has no field array '" + ScalesArrayName(name) + "' with " +
      std::to_string(a) + " values to find scale " + std::to_string(scale) + " in";
  }
  const vtkIdType n = arrays.Values->GetNumberOfTuples();
  column.resize(n);
  if (a == 1)
  {
    for (vtkIdType v = 0; v < n; ++v)
    {
      column[v] = arrays.Values->GetComponent(v, 0);
    }
    usedScale = scales[0];
    return {};
  }
  Eigen::VectorXd grid;
  if (!ScaleGrid(arrays.Kind, scales, grid).empty())
  {
    return "'" + ScalesArrayName(name) + "' is not increasing inside the domain of its scale kind";
  }
  const double u = std::clamp(GridVariable(arrays.Kind, scale), grid[0], grid[a - 1]);
  int j = 0;
  double weight = 0.0;
  GridSegment(grid, u, j, weight);
  for (vtkIdType v = 0; v < n; ++v)
  {
    column[v] = (1.0 - weight) * arrays.Values->GetComponent(v, j) +
      weight * arrays.Values->GetComponent(v, j + 1);
  }
  usedScale = ScaleFromGrid(arrays.Kind, u);
  return {};
}
} // namespace selfsim
