// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkSimilarityPaint.h"

#include "selfsimEditingInputs.h"
#include "selfsimPolyDataConversion.h"

#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkSimilarityPaint);

vtkSimilarityPaint::vtkSimilarityPaint()
{
  this->SetSimilarityArrayName("FanSimilarity");
  this->SetColourArrayName("Colour");
}

vtkSimilarityPaint::~vtkSimilarityPaint()
{
  this->SetSimilarityArrayName(nullptr);
  this->SetColourArrayName(nullptr);
}

int vtkSimilarityPaint::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  Eigen::VectorXd similarity;
  const std::string problem = selfsim::ReadSimilarity(input, this->SimilarityArrayName, similarity);
  if (!problem.empty())
  {
    vtkErrorMacro(<< "No paint: " << problem << ".");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  const std::string colourName = this->ColourArrayName ? this->ColourArrayName : "Colour";
  vtkDataArray* before = input->GetPointData()->GetArray(colourName.c_str());
  if (before && before->GetNumberOfComponents() < 3)
  {
    vtkErrorMacro(<< "No paint: the colour array '" << colourName << "' has "
                  << before->GetNumberOfComponents() << " components (3 or 4 are colours).");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 0;
  }
  // Floating-point colours are 0–1, integer ones 0–255 (VTK's two conventions).
  const double unit =
    before && (before->GetDataType() == VTK_FLOAT || before->GetDataType() == VTK_DOUBLE) ? 1.0
                                                                                          : 255.0;
  selfsim::PassInputToOutput(input, output);
  const vtkIdType n = input->GetNumberOfPoints();
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName(colourName.c_str());
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    const double s = similarity[v];
    const double a = this->Opacity * (this->InvertSimilarity ? 1.0 - s : s);
    for (int c = 0; c < 3; ++c)
    {
      const double old = before ? before->GetComponent(v, c) / unit : this->BaseColour[c];
      const double value =
        (1.0 - a) * std::clamp(old, 0.0, 1.0) + a * std::clamp(this->PaintColour[c], 0.0, 1.0);
      colours->SetTypedComponent(v, c, static_cast<unsigned char>(std::lround(255.0 * value)));
    }
  }
  output->GetPointData()->AddArray(colours);
  return 1;
}

void vtkSimilarityPaint::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SimilarityArrayName: "
     << (this->SimilarityArrayName ? this->SimilarityArrayName : "(none)") << "\n";
  os << indent << "ColourArrayName: " << (this->ColourArrayName ? this->ColourArrayName : "(none)")
     << "\n";
  os << indent << "PaintColour: " << this->PaintColour[0] << " " << this->PaintColour[1] << " "
     << this->PaintColour[2] << "\n";
  os << indent << "BaseColour: " << this->BaseColour[0] << " " << this->BaseColour[1] << " "
     << this->BaseColour[2] << "\n";
  os << indent << "Opacity: " << this->Opacity << "\n";
  os << indent << "InvertSimilarity: " << this->InvertSimilarity << "\n";
}
