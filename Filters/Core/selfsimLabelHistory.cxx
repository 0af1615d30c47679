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

std::int64_t LabelHistory::End(std::int64_t tag)
{
  if (!this->Opened)
  {
    return 0;
  }
  this->Opened = false;
  this->Last.assign(this->Open.begin(), this->Open.end());
  // Cell order, so that a step reads the same whatever the hash table did.
  std::sort(this->Last.begin(), this->Last.end());
  this->Open.clear();
  if ((!this->Last.empty() || tag >= 0) && this->Maximum > 0)
  {
    this->Steps.push_back({ this->Last, tag });
    if (static_cast<int>(this->Steps.size()) > this->Maximum)
    {
      this->Steps.erase(this->Steps.begin());
    }
  }
  return static_cast<std::int64_t>(this->Last.size());
}

std::int64_t LabelHistory::CellsInStep() const
{
  return static_cast<std::int64_t>(this->Opened ? this->Open.size() : this->Last.size());
}

std::vector<LabelHistory::Change> LabelHistory::Undo(std::int64_t* tag)
{
  if (this->Opened)
  {
    this->End();
  }
  std::vector<Change> changes;
  std::int64_t stepTag = -1;
  if (!this->Steps.empty())
  {
    changes = std::move(this->Steps.back().Changes);
    stepTag = this->Steps.back().Tag;
    this->Steps.pop_back();
  }
  if (tag)
  {
    *tag = stepTag;
  }
  return changes;
}

void LabelHistory::Clear()
{
  this->Steps.clear();
  this->Open.clear();
  this->Opened = false;
  this->Last.clear();
}
} // namespace selfsim
