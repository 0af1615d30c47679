// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkSimilarityModel
 * @brief   What a user has told a similarity map: labeled regions and committed relation sets,
 * with their file (Documentation/Algorithms.md §5.1, §5.8).
 *
 * A vtkSimilarityMap takes a model as a parameter (SetModel): the model's regions override the
 * label array of the map's input, and its committed relation sets (scale, interval, exception
 * map) are seen by every later update, so that the next query works on the perturbed signature
 * S' (Graus, Jacobson, Gingold, "Interacting with Self-Similarity", CAD 2021, §4.3). The model
 * never updates a pipeline: Commit() remembers the relation set of the last successful update
 * of a map that used this model, Save() writes what that update used, Load() reads a file back
 * for the mesh it is given. Changing the model (a region, a commit, a load) modifies it, so
 * maps that use it re-execute on their next update.
 *
 * A model belongs to one signature of one mesh: when a map hands it another signature (another
 * mesh, or a recomputed signature), the committed sets are forgotten with a warning.
 *
 * @warning Commit() and Save() need a successful update of a map that uses this model first.
 *
 * @sa vtkSimilarityMap vtkSimilaritySession
 */
#ifndef vtkSimilarityModel_h
#define vtkSimilarityModel_h

#include "SelfSimSimilarityModule.h"

#include <vtkObject.h>

#include <memory>

class vtkIdList;
class vtkPolyData;
class vtkSimilarityMap;

class SELFSIMSIMILARITY_EXPORT vtkSimilarityModel : public vtkObject
{
public:
  static vtkSimilarityModel* New();
  vtkTypeMacro(vtkSimilarityModel, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Adds a labeled region (input cell ids; label 1 similar or 2 dissimilar) over the map's label
  /// array, later regions over earlier ones; returns its id, or −1 (with an error) for a bad
  /// label.
  int AddRegion(vtkIdList* cells, int label);
  /// Removes a region: the labels are exactly as if it had never been added. Returns 1, or 0 if
  /// unknown.
  int RemoveRegion(int id);
  void ClearRegions();
  int GetNumberOfRegions();
  /// The cells the regions label `label` (later regions over earlier ones), in increasing order.
  void GetRegionCells(int label, vtkIdList* cells);

  /// Remembers the relation set of the last successful update of a map that used this model,
  /// then clears the regions. Returns 1, or 0 (with an error) when there is none.
  int Commit();
  /// Forgets every committed relation set.
  void ClearCommitted();
  int GetNumberOfCommittedSets();
  /// True when a map update left a relation set to commit and the model has not changed since
  /// (a change of the labels or of the map's parameters is seen only at the next update).
  bool HasRelationSet();

  /// Writes the signature identity, the labels of the last successful update and the committed
  /// sets as JSON, atomically. Needs a successful update first. Returns 1 on success.
  int Save(const char* fileName);
  /**
   * Reads a model saved for mesh (the input of the maps that will use this model, with the
   * multi-scale signature signatureName, or the first one when null or empty): the file's labels
   * become the regions and its committed sets replace the current ones. On an error of the
   * file (another mesh, a changed signature, a corrupt file) the regions and committed sets stay
   * as they were, but the model has taken mesh's signature (forgetting committed sets made on
   * another signature, with a warning). Returns 1 on success.
   */
  int Load(const char* fileName, vtkPolyData* mesh, const char* signatureName = nullptr);

protected:
  vtkSimilarityModel();
  ~vtkSimilarityModel() override;

private:
  vtkSimilarityModel(const vtkSimilarityModel&) = delete;
  void operator=(const vtkSimilarityModel&) = delete;

  friend class vtkSimilarityMap;
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
