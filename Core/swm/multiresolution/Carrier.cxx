// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/multiresolution/Carrier.h"

#include "swm/mesh/TriangleBVH.h"

#include <algorithm>

namespace swm
{

namespace
{

/// Runs work(i) for every point index, in chunks large enough that progress and scheduling
/// cost nothing beside the queries.
void forEachPoint(Index n, const Execution& execution, const std::function<void(Index)>& work)
{
  const Index chunkSize = 4096;
  parallelFor((n + chunkSize - 1) / chunkSize, execution,
    [&](Index chunk)
    {
      for (Index i = chunk * chunkSize; i < std::min(n, (chunk + 1) * chunkSize); ++i)
      {
        work(i);
      }
    });
}

} // namespace

std::vector<Point3> projectOntoSurface(
  const std::vector<Point3>& points, const TriangleBVH& surface, const Execution& execution)
{
  if (surface.numberOfTriangles() == 0)
  {
    throw Error("the surface to project onto has no triangles");
  }
  std::vector<Point3> projected(points.size());
  forEachPoint(static_cast<Index>(points.size()), execution,
    [&](Index i) { projected[i] = surface.closestPoint(points[i]).point; });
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
  const TriangleBVH carrier(carrierPoints, carrierPolygons);
  if (carrier.numberOfTriangles() == 0)
  {
    throw Error("the carrier has no triangles to carry its displacement over");
  }
  std::vector<Point3> moved(finePoints.size());
  forEachPoint(static_cast<Index>(finePoints.size()), execution,
    [&](Index i)
    {
      const TriangleBVH::Closest nearest = carrier.closestPoint(finePoints[i]);
      Point3 p = finePoints[i];
      for (int corner = 0; corner < 3; ++corner)
      {
        const Index v = nearest.vertices[corner];
        for (int axis = 0; axis < 3; ++axis)
        {
          p[axis] +=
            nearest.weights[corner] * (movedCarrierPoints[v][axis] - carrierPoints[v][axis]);
        }
      }
      moved[i] = p;
    });
  return moved;
}

} // namespace swm
