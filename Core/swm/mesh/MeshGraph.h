// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_MeshGraph_h
#define swm_MeshGraph_h

#include "swm/Types.h"

#include <vector>

namespace swm
{

/**
 * The vertex graph of a polygon mesh: one undirected edge for each pair of vertices that are
 * consecutive in some polygon, weighted by its Euclidean length. Duplicate polygons and edges
 * shared by more than two polygons give one edge. Neighbours are stored in compressed rows,
 * sorted by vertex id, so every traversal is deterministic.
 */
class MeshGraph
{
public:
  /// One end of an edge, seen from the other.
  struct Neighbour
  {
    /// The neighbouring vertex.
    Index vertex;
    /// The edge's Euclidean length.
    double length;
  };

  /// A contiguous, read-only run of neighbours.
  struct NeighbourRange
  {
    ///@{
    /// The run is [first, last).
    const Neighbour* first;
    const Neighbour* last;
    ///@}
    ///@{
    /// For range-based for loops.
    const Neighbour* begin() const { return first; }
    const Neighbour* end() const { return last; }
    ///@}
    /// The number of neighbours.
    Index size() const { return static_cast<Index>(last - first); }
  };

  /// A graph without vertices.
  MeshGraph() = default;

  /// Throws swm::Error on a polygon index outside [0, points.size()).
  static MeshGraph fromPolygons(const std::vector<Point3>& points, const PolygonList& polygons);

  /// The number of vertices: that of the points, including vertices without edges.
  Index numberOfVertices() const { return static_cast<Index>(this->RowStart.size()) - 1; }
  /// The number of undirected edges.
  Index numberOfEdges() const { return static_cast<Index>(this->Neighbours.size()) / 2; }
  /// The number of neighbours of `v`.
  Index degree(Index v) const { return this->RowStart[v + 1] - this->RowStart[v]; }
  /// The neighbours of `v`, by ascending vertex id.
  NeighbourRange neighbours(Index v) const
  {
    return { this->Neighbours.data() + this->RowStart[v],
      this->Neighbours.data() + this->RowStart[v + 1] };
  }

  /// Component label of every vertex, numbered from 0 in order of each component's lowest
  /// vertex id. A vertex without edges is a component of its own.
  std::vector<Index> componentLabels(Index* numberOfComponents = nullptr) const;

  /// The vertices of the connected component with the most vertices (the first such by
  /// componentLabels() on a tie), in ascending order; empty for an empty graph.
  std::vector<Index> largestComponent() const;

private:
  std::vector<Index> RowStart{ 0 };
  std::vector<Neighbour> Neighbours;
};

} // namespace swm

#endif
