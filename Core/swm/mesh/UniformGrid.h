// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_UniformGrid_h
#define swm_UniformGrid_h

#include "swm/Types.h"

#include <array>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace swm
{

/**
 * Items binned into a uniform grid of cubic cells: each item in every cell its box meets. For
 * the searches of a carrier (its vertices against a scan's triangles, a scan's vertices against
 * the carrier's triangles), where one side is small, the other huge, and all that matters is
 * what lies within a known radius: a grid of the small side answers with one array of item ids,
 * where a hierarchy of the huge side would cost more than the search.
 *
 * The cells keep their size whatever the box: a box too large for an array of every cell (a
 * stray vertex far from a scan) gets a table of the occupied cells instead, so that a cell never
 * holds more than its share of the items. Queries are const and thread-safe.
 */
class UniformGrid
{
public:
  /// A grid over the box [low, high] with cells of side `cell` (wider only where an axis would
  /// have more than 2^20 cells), an array of every cell when there are at most `maximumCells`.
  /// Throws swm::Error for a box or a cell size that is not finite, or a cell that is not
  /// positive. Holds no items until bin().
  UniformGrid(const Point3& low, const Point3& high, double cell, double maximumCells);

  /// Bins `count` items: box(i, low, high) sets item i's box. Replaces what was binned before.
  /// Within a cell, items come in increasing order.
  void bin(Index count, const std::function<void(Index, Point3&, Point3&)>& box);

  /// Calls visit(item) for the items of each cell that the box [low, high] meets: an item binned
  /// in several of those cells comes once for each. Nothing when the box misses the grid.
  template <typename Visit>
  void forEachItemNear(const Point3& low, const Point3& high, Visit&& visit) const
  {
    std::array<Index, 3> from, to;
    if (!this->cellRange(low, high, from, to))
    {
      return;
    }
    if (this->Dense)
    {
      for (Index z = from[2]; z <= to[2]; ++z)
      {
        for (Index y = from[1]; y <= to[1]; ++y)
        {
          const Index row = (z * this->Size[1] + y) * this->Size[0];
          this->visitItems(this->Start[row + from[0]], this->Start[row + to[0] + 1], visit);
        }
      }
      return;
    }
    const double cells = static_cast<double>(to[0] - from[0] + 1) *
      static_cast<double>(to[1] - from[1] + 1) * static_cast<double>(to[2] - from[2] + 1);
    if (cells > static_cast<double>(this->Occupied.size()))
    {
      // A box of more cells than are occupied: the occupied ones, in order, are fewer to try.
      for (size_t slot = 0; slot < this->Occupied.size(); ++slot)
      {
        const std::array<Index, 3> c = decode(this->Occupied[slot]);
        if (c[0] >= from[0] && c[0] <= to[0] && c[1] >= from[1] && c[1] <= to[1] &&
          c[2] >= from[2] && c[2] <= to[2])
        {
          this->visitItems(this->Start[slot], this->Start[slot + 1], visit);
        }
      }
      return;
    }
    for (Index z = from[2]; z <= to[2]; ++z)
    {
      for (Index y = from[1]; y <= to[1]; ++y)
      {
        for (Index x = from[0]; x <= to[0]; ++x)
        {
          const auto found = this->Slots.find(encode({ x, y, z }));
          if (found != this->Slots.end())
          {
            this->visitItems(this->Start[found->second], this->Start[found->second + 1], visit);
          }
        }
      }
    }
  }

  /// The side of a cell.
  double cellSize() const { return this->Cell; }
  /// Whether the grid keeps an array of every cell (true) or a table of the occupied ones.
  bool dense() const { return this->Dense; }

private:
  template <typename Visit>
  void visitItems(Index begin, Index end, Visit& visit) const
  {
    for (Index k = begin; k < end; ++k)
    {
      visit(this->Items[k]);
    }
  }
  /// The cells the box meets, clamped to the grid; false when it misses the grid.
  bool cellRange(const Point3& low, const Point3& high, std::array<Index, 3>& from,
    std::array<Index, 3>& to) const;
  static std::uint64_t encode(const std::array<Index, 3>& c)
  {
    return static_cast<std::uint64_t>(c[0]) | (static_cast<std::uint64_t>(c[1]) << 21) |
      (static_cast<std::uint64_t>(c[2]) << 42);
  }
  static std::array<Index, 3> decode(std::uint64_t key)
  {
    const std::uint64_t mask = (std::uint64_t{ 1 } << 21) - 1;
    return { static_cast<Index>(key & mask), static_cast<Index>((key >> 21) & mask),
      static_cast<Index>(key >> 42) };
  }

  Point3 Low{};
  double Cell = 1.0;
  std::array<Index, 3> Size{ 1, 1, 1 };
  bool Dense = true;
  /// Where each cell's items start in Items, and then the end: for every cell when dense, for
  /// each of Occupied otherwise.
  std::vector<Index> Start;
  std::vector<Index> Items;
  /// When not dense: the occupied cells' keys in increasing order, and each key's place there.
  std::vector<std::uint64_t> Occupied;
  std::unordered_map<std::uint64_t, Index> Slots;
};

} // namespace swm

#endif
