// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/multiresolution/Carrier.h"

#include "swm/mesh/TriangleBVH.h"

#include "swmTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using swm::Index;
using swm::Point3;

namespace
{

/// An affine displacement field, which linear interpolation over any triangle reproduces
/// exactly.
Point3 affineDisplacement(const Point3& x)
{
  return { 0.01 * x[0] - 0.02 * x[1] + 0.003, 0.015 * x[2] + 0.001 * x[0], -0.01 * x[1] + 0.02 };
}

/// A fine mesh lying on `coarse`: its points and, for every triangle, points at random
/// barycentric weights inside it.
std::vector<Point3> pointsOn(const swm::SurfaceMesh& coarse, int perTriangle, unsigned seed)
{
  std::vector<Point3> points = coarse.points;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& t : swm::triangulate(coarse.polygons).triangles)
  {
    for (int k = 0; k < perTriangle; ++k)
    {
      double a = unit(random);
      double b = unit(random);
      if (a + b > 1.0)
      {
        a = 1.0 - a;
        b = 1.0 - b;
      }
      Point3 p{};
      for (int axis = 0; axis < 3; ++axis)
      {
        p[axis] = (1.0 - a - b) * coarse.points[t[0]][axis] + a * coarse.points[t[1]][axis] +
          b * coarse.points[t[2]][axis];
      }
      points.push_back(p);
    }
  }
  return points;
}

} // namespace

TEST(Carrier, ProjectionPutsEveryPointOnTheSurfaceAndKeepsThoseOnIt)
{
  // 20,480 triangles: five chunks of the sweep, so that three threads share it.
  const swm::SurfaceMesh sphere = swm::testing::icosphere(5);
  // The hierarchy answers independently of the projection's sweep.
  const swm::TriangleBVH surface(sphere.points, sphere.polygons);
  std::vector<Point3> points = pointsOn(sphere, 1, 3);
  const size_t onSurface = points.size();
  // Points off the surface, near and far (up to 30 radii: several sweeps), and at the centre,
  // as far from every triangle as from any.
  std::mt19937 random(4);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  for (int i = 0; i < 500; ++i)
  {
    const double reach = i < 450 ? 1.0 : 20.0;
    points.push_back(
      { reach * coordinate(random), reach * coordinate(random), reach * coordinate(random) });
  }
  points.push_back({ 0.0, 0.0, 0.0 });
  std::vector<Point3> first;
  for (const int threads : { 1, 3 })
  {
    swm::Execution execution;
    execution.threads = threads;
    const std::vector<Point3> projected =
      swm::projectOntoSurface(points, sphere.points, sphere.polygons, execution);
    ASSERT_EQ(projected.size(), points.size());
    for (size_t i = 0; i < points.size(); ++i)
    {
      EXPECT_LT(surface.closestDistance(projected[i]), 1e-12) << i;
      // The projection is the nearest point: no point of the surface is nearer.
      const double moved = std::sqrt(std::pow(projected[i][0] - points[i][0], 2) +
        std::pow(projected[i][1] - points[i][1], 2) + std::pow(projected[i][2] - points[i][2], 2));
      EXPECT_NEAR(moved, surface.closestDistance(points[i]), 1e-12) << i;
      if (i < onSurface)
      {
        EXPECT_LT(moved, 1e-12) << "a point on the surface moved: " << i;
      }
    }
    if (first.empty())
    {
      first = projected;
    }
    EXPECT_EQ(projected, first) << threads << " threads";
  }
}

TEST(Carrier, ProjectionFansPolygonsAndReportsProgressToTheEnd)
{
  // A unit square as one quad, and points above and beside it.
  std::vector<Point3> corners = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  swm::PolygonList quad;
  quad.add({ 0, 1, 2, 3 });
  const std::vector<Point3> points = { { 0.25, 0.75, 0.5 }, { 3.0, 0.5, 0.0 },
    { -1.0, -1.0, 2.0 } };
  double last = 0.0;
  swm::Execution execution;
  execution.progress = [&](double fraction)
  {
    EXPECT_GE(fraction, last);
    last = fraction;
    return true;
  };
  const std::vector<Point3> projected = swm::projectOntoSurface(points, corners, quad, execution);
  const std::vector<Point3> expected = { { 0.25, 0.75, 0.0 }, { 1.0, 0.5, 0.0 },
    { 0.0, 0.0, 0.0 } };
  for (size_t i = 0; i < points.size(); ++i)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      EXPECT_NEAR(projected[i][axis], expected[i][axis], 1e-15) << i;
    }
  }
  EXPECT_GT(last, 0.9);
  EXPECT_LE(last, 1.0);
}

TEST(Carrier, TheTransferReproducesALinearDisplacementExactlyForAnyThreadCount)
{
  const swm::SurfaceMesh carrier = swm::testing::irregularTorus(24, 12);
  std::vector<Point3> moved = carrier.points;
  for (Point3& p : moved)
  {
    const Point3 d = affineDisplacement(p);
    for (int axis = 0; axis < 3; ++axis)
    {
      p[axis] += d[axis];
    }
  }
  // Over 10,000 fine points: several chunks, so that the threads share them.
  const std::vector<Point3> fine = pointsOn(carrier, 20, 7);
  std::vector<Point3> first;
  for (const int threads : { 1, 2, 5 })
  {
    swm::Execution execution;
    execution.threads = threads;
    const std::vector<Point3> result =
      swm::transferDisplacement(fine, carrier.points, carrier.polygons, moved, execution);
    ASSERT_EQ(result.size(), fine.size());
    double worst = 0.0;
    for (size_t i = 0; i < fine.size(); ++i)
    {
      const Point3 d = affineDisplacement(fine[i]);
      for (int axis = 0; axis < 3; ++axis)
      {
        worst = std::max(worst, std::abs(result[i][axis] - fine[i][axis] - d[axis]));
      }
    }
    EXPECT_LT(worst, 1e-14) << threads << " threads";
    if (first.empty())
    {
      first = result;
    }
    EXPECT_EQ(result, first) << threads << " threads";
  }
  // The carrier's own vertices move exactly as the carrier did.
  const std::vector<Point3> itself =
    swm::transferDisplacement(carrier.points, carrier.points, carrier.polygons, moved);
  EXPECT_EQ(itself, moved);
}

TEST(Carrier, AFinePointOffTheCarrierTakesTheDisplacementOfItsNearestPoint)
{
  // One triangle in z = 0 moved by (0, 0, 1) at its first corner only: a point above the
  // triangle's centroid takes a third of it, one beyond the first corner all of it.
  swm::SurfaceMesh triangle;
  triangle.points = { { 0.0, 0.0, 0.0 }, { 1.0, 0.0, 0.0 }, { 0.0, 1.0, 0.0 } };
  triangle.polygons.add({ 0, 1, 2 });
  std::vector<Point3> moved = triangle.points;
  moved[0][2] = 1.0;
  const std::vector<Point3> fine = { { 1.0 / 3.0, 1.0 / 3.0, 0.25 }, { -1.0, -1.0, 0.5 } };
  const std::vector<Point3> result =
    swm::transferDisplacement(fine, triangle.points, triangle.polygons, moved);
  EXPECT_NEAR(result[0][2], 0.25 + 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(result[1][2], 1.5, 1e-15);
  EXPECT_DOUBLE_EQ(result[1][0], -1.0);
}

TEST(Carrier, MismatchedOrEmptyCarriersAreRefused)
{
  const swm::SurfaceMesh carrier = swm::testing::icosphere(1);
  std::vector<Point3> shorter(carrier.points.begin(), carrier.points.end() - 1);
  EXPECT_THROW(swm::transferDisplacement(carrier.points, carrier.points, carrier.polygons, shorter),
    swm::Error);
  EXPECT_THROW(
    swm::transferDisplacement(carrier.points, carrier.points, {}, carrier.points), swm::Error);
  EXPECT_THROW(swm::projectOntoSurface(carrier.points, carrier.points, {}), swm::Error);
  swm::PolygonList flat;
  flat.add({ 0, 0, 1 });
  EXPECT_THROW(swm::projectOntoSurface(carrier.points, carrier.points, flat), swm::Error);
  std::vector<Point3> notANumber = { { std::nan(""), 0.0, 0.0 } };
  EXPECT_THROW(swm::projectOntoSurface(notANumber, carrier.points, carrier.polygons), swm::Error);
}
