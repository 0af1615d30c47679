// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkCohortReduction.h"

#include "selfsimDescriptorReduction.h"
#include "selfsimError.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>

vtkStandardNewMacro(vtkCohortReduction);

struct vtkCohortReduction::Moments
{
  selfsim::DescriptorMoments Value;
};

vtkCohortReduction::vtkCohortReduction()
  : Accumulated(new Moments)
{
}

vtkCohortReduction::~vtkCohortReduction()
{
  this->SetDescriptorArrayName(nullptr);
}

void vtkCohortReduction::Initialize()
{
  this->Accumulated->Value = selfsim::DescriptorMoments();
}

namespace
{
vtkDataArray* Descriptor(vtkPolyData* mesh, const char* name)
{
  return mesh && name && *name ? mesh->GetPointData()->GetArray(name) : nullptr;
}

// How many vertices have a value that is NaN or infinite.
vtkIdType NonFiniteRows(vtkDataArray* array)
{
  vtkIdType count = 0;
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      if (!std::isfinite(array->GetComponent(t, c)))
      {
        ++count;
        break;
      }
    }
  }
  return count;
}

Eigen::MatrixXd Rows(vtkDataArray* array)
{
  Eigen::MatrixXd X(array->GetNumberOfTuples(), array->GetNumberOfComponents());
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      X(t, c) = array->GetComponent(t, c);
    }
  }
  return X;
}
} // namespace

int vtkCohortReduction::AddMesh(vtkPolyData* mesh)
{
  vtkDataArray* array = Descriptor(mesh, this->DescriptorArrayName);
  if (!array)
  {
    vtkErrorMacro(<< "The mesh has no point array '"
                  << (this->DescriptorArrayName ? this->DescriptorArrayName : "")
                  << "' (set DescriptorArrayName to the descriptor to reduce).");
    return 0;
  }
  if (const vtkIdType bad = NonFiniteRows(array))
  {
    vtkErrorMacro(<< "The descriptor has values that are NaN or infinite at " << bad
                  << " vertices: the moments would be too.");
    return 0;
  }
  try
  {
    // Each mesh's moments alone, then added: the same grouping of the sums as moments computed
    // elsewhere and added by AddMoments, so the same bits.
    selfsim::DescriptorMoments moments;
    moments.Add(Rows(array));
    this->Accumulated->Value.Add(moments);
  }
  catch (const selfsim::Error& error)
  {
    vtkErrorMacro(<< "Cannot add the mesh: " << error.what() << ".");
    return 0;
  }
  return 1;
}

vtkIdType vtkCohortReduction::ComputeMoments(
  vtkPolyData* mesh, const char* arrayName, vtkDoubleArray* sum, vtkDoubleArray* products)
{
  vtkDataArray* array = Descriptor(mesh, arrayName);
  if (!array || !sum || !products)
  {
    vtkGenericWarningMacro(<< "No point array '" << (arrayName ? arrayName : "")
                           << "' to compute moments of.");
    return -1;
  }
  if (const vtkIdType bad = NonFiniteRows(array))
  {
    vtkGenericWarningMacro(<< "The point array '" << arrayName << "' has values that are NaN or "
                           << "infinite at " << bad << " vertices: no moments.");
    return -1;
  }
  selfsim::DescriptorMoments moments;
  moments.Add(Rows(array));
  const Eigen::Index d = moments.Sum.size();
  sum->SetNumberOfComponents(1);
  sum->SetNumberOfValues(d);
  products->SetNumberOfComponents(1);
  products->SetNumberOfValues(d * d);
  for (Eigen::Index i = 0; i < d; ++i)
  {
    sum->SetValue(i, moments.Sum[i]);
    for (Eigen::Index j = 0; j < d; ++j)
    {
      products->SetValue(i * d + j, moments.Products(i, j));
    }
  }
  return static_cast<vtkIdType>(moments.Count);
}

int vtkCohortReduction::AddMoments(vtkIdType count, vtkDoubleArray* sum, vtkDoubleArray* products)
{
  const vtkIdType d = sum ? sum->GetNumberOfValues() : 0;
  if (!sum || !products || count < 0 || products->GetNumberOfValues() != d * d)
  {
    vtkErrorMacro(<< "Moments whose sizes do not agree (sum of d values, products of d×d).");
    return 0;
  }
  selfsim::DescriptorMoments moments;
  moments.Count = count;
  moments.Sum.resize(d);
  moments.Products.resize(d, d);
  for (vtkIdType i = 0; i < d; ++i)
  {
    moments.Sum[i] = sum->GetValue(i);
    for (vtkIdType j = 0; j < d; ++j)
    {
      moments.Products(i, j) = products->GetValue(i * d + j);
    }
  }
  try
  {
    this->Accumulated->Value.Add(moments);
  }
  catch (const selfsim::Error& error)
  {
    vtkErrorMacro(<< "Cannot add the moments: " << error.what() << ".");
    return 0;
  }
  return 1;
}

vtkIdType vtkCohortReduction::GetNumberOfRows() const
{
  return static_cast<vtkIdType>(this->Accumulated->Value.Count);
}

int vtkCohortReduction::WriteTransform(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    vtkErrorMacro(<< "No transform file name.");
    return 0;
  }
  try
  {
    selfsim::ReductionOptions options;
    options.KeepFraction = this->KeepFraction;
    options.NumberOfComponents = this->NumberOfComponents;
    const selfsim::DescriptorTransform transform =
      selfsim::FitTransformFromMoments(this->DescriptorArrayName ? this->DescriptorArrayName : "",
        this->Accumulated->Value, options);
    selfsim::SaveDescriptorTransform(fileName, transform);
  }
  catch (const selfsim::Error& error)
  {
    vtkErrorMacro(<< "No cohort reduction written: " << error.what() << ".");
    return 0;
  }
  return 1;
}

void vtkCohortReduction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DescriptorArrayName: "
     << (this->DescriptorArrayName ? this->DescriptorArrayName : "(none)") << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "KeepFraction: " << this->KeepFraction << "\n";
  os << indent << "Rows: " << this->GetNumberOfRows() << "\n";
}
