// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/watermark/Extraction.h"

#include "swm/attacks/Attacks.h"
#include "swm/patches/PatchLayout.h"
#include "swm/watermark/Embedding.h"
#include "swmTestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

using swm::Index;
using swm::MeshGraph;

namespace
{

struct Watermarked
{
  swm::SurfaceMesh mesh;
  MeshGraph graph;
  std::vector<std::vector<Index>> patches;
  swm::WatermarkLayout layout;
  swm::Bits message;
  std::vector<swm::Point3> points;
};

/// A bumpy torus carrying a 24-bit message in patches of 400 vertices.
const Watermarked& scene()
{
  static const Watermarked w = []
  {
    Watermarked s;
    s.mesh = swm::testing::irregularTorus(120, 40);
    s.graph = MeshGraph::fromPolygons(s.mesh.points, s.mesh.polygons);
    swm::PatchOptions options;
    options.patchSize = 400;
    const swm::PatchLayout layout = swm::buildPatches(s.mesh.points, s.graph, options);
    s.patches = swm::patchVertexLists(layout.patchIds(s.mesh.numberOfPoints()), layout.size());
    s.layout.messageLength = 24;
    s.layout.chipRate = 4;
    s.layout.alpha = 2e-3 * swm::longestBoundingBoxEdge(s.mesh.points);
    s.message = swm::parseMessage("0x9a3c5f");
    s.points = swm::embedWatermark(
      s.mesh.points, s.graph, s.patches, s.message, swm::ChipSequence("extraction key"), s.layout)
                 .points;
    return s;
  }();
  return w;
}

Index bitErrors(const swm::Bits& a, const swm::Bits& b)
{
  Index errors = 0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    errors += a[i] != b[i] ? 1 : 0;
  }
  return errors;
}

swm::ExtractionResult extract(
  const std::vector<swm::Point3>& suspect, const char* key, const std::vector<double>& sampled = {})
{
  const Watermarked& s = scene();
  return swm::extractWatermark(
    s.mesh.points, suspect, s.graph, s.patches, sampled, swm::ChipSequence(key), s.layout);
}

} // namespace

TEST(Extraction, RoundTripReadsEveryBitAndDetects)
{
  const swm::ExtractionResult r = extract(scene().points, "extraction key");
  EXPECT_EQ(bitErrors(r.bits, scene().message), 0);
  EXPECT_TRUE(r.detected);
  EXPECT_LT(r.log10FalseAlarmProbability, -100.0);
  // The window keeps about 0.7 of each chip on patches of 400 vertices, and the shape-response
  // fit absorbs about 12 of each patch's 96 coefficients per axis.
  double mean = 0.0;
  for (Index b = 0; b < 24; ++b)
  {
    mean += std::abs(r.correlation[b]) / 24.0;
    EXPECT_GT(std::abs(r.correlation[b]), 0.3);
    EXPECT_LE(std::abs(r.correlation[b]), 1.0);
    EXPECT_GT(r.confidence[b], 0.3);
    EXPECT_LE(r.confidence[b], 1.0);
  }
  EXPECT_GT(mean, 0.55);
  for (size_t p = 0; p < r.patchCorrelation.size(); ++p)
  {
    EXPECT_GT(r.patchCorrelation[p], 0.5);
    EXPECT_EQ(r.patchCoverage[p], 1.0);
  }
}

TEST(Extraction, TheChecksumVerifiesAnIntactMessageAndNotOneWithABitFlipped)
{
  const Watermarked& s = scene();
  swm::WatermarkLayout layout = s.layout;
  layout.checksumBits = swm::ChecksumBits;
  const swm::ChipSequence chips("checksum key");
  const auto points =
    swm::embedWatermark(s.mesh.points, s.graph, s.patches, s.message, chips, layout).points;
  swm::SpectralResidual residual =
    swm::measureSpectralResidual(s.mesh.points, points, s.graph, s.patches, {}, layout);
  const swm::ExtractionResult intact = swm::correlateWatermark(residual, chips, layout);
  ASSERT_EQ(intact.bits.size(), 24u + swm::ChecksumBits);
  EXPECT_EQ(intact.message, s.message);
  EXPECT_EQ(intact.bits, swm::withChecksum(s.message));
  EXPECT_TRUE(intact.detected);
  EXPECT_TRUE(intact.verified);
  // Negating every chip of one bit, in every patch and axis, flips that bit alone after
  // maximum-likelihood decoding (a list of 1): still detected, no longer verified. Once for a
  // message bit, once for a checksum bit. With the default list the checksum may pick the intact
  // payload back, but never verifies a wrong one.
  for (const Index flipped : { Index(5), Index(24 + 3) })
  {
    swm::SpectralResidual changed = residual;
    for (Eigen::MatrixXd& r : changed.coefficients)
    {
      for (Index k = 0; k < layout.bandLength(); ++k)
      {
        if (layout.channelBitOfChip(k) == flipped)
        {
          r.row(k) *= -1.0;
        }
      }
    }
    const swm::ExtractionResult r = swm::correlateWatermark(changed, chips, layout, 1e-6, 1);
    EXPECT_EQ(bitErrors(r.bits, intact.bits), 1);
    EXPECT_TRUE(r.detected);
    EXPECT_FALSE(r.verified) << "bit " << flipped;
    EXPECT_EQ(r.listRank, -1);
    const swm::ExtractionResult listed = swm::correlateWatermark(changed, chips, layout);
    EXPECT_TRUE(listed.detected);
    EXPECT_EQ(listed.verified, bitErrors(listed.bits, intact.bits) == 0) << "bit " << flipped;
  }
  // Another key is neither detected nor verified; a layout without a checksum never verifies.
  EXPECT_FALSE(
    swm::correlateWatermark(residual, swm::ChipSequence("another key"), layout).verified);
  const swm::ExtractionResult withoutChecksum = extract(s.points, "extraction key");
  EXPECT_TRUE(withoutChecksum.detected);
  EXPECT_FALSE(withoutChecksum.verified);
  EXPECT_EQ(withoutChecksum.listRank, -1);
}

TEST(Extraction, SurvivesNoiseSmoothingAndQuantisation)
{
  const Watermarked& s = scene();
  const auto check = [&](const std::vector<swm::Point3>& attacked, const char* what)
  {
    const swm::ExtractionResult r = extract(attacked, "extraction key");
    EXPECT_EQ(bitErrors(r.bits, s.message), 0) << what;
    EXPECT_TRUE(r.detected) << what;
  };
  check(swm::addNoise(s.points, 0.001, swm::NoiseDistribution::Uniform, 1), "0.1% noise");
  check(swm::addNoise(s.points, 0.003, swm::NoiseDistribution::Uniform, 2), "0.3% noise");
  check(swm::umbrellaSmoothing(s.points, s.graph, 0.03, 10), "10 smoothing steps");
  check(swm::umbrellaSmoothing(s.points, s.graph, 0.03, 30), "30 smoothing steps");
  check(swm::quantize(s.points, 10), "10-bit quantisation");
}

TEST(Extraction, NullCasesAreNotDetected)
{
  const Watermarked& s = scene();
  EXPECT_FALSE(extract(s.points, "another key").detected);
  const swm::ExtractionResult original = extract(s.mesh.points, "extraction key");
  EXPECT_FALSE(original.detected);
  EXPECT_EQ(original.statistic, 0.0);
  EXPECT_EQ(original.falseAlarmProbability, 1.0);
  const auto noisy = swm::addNoise(s.mesh.points, 0.003, swm::NoiseDistribution::Gaussian, 5);
  EXPECT_FALSE(extract(noisy, "extraction key").detected);
}

TEST(Extraction, FalseAlarmsAgreeWithTheStatedProbability)
{
  // 200 wrong keys on the watermarked mesh: the statistic has mean m exactly under the null
  // hypothesis, and the stated probability bounds the rate of small p-values.
  const Watermarked& s = scene();
  const swm::SpectralResidual residual = swm::measureSpectralResidual(
    s.mesh.points, s.points, s.graph, s.patches, {}, s.layout, swm::ExtractionOptions());
  const int keys = 200;
  double meanStatistic = 0.0;
  int detections = 0;
  int belowOnePercent = 0;
  int belowTenPercent = 0;
  for (int k = 0; k < keys; ++k)
  {
    const swm::ExtractionResult r = swm::correlateWatermark(
      residual, swm::ChipSequence("wrong key " + std::to_string(k)), s.layout);
    meanStatistic += r.statistic / keys;
    detections += r.detected ? 1 : 0;
    belowOnePercent += r.falseAlarmProbability <= 0.01 ? 1 : 0;
    belowTenPercent += r.falseAlarmProbability <= 0.1 ? 1 : 0;
  }
  EXPECT_EQ(detections, 0);
  // Var(T) <= 2m, so the mean of 200 lies within 4 standard errors of m = 24.
  EXPECT_NEAR(meanStatistic, 24.0, 4.0 * std::sqrt(2.0 * 24.0 / keys));
  // The bound holds: at most 1% and 10% of the keys (plus binomial slack) fall below.
  EXPECT_LE(belowOnePercent, 2 + 3);
  EXPECT_LE(belowTenPercent, 20 + 13);
  const swm::ExtractionResult right =
    swm::correlateWatermark(residual, swm::ChipSequence("extraction key"), s.layout);
  EXPECT_TRUE(right.detected);
}

TEST(Extraction, CoverageWeightsPatchesAndUncoveredPatchesCountForNothing)
{
  const Watermarked& s = scene();
  std::vector<double> sampled(s.mesh.numberOfPoints(), 1.0);
  // Patch 0 entirely missing, patch 1 half sampled.
  std::vector<swm::Point3> suspect = s.points;
  for (const Index v : s.patches[0])
  {
    sampled[v] = 0.0;
    suspect[v] = s.mesh.points[v];
  }
  for (size_t i = 0; i < s.patches[1].size(); i += 2)
  {
    sampled[s.patches[1][i]] = 0.0;
  }
  const swm::ExtractionResult r = extract(suspect, "extraction key", sampled);
  EXPECT_EQ(r.patchCoverage[0], 0.0);
  EXPECT_EQ(r.patchCorrelation[0], 0.0);
  EXPECT_NEAR(r.patchCoverage[1], 0.5, 0.01);
  EXPECT_EQ(bitErrors(r.bits, s.message), 0);
  EXPECT_TRUE(r.detected);
  // No patch sampled at all: nothing to detect.
  const swm::ExtractionResult none =
    extract(s.points, "extraction key", std::vector<double>(s.mesh.numberOfPoints(), 0.0));
  EXPECT_FALSE(none.detected);
  EXPECT_EQ(none.statistic, 0.0);
}

TEST(Extraction, ChiSquareBound)
{
  EXPECT_EQ(swm::log10ChiSquareTailBound(10.0, 32), 0.0);
  EXPECT_EQ(swm::log10ChiSquareTailBound(32.0, 32), 0.0);
  // m = 2: the bound is (t/2) e^{-(t-2)/2}; the exact tail is e^{-t/2}.
  const double t = 30.0;
  EXPECT_NEAR(
    swm::log10ChiSquareTailBound(t, 2), std::log10(t / 2.0 * std::exp(-(t - 2.0) / 2.0)), 1e-12);
  EXPECT_GE(swm::log10ChiSquareTailBound(t, 2), std::log10(std::exp(-t / 2.0)));
}

TEST(Extraction, ThePapersMethodRoundTripsWithItsOwnChipsAndDetector)
{
  // Method::Ohbuchi2002: contiguous chips (eq. 4), one sequence for the three axes (eq. 5),
  // plain synthesis (eq. 7) and the band from the constant coefficient 0.
  const Watermarked& s = scene();
  swm::WatermarkLayout paper = s.layout;
  paper.departures = swm::Departures::of(swm::Method::Ohbuchi2002);
  paper.bandStart = 0;
  EXPECT_EQ(paper.channelBitOfChip(3), 0);
  EXPECT_EQ(paper.channelBitOfChip(4), 1);
  EXPECT_EQ(paper.chipAxis(2), 0);
  const swm::ChipSequence chips("paper key");
  const std::vector<swm::Point3> marked =
    swm::embedWatermark(s.mesh.points, s.graph, s.patches, s.message, chips, paper).points;
  // The eigenvectors are orthonormal and nothing is windowed, so every band coefficient of
  // every axis changes by exactly alpha * bit * chip, the same chip on the three axes.
  const swm::SpectralResidual residual = swm::measureSpectralResidual(
    s.mesh.points, marked, s.graph, s.patches, {}, paper, swm::ExtractionOptions());
  for (Index p = 0; p < static_cast<Index>(s.patches.size()); ++p)
  {
    const std::vector<std::int8_t> sequence = chips.chips(p, 0, paper.bandLength());
    for (Index k = 0; k < paper.bandLength(); ++k)
    {
      const double bit = s.message[k / paper.chipRate] ? 1.0 : -1.0;
      for (int axis = 0; axis < 3; ++axis)
      {
        ASSERT_NEAR(
          residual.coefficients[p](k, axis), paper.alpha * bit * sequence[k], 1e-9 * paper.alpha)
          << "patch " << p << " chip " << k << " axis " << axis;
      }
    }
  }
  const swm::ExtractionResult r = swm::correlateWatermark(residual, chips, paper);
  EXPECT_EQ(bitErrors(r.bits, s.message), 0);
  EXPECT_TRUE(r.detected);
  for (Index b = 0; b < paper.messageLength; ++b)
  {
    EXPECT_NEAR(r.correlation[b], s.message[b] ? 1.0 : -1.0, 1e-9);
    EXPECT_NEAR(r.confidence[b], 1.0, 1e-9);
  }
  // The axes share each chip, so the null variance is that of their sum: another key's
  // statistic stays near its mean, the number of bits.
  double meanStatistic = 0.0;
  for (int k = 0; k < 50; ++k)
  {
    const swm::ExtractionResult other =
      swm::correlateWatermark(residual, swm::ChipSequence("other key " + std::to_string(k)), paper);
    EXPECT_FALSE(other.detected) << k;
    meanStatistic += other.statistic / 50.0;
  }
  EXPECT_NEAR(meanStatistic, 24.0, 6.0);
  // Under the default method, coefficient 0 is refused.
  swm::WatermarkLayout ours = s.layout;
  ours.bandStart = 0;
  EXPECT_THROW(swm::checkCapacity(ours, s.patches), swm::Error);
  EXPECT_NO_THROW(swm::checkCapacity(paper, s.patches));
}

TEST(Method, NamesRoundTripAndUnknownOnesAreErrors)
{
  EXPECT_EQ(swm::methodName(swm::Method::Ohbuchi2002), "ohbuchi2002");
  EXPECT_EQ(swm::parseMethod("Ohbuchi2002"), swm::Method::Ohbuchi2002);
  EXPECT_EQ(swm::parseMethod("spectralwatermark"), swm::Method::SpectralWatermark);
  EXPECT_THROW(swm::parseMethod("ohbuchi"), swm::Error);
}

namespace
{

/// The scene's mesh watermarked with a 16-bit checksum under `code`, and its residual.
struct Coded
{
  swm::WatermarkLayout layout;
  swm::SpectralResidual residual;
};

Coded codedScene(swm::ChannelCode code, const swm::ChipSequence& chips)
{
  const Watermarked& s = scene();
  Coded c;
  c.layout = s.layout;
  c.layout.checksumBits = swm::ChecksumBits;
  c.layout.code = code;
  const auto points =
    swm::embedWatermark(s.mesh.points, s.graph, s.patches, s.message, chips, c.layout).points;
  c.residual =
    swm::measureSpectralResidual(s.mesh.points, points, s.graph, s.patches, {}, c.layout);
  return c;
}

} // namespace

TEST(Extraction, TheConvolutionalCodeRoundTripsAndCorrectsWhatRepetitionLoses)
{
  const Watermarked& s = scene();
  const swm::ChipSequence chips("code key");
  const Coded coded = codedScene(swm::ChannelCode::Convolutional, chips);
  const Coded repeated = codedScene(swm::ChannelCode::Repetition, chips);
  ASSERT_EQ(coded.layout.channelLength(), 2 * (24 + 16 + 6));
  const swm::ExtractionResult intact = swm::correlateWatermark(coded.residual, chips, coded.layout);
  EXPECT_EQ(intact.message, s.message);
  EXPECT_TRUE(intact.detected);
  EXPECT_TRUE(intact.verified);
  EXPECT_LT(intact.log10FalseAlarmProbability, -100.0);
  for (Index b = 0; b < coded.layout.payloadLength(); ++b)
  {
    // Intact, a coded bit reads like a repeated one: its sign is its value.
    EXPECT_EQ(intact.correlation[b] > 0.0, static_cast<bool>(intact.bits[b])) << "bit " << b;
    EXPECT_GT(std::abs(intact.correlation[b]), 0.3) << "bit " << b;
    EXPECT_GT(intact.confidence[b], 0.3) << "bit " << b;
  }
  EXPECT_FALSE(
    swm::correlateWatermark(coded.residual, swm::ChipSequence("another key"), coded.layout)
      .detected);

  // Negating every chip of four channel bits, spread over the codeword, loses four payload bits
  // under repetition and none under the code.
  const auto negated = [](const Coded& c, std::initializer_list<Index> bits)
  {
    swm::SpectralResidual changed = c.residual;
    for (Eigen::MatrixXd& r : changed.coefficients)
    {
      for (Index k = 0; k < c.layout.bandLength(); ++k)
      {
        if (std::find(bits.begin(), bits.end(), c.layout.channelBitOfChip(k)) != bits.end())
        {
          r.row(k) *= -1.0;
        }
      }
    }
    return changed;
  };
  const swm::ExtractionResult codedFlipped =
    swm::correlateWatermark(negated(coded, { 3, 30, 55, 80 }), chips, coded.layout);
  EXPECT_EQ(codedFlipped.message, s.message);
  EXPECT_TRUE(codedFlipped.verified);
  const swm::ExtractionResult repeatedFlipped =
    swm::correlateWatermark(negated(repeated, { 3, 12, 20, 33 }), chips, repeated.layout);
  EXPECT_EQ(bitErrors(repeatedFlipped.bits, swm::withChecksum(s.message)), 4);
  EXPECT_FALSE(repeatedFlipped.verified);

  // White noise on the band's coefficients, the same draws for both codes, at the same number
  // of coefficients, each code read by its most likely payload (a list of 1). Where repetition
  // loses about 1% of its bits, the code loses none. (At 3.5 alpha, where repetition loses 2.3%,
  // they lose as many; below that the code loses more: a rate-1/2 code gains only above its
  // threshold, about 2 dB of energy per bit over noise.) With the default list, the checksum
  // picking, neither loses more.
  std::mt19937 random(7);
  std::normal_distribution<double> normal(0.0, 3.0 * s.layout.alpha);
  Index repetitionErrors = 0;
  Index codeErrors = 0;
  Index repetitionListErrors = 0;
  Index codeListErrors = 0;
  for (int draw = 0; draw < 20; ++draw)
  {
    swm::SpectralResidual noisyCoded = coded.residual;
    swm::SpectralResidual noisyRepeated = repeated.residual;
    for (size_t p = 0; p < noisyCoded.coefficients.size(); ++p)
    {
      for (Index i = 0; i < noisyCoded.coefficients[p].size(); ++i)
      {
        const double noise = normal(random);
        noisyCoded.coefficients[p](i) += noise;
        noisyRepeated.coefficients[p](i) += noise;
      }
    }
    repetitionErrors += bitErrors(
      swm::correlateWatermark(noisyRepeated, chips, repeated.layout, 1e-6, 1).message, s.message);
    codeErrors += bitErrors(
      swm::correlateWatermark(noisyCoded, chips, coded.layout, 1e-6, 1).message, s.message);
    repetitionListErrors +=
      bitErrors(swm::correlateWatermark(noisyRepeated, chips, repeated.layout).message, s.message);
    codeListErrors +=
      bitErrors(swm::correlateWatermark(noisyCoded, chips, coded.layout).message, s.message);
  }
  std::cout << "white noise, 20 draws of 24 bits: repetition " << repetitionErrors
            << " bit errors, convolutional " << codeErrors << "; with the list "
            << repetitionListErrors << " and " << codeListErrors << "\n";
  EXPECT_GE(repetitionErrors, 3);
  EXPECT_LE(4 * codeErrors, repetitionErrors);
  EXPECT_LE(repetitionListErrors, repetitionErrors);
  EXPECT_LE(codeListErrors, codeErrors);
}
