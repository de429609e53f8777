// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_TriangleBVH_h
#define swm_TriangleBVH_h

#include "swm/mesh/Geometry.h"
#include "swm/mesh/SurfaceQuery.h"

#include <array>
#include <limits>
#include <vector>

namespace swm
{

/**
 * Squared distance from p to triangle abc, and the barycentric weights of the closest point
 * (Ericson, Real-Time Collision Detection, 5.1.5). A closest point on an edge or a vertex gets
 * exact zeros for the other weights; a degenerate triangle answers with its nearest vertex.
 */
double squaredDistanceToTriangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c,
  std::array<double, 3>& weights);

/**
 * A bounding-volume hierarchy over a mesh's triangles, for the ray casts and closest-point
 * queries of alignment and resampling.
 *
 * Written here rather than taken from VTK because VTK's locators are too slow for this use in
 * the VTK we build against (vtkStaticCellLocator allocates and clears one byte per cell on every
 * IntersectWithLine), while alignment casts about a million rays; `swm-bench-rays` measures
 * them side by side. Queries are const and thread-safe.
 */
class TriangleBVH : public SurfaceQuery
{
public:
  /// Builds the hierarchy over the polygons (fanned into triangles). The points are copied.
  TriangleBVH(const std::vector<Point3>& points, const PolygonList& polygons);

  bool intersectSegment(const Point3& from, const Point3& to, double& t) const override;
  bool intersectSegment(
    const Point3& from, const Point3& to, double& t, Point3& normal) const override;
  double closestDistance(const Point3& p) const override;

  /// The nearest point of the surface to a query point.
  struct Closest
  {
    /// The nearest point.
    Point3 point{ 0.0, 0.0, 0.0 };
    /// Its distance from the query point.
    double distance = std::numeric_limits<double>::infinity();
    ///@{
    /// The triangle, numbered as in triangulate(polygons), and its corners.
    Index triangle = -1;
    std::array<Index, 3> vertices{ -1, -1, -1 };
    ///@}
    /// Barycentric weights of `point` over `vertices`. On an edge or at a corner, the weights
    /// of the other corners are exactly zero, which tells the nearest feature apart.
    std::array<double, 3> weights{ 0.0, 0.0, 0.0 };
  };
  /// `distance` is infinite, and `triangle` is -1, when the surface has no triangles.
  Closest closestPoint(const Point3& p) const;

  /// The number of triangles, after fanning the polygons.
  Index numberOfTriangles() const { return static_cast<Index>(this->Triangles.size()); }

private:
  /// The first triangle the segment meets (an index into Triangles) and where; -1 for none.
  Index firstHit(const Point3& from, const Point3& to, double& t) const;

  struct Node
  {
    std::array<double, 3> low;
    std::array<double, 3> high;
    /// For a leaf, the first triangle and their count; otherwise the two children.
    Index first;
    Index count; // 0 for an inner node
    Index left;
    Index right;
  };

  std::vector<Point3> Points;
  std::vector<std::array<Index, 3>> Triangles;
  /// For each triangle in leaf order, its number in triangulate(polygons).
  std::vector<Index> TriangleIds;
  std::vector<Node> Nodes;
  /// Relative tolerance of the intersection tests, scaled to the model in absolute terms.
  double Tolerance = 0.0;
};

} // namespace swm

#endif
