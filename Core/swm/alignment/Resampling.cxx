// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/alignment/Resampling.h"

#include <algorithm>
#include <cmath>

namespace swm
{

ResampleResult resampleAlongNormals(const std::vector<Point3>& referencePoints,
  const PolygonList& referencePolygons, const SurfaceQuery& suspect, double searchRadius,
  const std::vector<Index>& patchIds, const std::vector<Matrix4>& patchCorrections,
  const Execution& execution)
{
  if (!(searchRadius > 0.0))
  {
    throw Error("the search radius must be positive");
  }
  const Index n = static_cast<Index>(referencePoints.size());
  if (!patchCorrections.empty() && static_cast<Index>(patchIds.size()) != n)
  {
    throw Error("per-patch corrections need a patch id for every vertex");
  }
  const std::vector<Point3> normals = vertexNormals(referencePoints, referencePolygons);
  std::vector<Matrix4> inverses;
  for (const Matrix4& m : patchCorrections)
  {
    inverses.push_back(inverse(m));
  }
  ResampleResult result;
  result.points = referencePoints;
  result.hit.assign(n, 0);
  result.distance.assign(n, 0.0);
  parallelForInChunks(n, 1024, execution,
    [&](Index v)
    {
      const Point3& x = referencePoints[v];
      const Point3& normal = normals[v];
      if (normal[0] == 0.0 && normal[1] == 0.0 && normal[2] == 0.0)
      {
        return;
      }
      const Index p = patchIds.empty() ? -1 : patchIds[v];
      const bool corrected = !inverses.empty() && p >= 0 && p < static_cast<Index>(inverses.size());
      // Cast in the suspect's frame: through the patch's correction where there is one.
      const Point3 origin = corrected ? transformPoint(inverses[p], x) : x;
      Point3 direction = corrected ? transformVector(inverses[p], normal) : normal;
      const double length = std::sqrt(
        direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2]);
      const double reach =
        corrected ? searchRadius / similarityScale(patchCorrections[p]) : searchRadius;
      for (double& c : direction)
      {
        c *= reach / length;
      }
      double best = 2.0;
      double side = 0.0;
      for (const double s : { 1.0, -1.0 })
      {
        const Point3 end{ origin[0] + s * direction[0], origin[1] + s * direction[1],
          origin[2] + s * direction[2] };
        double t = 0.0;
        if (suspect.intersectSegment(origin, end, t) && t < best)
        {
          best = t;
          side = s;
        }
      }
      if (side == 0.0)
      {
        return;
      }
      Point3 found{ origin[0] + side * best * direction[0], origin[1] + side * best * direction[1],
        origin[2] + side * best * direction[2] };
      if (corrected)
      {
        found = transformPoint(patchCorrections[p], found);
      }
      result.points[v] = found;
      result.hit[v] = 1;
      result.distance[v] = (found[0] - x[0]) * normal[0] + (found[1] - x[1]) * normal[1] +
        (found[2] - x[2]) * normal[2];
    });
  return result;
}

} // namespace swm
