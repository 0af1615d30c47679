// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class vtkSemanticCorrespondence
 * @brief For every point of one mesh, the point of another whose semantic descriptor is
 * nearest: correspondence between meshes labeled with the same labels.
 *
 * Léon et al. 2016 (§3.3): meshes described with one label set share a descriptor space, so
 * the nearest descriptor (L2, over the labels both meshes have) is a correspondence that
 * follows the parts, whatever the pose or tessellation (Documentation/Algorithms.md §11.3).
 * Exact nearest neighbours by a kd-tree (nanoflann) over the target's descriptors.
 *
 * Inputs: port 0, the mesh to match from; port 1 (SetTargetData / SetTargetConnection), the
 * mesh to match to. Both need `SemanticDistance` and the same field `SemanticLabelSet` (the
 * components' labels, in order: describe both with the same LabelSet), and should be described
 * alike otherwise (both normalised by size, the default, or both raw: not checked).
 *
 * Output: input 0 with
 * - point `SemanticMatch` (vtkIdType): the target's point nearest in descriptor space, −1 for
 *   a point with an infinite component (no match);
 * - point `SemanticMatchDistance` (double, descriptor units): the distance to it (+∞ then).
 *
 * @sa vtkSemanticSignature vtkSemanticDistanceMap
 */
#ifndef vtkSemanticCorrespondence_h
#define vtkSemanticCorrespondence_h

#include "SelfSimSemanticModule.h"

#include <vtkPolyDataAlgorithm.h>

class SELFSIMSEMANTIC_EXPORT vtkSemanticCorrespondence : public vtkPolyDataAlgorithm
{
public:
  static vtkSemanticCorrespondence* New();
  vtkTypeMacro(vtkSemanticCorrespondence, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The mesh to match to (input port 1).
  void SetTargetData(vtkDataObject* target) { this->SetInputData(1, target); }
  void SetTargetConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkSemanticCorrespondence();
  ~vtkSemanticCorrespondence() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSemanticCorrespondence(const vtkSemanticCorrespondence&) = delete;
  void operator=(const vtkSemanticCorrespondence&) = delete;
};

#endif
