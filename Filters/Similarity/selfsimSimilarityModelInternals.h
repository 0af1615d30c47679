// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimSimilarityModelInternals.h
 * @brief What vtkSimilarityModel holds, shared with vtkSimilarityMap (private to
 * SelfSim::Similarity).
 */
#ifndef selfsimSimilarityModelInternals_h
#define selfsimSimilarityModelInternals_h

#include "vtkSimilarityModel.h"

#include "selfsimSimilarityModel.h"

#include <vtkType.h>

#include <string>
#include <vector>

class vtkAbstractArray;
class vtkPolyData;

struct vtkSimilarityModel::Internals
{
  struct Region
  {
    int Id;
    int Label;
    std::vector<vtkIdType> Cells;
  };

  /// The signature (normalised, with the committed bumps) and the committed sets.
  selfsim::SimilarityModel Kernel;
  /// What the kernel's signature was read from (a cache key).
  vtkAbstractArray* SourceArray = nullptr;
  unsigned long long SourceTime = 0;
  vtkIdType SourcePoints = -1;

  std::vector<Region> Regions;
  int NextRegionId = 0;

  /// The last successful update's relation set, valid while HaveRelationSet is set (cleared by
  /// every change of the model), and the cell labels it used (what Save writes; empty before
  /// the first update of the current signature).
  bool HaveRelationSet = false;
  selfsim::RelationSet Latest;
  std::vector<int> LatestCellLabels;

  /**
   * Reads input's multi-scale signature (requested, or the first one when empty) into the
   * kernel unless it is already there; droppedCommitted tells that another signature replaced
   * one with committed sets. "" on success, else why.
   */
  std::string PrepareSignature(
    vtkPolyData* input, const std::string& requested, bool& droppedCommitted);
};

#endif
