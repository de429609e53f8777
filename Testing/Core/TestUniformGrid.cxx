// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/mesh/UniformGrid.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <limits>
#include <random>
#include <set>

using swm::Index;
using swm::Point3;

namespace
{

bool boxesMeet(const Point3& lowA, const Point3& highA, const Point3& lowB, const Point3& highB)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    if (highA[axis] < lowB[axis] || highB[axis] < lowA[axis])
    {
      return false;
    }
  }
  return true;
}

} // namespace

TEST(UniformGrid, EveryBoxThatMeetsAQueryBoxIsVisitedInIncreasingOrderPerCell)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(0.0, 10.0);
  std::uniform_real_distribution<double> extent(0.0, 1.5);
  const Index count = 2000;
  std::vector<Point3> lows(count), highs(count);
  for (Index i = 0; i < count; ++i)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      lows[i][axis] = coordinate(random);
      highs[i][axis] = lows[i][axis] + (i % 3 == 0 ? 0.0 : extent(random)); // some are points
    }
  }
  std::vector<std::pair<Point3, Point3>> queries;
  for (int query = 0; query < 300; ++query)
  {
    Point3 low{ coordinate(random), coordinate(random), coordinate(random) };
    Point3 high = low;
    if (query % 2 == 1)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        high[axis] += extent(random);
      }
    }
    queries.emplace_back(low, high);
  }
  queries.emplace_back(Point3{ -1.0, -1.0, -1.0 }, Point3{ 20.0, 20.0, 20.0 }); // every cell
  // An array of every cell, and a table of the occupied ones: the same answers.
  std::vector<std::vector<Index>> answers[2];
  for (const bool dense : { true, false })
  {
    swm::UniformGrid grid({ 0.0, 0.0, 0.0 }, { 11.5, 11.5, 11.5 }, 0.7, dense ? 1e6 : 10.0);
    EXPECT_DOUBLE_EQ(grid.cellSize(), 0.7);
    EXPECT_EQ(grid.dense(), dense);
    grid.bin(count,
      [&](Index i, Point3& low, Point3& high)
      {
        low = lows[i];
        high = highs[i];
      });
    for (size_t query = 0; query < queries.size(); ++query)
    {
      const auto& [low, high] = queries[query];
      std::vector<Index> visits;
      grid.forEachItemNear(low, high, [&](Index item) { visits.push_back(item); });
      const std::set<Index> visited(visits.begin(), visits.end());
      if (low == high)
      {
        // A point query reads one cell: its items come in increasing order, once each.
        EXPECT_TRUE(std::is_sorted(visits.begin(), visits.end()));
        EXPECT_EQ(visits.size(), visited.size());
      }
      for (Index i = 0; i < count; ++i)
      {
        if (boxesMeet(lows[i], highs[i], low, high))
        {
          EXPECT_EQ(visited.count(i), 1u) << "query " << query << " missed box " << i;
        }
      }
      // A cell is 0.7 wide: what is visited lies within a cell of the query box.
      Point3 grownLow = low;
      Point3 grownHigh = high;
      for (int axis = 0; axis < 3; ++axis)
      {
        grownLow[axis] -= 0.7;
        grownHigh[axis] += 0.7;
      }
      for (const Index i : visited)
      {
        EXPECT_TRUE(boxesMeet(lows[i], highs[i], grownLow, grownHigh)) << i;
      }
      answers[dense ? 0 : 1].emplace_back(visited.begin(), visited.end());
    }
  }
  EXPECT_EQ(answers[0], answers[1]);
}

TEST(UniformGrid, AFarPointKeepsTheCellsSmallAndBadBoxesAreRefused)
{
  // One item a million cells away: the cells keep their size, in a table of the occupied ones.
  swm::UniformGrid grid({ 0.0, 0.0, 0.0 }, { 1e5, 1.0, 1.0 }, 0.1, 1e6);
  EXPECT_DOUBLE_EQ(grid.cellSize(), 0.1);
  EXPECT_FALSE(grid.dense());
  grid.bin(3,
    [&](Index i, Point3& low, Point3& high) {
      low = high = Point3{ i == 2 ? 1e5 : 0.05 + 0.1 * static_cast<double>(i), 0.5, 0.5 };
    });
  std::vector<Index> near;
  grid.forEachItemNear({ 0.0, 0.4, 0.4 }, { 0.11, 0.6, 0.6 }, [&](Index i) { near.push_back(i); });
  EXPECT_EQ(near, (std::vector<Index>{ 0, 1 }));
  near.clear();
  grid.forEachItemNear({ 1e5, 0.5, 0.5 }, { 1e5, 0.5, 0.5 }, [&](Index i) { near.push_back(i); });
  EXPECT_EQ(near, std::vector<Index>{ 2 });
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(swm::UniformGrid({ 0, 0, 0 }, { inf, 1, 1 }, 0.1, 1e6), swm::Error);
  EXPECT_THROW(swm::UniformGrid({ 0, 0, 0 }, { 1, 1, 1 }, 0.0, 1e6), swm::Error);
  EXPECT_THROW(swm::UniformGrid({ 0, 0, 0 }, { 1, 1, 1 }, inf, 1e6), swm::Error);
}

TEST(UniformGrid, BoxesOutsideTheGridOrWithANaNMeetNoCell)
{
  // Ten cells a side, in a table of the occupied ones (more than 100 cells in all).
  swm::UniformGrid grid({ 0.0, 0.0, 0.0 }, { 1.0, 1.0, 1.0 }, 0.1, 100.0);
  EXPECT_FALSE(grid.dense());
  grid.bin(2,
    [&](Index i, Point3& low, Point3& high)
    {
      low = high = Point3{ 0.5 * static_cast<double>(i), 0.5, 0.5 };
      if (i == 1)
      {
        high = { 5.0, 5.0, 5.0 }; // reaches past the grid: clamped into it
      }
    });
  Index visits = 0;
  grid.forEachItemNear({ 2.0, 2.0, 2.0 }, { 3.0, 3.0, 3.0 }, [&](Index) { ++visits; });
  EXPECT_EQ(visits, 0) << "a box wholly outside the grid meets no cell";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  grid.forEachItemNear({ nan, 0.5, 0.5 }, { nan, 0.5, 0.5 }, [&](Index) { ++visits; });
  EXPECT_EQ(visits, 0) << "a box with a NaN meets no cell";
  std::set<Index> near;
  grid.forEachItemNear({ 0.95, 0.95, 0.95 }, { 2.0, 2.0, 2.0 }, [&](Index i) { near.insert(i); });
  EXPECT_EQ(near, std::set<Index>{ 1 });
  // Binning again replaces the items.
  grid.bin(0, [&](Index, Point3&, Point3&) {});
  grid.forEachItemNear({ 0.0, 0.0, 0.0 }, { 1.0, 1.0, 1.0 }, [&](Index) { ++visits; });
  EXPECT_EQ(visits, 0);
}
