// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkGeodesicFans.h"

#include "selfsimError.h"
#include "selfsimFanSurface.h"
#include "selfsimGeodesicFans.h"
#include "selfsimMeshOperators.h"
#include "selfsimMeshTopology.h"
#include "selfsimMultiScaleArrays.h"
#include "selfsimPolyDataConversion.h"
#include "selfsimStraightestGeodesics.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkGeodesicFans);

namespace
{
struct SignalSpec
{
  std::string Name;
  double Weight = 1.0;
  /// `Name@scale`: one scale of a multi-scale signature (NaN: the whole array).
  double Scale = std::numeric_limits<double>::quiet_NaN();
  /// The signal as given, with its weight ("1" when none was given): what FanSignals records.
  std::string Typed;
};

/// "a,b:0.5,S@0.4" into names, weights and scales; "" when it parses, else why not. A name
/// that is a point array as it stands (isArray) is never split at its '@'.
std::string ParseSignals(const std::string& text,
  const std::function<bool(const std::string&)>& isArray, std::vector<SignalSpec>& specs)
{
  specs.clear();
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (item.empty())
    {
      continue;
    }
    SignalSpec spec;
    const size_t colon = item.rfind(':');
    spec.Name = item.substr(0, colon);
    spec.Typed = spec.Name + ":" + (colon == std::string::npos ? "1" : item.substr(colon + 1));
    if (colon != std::string::npos)
    {
      const std::string weight = item.substr(colon + 1);
      char* end = nullptr;
      spec.Weight = std::strtod(weight.c_str(), &end);
      if (weight.empty() || *end != '\0' || !(spec.Weight > 0.0) || !std::isfinite(spec.Weight))
      {
        return "the signal '" + item + "' has no weight > 0 after its ':'";
      }
    }
    const size_t at = spec.Name.rfind('@');
    if (at != std::string::npos && !isArray(spec.Name))
    {
      const std::string scale = spec.Name.substr(at + 1);
      char* end = nullptr;
      spec.Scale = std::strtod(scale.c_str(), &end);
      spec.Name.resize(at);
      if (scale.empty() || *end != '\0' || !std::isfinite(spec.Scale) || spec.Name.empty())
      {
        return "the signal '" + item + "' has no scale (a number) after its '@'";
      }
      if (spec.Name == "geometry")
      {
        return "the signal '" + item + "': geometry has no scales";
      }
    }
    specs.push_back(spec);
  }
  if (specs.empty())
  {
    return "no signal: Signals lists 'geometry' and point arrays, e.g. 'geometry,Curvature:0.5'";
  }
  return {};
}
} // namespace

struct vtkGeodesicFans::Internals
{
  selfsim::FanSurfaceCache Surface;
};

vtkGeodesicFans::vtkGeodesicFans()
  : Cache(new Internals)
{
  this->SetSignals("geometry");
}

vtkGeodesicFans::~vtkGeodesicFans()
{
  this->SetSignals(nullptr);
}

int vtkGeodesicFans::RequestData(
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
  std::vector<SignalSpec> specs;
  const std::string parseProblem = ParseSignals(
    this->Signals ? this->Signals : "",
    [input](const std::string& name)
    { return input && input->GetPointData()->GetArray(name.c_str()) != nullptr; },
    specs);
  if (!parseProblem.empty())
  {
    return fail("No fans: " + parseProblem + ".");
  }
  selfsim::TriangleMesh mesh;
  if (const unsigned long code = selfsim::ConvertFilterInput(this, input, false, mesh))
  {
    this->SetErrorCode(code);
    return 0;
  }
  const int n = mesh.NumberOfVertices();
  std::vector<selfsim::FanSignal> signals;
  for (const SignalSpec& spec : specs)
  {
    selfsim::FanSignal signal;
    signal.Weight = spec.Weight;
    if (spec.Name == "geometry")
    {
      signal.Geometry = true;
    }
    else if (!std::isnan(spec.Scale))
    {
      // One column of a multi-scale signature, interpolated at the scale as every other
      // filter reads one (the grid's own variable, clamped at the ends).
      selfsim::MultiScaleArrays arrays;
      std::string problem = selfsim::GetMultiScaleArrays(input, spec.Name, true, arrays);
      Eigen::VectorXd column;
      double usedScale = 0.0;
      if (problem.empty())
      {
        problem = selfsim::MultiScaleColumnAt(arrays, spec.Scale, column, usedScale);
      }
      if (problem.empty() && column.size() != input->GetNumberOfPoints())
      {
        problem = "the signature has one value per point of another mesh";
      }
      if (!problem.empty())
      {
        std::ostringstream what;
        what << "No fans: the signal '" << spec.Name << "@" << spec.Scale << "': " << problem
             << ".";
        return fail(what.str());
      }
      signal.Values.resize(n, 1);
      for (int v = 0; v < n; ++v)
      {
        signal.Values(v, 0) = column[mesh.InputPointIds[v]];
      }
      if (!signal.Values.allFinite())
      {
        return fail("No fans: the signature '" + spec.Name + "' has values that are not finite.");
      }
    }
    else
    {
      vtkDataArray* array = input->GetPointData()->GetArray(spec.Name.c_str());
      if (!array)
      {
        return fail("No fans: the signal '" + spec.Name +
          "' is neither 'geometry' nor a point array of the input.");
      }
      signal.Values.resize(n, array->GetNumberOfComponents());
      for (int v = 0; v < n; ++v)
      {
        for (int c = 0; c < array->GetNumberOfComponents(); ++c)
        {
          signal.Values(v, c) = array->GetComponent(mesh.InputPointIds[v], c);
        }
      }
      if (!signal.Values.allFinite())
      {
        return fail("No fans: the point array '" + spec.Name + "' has values that are not finite.");
      }
    }
    signals.push_back(std::move(signal));
  }
  const double diagonal = selfsim::PrincipalBoxDiagonal(mesh.Vertices);
  if (!(diagonal > 0.0))
  {
    return fail("No fans: the mesh has no extent (all its vertices coincide).");
  }
  this->UpdateProgress(0.02);

  selfsim::FanOptions options;
  options.Spokes = this->NumberOfSpokes;
  options.Samples = this->SamplesPerSpoke;
  options.Extent = this->Extent * diagonal;
  selfsim::FanSet fans;
  int nonManifold = 0;
  try // not only selfsim::Error: nothing may escape into VTK
  {
    // Counter-clockwise angles need consistently oriented faces (closed components outward).
    const std::shared_ptr<const selfsim::FanSurface> surface =
      this->Cache->Surface.Get(selfsim::GeometryKeyOf(input), mesh.Vertices, mesh.Faces);
    const selfsim::StraightestGeodesics& geodesics = *surface->Geodesics;
    const Eigen::MatrixXd& normals = surface->Normals;
    for (int v = 0; v < n; ++v)
    {
      nonManifold += geodesics.HasFaces(v) && !geodesics.IsManifold(v);
    }
    if (nonManifold > 0)
    {
      vtkWarningMacro(<< nonManifold << " vertices are not manifold (their faces form no single "
                      << "fan): their fans are all masked.");
    }
    this->UpdateProgress(0.1);
    const bool finished = selfsim::ComputeFans(geodesics, normals, signals, options, fans,
      [this](double done)
      {
        this->UpdateProgress(0.1 + 0.85 * done);
        return !this->GetAbortExecute();
      });
    if (!finished)
    {
      return 0;
    }
  }
  catch (const std::exception& error)
  {
    return fail(std::string("No fans: ") + error.what() + ".");
  }

  selfsim::PassInputToOutput(input, output);
  const vtkIdType points = input->GetNumberOfPoints();
  const int S = fans.Spokes, R = fans.Samples, d = fans.Dimension;
  vtkNew<vtkFloatArray> values;
  values->SetName("FanValues");
  values->SetNumberOfComponents(S * R * d);
  values->SetNumberOfTuples(points);
  values->Fill(0.0);
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName("FanMask");
  mask->SetNumberOfComponents(S * R);
  mask->SetNumberOfTuples(points);
  mask->Fill(0);
  vtkNew<vtkDoubleArray> base, normal;
  base->SetName("FanPolarBase");
  normal->SetName("FanNormal");
  for (vtkDoubleArray* array : { base.Get(), normal.Get() })
  {
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(points);
    array->Fill(0.0);
  }
  for (int v = 0; v < n; ++v)
  {
    const vtkIdType id = mesh.InputPointIds[v];
    std::copy_n(fans.Values.row(v).data(), S * R * d, values->GetPointer(id * S * R * d));
    std::copy_n(fans.Mask.row(v).data(), S * R, mask->GetPointer(id * S * R));
    for (int c = 0; c < 3; ++c)
    {
      base->SetComponent(id, c, fans.PolarBase(v, c));
      normal->SetComponent(id, c, fans.Normals(v, c));
    }
  }
  output->GetPointData()->AddArray(values);
  output->GetPointData()->AddArray(mask);
  output->GetPointData()->AddArray(base);
  output->GetPointData()->AddArray(normal);

  vtkFieldData* field = output->GetFieldData();
  auto addInt = [field](const char* name, int value)
  {
    vtkNew<vtkIntArray> array;
    array->SetName(name);
    array->InsertNextValue(value);
    field->AddArray(array);
  };
  addInt("FanSpokes", S);
  addInt("FanSamplesPerSpoke", R);
  addInt("FanDimension", d);
  addInt("NonManifoldFanVertices", nonManifold);
  vtkNew<vtkDoubleArray> extent;
  extent->SetName("FanExtent");
  extent->InsertNextValue(options.Extent);
  field->AddArray(extent);
  vtkNew<vtkStringArray> names;
  names->SetName("FanSignals");
  for (const SignalSpec& spec : specs)
  {
    names->InsertNextValue(spec.Typed);
  }
  field->AddArray(names);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkGeodesicFans::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSpokes: " << this->NumberOfSpokes << "\n";
  os << indent << "SamplesPerSpoke: " << this->SamplesPerSpoke << "\n";
  os << indent << "Extent: " << this->Extent << "\n";
  os << indent << "Signals: " << (this->Signals ? this->Signals : "(none)") << "\n";
}
