// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/alignment/Alignment.h"

#include "swm/alignment/Resampling.h"
#include "swm/attacks/Attacks.h"
#include "swm/mesh/TriangleBVH.h"
#include "swmTestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using swm::Index;
using swm::Matrix4;
using swm::Point3;

namespace
{

/// A lumpy, asymmetric closed surface: a torus with bumps, so that moments have distinct axes
/// and no rotation maps it, or half of it, onto itself.
swm::SurfaceMesh lumpyTorus()
{
  swm::SurfaceMesh mesh = swm::testing::torus(90, 36, 3.0, 1.0);
  for (Point3& p : mesh.points)
  {
    p[0] *= 1.4;
    p[2] *= 0.8;
    p[2] += 0.3 * std::sin(1.3 * p[0]) * std::cos(0.7 * p[1]) +
      0.25 * std::cos(0.9 * p[0] + 0.5 * p[1] + 0.3);
  }
  return mesh;
}

double maximumPointError(const std::vector<Point3>& a, const std::vector<Point3>& b)
{
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    worst = std::max(worst,
      std::sqrt(std::pow(a[i][0] - b[i][0], 2) + std::pow(a[i][1] - b[i][1], 2) +
        std::pow(a[i][2] - b[i][2], 2)));
  }
  return worst;
}

/// The polygons of `mesh` wholly on the low side of a plane with `normal` that leaves half of
/// the vertices on each side, with their vertices; `original` gets each kept vertex's old id.
swm::SurfaceMesh halfByPlane(
  const swm::SurfaceMesh& mesh, const Point3& normal, std::vector<Index>& original)
{
  std::vector<double> height(mesh.points.size());
  for (size_t v = 0; v < height.size(); ++v)
  {
    height[v] =
      normal[0] * mesh.points[v][0] + normal[1] * mesh.points[v][1] + normal[2] * mesh.points[v][2];
  }
  std::vector<double> sorted = height;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double cut = sorted[sorted.size() / 2];
  swm::SurfaceMesh half;
  std::vector<Index> newId(mesh.points.size(), -1);
  original.clear();
  for (Index c = 0; c < mesh.polygons.size(); ++c)
  {
    const Index* begin = mesh.polygons.connectivity.data() + mesh.polygons.offsets[c];
    const Index* end = mesh.polygons.connectivity.data() + mesh.polygons.offsets[c + 1];
    if (std::all_of(begin, end, [&](Index v) { return height[v] <= cut; }))
    {
      for (const Index* v = begin; v != end; ++v)
      {
        if (newId[*v] < 0)
        {
          newId[*v] = static_cast<Index>(half.points.size());
          half.points.push_back(mesh.points[*v]);
          original.push_back(*v);
        }
        half.polygons.connectivity.push_back(newId[*v]);
      }
      half.polygons.offsets.push_back(static_cast<Index>(half.polygons.connectivity.size()));
    }
  }
  return half;
}

} // namespace

TEST(Geometry, MatricesSamplingAndMoments)
{
  const Matrix4 m = swm::randomSimilarity(4, 0.5, 2.0, 3.0);
  const Matrix4 identity = swm::multiply(m, swm::inverse(m));
  for (int k = 0; k < 16; ++k)
  {
    EXPECT_NEAR(identity[k], swm::identityMatrix()[k], 1e-12);
  }
  // A flat 10 x 4 rectangle: uniform samples have the rectangle's centroid and variances.
  const swm::SurfaceMesh grid = swm::testing::grid(11, 5);
  const auto samples = swm::sampleSurface(grid.points, swm::triangulate(grid.polygons), 20000);
  const swm::Moments moments = swm::moments(samples);
  EXPECT_NEAR(moments.centroid[0], 5.0, 1e-3);
  EXPECT_NEAR(moments.centroid[1], 2.0, 1e-3);
  EXPECT_NEAR(moments.covariance(0, 0), 100.0 / 12.0, 1e-2);
  EXPECT_NEAR(moments.covariance(1, 1), 16.0 / 12.0, 1e-2);
  const auto again = swm::sampleSurface(grid.points, swm::triangulate(grid.polygons), 20000);
  ASSERT_EQ(again.size(), samples.size());
  EXPECT_EQ(again[123].position, samples[123].position) << "sampling must be deterministic";
}

TEST(Alignment, RecoversARandomSimilarityWithoutHelp)
{
  const swm::SurfaceMesh reference = lumpyTorus();
  const swm::TriangleBVH referenceSurface(reference.points, reference.polygons);
  for (const std::uint64_t seed : { 1u, 2u, 3u })
  {
    const Matrix4 attack = swm::randomSimilarity(seed, 0.5, 2.0, 5.0);
    swm::SurfaceMesh suspect = reference;
    suspect.points = swm::transformPoints(reference.points, attack);
    const swm::TriangleBVH suspectSurface(suspect.points, suspect.polygons);
    const swm::AlignmentResult result = swm::alignSurfaces(
      suspect, suspectSurface, reference, referenceSurface, {}, 0, swm::AlignmentOptions());
    // The recovered transform undoes the attack to a small fraction of the model's size.
    const double size = swm::boundingBoxDiagonal(reference.points);
    EXPECT_LT(
      maximumPointError(swm::transformPoints(suspect.points, result.matrix), reference.points),
      1e-3 * size)
      << "seed " << seed;
    EXPECT_LT(result.error, 1e-4) << "seed " << seed;
    EXPECT_GT(result.hitFraction, 0.99);
    EXPECT_GT(result.candidates, 24);
  }
}

TEST(Alignment, RecoversHalfTheSurfaceMovedByASimilarityAndTrustsIt)
{
  // A plane cut keeps half of the surface, and a similarity moves it; the fit must not slide
  // or grow the half over the missing part.
  const swm::SurfaceMesh reference = lumpyTorus();
  const swm::TriangleBVH referenceSurface(reference.points, reference.polygons);
  const double size = swm::boundingBoxDiagonal(reference.points);
  const std::vector<Point3> normals = { { 0.9, 0.3, 0.3 }, { 0.2, 0.95, 0.24 },
    { -0.4, 0.3, 0.87 } };
  for (size_t k = 0; k < normals.size(); ++k)
  {
    std::vector<Index> original;
    swm::SurfaceMesh suspect = halfByPlane(reference, normals[k], original);
    const swm::Matrix4 attack = swm::randomSimilarity(20 + k, 0.5, 2.0, 5.0);
    suspect.points = swm::transformPoints(suspect.points, attack);
    const swm::TriangleBVH suspectSurface(suspect.points, suspect.polygons);
    const swm::AlignmentResult result = swm::alignSurfaces(
      suspect, suspectSurface, reference, referenceSurface, {}, 0, swm::AlignmentOptions());
    const std::vector<Point3> back = swm::transformPoints(suspect.points, result.matrix);
    std::vector<Point3> truth;
    for (const Index v : original)
    {
      truth.push_back(reference.points[v]);
    }
    EXPECT_LT(maximumPointError(back, truth), 1e-3 * size) << "cut " << k;
    EXPECT_LT(result.error, 1e-4) << "cut " << k;
    EXPECT_GT(result.suspectInlierFraction, 0.99) << "cut " << k;
    EXPECT_NEAR(result.overlap, 0.5, 0.1) << "cut " << k;
    EXPECT_TRUE(swm::alignmentTrusted(result)) << "cut " << k;
  }
}

TEST(Alignment, AFitThatPutsTheSuspectOffTheReferenceIsNotTrusted)
{
  // Turned half a turn and started from the identity, the fit cannot reach the right pose
  // within its bounds; it must say so.
  const swm::SurfaceMesh reference = lumpyTorus();
  const swm::TriangleBVH referenceSurface(reference.points, reference.polygons);
  std::vector<Index> original;
  swm::SurfaceMesh suspect = halfByPlane(reference, { 0.9, 0.3, 0.3 }, original);
  swm::Matrix4 turn = swm::identityMatrix();
  turn[0] = -1.0;
  turn[5] = -1.0;
  suspect.points = swm::transformPoints(suspect.points, turn);
  const swm::TriangleBVH suspectSurface(suspect.points, suspect.polygons);
  swm::AlignmentOptions options;
  options.coarse = swm::AlignmentOptions::Coarse::None;
  const swm::AlignmentResult result =
    swm::alignSurfaces(suspect, suspectSurface, reference, referenceSurface, {}, 0, options);
  EXPECT_LT(result.suspectInlierFraction, swm::TrustedInlierFraction);
  EXPECT_FALSE(swm::alignmentTrusted(result));
  // The same half with the moment search is found, and trusted.
  options.coarse = swm::AlignmentOptions::Coarse::Moments;
  EXPECT_TRUE(swm::alignmentTrusted(
    swm::alignSurfaces(suspect, suspectSurface, reference, referenceSurface, {}, 0, options)));
}

TEST(Alignment, InitialAndNoneStartWhereTheyAreTold)
{
  const swm::SurfaceMesh reference = lumpyTorus();
  const swm::TriangleBVH referenceSurface(reference.points, reference.polygons);
  const Matrix4 attack = swm::randomSimilarity(9, 0.9, 1.1, 0.3);
  swm::SurfaceMesh suspect = reference;
  suspect.points = swm::transformPoints(reference.points, attack);
  const swm::TriangleBVH suspectSurface(suspect.points, suspect.polygons);
  swm::AlignmentOptions options;
  options.coarse = swm::AlignmentOptions::Coarse::Initial;
  options.initialTransform = swm::inverse(attack);
  const swm::AlignmentResult result =
    swm::alignSurfaces(suspect, suspectSurface, reference, referenceSurface, {}, 0, options);
  EXPECT_EQ(result.candidates, 0);
  EXPECT_LT(result.error, 1e-4);
  options.allowScaling = false;
  options.coarse = swm::AlignmentOptions::Coarse::None;
  const swm::AlignmentResult rigid =
    swm::alignSurfaces(reference, referenceSurface, reference, referenceSurface, {}, 0, options);
  EXPECT_NEAR(swm::similarityScale(rigid.matrix), 1.0, 1e-12);
  EXPECT_LT(rigid.error, 1e-6);
}

TEST(Alignment, BadOptionsAreErrors)
{
  const swm::SurfaceMesh reference = lumpyTorus();
  const swm::TriangleBVH surface(reference.points, reference.polygons);
  swm::AlignmentOptions options;
  options.trimFraction = 1.0;
  EXPECT_THROW(
    swm::alignSurfaces(reference, surface, reference, surface, {}, 0, options), swm::Error);
  options = swm::AlignmentOptions();
  options.searchRadius = 0.0;
  EXPECT_THROW(
    swm::alignSurfaces(reference, surface, reference, surface, {}, 0, options), swm::Error);
  swm::SurfaceMesh flat;
  flat.points.assign(10, Point3{ 1.0, 1.0, 1.0 });
  flat.polygons.add({ 0, 1, 2 });
  const swm::TriangleBVH flatSurface(flat.points, flat.polygons);
  EXPECT_THROW(
    swm::alignSurfaces(flat, flatSurface, reference, surface, {}, 0, swm::AlignmentOptions()),
    swm::Error);
}

TEST(Alignment, Equation9MatchesAHandComputedValue)
{
  // The reference: the unit square at z = 0, two triangles with barycentres at x = 2/3 and 1/3.
  swm::SurfaceMesh reference;
  reference.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  reference.polygons.add({ 0, 1, 2 });
  reference.polygons.add({ 0, 2, 3 });
  // The suspect: the plane z = 0.1 + 0.2 x, wider than the reference.
  swm::SurfaceMesh suspect;
  for (const auto& [x, y] :
    std::vector<std::pair<double, double>>{ { -1, -1 }, { 2, -1 }, { 2, 2 }, { -1, 2 } })
  {
    suspect.points.push_back({ x, y, 0.1 + 0.2 * x });
  }
  suspect.polygons.add({ 0, 1, 2 });
  suspect.polygons.add({ 0, 2, 3 });
  const swm::TriangleBVH suspectSurface(suspect.points, suspect.polygons);
  swm::AlignmentOptions options;
  options.objective = swm::AlignmentOptions::Objective::Equation9;
  options.searchRadius = 0.5;
  options.trimFraction = 0.5; // not used: eq. 9 trims nothing
  // Eq. 9: the distances from each barycentre to the plane, |0.2 x + 0.1| / sqrt(1.04), summed.
  const double sum = (0.1 + 0.2 * 2.0 / 3.0 + 0.1 + 0.2 / 3.0) / std::sqrt(1.04);
  const double diagonal = std::sqrt(2.0);
  // The error is the sum over the two rays and the diagonal.
  EXPECT_NEAR(swm::alignmentError(reference, suspectSurface, swm::identityMatrix(), options),
    sum / 2.0 / diagonal, 1e-12);
  // Along the ray, without the plane's cosine, the distances are 1.0198 times longer.
  options.objective = swm::AlignmentOptions::Objective::TrimmedSquares;
  options.trimFraction = 0.0;
  EXPECT_GT(swm::alignmentError(reference, suspectSurface, swm::identityMatrix(), options),
    1.01 * sum / 2.0 / diagonal);
}

TEST(Alignment, EveryFitReportsTheEquation9ErrorOverTheRaysThatHit)
{
  // The square of the hand-computed case, lifted by 0.01: the fit puts it back, and every ray
  // of the two triangles hits.
  swm::SurfaceMesh reference;
  reference.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  reference.polygons.add({ 0, 1, 2 });
  reference.polygons.add({ 0, 2, 3 });
  swm::SurfaceMesh suspect = reference;
  for (Point3& p : suspect.points)
  {
    p[2] = 0.01;
  }
  const swm::TriangleBVH referenceSurface(reference.points, reference.polygons);
  const swm::TriangleBVH suspectSurface(suspect.points, suspect.polygons);
  swm::AlignmentOptions options;
  options.coarse = swm::AlignmentOptions::Coarse::None;
  options.allowScaling = false;
  const swm::AlignmentResult fitted =
    swm::alignSurfaces(suspect, suspectSurface, reference, referenceSurface, {}, 0, options);
  EXPECT_LT(fitted.equation9Error, 1e-6);
  EXPECT_DOUBLE_EQ(fitted.equation9HitFraction, 1.0);

  // The lumpy torus moved by a similarity, whole and with half of it cut away, fitted with
  // either objective. Whole, every ray hits and the error is that of a good fit. Half, the rays
  // of the missing half miss. Our fit stays as good; the paper's, which trims nothing and
  // charges each miss the search radius, is pulled towards the missing half (0.0019 here).
  const swm::SurfaceMesh torus = lumpyTorus();
  const swm::TriangleBVH torusSurface(torus.points, torus.polygons);
  std::vector<Index> original;
  swm::SurfaceMesh half = halfByPlane(torus, { 0.9, 0.3, 0.3 }, original);
  swm::SurfaceMesh whole = torus;
  const Matrix4 attack = swm::randomSimilarity(5, 0.5, 2.0, 5.0);
  half.points = swm::transformPoints(half.points, attack);
  whole.points = swm::transformPoints(whole.points, attack);
  const swm::TriangleBVH halfSurface(half.points, half.polygons);
  const swm::TriangleBVH wholeSurface(whole.points, whole.polygons);
  for (const auto objective : { swm::AlignmentOptions::Objective::TrimmedSquares,
         swm::AlignmentOptions::Objective::Equation9 })
  {
    swm::AlignmentOptions fitOptions;
    fitOptions.objective = objective;
    const swm::AlignmentResult fit =
      swm::alignSurfaces(whole, wholeSurface, torus, torusSurface, {}, 0, fitOptions);
    EXPECT_LT(fit.equation9Error, 1e-4);
    EXPECT_DOUBLE_EQ(fit.equation9HitFraction, 1.0);
    const swm::AlignmentResult cut =
      swm::alignSurfaces(half, halfSurface, torus, torusSurface, {}, 0, fitOptions);
    EXPECT_GT(cut.equation9HitFraction, 0.4);
    EXPECT_LT(cut.equation9HitFraction, 0.75);
    const bool ours = objective == swm::AlignmentOptions::Objective::TrimmedSquares;
    EXPECT_LT(cut.equation9Error, ours ? 1e-5 : 5e-3);
  }
}

TEST(Alignment, Equation9RecoversASimilarityPerPatch)
{
  const swm::SurfaceMesh reference = lumpyTorus();
  const swm::TriangleBVH referenceSurface(reference.points, reference.polygons);
  swm::SurfaceMesh suspect = reference;
  suspect.points = swm::transformPoints(reference.points, swm::randomSimilarity(7, 0.5, 2.0, 5.0));
  const swm::TriangleBVH suspectSurface(suspect.points, suspect.polygons);
  std::vector<Index> patchIds(reference.points.size());
  for (size_t v = 0; v < patchIds.size(); ++v)
  {
    patchIds[v] = reference.points[v][0] < 0.0 ? 0 : 1;
  }
  swm::AlignmentOptions options;
  options.objective = swm::AlignmentOptions::Objective::Equation9;
  options.alignPerPatch = true;
  const swm::AlignmentResult result =
    swm::alignSurfaces(suspect, suspectSurface, reference, referenceSurface, patchIds, 2, options);
  const std::vector<Point3> back = swm::transformPoints(suspect.points, result.matrix);
  const double diagonal = swm::boundingBoxDiagonal(reference.points);
  EXPECT_LT(maximumPointError(back, reference.points), 1e-3 * diagonal);
  EXPECT_LT(result.error, 1e-4);
  ASSERT_EQ(result.patchMatrices.size(), 2u);
  EXPECT_LT(result.patchErrors[0], 1e-4);
  EXPECT_LT(result.patchErrors[1], 1e-4);
  // PRAXIS takes random steps; they are seeded, so an alignment repeats exactly.
  const swm::AlignmentResult again =
    swm::alignSurfaces(suspect, suspectSurface, reference, referenceSurface, patchIds, 2, options);
  EXPECT_EQ(again.matrix, result.matrix);
  EXPECT_EQ(again.patchMatrices, result.patchMatrices);
}

TEST(Resampling, OffsetSurfaceGivesItsOffset)
{
  // Resample a sphere of radius 1.01 onto a sphere of radius 1: every ray hits at 0.01.
  swm::SurfaceMesh sphere = swm::testing::torus(60, 30, 0.0, 1.0);
  swm::SurfaceMesh grown = sphere;
  for (Point3& p : grown.points)
  {
    for (double& c : p)
    {
      c *= 1.01;
    }
  }
  const swm::TriangleBVH surface(grown.points, grown.polygons);
  const swm::ResampleResult result =
    swm::resampleAlongNormals(sphere.points, sphere.polygons, surface, 0.05);
  Index hits = 0;
  for (size_t v = 0; v < sphere.points.size(); ++v)
  {
    if (!result.hit[v])
    {
      EXPECT_EQ(result.points[v], sphere.points[v]);
      continue;
    }
    ++hits;
    EXPECT_NEAR(std::abs(result.distance[v]), 0.01, 2e-4) << v;
  }
  EXPECT_GT(hits, static_cast<Index>(0.95 * sphere.points.size()));
  // Too short a ray finds nothing, and every vertex keeps its place.
  const swm::ResampleResult none =
    swm::resampleAlongNormals(sphere.points, sphere.polygons, surface, 0.001);
  EXPECT_EQ(none.points, sphere.points);
}
