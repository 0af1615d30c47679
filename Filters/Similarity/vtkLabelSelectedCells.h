// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkLabelSelectedCells
 * @brief Writes a label into the faces of a selection: a similarity map's labels from a
 * selection tool (ParaView's Select Cells, a polygon, an id list).
 *
 * Input 0 is a mesh (vtkPolyData); input 1, optional, a vtkSelection of its cells or points, of
 * any kind vtkExtractSelection understands (ids, frustum, polygon, thresholds, blocks). The
 * selected faces get LabelValue in the cell array LabelArrayName; for a point selection, the
 * faces all of whose points are selected (with the CONTAINING_CELLS qualifier: every face that
 * touches a selected point, as vtkExtractSelection has it). INVERSE selections and several nodes
 * of one kind work as in vtkExtractSelection; ids beyond the mesh select nothing. Every other face
 * keeps the input's label, or 0 when the input has no such array. Two of these in a row (value 1,
 * then 2) label a mesh for vtkSimilarityMap (Algorithms.md §5.1: 0 none, 1 similar, 2 dissimilar);
 * value 0 erases.
 *
 * Output arrays (the input's arrays are passed through):
 * - `LabelArrayName` (cell, vtkUnsignedCharArray, 1 component; `Label` by default): the labels.
 *   An input label array of that name is replaced by this one (its values kept, clamped to
 *   0–255).
 * - `LabeledCellCount` (field, vtkIdTypeArray, 1): the faces this filter labeled.
 *
 * @warning Without a selection (nothing on input 1, or an empty one) the labels pass unchanged
 * and the filter warns. A selection that mixes point and cell nodes, or selects other elements
 * (rows, vertices of a graph), is an error.
 *
 * @sa vtkSimilarityMap vtkExtractSelection vtkSimilarityModel
 */
#ifndef vtkLabelSelectedCells_h
#define vtkLabelSelectedCells_h

#include "SelfSimSimilarityModule.h"

#include <vtkPolyDataAlgorithm.h>

class vtkAlgorithmOutput;
class vtkSelection;

class SELFSIMSIMILARITY_EXPORT vtkLabelSelectedCells : public vtkPolyDataAlgorithm
{
public:
  static vtkLabelSelectedCells* New();
  vtkTypeMacro(vtkLabelSelectedCells, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The cell array written. Default `Label` (vtkSimilarityMap's default).
  vtkSetStringMacro(LabelArrayName);
  vtkGetStringMacro(LabelArrayName);
  ///@}

  ///@{
  /// The label written into the selected faces, 0–255. Default 1 (similar); 2 is dissimilar,
  /// 0 erases.
  vtkSetClampMacro(LabelValue, int, 0, 255);
  vtkGetMacro(LabelValue, int);
  ///@}

  /// The selection (input port 1).
  void SetSelectionConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSelectionData(vtkSelection* selection);

protected:
  vtkLabelSelectedCells();
  ~vtkLabelSelectedCells() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkLabelSelectedCells(const vtkLabelSelectedCells&) = delete;
  void operator=(const vtkLabelSelectedCells&) = delete;

  char* LabelArrayName = nullptr;
  int LabelValue = 1;
};

#endif
