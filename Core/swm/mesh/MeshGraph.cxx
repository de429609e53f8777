// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/mesh/MeshGraph.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

namespace swm
{

MeshGraph MeshGraph::fromPolygons(const std::vector<Point3>& points, const PolygonList& polygons)
{
  const Index n = static_cast<Index>(points.size());
  std::vector<std::pair<Index, Index>> halfEdges;
  halfEdges.reserve(2 * polygons.connectivity.size());
  for (Index p = 0; p < polygons.size(); ++p)
  {
    const Index begin = polygons.offsets[p];
    const Index end = polygons.offsets[p + 1];
    const Index count = end - begin;
    for (Index k = 0; k < count; ++k)
    {
      const Index a = polygons.connectivity[begin + k];
      const Index b = polygons.connectivity[begin + (k + 1) % count];
      if (a < 0 || a >= n || b < 0 || b >= n)
      {
        throw Error("polygon " + std::to_string(p) + " refers to vertex " +
          std::to_string(a < 0 || a >= n ? a : b) + ", but the mesh has " + std::to_string(n) +
          " vertices");
      }
      if (a != b)
      {
        halfEdges.emplace_back(a, b);
        halfEdges.emplace_back(b, a);
      }
    }
  }
  std::sort(halfEdges.begin(), halfEdges.end());
  halfEdges.erase(std::unique(halfEdges.begin(), halfEdges.end()), halfEdges.end());

  MeshGraph graph;
  graph.RowStart.assign(n + 1, 0);
  graph.Neighbours.reserve(halfEdges.size());
  for (const auto& [a, b] : halfEdges)
  {
    ++graph.RowStart[a + 1];
    const Point3& pa = points[a];
    const Point3& pb = points[b];
    const double length = std::sqrt((pa[0] - pb[0]) * (pa[0] - pb[0]) +
      (pa[1] - pb[1]) * (pa[1] - pb[1]) + (pa[2] - pb[2]) * (pa[2] - pb[2]));
    graph.Neighbours.push_back({ b, length });
  }
  std::partial_sum(graph.RowStart.begin(), graph.RowStart.end(), graph.RowStart.begin());
  return graph;
}

std::vector<Index> MeshGraph::componentLabels(Index* numberOfComponents) const
{
  const Index n = this->numberOfVertices();
  std::vector<Index> label(n, -1);
  std::vector<Index> stack;
  Index count = 0;
  for (Index start = 0; start < n; ++start)
  {
    if (label[start] >= 0)
    {
      continue;
    }
    label[start] = count;
    stack.push_back(start);
    while (!stack.empty())
    {
      const Index v = stack.back();
      stack.pop_back();
      for (const Neighbour& w : this->neighbours(v))
      {
        if (label[w.vertex] < 0)
        {
          label[w.vertex] = count;
          stack.push_back(w.vertex);
        }
      }
    }
    ++count;
  }
  if (numberOfComponents)
  {
    *numberOfComponents = count;
  }
  return label;
}

std::vector<Index> MeshGraph::largestComponent() const
{
  Index count = 0;
  const std::vector<Index> label = this->componentLabels(&count);
  std::vector<Index> size(count, 0);
  for (const Index l : label)
  {
    ++size[l];
  }
  std::vector<Index> vertices;
  if (count == 0)
  {
    return vertices;
  }
  const Index largest = std::max_element(size.begin(), size.end()) - size.begin();
  for (Index v = 0; v < static_cast<Index>(label.size()); ++v)
  {
    if (label[v] == largest)
    {
      vertices.push_back(v);
    }
  }
  return vertices;
}

} // namespace swm
