// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/patches/PatchLayout.h"

#include "swm/mesh/Dijkstra.h"

#include "swmTestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <set>

using swm::Index;
using swm::MeshGraph;
using swm::PatchLayout;
using swm::PatchOptions;

namespace
{

/// Every patch is connected through its own vertices, and no vertex is in two patches.
void expectDisjointAndConnected(const MeshGraph& graph, const PatchLayout& layout)
{
  const std::vector<Index> ids = layout.patchIds(graph.numberOfVertices());
  Index assigned = 0;
  for (const Index id : ids)
  {
    assigned += id >= 0 ? 1 : 0;
  }
  Index total = 0;
  for (Index p = 0; p < layout.size(); ++p)
  {
    const std::vector<Index>& patch = layout.vertices[p];
    total += static_cast<Index>(patch.size());
    ASSERT_FALSE(patch.empty());
    EXPECT_EQ(patch.front(), layout.centers[p]);
    std::set<Index> reached{ patch.front() };
    std::vector<Index> stack{ patch.front() };
    while (!stack.empty())
    {
      const Index v = stack.back();
      stack.pop_back();
      for (const MeshGraph::Neighbour& w : graph.neighbours(v))
      {
        if (ids[w.vertex] == p && reached.insert(w.vertex).second)
        {
          stack.push_back(w.vertex);
        }
      }
    }
    EXPECT_EQ(reached.size(), patch.size()) << "patch " << p << " is not connected";
  }
  EXPECT_EQ(assigned, total) << "a vertex belongs to two patches";
}

struct Fixture
{
  swm::SurfaceMesh mesh;
  MeshGraph graph;
  explicit Fixture(swm::SurfaceMesh m)
    : mesh(std::move(m))
    , graph(MeshGraph::fromPolygons(mesh.points, mesh.polygons))
  {
  }
  PatchLayout patches(
    Index size, Index maximum = 0, Index s0 = -1, Index s1 = -1, bool partition = false) const
  {
    PatchOptions options;
    options.partition = partition;
    options.patchSize = size;
    options.maximumNumberOfPatches = maximum;
    options.seeds[0] = s0;
    options.seeds[1] = s1;
    return swm::buildPatches(this->mesh.points, this->graph, options);
  }
};

} // namespace

TEST(PatchLayout, TorusIsTiledByEqualDisjointConnectedPatches)
{
  const Fixture torus(swm::testing::torus(96, 32));
  const PatchLayout layout = torus.patches(150);
  // 3072 vertices: a hexagonal packing of 150-vertex discs holds 18; demand most of that.
  EXPECT_GE(layout.size(), 14);
  for (const auto& patch : layout.vertices)
  {
    EXPECT_EQ(patch.size(), 150u);
  }
  expectDisjointAndConnected(torus.graph, layout);
  EXPECT_TRUE(layout.warnings.empty());
  EXPECT_GT(layout.latticeSpacing, 0.0);
}

/// Every vertex of a component that holds a centre is in exactly one patch, and every patch has
/// from `size` to `most` vertices.
void expectPartition(const MeshGraph& graph, const PatchLayout& layout, Index size, Index most)
{
  expectDisjointAndConnected(graph, layout);
  const std::vector<Index> label = graph.componentLabels();
  std::set<Index> covered;
  for (const Index c : layout.centers)
  {
    covered.insert(label[c]);
  }
  const std::vector<Index> ids = layout.patchIds(graph.numberOfVertices());
  for (Index v = 0; v < graph.numberOfVertices(); ++v)
  {
    EXPECT_EQ(ids[v] >= 0, covered.count(label[v]) > 0) << "vertex " << v;
  }
  for (const auto& patch : layout.vertices)
  {
    EXPECT_GE(static_cast<Index>(patch.size()), size);
    EXPECT_LE(static_cast<Index>(patch.size()), most);
  }
}

TEST(PatchLayout, PartitionPutsEveryVertexInExactlyOnePatchOfBoundedSize)
{
  const Fixture torus(swm::testing::torus(96, 32));
  const PatchLayout discs = torus.patches(150);
  const PatchLayout cells = torus.patches(150, 0, -1, -1, true);
  // The same centres; the cells add what the discs leave out.
  EXPECT_EQ(cells.centers, discs.centers);
  expectPartition(torus.graph, cells, 150, 300);
  const PatchLayout again = torus.patches(150, 0, -1, -1, true);
  EXPECT_EQ(again.vertices, cells.vertices);
  // An irregular mesh, its seeds given.
  const Fixture irregular(swm::testing::irregularTorus(80, 30));
  expectPartition(irregular.graph, irregular.patches(200, 0, 7, 900, true), 200, 500);
}

TEST(PatchLayout, PartitionCoversHolesComponentsAndNonManifoldVertices)
{
  // A grid with a hole, and two grids that share one corner vertex (a non-manifold vertex),
  // beside a component too small for a patch.
  swm::SurfaceMesh holed;
  const swm::SurfaceMesh quads = swm::testing::grid(40, 40, true);
  holed.points = quads.points;
  for (Index f = 0; f < quads.polygons.size(); ++f)
  {
    if (f % 39 >= 15 && f % 39 < 25 && f / 39 >= 15 && f / 39 < 25)
    {
      continue;
    }
    const Index* q = quads.polygons.connectivity.data() + quads.polygons.offsets[f];
    holed.polygons.add({ q[0], q[1], q[2], q[3] });
  }
  swm::SurfaceMesh bowtie =
    swm::testing::disjointUnion(swm::testing::grid(30, 30), swm::testing::grid(30, 30), 29.0);
  // The second grid's first vertex lies on the first grid's vertex (29, 0): merge them, which
  // leaves the second grid's own copy an isolated vertex.
  const Index shared = 29;
  for (Index& v : bowtie.polygons.connectivity)
  {
    v = v == 30 * 30 ? shared : v;
  }
  const swm::SurfaceMesh& merged = bowtie;
  const Fixture all(swm::testing::disjointUnion(
    swm::testing::disjointUnion(holed, merged, 100.0), swm::testing::grid(6, 6), 300.0));
  const PatchLayout layout = all.patches(120, 0, -1, -1, true);
  expectPartition(all.graph, layout, 120, 360);
  const std::vector<Index> ids = layout.patchIds(all.graph.numberOfVertices());
  EXPECT_GE(ids[1600 + shared], 0) << "the non-manifold vertex is in a patch";
  EXPECT_EQ(ids.back(), -1) << "the 36-vertex component is too small for a patch";
}

TEST(PatchLayout, AutomaticPatchSizeKeepsComponentsUpToTheLimitWhole)
{
  const Fixture torus(swm::testing::torus(96, 32));
  EXPECT_EQ(swm::automaticPatchSize(torus.graph), 96 * 32);
  const PatchLayout whole = torus.patches(swm::automaticPatchSize(torus.graph), 0, -1, -1, true);
  ASSERT_EQ(whole.size(), 1);
  EXPECT_EQ(whole.vertices[0].size(), 96u * 32u);
  EXPECT_TRUE(whole.warnings.empty());
  // Above the limit, cells of the limit to twice it.
  EXPECT_EQ(swm::automaticPatchSize(torus.graph, 1000), 1000);
  expectPartition(torus.graph,
    torus.patches(swm::automaticPatchSize(torus.graph, 1000), 0, -1, -1, true), 1000, 2000);
  // The largest component sets the size; smaller ones carry nothing.
  const Fixture mixed(
    swm::testing::disjointUnion(swm::testing::torus(48, 16), swm::testing::grid(5, 5), 20.0));
  EXPECT_EQ(swm::automaticPatchSize(mixed.graph), 48 * 16);
}

TEST(PatchLayout, SameInputGivesSamePatches)
{
  const Fixture torus(swm::testing::torus(64, 24));
  const PatchLayout a = torus.patches(100);
  const PatchLayout b = torus.patches(100);
  EXPECT_EQ(a.centers, b.centers);
  EXPECT_EQ(a.vertices, b.vertices);
  // The centres are the patch key: growing from them gives the same patches.
  const PatchLayout regrown = swm::growPatches(torus.graph, a.centers, 100);
  EXPECT_EQ(regrown.vertices, a.vertices);
}

TEST(PatchLayout, TheSpacingsTriedInParallelGiveTheSerialLayout)
{
  // Centres recorded from the layout before its spacings were tried in parallel (0ba45fb), on
  // the bunny: default seeds, and seeds 0 and 5, which lie nearer than one spacing.
  const swm::SurfaceMesh bunny =
    swm::testing::readPlainOFF(std::string(SWM_DATA_DIR) + "/bunny_closed_34835v.off");
  const MeshGraph graph = MeshGraph::fromPolygons(bunny.points, bunny.polygons);
  const std::vector<Index> defaultSeeds{ 526, 16047, 8879, 16257, 29784, 11818, 18911, 13162, 31118,
    1659, 7814, 10806, 31337, 30060, 29591, 14752, 32302, 17888, 31849, 34117, 21205, 20845, 16236,
    1173, 9332, 11452, 1805, 6905, 18108 };
  const std::vector<Index> nearSeeds{ 2876, 8940, 21532, 3076, 354, 14671, 4535, 6882, 27856, 14965,
    2093, 6388, 16557, 21343, 25230, 32927, 26174, 31374, 21128, 20164, 17020, 30277, 18292, 20329,
    7739, 4926 };
  for (const int threads : { 1, 2, 16 })
  {
    swm::Execution execution;
    execution.threads = threads;
    PatchOptions options;
    options.patchSize = 1000;
    options.partition = true;
    const PatchLayout layout = swm::buildPatches(bunny.points, graph, options, execution);
    EXPECT_EQ(layout.centers, defaultSeeds) << threads << " threads";
    expectDisjointAndConnected(graph, layout);
    options.seeds[0] = 0;
    options.seeds[1] = 5;
    EXPECT_EQ(swm::buildPatches(bunny.points, graph, options, execution).centers, nearSeeds)
      << threads << " threads";
  }
}

TEST(PatchLayout, TheLayoutReportsProgressAndStopsWhenAsked)
{
  const Fixture torus(swm::testing::torus(160, 60));
  PatchOptions options;
  options.patchSize = 300;
  for (const int threads : { 1, 2 })
  {
    std::vector<double> reported;
    swm::Execution execution = swm::testing::recordingProgress(threads, reported);
    const PatchLayout layout =
      swm::buildPatches(torus.mesh.points, torus.graph, options, execution);
    EXPECT_GT(layout.size(), 20);
    ASSERT_FALSE(reported.empty());
    EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
    EXPECT_GT(reported.size(), 7u);
    // The tries take 0.9 of the layout's progress; growing the patches after them, the rest.
    EXPECT_DOUBLE_EQ(reported.back(), 0.9);
  }

  // An abort reaches a try while it lays its lattice: on a mesh where one try takes over a
  // second here, the layout stops before the first try ends (at 0.9 / 7 of the progress), and
  // soon after the stop is asked for, not at the try's next stage.
  using Clock = std::chrono::steady_clock;
  const Fixture large(swm::testing::torus(900, 300));
  for (const int threads : { 1, 2 })
  {
    swm::Execution execution;
    execution.threads = threads;
    double stoppedAt = -1.0;
    Clock::time_point asked;
    execution.progress = [&](double fraction)
    {
      if (fraction == 0.0)
      {
        return true; // the starts are laid: let the tries begin
      }
      if (stoppedAt < 0.0)
      {
        stoppedAt = fraction;
        asked = Clock::now();
      }
      return false;
    };
    EXPECT_THROW(
      swm::buildPatches(large.mesh.points, large.graph, options, execution), swm::Aborted);
    const double stopping = std::chrono::duration<double>(Clock::now() - asked).count();
    EXPECT_GT(stoppedAt, 0.0) << threads << " threads";
    EXPECT_LT(stoppedAt, 0.9 / 7) << threads << " threads";
    EXPECT_LT(stopping, 0.25) << threads << " threads";
  }
}

TEST(PatchLayout, FirstSeedIsTheFirstCentre)
{
  const Fixture torus(swm::testing::torus(64, 24));
  const PatchLayout layout = torus.patches(100, 0, 500, 520);
  ASSERT_GE(layout.size(), 2);
  EXPECT_EQ(layout.centers[0], 500);
  expectDisjointAndConnected(torus.graph, layout);
  // The first edge follows the shortest path from seed 0 towards seed 1, one spacing long.
  const PatchLayout towards = torus.patches(100, 0, 0, 32);
  ASSERT_GE(towards.size(), 2);
  EXPECT_EQ(towards.centers[0], 0);
  swm::Dijkstra dijkstra(torus.graph);
  std::vector<double> fromSeed(torus.graph.numberOfVertices());
  dijkstra.run({ 0 },
    [&](Index v, double d)
    {
      fromSeed[v] = d;
      return true;
    });
  double viaSecond = 0.0;
  dijkstra.run({ towards.centers[1] },
    [&](Index v, double d)
    {
      viaSecond = d;
      return v != 32;
    });
  EXPECT_NEAR(fromSeed[towards.centers[1]] + viaSecond, fromSeed[32], 1e-9);
  // It is the first vertex past one spacing: at most one edge (here under 0.5) beyond.
  EXPECT_GE(fromSeed[towards.centers[1]], towards.latticeSpacing);
  EXPECT_LT(fromSeed[towards.centers[1]], towards.latticeSpacing + 0.5);
}

TEST(PatchLayout, ThePapersSeedsAreTheFirstTwoCentres)
{
  const Fixture torus(swm::testing::torus(64, 24));
  PatchOptions options;
  options.patchSize = 100;
  options.seeds[0] = 0;
  options.seeds[1] = 40;
  options.seedsAreCenters = true;
  const PatchLayout layout = swm::buildPatches(torus.mesh.points, torus.graph, options);
  ASSERT_GE(layout.size(), 2);
  EXPECT_EQ(layout.centers[0], 0);
  EXPECT_EQ(layout.centers[1], 40);
  expectDisjointAndConnected(torus.graph, layout);
  // Their surface distance is the lattice spacing.
  swm::Dijkstra dijkstra(torus.graph);
  double distance = 0.0;
  dijkstra.run({ 0 },
    [&](Index v, double d)
    {
      distance = d;
      return v != 40;
    });
  EXPECT_DOUBLE_EQ(layout.latticeSpacing, distance);
  // Neighbours leave no room for a patch of 100 vertices between them.
  options.seeds[1] = 1;
  EXPECT_THROW(swm::buildPatches(torus.mesh.points, torus.graph, options), swm::Error);
  // Nor do one patch, or a mesh of fewer than two patches' vertices.
  options.seeds[1] = 40;
  options.maximumNumberOfPatches = 1;
  EXPECT_THROW(swm::buildPatches(torus.mesh.points, torus.graph, options), swm::Error);
  options.maximumNumberOfPatches = 0;
  options.patchSize = 1000;
  EXPECT_THROW(swm::buildPatches(torus.mesh.points, torus.graph, options), swm::Error);
}

TEST(PatchLayout, MaximumNumberOfPatchesKeepsTheFirstOnes)
{
  const Fixture torus(swm::testing::torus(64, 24));
  const PatchLayout all = torus.patches(100);
  ASSERT_GT(all.size(), 3);
  const PatchLayout three = torus.patches(100, 3);
  ASSERT_EQ(three.size(), 3);
  for (Index p = 0; p < 3; ++p)
  {
    EXPECT_EQ(three.centers[p], all.centers[p]);
  }

  // Whole cells under a maximum are the cells they have in the whole partition: no larger, and
  // the rest of the surface is in no patch.
  const PatchLayout partition = torus.patches(100, 0, -1, -1, true);
  const PatchLayout firstThree = torus.patches(100, 3, -1, -1, true);
  ASSERT_EQ(firstThree.size(), 3);
  Index covered = 0;
  for (Index p = 0; p < 3; ++p)
  {
    EXPECT_EQ(firstThree.centers[p], partition.centers[p]);
    EXPECT_EQ(firstThree.vertices[p], partition.vertices[p]);
    covered += static_cast<Index>(firstThree.vertices[p].size());
  }
  EXPECT_LT(covered, torus.graph.numberOfVertices() / 2);
  expectDisjointAndConnected(torus.graph, firstThree);
}

TEST(PatchLayout, PolygonsHolesAndComponents)
{
  // A quad grid with a square hole, beside a triangle grid: two components, both patched.
  swm::SurfaceMesh holed;
  const swm::SurfaceMesh quads = swm::testing::grid(40, 40, true);
  holed.points = quads.points;
  for (Index f = 0; f < quads.polygons.size(); ++f)
  {
    const Index i = f % 39;
    const Index j = f / 39;
    if (i >= 15 && i < 25 && j >= 15 && j < 25)
    {
      continue;
    }
    const Index* q = quads.polygons.connectivity.data() + quads.polygons.offsets[f];
    holed.polygons.add({ q[0], q[1], q[2], q[3] });
  }
  const Fixture both(swm::testing::disjointUnion(holed, swm::testing::grid(30, 30), 100.0));
  const PatchLayout layout = both.patches(120);
  expectDisjointAndConnected(both.graph, layout);
  bool first = false;
  bool second = false;
  for (const Index c : layout.centers)
  {
    first = first || c < 1600;
    second = second || c >= 1600;
  }
  EXPECT_TRUE(first && second);
  EXPECT_GE(layout.size(), 12);
}

TEST(PatchLayout, SmallMeshGetsOnePatchPerComponentWithAWarning)
{
  const Fixture small(
    swm::testing::disjointUnion(swm::testing::grid(5, 5), swm::testing::grid(4, 4), 10.0));
  const PatchLayout layout = small.patches(1000);
  ASSERT_EQ(layout.size(), 2);
  EXPECT_EQ(layout.vertices[0].size(), 25u);
  EXPECT_EQ(layout.vertices[1].size(), 16u);
  ASSERT_EQ(layout.warnings.size(), 1u);
  expectDisjointAndConnected(small.graph, layout);
}

TEST(PatchLayout, ComponentsSmallerThanAPatchAreLeftOut)
{
  const Fixture mixed(
    swm::testing::disjointUnion(swm::testing::torus(48, 16), swm::testing::grid(5, 5), 20.0));
  const PatchLayout layout = mixed.patches(100);
  ASSERT_GT(layout.size(), 0);
  for (const Index c : layout.centers)
  {
    EXPECT_LT(c, 48 * 16);
  }
}

TEST(PatchLayout, BadRequestsAreErrors)
{
  const Fixture torus(swm::testing::torus(32, 16));
  EXPECT_THROW(torus.patches(2), swm::Error);
  EXPECT_THROW(torus.patches(50, -1), swm::Error);
  EXPECT_THROW(torus.patches(50, 0, 3, 3), swm::Error);
  EXPECT_THROW(torus.patches(50, 0, 3, 100000), swm::Error);
  const Fixture two(
    swm::testing::disjointUnion(swm::testing::grid(8, 8), swm::testing::grid(8, 8), 20.0));
  EXPECT_THROW(two.patches(20, 0, 0, 70), swm::Error);
  EXPECT_THROW(swm::growPatches(torus.graph, { 1, 1 }, 10), swm::Error);
}
