// SPDX-License-Identifier: GPL-3.0-or-later
// The studio's semantic mode (Documentation/Algorithms.md §11.7, Léon et al. 2016 §5): the
// descriptor of the edited mesh from its part labels, then a pick (a label by its number, a
// point by a click, an isoline by a second click after i) whose weight is shown in colour, and
// the edits by that weight: o smooths, n adds noise, Up/Down extrude, u undoes, e saves. The work
// is the filters' (vtkSemanticSignature once, vtkSemanticWeight per pick, vtkWeightedEdit per
// key); the studio keeps the edited mesh and the undo stack it shares with the fan mode.
#include "selfsimStudio.h"

#include "vtkSemanticLabelReader.h"
#include "vtkSemanticSignature.h"
#include "vtkSemanticWeight.h"
#include "vtkWeightedEdit.h"

#include <vtkAbstractArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace selfsim
{
namespace studio
{
bool Studio::DescribeSemantics()
{
  if (this->Edited->GetPointData()->GetArray("SemanticDistance"))
  {
    return true; // computed once, carried through the edits
  }
  vtkSmartPointer<vtkPolyData> labeled = this->Edited;
  if (!this->Opts.SemanticLabels.empty())
  {
    vtkNew<vtkSemanticLabelReader> reader;
    reader->SetInputData(this->Edited);
    reader->SetFileName(this->Opts.SemanticLabels.c_str());
    reader->Update();
    if (reader->GetErrorCode() != 0)
    {
      this->SetStatus("cannot read the part labels " + this->Opts.SemanticLabels +
        " for this mesh (see the terminal)");
      return false;
    }
    labeled = reader->GetOutput();
  }
  else if (!this->Edited->GetCellData()->GetArray("SemanticLabel"))
  {
    this->SetStatus("the semantic mode needs part labels: --semantic-labels FILE, or a mesh "
                    "with the cell array SemanticLabel");
    return false;
  }
  this->SemanticDescriptor->SetInputData(labeled);
  this->SemanticDescriptor->Update();
  if (this->SemanticDescriptor->GetErrorCode() != 0)
  {
    this->SetStatus("no semantic descriptor (see the terminal)");
    return false;
  }
  vtkPolyData* described = this->SemanticDescriptor->GetOutput();
  // The descriptor and the labels join the edited mesh; its geometry stays as it is.
  this->Edited->GetPointData()->AddArray(described->GetPointData()->GetArray("SemanticDistance"));
  this->Edited->GetCellData()->AddArray(described->GetCellData()->GetArray("SemanticLabel"));
  for (const char* name :
    { "SemanticLabelNames", "SemanticLabelSet", "SemanticSampleCount", "SemanticNormalization" })
  {
    if (vtkAbstractArray* array = described->GetFieldData()->GetAbstractArray(name))
    {
      this->Edited->GetFieldData()->AddArray(array);
    }
  }
  this->SemanticLabelNames.clear();
  if (auto* set = vtkStringArray::SafeDownCast(
        described->GetFieldData()->GetAbstractArray("SemanticLabelSet")))
  {
    for (vtkIdType l = 0; l < set->GetNumberOfValues(); ++l)
    {
      this->SemanticLabelNames.push_back(set->GetValue(l));
    }
  }
  std::printf("semantic descriptor: %zu labels\n", this->SemanticLabelNames.size());
  std::fflush(stdout);
  return true;
}

void Studio::ToggleSemanticMode()
{
  if (this->FanMode)
  {
    this->ToggleFanMode(); // one editing mode at a time
  }
  this->SemanticMode = !this->SemanticMode;
  this->SemanticIsolineNext = false;
  if (this->SemanticMode)
  {
    this->EnsureEdited();
    if (!this->DescribeSemantics())
    {
      this->SemanticMode = false;
      this->Render();
      return;
    }
    this->SemanticWeight->SetInputData(this->Edited);
    this->SemanticEdit->SetInputConnection(this->SemanticWeight->GetOutputPort());
    this->SemanticColours->SetHueRange(0.0, 0.0);
    this->SemanticColours->SetSaturationRange(0.0, 0.85);
    this->SemanticColours->SetValueRange(0.85, 0.85);
    this->SemanticColours->SetTableRange(0.0, 1.0);
    this->SemanticColours->Build();
  }
  this->Brush->SetEnabled(!this->SemanticMode && !this->CurveMode);
  this->CurveWidget->SetEnabled(!this->SemanticMode && this->CurveMode);
  if (this->SemanticMode)
  {
    this->ShowEdited();
    std::string labels;
    for (size_t l = 0; l < this->SemanticLabelNames.size() && l < 9; ++l)
    {
      labels += " " + std::to_string(l + 1) + " " + this->SemanticLabelNames[l];
    }
    this->SetStatus("semantic mode: click a point (i: then its isoline) or pick a label:" + labels +
      "; o smooth, n noise, Up/Down extrude, u undo, d leaves");
    this->Render();
  }
  else
  {
    this->Recolour();
  }
}

bool Studio::ShowSemanticWeight()
{
  this->SemanticWeight->Update();
  if (this->SemanticWeight->GetErrorCode() != 0)
  {
    this->SetStatus("no semantic weight (see the terminal)");
    this->Render();
    return false;
  }
  vtkPolyData* weighted = this->SemanticWeight->GetOutput();
  this->MeshMapper->SetInputData(weighted);
  this->MeshMapper->SetScalarModeToUsePointFieldData();
  this->MeshMapper->SetColorModeToMapScalars();
  this->MeshMapper->SelectColorArray("SemanticWeight");
  this->MeshMapper->SetLookupTable(this->SemanticColours);
  this->MeshMapper->UseLookupTableScalarRangeOn();
  this->MeshMapper->ScalarVisibilityOn();
  vtkDataArray* weight = weighted->GetPointData()->GetArray("SemanticWeight");
  double total = 0.0;
  for (vtkIdType v = 0; v < weight->GetNumberOfTuples(); ++v)
  {
    total += weight->GetComponent(v, 0);
  }
  const int mode = this->SemanticWeight->GetMode();
  char line[240];
  if (mode == vtkSemanticWeight::Label)
  {
    std::snprintf(line, sizeof(line), "semantic weight of label %s: %.0f vertices' worth",
      this->SemanticWeight->GetLabelName(), total);
  }
  else
  {
    std::snprintf(line, sizeof(line), "semantic weight from vertex %lld%s: %.0f vertices' worth",
      static_cast<long long>(this->SemanticWeight->GetSourceVertex()),
      mode == vtkSemanticWeight::Isoline
        ? (" inside isoline " + std::to_string(this->SemanticWeight->GetIsolineValue())).c_str()
        : "",
      total);
  }
  std::printf("%s\n", line);
  std::fflush(stdout);
  this->SetStatus(std::string(line) + "; o smooth, n noise, Up/Down extrude, u undo");
  this->Render();
  return true;
}

bool Studio::OnSemanticMouse(unsigned long event, int x, int y)
{
  if (event != vtkCommand::LeftButtonPressEvent)
  {
    return false;
  }
  const vtkIdType vertex = this->PickVertex(x, y);
  if (vertex < 0)
  {
    return false; // beside the mesh: the camera turns
  }
  if (this->SemanticIsolineNext)
  {
    // The isoline through the clicked vertex: its distance from the picked point.
    this->SemanticIsolineNext = false;
    this->SemanticWeight->SetModeToPoint();
    this->SemanticWeight->Update();
    vtkDataArray* distance = this->SemanticWeight->GetErrorCode() == 0
      ? this->SemanticWeight->GetOutput()->GetPointData()->GetArray("SemanticEditDistance")
      : nullptr;
    const double value = distance ? distance->GetComponent(vertex, 0) : 0.0;
    if (!std::isfinite(value))
    {
      this->SetStatus("no isoline there: the picked point's distance does not reach it");
      this->Render();
      return true;
    }
    this->SemanticWeight->SetIsolineValue(value);
    this->SemanticWeight->SetModeToIsoline();
  }
  else
  {
    this->SemanticWeight->SetModeToPoint();
    this->SemanticWeight->SetSourceVertex(vertex);
    this->SemanticPointPicked = true;
  }
  this->ShowSemanticWeight();
  return true;
}

bool Studio::OnSemanticKey(const std::string& key)
{
  if (!this->SemanticMode)
  {
    return false;
  }
  if (key.size() == 1 && key[0] >= '1' && key[0] <= '9')
  {
    const size_t label = static_cast<size_t>(key[0] - '1');
    if (label < this->SemanticLabelNames.size())
    {
      this->SemanticWeight->SetModeToLabel();
      this->SemanticWeight->SetLabelName(this->SemanticLabelNames[label].c_str());
      this->ShowSemanticWeight();
    }
    return true;
  }
  if (key == "i")
  {
    // The isoline is one of a picked point's distance: a point first.
    const bool point =
      this->SemanticPointPicked && this->SemanticWeight->GetMode() != vtkSemanticWeight::Label;
    this->SemanticIsolineNext = point;
    this->SetStatus(point ? "click where the isoline should pass"
                          : "click a point first; i then picks the isoline of its distance");
    this->Render();
    return true;
  }
  if (key == "u")
  {
    if (!this->FanUndo.empty())
    {
      this->Edited->DeepCopy(this->FanUndo.back());
      this->FanUndo.pop_back();
      std::printf("semantic edit undone\n");
      std::fflush(stdout);
      // Back past the mode's first entry (a fan edit before it): the copy has no descriptor yet.
      if (!this->DescribeSemantics())
      {
        this->Render();
        return true;
      }
      this->ShowSemanticWeight();
    }
    return true;
  }
  if (key == "e")
  {
    this->WriteEdited();
    return true;
  }
  std::string what;
  if (key == "o")
  {
    this->SemanticEdit->SetOperationToSmooth();
    what = "smooth";
  }
  else if (key == "n")
  {
    this->SemanticEdit->SetOperationToNoise();
    what = "noise";
  }
  else if (key == "Up" || key == "Down")
  {
    this->SemanticEdit->SetOperationToExtrude();
    // A step of 1% of √area per key, outwards or inwards.
    this->SemanticEdit->SetExtrusionDistance(key == "Up" ? 0.01 : -0.01);
    what = key == "Up" ? "extrude" : "intrude";
  }
  else
  {
    // The studio's own keys (help, leave, screenshot, camera) still work in this mode.
    return key != "d" && key != "h" && key != "Escape" && key != "w" && key != "F12" && key != "r";
  }
  if (this->SemanticWeight->GetMode() == vtkSemanticWeight::Label
      ? !this->SemanticWeight->GetLabelName()
      : this->SemanticWeight->GetOutput()->GetNumberOfPoints() == 0)
  {
    this->SetStatus("semantic mode: pick a point or a label first");
    this->Render();
    return true;
  }
  this->SemanticEdit->Update();
  if (this->SemanticEdit->GetErrorCode() != 0)
  {
    return true;
  }
  this->CommitEdit(this->SemanticEdit->GetOutput(), "semantic edit " + what);
  return true;
}
} // namespace studio
} // namespace selfsim
