// SPDX-License-Identifier: GPL-3.0-or-later
// Grouped bar charts as PNG (the study commands' --chart), rendered off screen with VTK's charts.
#include "selfsimApp.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkColorSeries.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPlotBar.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>
#include <fstream>

namespace selfsim
{
namespace app
{

std::string WriteBarChart(const std::string& path, const BarChart& chart)
{
  if (!std::getenv("DISPLAY"))
  {
    return "drawing a chart needs an X display (run under xvfb-run)";
  }
  if (chart.Categories.empty() || chart.Series.empty())
  {
    return "nothing to draw";
  }
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x;
  x->SetName("Category");
  table->AddColumn(x);
  for (size_t s = 0; s < chart.Series.size(); ++s)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(chart.Series[s].c_str());
    table->AddColumn(column);
  }
  table->SetNumberOfRows(static_cast<vtkIdType>(chart.Categories.size()));
  for (size_t c = 0; c < chart.Categories.size(); ++c)
  {
    table->SetValue(static_cast<vtkIdType>(c), 0, static_cast<double>(c));
    for (size_t s = 0; s < chart.Series.size(); ++s)
    {
      table->SetValue(static_cast<vtkIdType>(c), static_cast<vtkIdType>(s) + 1, chart.Values[s][c]);
    }
  }
  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(chart.Width, chart.Height);
  vtkNew<vtkChartXY> xy;
  view->GetScene()->AddItem(xy);
  xy->SetTitle(chart.Title);
  xy->GetTitleProperties()->SetFontSize(16);
  xy->SetShowLegend(chart.Series.size() > 1);
  xy->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  xy->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  xy->SetBarWidthFraction(0.8f);
  vtkNew<vtkColorSeries> colours;
  colours->SetColorScheme(vtkColorSeries::BREWER_QUALITATIVE_SET2);
  for (size_t s = 0; s < chart.Series.size(); ++s)
  {
    vtkPlot* bars = xy->AddPlot(vtkChart::BAR);
    bars->SetInputData(table, 0, static_cast<vtkIdType>(s) + 1);
    const vtkColor3ub colour = colours->GetColorRepeating(static_cast<int>(s));
    bars->SetColor(colour.GetRed(), colour.GetGreen(), colour.GetBlue(), 255);
  }
  vtkAxis* bottom = xy->GetAxis(vtkAxis::BOTTOM);
  vtkNew<vtkDoubleArray> positions;
  vtkNew<vtkStringArray> labels;
  for (size_t c = 0; c < chart.Categories.size(); ++c)
  {
    positions->InsertNextValue(static_cast<double>(c));
    labels->InsertNextValue(chart.Categories[c]);
  }
  bottom->SetCustomTickPositions(positions, labels);
  bottom->SetRange(-0.6, static_cast<double>(chart.Categories.size()) - 0.4);
  bottom->SetBehavior(vtkAxis::FIXED);
  bottom->GetLabelProperties()->SetOrientation(90.0);
  bottom->GetLabelProperties()->SetJustificationToRight();
  bottom->GetLabelProperties()->SetVerticalJustificationToCentered();
  bottom->SetTitle("");
  bottom->SetGridVisible(false);
  vtkAxis* left = xy->GetAxis(vtkAxis::LEFT);
  left->SetTitle(chart.ValueTitle);
  left->SetMinimum(0.0);
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> image;
  image->SetInput(view->GetRenderWindow());
  image->ReadFrontBufferOff();
  image->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(image->GetOutputPort());
  writer->Write();
  if (!std::ifstream(path).good())
  {
    return "cannot write '" + path + "'";
  }
  return {};
}

} // namespace app
} // namespace selfsim
