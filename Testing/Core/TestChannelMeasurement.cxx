// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/watermark/ChannelMeasurement.h"

#include "swm/patches/PatchLayout.h"
#include "swm/watermark/Embedding.h"
#include "swmTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

namespace
{

/// A bumpy torus watermarked with a 24-bit message, its checksum and the convolutional code, in
/// patches of 400 vertices, and its measured residual.
struct Measured
{
  swm::WatermarkLayout layout;
  swm::Bits message;
  swm::SpectralResidual residual;
};

const Measured& torus()
{
  static const Measured m = []
  {
    Measured s;
    const swm::SurfaceMesh mesh = swm::testing::irregularTorus(120, 40);
    const swm::MeshGraph graph = swm::MeshGraph::fromPolygons(mesh.points, mesh.polygons);
    swm::PatchOptions options;
    options.patchSize = 400;
    const swm::PatchLayout layout = swm::buildPatches(mesh.points, graph, options);
    const auto patches =
      swm::patchVertexLists(layout.patchIds(mesh.numberOfPoints()), layout.size());
    s.layout.messageLength = 24;
    s.layout.checksumBits = swm::ChecksumBits;
    s.layout.code = swm::ChannelCode::Convolutional;
    s.layout.chipRate = 4;
    s.layout.alpha = 2e-3 * swm::longestBoundingBoxEdge(mesh.points);
    s.message = swm::parseMessage("0x9a3c5f");
    const auto points = swm::embedWatermark(
      mesh.points, graph, patches, s.message, swm::ChipSequence("channel key"), s.layout)
                          .points;
    s.residual = swm::measureSpectralResidual(mesh.points, points, graph, patches, {}, s.layout);
    return s;
  }();
  return m;
}

} // namespace

TEST(ChannelMeasurement, AnUntouchedWatermarkHasTheWindowsGainAndLittleNoise)
{
  const Measured& s = torus();
  const swm::ChannelMeasurement m =
    swm::measureChannel(s.residual, swm::ChipSequence("channel key"), s.layout, s.message);
  const swm::Index patches = static_cast<swm::Index>(s.residual.coverage.size());
  EXPECT_EQ(m.uses, patches * s.layout.bandLength() * 3);
  std::cout << "untouched: gain " << m.gain << ", noise " << m.noise << ", capacity "
            << m.capacityBits << " bits over " << m.uses << " uses\n";
  // The synthesis window keeps most of each coefficient (less on patches as small as these
  // than on the library's); the rest leaks into the other coefficients, as noise.
  EXPECT_GT(m.gain, 0.5);
  EXPECT_LT(m.gain, 1.0);
  EXPECT_LT(m.noise, 0.5);
  EXPECT_NEAR(m.snr, m.gain * m.gain / (m.noise * m.noise), 1e-9 * m.snr);
  EXPECT_NEAR(m.ebN0, m.uses * m.snr / (2.0 * 24), 1e-9 * m.ebN0);
  EXPECT_NEAR(m.capacityBits, 0.5 * m.uses * std::log2(1.0 + m.snr), 1e-9 * m.capacityBits);
  EXPECT_GT(m.capacityBits, 24.0);
  ASSERT_EQ(m.partGain.size(), static_cast<size_t>(swm::ChannelBandParts));
  for (const double g : m.partGain)
  {
    EXPECT_NEAR(g, m.gain, 0.15);
  }
}

TEST(ChannelMeasurement, RecoversAKnownGainAndNoise)
{
  const Measured& s = torus();
  const swm::ChipSequence chips("channel key");
  const swm::ChannelMeasurement clean = swm::measureChannel(s.residual, chips, s.layout, s.message);
  // Half the watermark, plus white Gaussian noise of 0.7 alpha on every coefficient.
  std::mt19937 random(7);
  std::normal_distribution<double> gaussian(0.0, 0.7 * s.layout.alpha);
  swm::SpectralResidual attacked = s.residual;
  for (Eigen::MatrixXd& r : attacked.coefficients)
  {
    r *= 0.5;
    for (Eigen::Index i = 0; i < r.size(); ++i)
    {
      r.data()[i] += gaussian(random);
    }
  }
  const swm::ChannelMeasurement m = swm::measureChannel(attacked, chips, s.layout, s.message);
  const double expectedNoise = std::sqrt(0.25 * clean.noise * clean.noise + 0.49);
  EXPECT_NEAR(m.gain, 0.5 * clean.gain, 0.03);
  EXPECT_NEAR(m.noise, expectedNoise, 0.03);
  EXPECT_NEAR(m.snr, std::pow(0.5 * clean.gain / expectedNoise, 2), 0.1 * m.snr);
  for (size_t part = 0; part < m.partGain.size(); ++part)
  {
    EXPECT_NEAR(m.partGain[part], 0.5 * clean.partGain[part], 0.06) << part;
  }
  // Another message, or another key, sees no gain: what is measured is this watermark's.
  const swm::ChannelMeasurement other =
    swm::measureChannel(s.residual, chips, s.layout, swm::parseMessage("0x3b71d2"));
  EXPECT_LT(std::abs(other.gain), 0.3 * clean.gain);
  const swm::ChannelMeasurement wrongKey =
    swm::measureChannel(s.residual, swm::ChipSequence("another key"), s.layout, s.message);
  EXPECT_LT(std::abs(wrongKey.gain), 0.1);
  EXPECT_LT(wrongKey.capacityBits, 24.0);
}

TEST(ChannelMeasurement, AMessageOfTheWrongLengthOrNothingMeasuredIsAnError)
{
  const Measured& s = torus();
  const swm::ChipSequence chips("channel key");
  EXPECT_THROW(
    swm::measureChannel(s.residual, chips, s.layout, swm::parseMessage("0x9a3c")), swm::Error);
  swm::SpectralResidual empty = s.residual;
  for (double& coverage : empty.coverage)
  {
    coverage = 0.0;
  }
  EXPECT_THROW(swm::measureChannel(empty, chips, s.layout, s.message), swm::Error);
  EXPECT_EQ(swm::decibels(1.0), 0.0);
  EXPECT_NEAR(swm::decibels(std::log(2.0)), -1.59, 0.01);
}
