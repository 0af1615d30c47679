// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimLabelHistory.h
 * @brief The undo history of label edits (Documentation/Algorithms.md §5.1): steps of
 * (cell, value before) that restore exactly what a step changed.
 *
 * The label brush records its strokes in one, vtkSimilaritySession the whole workflow's edits
 * (strokes, accepted and rejected suggestions, clearing) in another: one implementation of what
 * "undo" means.
 */
#ifndef selfsimLabelHistory_h
#define selfsimLabelHistory_h

#include "SelfSimCoreModule.h"

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace selfsim
{
class SELFSIMCORE_EXPORT LabelHistory
{
public:
  /// A cell and the label it had before the step first changed it.
  using Change = std::pair<std::int64_t, double>;

  /// Keeps at most maximumSteps steps (the oldest are forgotten; 0 keeps none).
  explicit LabelHistory(int maximumSteps = 100);

  void SetMaximumSteps(int steps);
  int MaximumSteps() const { return this->Maximum; }

  /// Opens a step (closing an open one first).
  void Begin();
  /// Inside a step: the value cell had before; only the first record of a cell in a step counts.
  void Record(std::int64_t cell, double before);
  /// Closes the step; a step that changed nothing and has no tag (tag < 0) is dropped. A tag
  /// (≥ 0) lets the owner undo what else the step did (a decision, say). Returns the cells it
  /// changed.
  std::int64_t End(std::int64_t tag = -1);
  bool IsOpen() const { return this->Opened; }
  /// Cells changed by the open step, or by the last closed one.
  std::int64_t CellsInStep() const;
  /// The last closed step's changes in cell order, kept whatever MaximumSteps (even 0) is.
  const std::vector<Change>& LastStep() const { return this->Last; }

  /// The last step's changes (write each value back to its cell), removed from the history;
  /// empty when there is nothing to undo. An open step is closed first. tag (optional) receives
  /// the step's tag (−1 for none or no step).
  std::vector<Change> Undo(std::int64_t* tag = nullptr);
  int NumberOfSteps() const { return static_cast<int>(this->Steps.size()); }
  void Clear();

private:
  int Maximum;
  bool Opened = false;
  std::unordered_map<std::int64_t, double> Open;
  std::vector<Change> Last;
  struct Step
  {
    std::vector<Change> Changes;
    std::int64_t Tag = -1;
  };
  std::vector<Step> Steps;
};
} // namespace selfsim

#endif
