// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkSemanticLabelReader
 * @brief Attaches part labels read from a labels file to the mesh they were made for.
 *
 * Reads the text format of Kalogerakis, Hertzmann and Singh, "Learning 3D mesh segmentation and
 * labeling" (SIGGRAPH 2010), in which the Princeton Segmentation Benchmark's part labels are
 * distributed: a label name on a line, the next line the 1-based ids of its faces, repeated
 * (a name may come back: its faces join the same label). Face ids are the input's cell ids plus
 * one, so the input must be the mesh exactly as the labels' author had it (same cells, same
 * order: read it with vtkMeshReader, without cleaning). Every cell must be listed exactly once.
 *
 * Output: the input with
 * - cell `SemanticLabel` (int): the index of the cell's label in `SemanticLabelNames`;
 * - field `SemanticLabelNames` (strings, in the order of their first appearance in the file).
 *
 * @warning A file that lists a face id beyond the input's cells, a face twice, or leaves a cell
 * out is an error (nothing is attached), as is a missing or unreadable file.
 *
 * @sa vtkSemanticSignature vtkMeshReader
 */
#ifndef vtkSemanticLabelReader_h
#define vtkSemanticLabelReader_h

#include "SelfSimSemanticModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMSEMANTIC_EXPORT vtkSemanticLabelReader : public vtkPolyDataAlgorithm
{
public:
  static vtkSemanticLabelReader* New();
  vtkTypeMacro(vtkSemanticLabelReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The labels file. Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

protected:
  vtkSemanticLabelReader();
  ~vtkSemanticLabelReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkSemanticLabelReader(const vtkSemanticLabelReader&) = delete;
  void operator=(const vtkSemanticLabelReader&) = delete;
};

#endif
