// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/multiresolution/Carrier.h"

#include "swm/mesh/Geometry.h"
#include "swm/mesh/TriangleBVH.h"
#include "swm/mesh/UniformGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>

namespace swm
{

namespace
{

/// A query's nearest triangle so far. Ties go to the lower triangle (its second corner's place
/// in the polygons' connectivity), so the answer does not depend on the order triangles come in.
struct Nearest
{
  double squared = std::numeric_limits<double>::infinity();
  Index triangle = std::numeric_limits<Index>::max();
  Point3 point{ 0.0, 0.0, 0.0 };
};

/// The box of triangle abc grown by `radius` on every side.
void grownBox(
  const Point3& a, const Point3& b, const Point3& c, double radius, Point3& low, Point3& high)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    low[axis] = std::min({ a[axis], b[axis], c[axis] }) - radius;
    high[axis] = std::max({ a[axis], b[axis], c[axis] }) + radius;
  }
}

/// Keeps the triangle if it is nearer than `best`, or as near and numbered lower.
void keepNearer(Nearest& best, double squared, Index triangle, const std::array<double, 3>& weights,
  const Point3& a, const Point3& b, const Point3& c)
{
  if (squared < best.squared || (squared == best.squared && triangle < best.triangle))
  {
    best.squared = squared;
    best.triangle = triangle;
    for (int axis = 0; axis < 3; ++axis)
    {
      best.point[axis] = weights[0] * a[axis] + weights[1] * b[axis] + weights[2] * c[axis];
    }
  }
}

/// Cells of a search with this radius: twice as wide, so that a small box grown by the radius
/// spans about two a side; at most 64 a binned item or 4 million in all (32 MB of starts).
UniformGrid searchGrid(Point3 low, Point3 high, double radius, Index items)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    low[axis] -= radius;
    high[axis] += radius;
  }
  return UniformGrid(
    low, high, 2.0 * radius, std::min(4.0e6, std::max(4096.0, 64.0 * static_cast<double>(items))));
}

} // namespace

std::vector<Point3> projectOntoSurface(const std::vector<Point3>& points,
  const std::vector<Point3>& surfacePoints, const PolygonList& surfacePolygons,
  const Execution& execution)
{
  const double area = surfaceArea(surfacePoints, surfacePolygons);
  if (!(area > 0.0) || !std::isfinite(area))
  {
    throw Error("the surface to project onto has no triangles with a finite area");
  }
  for (const Point3& p : points)
  {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      throw Error("a point to project has a coordinate that is not a finite number");
    }
  }
  const Index m = static_cast<Index>(points.size());
  if (m == 0)
  {
    return {};
  }
  std::vector<Nearest> nearest(points.size());
  std::vector<std::mutex> locks(points.size());
  std::vector<Index> open(points.size());
  std::iota(open.begin(), open.end(), Index{ 0 });
  // A quarter of the queries' spacing were they spread over the surface: a carrier's vertices lie
  // nearer to the mesh than that, and a query farther away costs a sweep with twice the radius.
  double radius = 0.25 * std::sqrt(area / static_cast<double>(m));
  const Index polygons = surfacePolygons.size();
  for (int round = 0; !open.empty(); ++round)
  {
    Point3 low = points[open[0]];
    Point3 high = low;
    for (const Index q : open)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        low[axis] = std::min(low[axis], points[q][axis]);
        high[axis] = std::max(high[axis], points[q][axis]);
      }
    }
    UniformGrid grid = searchGrid(low, high, radius, static_cast<Index>(open.size()));
    grid.bin(static_cast<Index>(open.size()),
      [&](Index k, Point3& from, Point3& to) { from = to = points[open[k]]; });
    Execution sweep = execution;
    if (execution.progress)
    {
      // The first sweep is nearly all the work; later ones share what is left.
      const double from = round == 0 ? 0.0 : 1.0 - 0.1 * std::pow(0.5, round - 1);
      const double to = round == 0 ? 0.9 : 1.0 - 0.1 * std::pow(0.5, round);
      sweep.progress = [&execution, from, to](double done)
      { return execution.progress(from + (to - from) * done); };
    }
    parallelForInChunks(polygons, 4096, sweep,
      [&](Index p)
      {
        forEachFanTriangle(surfacePolygons, p,
          [&](Index triangle, const std::array<Index, 3>& corners)
          {
            const Point3& a = surfacePoints[corners[0]];
            const Point3& b = surfacePoints[corners[1]];
            const Point3& c = surfacePoints[corners[2]];
            Point3 from, to;
            grownBox(a, b, c, radius, from, to);
            grid.forEachItemNear(from, to,
              [&](Index k)
              {
                const Index q = open[k];
                std::array<double, 3> weights;
                const double squared = squaredDistanceToTriangle(points[q], a, b, c, weights);
                const std::lock_guard<std::mutex> guard(locks[q]);
                keepNearer(nearest[q], squared, triangle, weights, a, b, c);
              });
          });
      });
    // A query whose nearest triangle lies within the radius has met every triangle that could
    // be nearer (each of those reaches its cell); the others try again farther out.
    std::vector<Index> still;
    for (const Index q : open)
    {
      if (!(nearest[q].squared <= radius * radius))
      {
        still.push_back(q);
      }
    }
    open.swap(still);
    radius *= 2.0;
  }
  std::vector<Point3> projected(points.size());
  for (size_t i = 0; i < points.size(); ++i)
  {
    projected[i] = nearest[i].point;
  }
  return projected;
}

std::vector<Point3> transferDisplacement(const std::vector<Point3>& finePoints,
  const std::vector<Point3>& carrierPoints, const PolygonList& carrierPolygons,
  const std::vector<Point3>& movedCarrierPoints, const Execution& execution)
{
  if (movedCarrierPoints.size() != carrierPoints.size())
  {
    throw Error("the moved carrier has " + std::to_string(movedCarrierPoints.size()) +
      " points and the carrier " + std::to_string(carrierPoints.size()) +
      ": they must be one mesh before and after");
  }
  const std::vector<std::array<Index, 3>> triangles = triangulate(carrierPolygons).triangles;
  if (triangles.empty())
  {
    throw Error("the carrier has no triangles to carry its displacement over");
  }
  // Fine points lie on or near the carrier: most find their nearest carrier triangle among the
  // few of a grid cell, within a quarter of the carrier's spacing; the rest ask a hierarchy.
  const double area = surfaceArea(carrierPoints, carrierPolygons);
  if (!(area > 0.0) || !std::isfinite(area))
  {
    throw Error("the carrier has no triangles with a finite area to carry its displacement over");
  }
  const BoundingBox box = boundingBox(carrierPoints);
  const double radius = 0.25 * std::sqrt(area / static_cast<double>(carrierPoints.size()));
  UniformGrid grid = searchGrid(box.low, box.high, radius, static_cast<Index>(triangles.size()));
  grid.bin(static_cast<Index>(triangles.size()),
    [&](Index t, Point3& low, Point3& high)
    {
      grownBox(carrierPoints[triangles[t][0]], carrierPoints[triangles[t][1]],
        carrierPoints[triangles[t][2]], radius, low, high);
    });
  const TriangleBVH hierarchy(carrierPoints, carrierPolygons);
  std::vector<Point3> moved(finePoints.size());
  parallelForInChunks(static_cast<Index>(finePoints.size()), 4096, execution,
    [&](Index i)
    {
      const Point3& x = finePoints[i];
      double best = std::numeric_limits<double>::infinity();
      Index nearest = -1;
      std::array<double, 3> weights{};
      grid.forEachItemNear(x, x,
        [&](Index t)
        {
          std::array<double, 3> w;
          const double squared = squaredDistanceToTriangle(x, carrierPoints[triangles[t][0]],
            carrierPoints[triangles[t][1]], carrierPoints[triangles[t][2]], w);
          if (squared < best)
          {
            best = squared;
            nearest = t;
            weights = w;
          }
        });
      std::array<Index, 3> corners;
      if (best <= radius * radius)
      {
        corners = triangles[nearest];
      }
      else
      {
        // No triangle within the radius: none of the cell's is surely the nearest.
        const TriangleBVH::Closest closest = hierarchy.closestPoint(x);
        corners = closest.vertices;
        weights = closest.weights;
      }
      Point3 p = x;
      for (int corner = 0; corner < 3; ++corner)
      {
        const Index v = corners[corner];
        for (int axis = 0; axis < 3; ++axis)
        {
          p[axis] += weights[corner] * (movedCarrierPoints[v][axis] - carrierPoints[v][axis]);
        }
      }
      moved[i] = p;
    });
  return moved;
}

} // namespace swm
