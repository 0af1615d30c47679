// SPDX-License-Identifier: GPL-3.0-or-later
// The studio's Figure-4 chart: a few labeled vertices' signatures against scale, E_scale, t_s
// and the interval.
#include "selfsimStudio.h"

#include "selfsimLabels.h"
#include "selfsimMultiScaleSignature.h"

#include <vtkAxis.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPointData.h>
#include <vtkTable.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace selfsim
{
namespace studio
{
void Studio::UpdateChart()
{
  vtkPolyData* out = this->Session->GetSimilarityMap();
  if (!out)
  {
    this->Chart->SetVisible(false);
    return;
  }
  const std::string name = this->ArrayName();
  vtkDataArray* signature = out->GetPointData()->GetArray(name.c_str());
  vtkDataArray* scales = out->GetFieldData()->GetArray(selfsim::ScalesArrayName(name).c_str());
  vtkDataArray* objective = out->GetFieldData()->GetArray("ScaleObjective");
  vtkDataArray* used = out->GetCellData()->GetArray("SimilarityLabel");
  if (!signature || !scales || !objective || !used)
  {
    this->Chart->SetVisible(false);
    return;
  }
  this->Chart->ClearPlots();
  const vtkIdType a = scales->GetNumberOfTuples();
  // Up to 5 vertices of each label, spread over the labeled faces.
  std::vector<vtkIdType> picks[2];
  std::vector<vtkIdType> labeled[2];
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < used->GetNumberOfTuples(); ++c)
  {
    const int label = static_cast<int>(used->GetComponent(c, 0));
    if (label == selfsim::SimilarLabel || label == selfsim::DissimilarLabel)
    {
      out->GetCellPoints(c, ids);
      labeled[label - 1].push_back(ids->GetId(0));
    }
  }
  for (int k = 0; k < 2; ++k)
  {
    for (int i = 0; i < 5 && !labeled[k].empty(); ++i)
    {
      picks[k].push_back(labeled[k][labeled[k].size() * static_cast<size_t>(i) / 5]);
    }
  }
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x;
  x->SetName("log10 scale");
  table->AddColumn(x);
  vtkNew<vtkDoubleArray> e;
  e->SetName("E_scale");
  table->AddColumn(e);
  std::vector<std::string> columns;
  for (int k = 0; k < 2; ++k)
  {
    for (size_t i = 0; i < picks[k].size(); ++i)
    {
      vtkNew<vtkDoubleArray> column;
      columns.push_back((k == 0 ? "similar " : "dissimilar ") + std::to_string(i));
      column->SetName(columns.back().c_str());
      table->AddColumn(column);
    }
  }
  table->SetNumberOfRows(a);
  for (vtkIdType j = 0; j < a; ++j)
  {
    table->SetValue(j, 0, std::log10(std::max(scales->GetComponent(j, 0), 1e-300)));
    table->SetValue(j, 1, objective->GetComponent(j, 0));
    int column = 2;
    for (int k = 0; k < 2; ++k)
    {
      for (vtkIdType v : picks[k])
      {
        table->SetValue(j, column++, signature->GetComponent(v, static_cast<int>(j)));
      }
    }
  }
  int column = 2;
  for (int k = 0; k < 2; ++k)
  {
    for (size_t i = 0; i < picks[k].size(); ++i)
    {
      vtkPlot* line = this->Chart->AddPlot(vtkChart::LINE);
      line->SetInputData(table, 0, column++);
      k == 0 ? line->SetColor(40, 170, 70, 255) : line->SetColor(210, 50, 40, 255);
    }
  }
  vtkPlot* energy = this->Chart->AddPlot(vtkChart::LINE);
  energy->SetInputData(table, 0, 1);
  energy->SetColor(60, 60, 60, 255);
  energy->GetPen()->SetLineType(vtkPen::DASH_LINE);
  this->Chart->SetPlotCorner(energy, 1);
  // t_s and the interval.
  const double ts = std::log10(
    std::max(out->GetFieldData()->GetArray("SimilarityScale")->GetComponent(0, 0), 1e-300));
  vtkDataArray* interval = out->GetFieldData()->GetArray("SimilarityInterval");
  vtkNew<vtkTable> marks;
  vtkNew<vtkDoubleArray> mx, low, high;
  mx->SetName("x");
  low->SetName("interval min");
  high->SetName("interval max");
  marks->AddColumn(mx);
  marks->AddColumn(low);
  marks->AddColumn(high);
  marks->SetNumberOfRows(2);
  marks->SetValue(0, 0, table->GetValue(0, 0).ToDouble());
  marks->SetValue(1, 0, table->GetValue(a - 1, 0).ToDouble());
  for (int r = 0; r < 2; ++r)
  {
    marks->SetValue(r, 1, interval->GetComponent(0, 0));
    marks->SetValue(r, 2, interval->GetComponent(1, 0));
  }
  for (int c = 1; c <= 2; ++c)
  {
    vtkPlot* bound = this->Chart->AddPlot(vtkChart::LINE);
    bound->SetInputData(marks, 0, c);
    bound->SetColor(230, 140, 20, 255);
  }
  vtkNew<vtkTable> chosen;
  vtkNew<vtkDoubleArray> cx, cy;
  cx->SetName("t_s");
  cy->SetName("chosen scale");
  chosen->AddColumn(cx);
  chosen->AddColumn(cy);
  chosen->SetNumberOfRows(2);
  double range[2] = { interval->GetComponent(0, 0), interval->GetComponent(1, 0) };
  for (vtkIdType j = 0; j < a; ++j)
  {
    for (int c = 2; c < table->GetNumberOfColumns(); ++c)
    {
      range[0] = std::min(range[0], table->GetValue(j, c).ToDouble());
      range[1] = std::max(range[1], table->GetValue(j, c).ToDouble());
    }
  }
  chosen->SetValue(0, 0, ts);
  chosen->SetValue(1, 0, ts);
  chosen->SetValue(0, 1, range[0]);
  chosen->SetValue(1, 1, range[1]);
  vtkPlot* mark = this->Chart->AddPlot(vtkChart::LINE);
  mark->SetInputData(chosen, 0, 1);
  mark->SetColor(30, 30, 30, 255);
  mark->SetWidth(2.0);
  this->Chart->SetVisible(true);
}

} // namespace studio
} // namespace selfsim
