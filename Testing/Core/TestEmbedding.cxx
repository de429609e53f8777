// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/watermark/Embedding.h"

#include "swm/metrics/SurfaceDistance.h"
#include "swm/patches/PatchLayout.h"
#include "swmFigures.h"
#include "swmTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using swm::Index;
using swm::MeshGraph;

namespace
{

struct Scene
{
  swm::SurfaceMesh mesh;
  MeshGraph graph;
  std::vector<std::vector<Index>> patches;
  std::vector<Index> patchIds;
};

Scene torusScene(Index patchSize)
{
  Scene scene;
  scene.mesh = swm::testing::irregularTorus(120, 40);
  scene.graph = MeshGraph::fromPolygons(scene.mesh.points, scene.mesh.polygons);
  swm::PatchOptions options;
  options.patchSize = patchSize;
  const swm::PatchLayout layout = swm::buildPatches(scene.mesh.points, scene.graph, options);
  scene.patchIds = layout.patchIds(scene.mesh.numberOfPoints());
  scene.patches = swm::patchVertexLists(scene.patchIds, layout.size());
  return scene;
}

swm::WatermarkLayout layoutFor(Index bits, Index chipRate, double alpha)
{
  swm::WatermarkLayout layout;
  layout.messageLength = bits;
  layout.chipRate = chipRate;
  layout.alpha = alpha;
  return layout;
}

} // namespace

TEST(Embedding, OnlyPatchVerticesMoveAndTheBandCarriesTheChips)
{
  const Scene scene = torusScene(400);
  ASSERT_GE(scene.patches.size(), 4u);
  const swm::Bits message = swm::parseMessage("0xc3a5");
  const swm::ChipSequence chips("torus key");
  const swm::WatermarkLayout layout = layoutFor(16, 5, 1e-3);
  const swm::EmbeddingResult result =
    swm::embedWatermark(scene.mesh.points, scene.graph, scene.patches, message, chips, layout);
  for (Index v = 0; v < scene.mesh.numberOfPoints(); ++v)
  {
    if (scene.patchIds[v] < 0)
    {
      EXPECT_EQ(result.points[v], scene.mesh.points[v]) << "vertex " << v << " is outside";
    }
  }
  // Projected back onto the band, each chip comes back as alpha * bit * chip, attenuated a
  // little by the synthesis window; summed over its chips, every bit reads back right.
  double gain = 0.0;
  Index chipsSeen = 0;
  for (Index p = 0; p < static_cast<Index>(scene.patches.size()); ++p)
  {
    const std::vector<Index>& patch = scene.patches[p];
    const swm::Spectrum spectrum =
      swm::patchSpectrum(scene.graph, patch, layout, swm::defaultSpectrumSolver());
    for (int axis = 0; axis < 3; ++axis)
    {
      Eigen::VectorXd delta(static_cast<Index>(patch.size()));
      for (Index i = 0; i < static_cast<Index>(patch.size()); ++i)
      {
        delta[i] = result.points[patch[i]][axis] - scene.mesh.points[patch[i]][axis];
      }
      const Eigen::VectorXd coefficients = spectrum.vectors.transpose() * delta;
      const std::vector<std::int8_t> sequence = chips.chips(p, axis, layout.bandLength());
      std::vector<double> correlation(16, 0.0);
      for (Index k = 0; k < layout.bandLength(); ++k)
      {
        const double expected =
          layout.alpha * (message[layout.channelBitOfChip(k)] ? 1.0 : -1.0) * sequence[k];
        gain += coefficients[layout.bandStart + k] / expected;
        ++chipsSeen;
        correlation[layout.channelBitOfChip(k)] += coefficients[layout.bandStart + k] * sequence[k];
      }
      for (Index b = 0; b < 16; ++b)
      {
        EXPECT_EQ(correlation[b] > 0, message[b]) << "patch " << p << " axis " << axis;
      }
    }
  }
  gain /= static_cast<double>(chipsSeen);
  std::cout << "mean band gain of the windowed synthesis: " << gain << "\n";
  // Patches of 400 vertices have a third of their vertices in the two outer rings.
  EXPECT_GT(gain, 0.65);
  EXPECT_LE(gain, 1.0);
}

TEST(Embedding, ResultDoesNotDependOnThreads)
{
  const Scene scene = torusScene(300);
  const swm::Bits message = swm::parseMessage("0xdeadbeef");
  const swm::ChipSequence chips("threads");
  const swm::WatermarkLayout layout = layoutFor(32, 3, 2e-3);
  swm::Execution one;
  one.threads = 1;
  swm::Execution four;
  four.threads = 4;
  const auto a =
    swm::embedWatermark(scene.mesh.points, scene.graph, scene.patches, message, chips, layout, one);
  const auto b = swm::embedWatermark(
    scene.mesh.points, scene.graph, scene.patches, message, chips, layout, four);
  EXPECT_EQ(a.points, b.points);
}

TEST(Embedding, ProgressIsReportedAndAbortStops)
{
  const Scene scene = torusScene(300);
  const swm::Bits message = swm::parseMessage("0xff");
  const swm::ChipSequence chips("abort");
  const swm::WatermarkLayout layout = layoutFor(8, 2, 1e-3);
  for (const int threads : { 1, 2 })
  {
    std::vector<double> reported;
    swm::Execution execution = swm::testing::recordingProgress(threads, reported);
    swm::embedWatermark(
      scene.mesh.points, scene.graph, scene.patches, message, chips, layout, execution);
    ASSERT_EQ(reported.empty(), false);
    EXPECT_DOUBLE_EQ(reported.back(), 1.0);
    Index calls = 0;
    execution.progress = [&](double) { return ++calls < 2; };
    EXPECT_THROW(swm::embedWatermark(scene.mesh.points, scene.graph, scene.patches, message, chips,
                   layout, execution),
      swm::Aborted);
    EXPECT_LT(calls, static_cast<Index>(scene.patches.size()));
  }
}

TEST(Embedding, TheSeamIsNoLargerThanTheDisplacementInside)
{
  const Scene scene = torusScene(500);
  const swm::WatermarkLayout layout = layoutFor(32, 4, 1e-3);
  const auto result = swm::embedWatermark(scene.mesh.points, scene.graph, scene.patches,
    swm::parseMessage("0x0123abcd"), swm::ChipSequence("seam"), layout);
  // Synthesis scales each vertex's displacement by its taper, so dividing by it gives the
  // displacement the patch would have had without the window.
  std::vector<double> taper(scene.mesh.points.size(), 0.0);
  for (const auto& patch : scene.patches)
  {
    const std::vector<double> weights = swm::seamTaper(scene.graph, patch);
    for (std::size_t i = 0; i < patch.size(); ++i)
    {
      taper[patch[i]] = weights[i];
    }
  }
  double interior[2] = { 0.0, 0.0 };
  double seam[2] = { 0.0, 0.0 };
  Index interiorCount = 0;
  Index seamCount = 0;
  const auto moved = [&](Index v)
  {
    double d = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      d += std::pow(result.points[v][a] - scene.mesh.points[v][a], 2);
    }
    return std::sqrt(d);
  };
  for (Index v = 0; v < scene.mesh.numberOfPoints(); ++v)
  {
    if (scene.patchIds[v] < 0)
    {
      continue;
    }
    bool border = false;
    for (const MeshGraph::Neighbour& w : scene.graph.neighbours(v))
    {
      border = border || scene.patchIds[w.vertex] != scene.patchIds[v];
    }
    // The step across the seam is the border vertex's own displacement: the other side
    // does not move.
    ASSERT_GT(taper[v], 0.0);
    const double tapered = moved(v);
    const double untapered = tapered / taper[v];
    (border ? seam[0] : interior[0]) += tapered * tapered;
    (border ? seam[1] : interior[1]) += untapered * untapered;
    ++(border ? seamCount : interiorCount);
  }
  const double withTaper = std::sqrt(seam[0] / seamCount) / std::sqrt(interior[0] / interiorCount);
  const double withoutTaper =
    std::sqrt(seam[1] / seamCount) / std::sqrt(interior[1] / interiorCount);
  std::cout << "seam RMS / interior RMS displacement: " << withTaper << " with the window, "
            << withoutTaper << " without\n";
  EXPECT_LT(withTaper, 0.75);
  EXPECT_GT(withoutTaper, 1.0); // why the window is there
  swmtest::recordFigure("seam_ratio_with_taper", withTaper);
  swmtest::recordFigure("seam_ratio_without_taper", withoutTaper);
}

TEST(Embedding, CapacityErrorsSayWhatFits)
{
  const Scene scene = torusScene(200);
  try
  {
    swm::embedWatermark(scene.mesh.points, scene.graph, scene.patches,
      swm::parseMessage("0xdeadbeefdeadbeef"), swm::ChipSequence("k"), layoutFor(64, 4, 1e-3));
    FAIL() << "256 chips cannot fit in patches of 200";
  }
  catch (const swm::Error& e)
  {
    const std::string text = e.what();
    EXPECT_NE(text.find("at most 49 bits fit at this chip rate"), std::string::npos) << text;
    EXPECT_NE(text.find("64 bits at chip rate 3 or less"), std::string::npos) << text;
  }
  EXPECT_THROW(swm::embedWatermark(scene.mesh.points, scene.graph, scene.patches,
                 swm::parseMessage("0xff"), swm::ChipSequence("k"), layoutFor(4, 1, 1e-3)),
    swm::Error);
  EXPECT_THROW(swm::embedWatermark(scene.mesh.points, scene.graph, {}, swm::parseMessage("0xff"),
                 swm::ChipSequence("k"), layoutFor(8, 1, 1e-3)),
    swm::Error);
}

TEST(Embedding, ATargetMRMSIsMetByScalingTheDisplacement)
{
  const Scene scene = torusScene(400);
  const swm::EmbeddingResult result = swm::embedWatermark(scene.mesh.points, scene.graph,
    scene.patches, swm::parseMessage("0xc3a5"), swm::ChipSequence("k"), layoutFor(16, 5, 1e-3));
  for (const double target : { 1e-4, 1.9e-4, 1e-3 })
  {
    const double scale = swm::scaleForTargetMRMS(scene.mesh, result.points, target);
    swm::SurfaceMesh moved = scene.mesh;
    moved.points = swm::scaledDisplacement(scene.mesh.points, result.points, scale);
    const double mrms = swm::surfaceDistance(scene.mesh, moved).relativeMRMS();
    EXPECT_NEAR(mrms / target, 1.0, 0.005) << target;
  }
  // Scaling the displacement is embedding at the scaled strength: the embedding is linear.
  const swm::EmbeddingResult twice = swm::embedWatermark(scene.mesh.points, scene.graph,
    scene.patches, swm::parseMessage("0xc3a5"), swm::ChipSequence("k"), layoutFor(16, 5, 2e-3));
  const std::vector<swm::Point3> scaled =
    swm::scaledDisplacement(scene.mesh.points, result.points, 2.0);
  for (size_t i = 0; i < scaled.size(); ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      ASSERT_NEAR(scaled[i][a], twice.points[i][a], 1e-12);
    }
  }
  EXPECT_THROW(swm::scaleForTargetMRMS(scene.mesh, scene.mesh.points, 1e-4), swm::Error);
  EXPECT_THROW(swm::scaleForTargetMRMS(scene.mesh, result.points, 0.0), swm::Error);
}

TEST(Embedding, TheAutomaticChipRateFillsAboutTheLowestTwentiethOfTheSmallestPatch)
{
  // 5% of 20,000 vertices is 1000 coefficients: 12 chips for 80 bits, capped at 10.
  EXPECT_EQ(swm::automaticChipRate(20000, 80), 10);
  EXPECT_EQ(swm::automaticChipRate(9383, 80), 5);
  // Small patches get the floor of 3, and never more than fit.
  EXPECT_EQ(swm::automaticChipRate(2775, 80), 3);
  EXPECT_EQ(swm::automaticChipRate(250, 80), 3);
  EXPECT_EQ(swm::automaticChipRate(200, 80), 2);
  EXPECT_EQ(swm::automaticChipRate(150, 80), 1);
  EXPECT_THROW(swm::automaticChipRate(150, 0), swm::Error);
}
