// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_Geometry_h
#define swm_Geometry_h

#include "swm/Types.h"

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace swm
{

/// A row-major 4x4 matrix of an affine map, as VTK's vtkMatrix4x4 stores it.
using Matrix4 = std::array<double, 16>;

/// The identity map.
Matrix4 identityMatrix();
/// The product a b: the map that applies b first, then a.
Matrix4 multiply(const Matrix4& a, const Matrix4& b);
/// The inverse of an affine map with an invertible linear part.
Matrix4 inverse(const Matrix4& m);
/// The image of a point: linear part and translation.
Point3 transformPoint(const Matrix4& m, const Point3& p);
/// The linear part only (directions).
Point3 transformVector(const Matrix4& m, const Point3& v);
/// The uniform scale of a similarity (cube root of the linear part's determinant).
double similarityScale(const Matrix4& m);

/// Triangles of a polygon mesh: each polygon fanned from its first vertex.
struct TriangleSoup
{
  /// The three vertex ids of each triangle, in the polygon's orientation.
  std::vector<std::array<Index, 3>> triangles;
  /// Which polygon each triangle came from.
  std::vector<Index> polygon;
};
/**
 * Calls triangle(corner, {a, b, c}) for each triangle of polygon `p`'s fan from its first
 * vertex, in order; `corner` is b's place in the connectivity, a number of its own for each
 * triangle of the mesh. The one place that says how polygons become triangles; a polygon of
 * fewer than three vertices gives none.
 */
template <typename Triangle>
void forEachFanTriangle(const PolygonList& polygons, Index p, Triangle&& triangle)
{
  const Index first = polygons.offsets[p];
  for (Index corner = first + 1; corner + 1 < polygons.offsets[p + 1]; ++corner)
  {
    triangle(corner,
      std::array<Index, 3>{ polygons.connectivity[first], polygons.connectivity[corner],
        polygons.connectivity[corner + 1] });
  }
}
/// Fans every polygon from its first vertex; polygons of fewer than three vertices give none.
TriangleSoup triangulate(const PolygonList& polygons);

/// The area of triangle `t` of `points`.
double triangleArea(const std::vector<Point3>& points, const std::array<Index, 3>& t);
/// The total area of the triangles.
double surfaceArea(const std::vector<Point3>& points, const TriangleSoup& soup);
/// The total area of the polygons' fans, as of triangulate(polygons), without building them.
double surfaceArea(const std::vector<Point3>& points, const PolygonList& polygons);
/// The volume enclosed by the triangles, positive when they face outwards (for an open mesh,
/// that of the cone from its centroid).
double signedVolume(const std::vector<Point3>& points, const TriangleSoup& soup);
/// Edges that belong to exactly one polygon: zero for a closed mesh.
Index countBoundaryEdges(const PolygonList& polygons);
/// Unit normal (zero for a degenerate triangle).
Point3 triangleNormal(const std::vector<Point3>& points, const std::array<Index, 3>& t);

/// Per vertex, the area-weighted mean of the normals of its polygons (Newell's method per
/// polygon), normalised; zero where a vertex has no polygon of non-zero area.
std::vector<Point3> vertexNormals(const std::vector<Point3>& points, const PolygonList& polygons);

/// A point on a triangle, with the triangle it lies on.
struct SurfaceSample
{
  /// Where the point lies.
  Point3 position;
  /// The unit normal of its triangle (zero for a degenerate one).
  Point3 normal;
  /// Its triangle's index in the TriangleSoup.
  Index triangle;
};

/**
 * `count` points spread over the surface in proportion to area, by a Sobol low-discrepancy
 * sequence (Boost's): the first coordinate picks the triangle by cumulative area, the other two
 * the barycentric position (folded into the triangle). Deterministic.
 */
std::vector<SurfaceSample> sampleSurface(
  const std::vector<Point3>& points, const TriangleSoup& soup, Index count);

/// Centroid and covariance of a point set, the moments of the paper's eq. 8.
struct Moments
{
  /// The mean position.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  /// The mean of (p - centroid)(p - centroid)^T, divided by count (not count - 1).
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  /// The number of samples used.
  Index count = 0;
};
/// The moments of the samples' positions: all of them, or those with a non-zero `keep` entry.
/// All zero when no sample is used.
Moments moments(const std::vector<SurfaceSample>& samples, const std::vector<char>* keep = nullptr);

/// An axis-aligned box.
struct BoundingBox
{
  ///@{
  /// The smallest and the largest coordinate along each axis.
  Point3 low;
  Point3 high;
  ///@}
  /// The longest of the box's three edges.
  double longestSide() const;
};
/// The axis-aligned box of the points; low = +inf, high = -inf when there are none.
BoundingBox boundingBox(const std::vector<Point3>& points);
/// The length of the bounding-box diagonal of the points; 0 when there are none.
double boundingBoxDiagonal(const std::vector<Point3>& points);

} // namespace swm

#endif
