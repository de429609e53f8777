// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/mesh/MeshGraph.h"

#include "swmTestMeshes.h"

#include <gtest/gtest.h>

#include <numeric>

#include <cmath>

using swm::Index;
using swm::MeshGraph;

TEST(MeshGraph, GridHasEverySideAndDiagonalOnce)
{
  const swm::SurfaceMesh mesh = swm::testing::grid(5, 4);
  const MeshGraph graph = MeshGraph::fromPolygons(mesh.points, mesh.polygons);
  EXPECT_EQ(graph.numberOfVertices(), 20);
  // 4*4 horizontal, 5*3 vertical and 4*3 diagonal edges.
  EXPECT_EQ(graph.numberOfEdges(), 16 + 15 + 12);
  // An interior vertex of this triangulation has six neighbours, a corner two or three.
  EXPECT_EQ(graph.degree(6), 6);
  EXPECT_EQ(graph.degree(0), 3);
  EXPECT_EQ(graph.degree(4), 2);
  for (const MeshGraph::Neighbour& w : graph.neighbours(6))
  {
    const double expected = (w.vertex == 12 || w.vertex == 0) ? std::sqrt(2.0) : 1.0;
    EXPECT_DOUBLE_EQ(w.length, expected) << "edge 6-" << w.vertex;
  }
}

TEST(MeshGraph, NeighboursAreSortedAndSymmetric)
{
  const swm::SurfaceMesh mesh = swm::testing::torus(12, 8);
  const MeshGraph graph = MeshGraph::fromPolygons(mesh.points, mesh.polygons);
  for (Index v = 0; v < graph.numberOfVertices(); ++v)
  {
    Index previous = -1;
    for (const MeshGraph::Neighbour& w : graph.neighbours(v))
    {
      EXPECT_GT(w.vertex, previous);
      previous = w.vertex;
      bool back = false;
      for (const MeshGraph::Neighbour& u : graph.neighbours(w.vertex))
      {
        back = back || (u.vertex == v && u.length == w.length);
      }
      EXPECT_TRUE(back) << v << "-" << w.vertex;
    }
  }
  // A closed triangulated torus: E = 3V.
  EXPECT_EQ(graph.numberOfEdges(), 3 * graph.numberOfVertices());
}

TEST(MeshGraph, DuplicateAndNonManifoldFacesGiveOneEdge)
{
  swm::SurfaceMesh mesh;
  mesh.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 0, 0, 1 } };
  mesh.polygons.add({ 0, 1, 2 });
  mesh.polygons.add({ 0, 1, 2 }); // duplicate face
  mesh.polygons.add({ 1, 3, 2 });
  mesh.polygons.add({ 1, 2, 4 }); // third face on edge 1-2
  mesh.polygons.add({ 3, 3, 1 }); // degenerate face with a repeated vertex
  const MeshGraph graph = MeshGraph::fromPolygons(mesh.points, mesh.polygons);
  EXPECT_EQ(graph.numberOfEdges(), 7);
  EXPECT_EQ(graph.degree(1), 4);
}

TEST(MeshGraph, PolygonsOfAnySizeGiveTheirSides)
{
  const swm::SurfaceMesh quads = swm::testing::grid(4, 3, true);
  const MeshGraph graph = MeshGraph::fromPolygons(quads.points, quads.polygons);
  EXPECT_EQ(graph.numberOfEdges(), 3 * 3 + 4 * 2);
}

TEST(MeshGraph, ComponentsAreLabelledByLowestVertex)
{
  swm::SurfaceMesh mesh =
    swm::testing::disjointUnion(swm::testing::grid(3, 3), swm::testing::grid(4, 4), 10.0);
  mesh.points.push_back({ 50, 50, 50 }); // an unreferenced vertex
  const MeshGraph graph = MeshGraph::fromPolygons(mesh.points, mesh.polygons);
  Index count = 0;
  const std::vector<Index> label = graph.componentLabels(&count);
  EXPECT_EQ(count, 3);
  EXPECT_EQ(label[0], 0);
  EXPECT_EQ(label[8], 0);
  EXPECT_EQ(label[9], 1);
  EXPECT_EQ(label[24], 1);
  EXPECT_EQ(label[25], 2);
  EXPECT_EQ(graph.degree(25), 0);
}

TEST(MeshGraph, TheLargestComponentIsItsVerticesInOrder)
{
  // A 3 x 3 grid (9 vertices), a 4 x 4 grid (16, vertices 9 to 24) and a lone vertex.
  swm::SurfaceMesh mesh =
    swm::testing::disjointUnion(swm::testing::grid(3, 3), swm::testing::grid(4, 4), 10.0);
  mesh.points.push_back({ 50, 50, 50 });
  const std::vector<Index> largest =
    MeshGraph::fromPolygons(mesh.points, mesh.polygons).largestComponent();
  std::vector<Index> expected(16);
  std::iota(expected.begin(), expected.end(), Index(9));
  EXPECT_EQ(largest, expected);
  EXPECT_TRUE(MeshGraph::fromPolygons({}, swm::PolygonList()).largestComponent().empty());
}

TEST(MeshGraph, IndexOutOfRangeIsAnError)
{
  swm::SurfaceMesh mesh = swm::testing::grid(2, 2);
  mesh.polygons.add({ 0, 1, 7 });
  EXPECT_THROW(MeshGraph::fromPolygons(mesh.points, mesh.polygons), swm::Error);
  mesh = swm::testing::grid(2, 2);
  mesh.polygons.add({ 0, -1, 2 });
  EXPECT_THROW(MeshGraph::fromPolygons(mesh.points, mesh.polygons), swm::Error);
}
