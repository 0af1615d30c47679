// SPDX-License-Identifier: GPL-3.0-or-later
#include "selfsimLabelHistory.h"

#include <algorithm>

namespace selfsim
{
LabelHistory::LabelHistory(int maximumSteps)
  : Maximum(std::max(0, maximumSteps))
{
}

void LabelHistory::SetMaximumSteps(int steps)
{
  this->Maximum = std::max(0, steps);
  while (static_cast<int>(this->Steps.size()) > this->Maximum)
  {
    this->Steps.erase(this->Steps.begin());
  }
}

void LabelHistory::Begin()
{
  if (this->Opened)
  {
    this->End();
  }
  this->Opened = true;
  this->Open.clear();
}

void LabelHistory::Record(std::int64_t cell, double before)
{
  if (this->Opened)
  {
    this->Open.emplace(cell, before);
  }
}

std::int64_t LabelHistory::End()
{
  if (!this->Opened)
  {
    return 0;
  }
  this->Opened = false;
  this->LastCells = static_cast<std::int64_t>(this->Open.size());
  if (!this->Open.empty() && this->Maximum > 0)
  {
    std::vector<Change> step(this->Open.begin(), this->Open.end());
    // Cell order, so that a step reads the same whatever the hash table did.
    std::sort(step.begin(), step.end());
    this->Steps.push_back(std::move(step));
    if (static_cast<int>(this->Steps.size()) > this->Maximum)
    {
      this->Steps.erase(this->Steps.begin());
    }
  }
  this->Open.clear();
  return this->LastCells;
}

std::int64_t LabelHistory::CellsInStep() const
{
  return this->Opened ? static_cast<std::int64_t>(this->Open.size()) : this->LastCells;
}

std::vector<LabelHistory::Change> LabelHistory::Undo()
{
  if (this->Opened)
  {
    this->End();
  }
  std::vector<Change> step;
  if (!this->Steps.empty())
  {
    step = std::move(this->Steps.back());
    this->Steps.pop_back();
  }
  return step;
}

void LabelHistory::Clear()
{
  this->Steps.clear();
  this->Open.clear();
  this->Opened = false;
  this->LastCells = 0;
}
} // namespace selfsim
