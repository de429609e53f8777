// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/mesh/UniformGrid.h"

#include <algorithm>
#include <cmath>

namespace swm
{

namespace
{
/// Cells along an axis at most, so that a cell's coordinates fit in 21 bits each.
constexpr double MaximumCellsAlongAnAxis = 1048576.0;
} // namespace

UniformGrid::UniformGrid(const Point3& low, const Point3& high, double cell, double maximumCells)
  : Low(low)
  , Cell(cell)
{
  if (!(cell > 0.0) || !std::isfinite(cell))
  {
    throw Error("the cells of a grid must have a positive, finite size");
  }
  double widest = 0.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!std::isfinite(low[axis]) || !std::isfinite(high[axis]))
    {
      throw Error("a grid's box must be finite");
    }
    widest = std::max(widest, high[axis] - low[axis]);
  }
  this->Cell = std::max(this->Cell, widest / (MaximumCellsAlongAnAxis - 1.0));
  double cells = 1.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double along = std::floor(std::max(0.0, high[axis] - low[axis]) / this->Cell) + 1.0;
    this->Size[axis] = static_cast<Index>(std::min(along, MaximumCellsAlongAnAxis));
    cells *= static_cast<double>(this->Size[axis]);
  }
  this->Dense = cells <= std::max(1.0, maximumCells);
  if (this->Dense)
  {
    this->Start.assign(static_cast<size_t>(cells) + 1, 0);
  }
}

bool UniformGrid::cellRange(
  const Point3& low, const Point3& high, std::array<Index, 3>& from, std::array<Index, 3>& to) const
{
  for (int axis = 0; axis < 3; ++axis)
  {
    const double last = static_cast<double>(this->Size[axis] - 1);
    const double a = std::floor((low[axis] - this->Low[axis]) / this->Cell);
    const double b = std::floor((high[axis] - this->Low[axis]) / this->Cell);
    if (!(b >= 0.0 && a <= last))
    {
      return false; // also for a box with a NaN
    }
    from[axis] = static_cast<Index>(std::max(a, 0.0));
    to[axis] = static_cast<Index>(std::min(b, last));
  }
  return true;
}

void UniformGrid::bin(Index count, const std::function<void(Index, Point3&, Point3&)>& box)
{
  const auto forEachCell = [&](Index item, const auto& use)
  {
    Point3 low, high;
    box(item, low, high);
    std::array<Index, 3> from, to;
    if (!this->cellRange(low, high, from, to))
    {
      return;
    }
    for (Index z = from[2]; z <= to[2]; ++z)
    {
      for (Index y = from[1]; y <= to[1]; ++y)
      {
        for (Index x = from[0]; x <= to[0]; ++x)
        {
          use(std::array<Index, 3>{ x, y, z });
        }
      }
    }
  };
  if (this->Dense)
  {
    // A counting sort by cell: count, then place, each pass over the items' cells.
    std::fill(this->Start.begin(), this->Start.end(), 0);
    const auto index = [&](const std::array<Index, 3>& c)
    { return (c[2] * this->Size[1] + c[1]) * this->Size[0] + c[0]; };
    for (Index i = 0; i < count; ++i)
    {
      forEachCell(i, [&](const std::array<Index, 3>& c) { ++this->Start[index(c) + 1]; });
    }
    for (size_t c = 1; c < this->Start.size(); ++c)
    {
      this->Start[c] += this->Start[c - 1];
    }
    this->Items.resize(static_cast<size_t>(this->Start.back()));
    std::vector<Index> next(this->Start.begin(), this->Start.end() - 1);
    for (Index i = 0; i < count; ++i)
    {
      forEachCell(i, [&](const std::array<Index, 3>& c) { this->Items[next[index(c)]++] = i; });
    }
    return;
  }
  // The occupied cells only: (key, item) pairs sorted, then a slot per key.
  std::vector<std::pair<std::uint64_t, Index>> pairs;
  for (Index i = 0; i < count; ++i)
  {
    forEachCell(i, [&](const std::array<Index, 3>& c) { pairs.emplace_back(encode(c), i); });
  }
  std::sort(pairs.begin(), pairs.end());
  this->Occupied.clear();
  this->Slots.clear();
  this->Start.assign(1, 0);
  this->Items.resize(pairs.size());
  for (size_t k = 0; k < pairs.size(); ++k)
  {
    if (k == 0 || pairs[k].first != pairs[k - 1].first)
    {
      if (k > 0)
      {
        this->Start.push_back(static_cast<Index>(k));
      }
      this->Slots.emplace(pairs[k].first, static_cast<Index>(this->Occupied.size()));
      this->Occupied.push_back(pairs[k].first);
    }
    this->Items[k] = pairs[k].second;
  }
  if (!pairs.empty())
  {
    this->Start.push_back(static_cast<Index>(pairs.size()));
  }
}

} // namespace swm
