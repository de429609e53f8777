// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_Carrier_h
#define swm_Carrier_h

#include "swm/Parallel.h"
#include "swm/Types.h"

#include <vector>

/**
 * Watermarking a large mesh through a carrier, a coarse proxy of it (after Praun, Hoppe and
 * Finkelstein, "Robust mesh watermarking", 1999): the watermark lives in the carrier's spectrum,
 * whose low frequencies are the shape's and survive simplification of the large mesh to a small
 * share of its vertices, and the carrier, not the large mesh, is the reference. The carrier
 * itself is made by VTK's decimation (vtkWatermarkCarrier); these are the two steps around it.
 */
namespace swm
{

/**
 * Each point moved to the nearest point of the surface (`surfacePoints` and the fans of
 * `surfacePolygons`). A carrier's vertices are put back onto the mesh it simplifies, so that the
 * reference lies on the original surface and resampling a suspect onto it measures the
 * watermark, not the carrier's approximation error.
 *
 * The surface's triangles are swept against a grid of the points, rather than the points sent
 * down a hierarchy of the triangles: the points are few (a carrier's 50,000) and the triangles
 * many (a scan's tens of millions), whose hierarchy would cost more time and memory than the
 * rest of the carrier. A point with no triangle within a quarter of the points' spacing on the
 * surface costs one more sweep for each doubling of that radius. Triangles run in parallel; the
 * result does not depend on the thread count. Throws swm::Error when the surface has no area.
 */
std::vector<Point3> projectOntoSurface(const std::vector<Point3>& points,
  const std::vector<Point3>& surfacePoints, const PolygonList& surfacePolygons,
  const Execution& execution = {});

/**
 * The fine mesh's points moved by the carrier's displacement (`movedCarrierPoints` minus
 * `carrierPoints`), interpolated linearly over the carrier triangle nearest each fine point. The
 * watermark's displacement is smooth over the carrier (its lowest frequencies, faded in at patch
 * borders), so its linear interpolation is smooth on the fine mesh and carries the same
 * spectrum. Throws swm::Error when the carrier has no triangles or the two carrier point lists
 * differ in size. Points run in parallel; the result does not depend on the thread count.
 */
std::vector<Point3> transferDisplacement(const std::vector<Point3>& finePoints,
  const std::vector<Point3>& carrierPoints, const PolygonList& carrierPolygons,
  const std::vector<Point3>& movedCarrierPoints, const Execution& execution = {});

} // namespace swm

#endif
