// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file selfsimGeometryKey.h
 * @brief What a cache of a mesh's geometry is keyed on: which points and cells, and when they
 * last changed.
 *
 * Operators, acceleration structures and graphs depend on a mesh's points and cells only, not
 * on its attribute arrays: painting a label must not rebuild a ray caster. A filter fills the
 * key from its input (selfsim::GeometryKeyOf in SelfSim::Mesh reads a vtkPolyData's points and
 * cell arrays) and rebuilds its cache when the key differs from the cached one.
 */
#ifndef selfsimGeometryKey_h
#define selfsimGeometryKey_h

#include <cstdint>

namespace selfsim
{
struct GeometryKey
{
  /// Identity of the points container (its address; 0 for none) and of the cell containers
  /// (a combination of their addresses).
  std::uintptr_t Points = 0;
  std::uintptr_t Cells = 0;
  /// The largest modification time of the points and of every cell array.
  std::uint64_t Time = 0;
  std::int64_t NumberOfPoints = 0;
  std::int64_t NumberOfCells = 0;

  bool operator==(const GeometryKey& other) const
  {
    return this->Points == other.Points && this->Cells == other.Cells && this->Time == other.Time &&
      this->NumberOfPoints == other.NumberOfPoints && this->NumberOfCells == other.NumberOfCells;
  }
  bool operator!=(const GeometryKey& other) const { return !(*this == other); }
  /// A key that matches no mesh (what an empty cache holds).
  bool IsEmpty() const { return this->Points == 0 && this->Cells == 0 && this->Time == 0; }
};
} // namespace selfsim

#endif
