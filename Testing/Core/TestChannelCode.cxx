// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/watermark/ChannelCode.h"
#include "swm/watermark/Message.h"
#include "swm/watermark/WatermarkLayout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace
{

swm::Bits randomPayload(swm::Index length, unsigned seed)
{
  std::mt19937 random(seed);
  swm::Bits bits(static_cast<size_t>(length));
  for (auto&& bit : bits)
  {
    bit = (random() & 1U) != 0;
  }
  return bits;
}

std::vector<double> softValues(const swm::Bits& channel)
{
  std::vector<double> soft;
  for (const bool bit : channel)
  {
    soft.push_back(bit ? 1.0 : -1.0);
  }
  return soft;
}

/// The channel bits in which the codewords of `payload` and of `payload` with bit `at` flipped
/// differ: the code is linear, so they are the ones of the impulse at `at`.
std::vector<size_t> differingBits(const swm::Bits& payload, swm::Index at)
{
  swm::Bits other = payload;
  other[at] = !other[at];
  const swm::Bits a = swm::encodeChannel(swm::ChannelCode::Convolutional, payload);
  const swm::Bits b = swm::encodeChannel(swm::ChannelCode::Convolutional, other);
  std::vector<size_t> differing;
  for (size_t j = 0; j < a.size(); ++j)
  {
    if (a[j] != b[j])
    {
      differing.push_back(j);
    }
  }
  return differing;
}

/// Decodes the codeword of `payload` with the first `flipped` of the bits that tell it from its
/// nearest other codeword flipped and the next `erased` erased; whether the payload comes back.
bool decodesThrough(const swm::Bits& payload, swm::Index at, size_t flipped, size_t erased)
{
  std::vector<double> soft =
    softValues(swm::encodeChannel(swm::ChannelCode::Convolutional, payload));
  const std::vector<size_t> differing = differingBits(payload, at);
  for (size_t i = 0; i < flipped + erased; ++i)
  {
    soft[differing[i]] = i < flipped ? -soft[differing[i]] : 0.0;
  }
  return swm::decodeChannel(swm::ChannelCode::Convolutional, soft,
           static_cast<swm::Index>(payload.size())) == payload;
}

/// A 64-bit message and its checksum under the convolutional code at chip rate 3.
swm::WatermarkLayout codedLayout()
{
  swm::WatermarkLayout layout;
  layout.messageLength = 64;
  layout.checksumBits = swm::ChecksumBits;
  layout.chipRate = 3;
  layout.code = swm::ChannelCode::Convolutional;
  return layout;
}

} // namespace

TEST(ChannelCode, NamesRoundTrip)
{
  for (const swm::ChannelCode code :
    { swm::ChannelCode::Repetition, swm::ChannelCode::Convolutional })
  {
    EXPECT_EQ(swm::parseChannelCode(swm::channelCodeName(code)), code);
  }
  EXPECT_EQ(swm::parseChannelCode("Convolutional"), swm::ChannelCode::Convolutional);
  EXPECT_THROW(swm::parseChannelCode("turbo"), swm::Error);
}

TEST(ChannelCode, RepetitionIsThePayloadReadBySign)
{
  const swm::Bits payload = randomPayload(80, 1);
  EXPECT_EQ(swm::encodeChannel(swm::ChannelCode::Repetition, payload), payload);
  std::vector<double> soft = softValues(payload);
  soft[3] = -soft[3];
  swm::Bits wrong = payload;
  wrong[3] = !wrong[3];
  // One flipped channel bit is one wrong payload bit: repetition corrects nothing by itself.
  EXPECT_EQ(swm::decodeChannel(swm::ChannelCode::Repetition, soft, 80), wrong);
}

TEST(ChannelCode, TheConvolutionalCodeHasFreeDistanceTen)
{
  const swm::Bits payload = randomPayload(80, 2);
  const swm::Bits channel = swm::encodeChannel(swm::ChannelCode::Convolutional, payload);
  ASSERT_EQ(static_cast<swm::Index>(channel.size()),
    swm::channelLength(swm::ChannelCode::Convolutional, 80));
  EXPECT_EQ(channel.size(), 2u * (80 + swm::ConvolutionalTailBits));
  EXPECT_EQ(swm::decodeChannel(swm::ChannelCode::Convolutional, softValues(channel), 80), payload);
  // One payload bit changes ConvolutionalFreeDistance channel bits, wherever it is (the last
  // ones included: the tail ends every codeword in the same state).
  for (const swm::Index at : { 0, 1, 40, 78, 79 })
  {
    EXPECT_EQ(
      static_cast<swm::Index>(differingBits(payload, at).size()), swm::ConvolutionalFreeDistance)
      << "bit " << at;
  }
}

TEST(ChannelCode, SoftViterbiCorrectsFlipsAndErasuresUpToTheFreeDistanceAndFailsPastIt)
{
  // t flipped and e erased channel bits are corrected when 2 t + e < 10, the free distance.
  // At 2 t + e = 10 the sent codeword and its nearest neighbour are equally likely, and one
  // past that the neighbour is the nearer: the decoder must take it.
  const swm::Bits payload = randomPayload(80, 3);
  for (const swm::Index at : { 0, 37, 79 })
  {
    for (const auto& [flipped, erased] :
      std::vector<std::pair<size_t, size_t>>{ { 4, 0 }, { 4, 1 }, { 3, 3 }, { 2, 5 }, { 0, 9 } })
    {
      EXPECT_TRUE(decodesThrough(payload, at, flipped, erased))
        << flipped << " flipped and " << erased << " erased at bit " << at;
    }
    for (const auto& [flipped, erased] :
      std::vector<std::pair<size_t, size_t>>{ { 6, 0 }, { 5, 1 }, { 3, 5 }, { 1, 9 } })
    {
      EXPECT_FALSE(decodesThrough(payload, at, flipped, erased))
        << flipped << " flipped and " << erased << " erased at bit " << at;
    }
  }
  // Repetition, at the same number of channel bits, loses a bit to a single flip (above); the
  // code corrects four flips spread anywhere in a codeword.
  std::vector<double> soft =
    softValues(swm::encodeChannel(swm::ChannelCode::Convolutional, payload));
  for (const size_t j : { 5, 50, 95, 140 })
  {
    soft[j] = -soft[j];
  }
  EXPECT_EQ(swm::decodeChannel(swm::ChannelCode::Convolutional, soft, 80), payload);
}

TEST(ChannelCode, SoftValuesWeighTheDecision)
{
  // Five flipped against five intact bits is a tie in hard decisions; their confidence decides.
  const swm::Bits payload = randomPayload(80, 4);
  const std::vector<size_t> differing = differingBits(payload, 20);
  std::vector<double> soft =
    softValues(swm::encodeChannel(swm::ChannelCode::Convolutional, payload));
  for (size_t i = 0; i < 5; ++i)
  {
    soft[differing[i]] = -0.3 * soft[differing[i]];
  }
  EXPECT_EQ(swm::decodeChannel(swm::ChannelCode::Convolutional, soft, 80), payload);
  for (size_t i = 5; i < 10; ++i)
  {
    soft[differing[i]] *= 0.1;
  }
  EXPECT_NE(swm::decodeChannel(swm::ChannelCode::Convolutional, soft, 80), payload);
}

namespace
{

/// The log-likelihood, up to a constant, of `payload` given the soft values: the correlation of
/// its codeword's +-1 values with them.
double metricOf(swm::ChannelCode code, const swm::Bits& payload, const std::vector<double>& soft)
{
  const swm::Bits channel = swm::encodeChannel(code, payload);
  double metric = 0.0;
  for (size_t j = 0; j < channel.size(); ++j)
  {
    metric += channel[j] ? soft[j] : -soft[j];
  }
  return metric;
}

} // namespace

TEST(ChannelCode, TheListIsTheMostLikelyPayloadsInOrder)
{
  // Against every payload of 8 and of 4 bits, ranked by brute force.
  std::mt19937 random(11);
  std::normal_distribution<double> noise(0.0, 1.2);
  for (const swm::ChannelCode code :
    { swm::ChannelCode::Convolutional, swm::ChannelCode::Repetition })
  {
    for (const swm::Index bits : { 8, 4 })
    {
      std::vector<double> soft =
        softValues(swm::encodeChannel(code, randomPayload(bits, static_cast<unsigned>(bits))));
      for (double& value : soft)
      {
        value += noise(random);
      }
      std::vector<std::pair<double, swm::Bits>> ranked;
      for (unsigned value = 0; value < (1U << bits); ++value)
      {
        swm::Bits payload(static_cast<size_t>(bits));
        for (swm::Index i = 0; i < bits; ++i)
        {
          payload[i] = ((value >> i) & 1U) != 0;
        }
        ranked.emplace_back(metricOf(code, payload, soft), payload);
      }
      std::sort(ranked.begin(), ranked.end(),
        [](const auto& a, const auto& b) { return a.first > b.first; });
      const std::vector<swm::Bits> list = swm::decodeChannelList(code, soft, bits, 16);
      // 16 of 256 payloads, or all 16 of 16.
      ASSERT_EQ(list.size(), 16u) << swm::channelCodeName(code) << ", " << bits << " bits";
      for (size_t r = 0; r < list.size(); ++r)
      {
        EXPECT_EQ(list[r], ranked[r].second)
          << swm::channelCodeName(code) << ", " << bits << " bits, rank " << r;
      }
      EXPECT_EQ(list.front(), swm::decodeChannel(code, soft, bits));
      // A list longer than the payloads there are holds each once.
      if (bits == 4)
      {
        EXPECT_EQ(swm::decodeChannelList(code, soft, bits, swm::MaximumListSize).size(), 16u);
      }
    }
  }
  EXPECT_THROW(
    swm::decodeChannelList(swm::ChannelCode::Convolutional, std::vector<double>(28), 8, 0),
    swm::Error);
  EXPECT_THROW(swm::decodeChannelList(
                 swm::ChannelCode::Repetition, std::vector<double>(8), 8, swm::MaximumListSize + 1),
    swm::Error);
}

TEST(ChannelCode, TheChecksumPicksTheSentPayloadFromTheListUntilTheListIsTooShort)
{
  // At each error event, the 10 channel bits that tell the sent payload from the one with
  // payload bit `at` flipped lean weakly (0.05 of a clean bit) towards the latter, so the most
  // likely payload is wrong at every event, by the same small margin. The sent payload then
  // ranks behind every payload that corrects only some of the events: 2^events - 1 of them.
  // 3 events fit a list of 16; 5 do not, but fit the longest list.
  const swm::Bits payload = swm::withChecksum(randomPayload(64, 12));
  const swm::Index length = static_cast<swm::Index>(payload.size());
  const std::vector<swm::Index> events = { 5, 20, 35, 50, 65 };
  for (const size_t eventCount : { size_t(3), size_t(5) })
  {
    std::vector<double> soft =
      softValues(swm::encodeChannel(swm::ChannelCode::Convolutional, payload));
    for (size_t e = 0; e < eventCount; ++e)
    {
      for (const size_t j : differingBits(payload, events[e]))
      {
        soft[j] *= -0.05;
      }
    }
    const swm::Bits best = swm::decodeChannel(swm::ChannelCode::Convolutional, soft, length);
    EXPECT_NE(best, payload);
    EXPECT_FALSE(swm::checksumMatches(best));
    const std::vector<swm::Bits> list =
      swm::decodeChannelList(swm::ChannelCode::Convolutional, soft, length, 16);
    const auto sent = std::find(list.begin(), list.end(), payload);
    const auto picked = std::find_if(list.begin(), list.end(), swm::checksumMatches);
    if (eventCount == 3)
    {
      ASSERT_NE(sent, list.end());
      EXPECT_EQ(sent - list.begin(), 7);
      EXPECT_EQ(picked, sent);
    }
    else
    {
      EXPECT_EQ(sent, list.end());
      EXPECT_EQ(picked, list.end());
      const std::vector<swm::Bits> longer =
        swm::decodeChannelList(swm::ChannelCode::Convolutional, soft, length, swm::MaximumListSize);
      const auto found = std::find(longer.begin(), longer.end(), payload);
      ASSERT_NE(found, longer.end());
      EXPECT_EQ(found - longer.begin(), 31);
    }
  }
}

TEST(ChannelCode, TheChecksumAndTheListReadPayloadsTheMostLikelyOneLoses)
{
  // 300 messages with their checksums at 2 dB of energy per payload bit over the noise density,
  // chip rate 3, as swm-bench-code simulates them: the list of 16 reads at least half of those
  // that the most likely payload loses, and never passes a wrong payload off as verified.
  const swm::WatermarkLayout layout = codedLayout();
  const double sigma = std::sqrt(3.0 / (2.0 * std::pow(10.0, 0.2)));
  std::mt19937_64 random(13);
  std::normal_distribution<double> noise(0.0, sigma);
  int mostLikelyWrong = 0;
  int listWrong = 0;
  int wrongVerified = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const swm::Bits payload =
      swm::withChecksum(randomPayload(64, 100U + static_cast<unsigned>(trial)));
    const swm::Bits channel = swm::encodeChannel(layout.code, payload);
    std::vector<double> soft(channel.size(), 0.0);
    for (swm::Index k = 0; k < layout.bandLength(); ++k)
    {
      const swm::Index b = layout.channelBitOfChip(k);
      soft[b] += (channel[b] ? 1.0 : -1.0) + noise(random);
    }
    const std::vector<swm::Bits> list = swm::decodeChannelList(layout.code, soft, 80, 16);
    mostLikelyWrong += list.front() != payload ? 1 : 0;
    const auto picked = std::find_if(list.begin(), list.end(), swm::checksumMatches);
    listWrong += picked == list.end() || *picked != payload ? 1 : 0;
    wrongVerified += picked != list.end() && *picked != payload ? 1 : 0;
  }
  std::cout << "of 300 payloads at 2 dB: " << mostLikelyWrong << " most likely wrong, " << listWrong
            << " wrong with the list, " << wrongVerified << " wrong and verified\n";
  EXPECT_GE(mostLikelyWrong, 10);
  EXPECT_LE(2 * listWrong, mostLikelyWrong);
  EXPECT_EQ(wrongVerified, 0);
}

TEST(ChannelCode, WrongLengthsAreErrors)
{
  EXPECT_THROW(
    swm::decodeChannel(swm::ChannelCode::Convolutional, std::vector<double>(80), 80), swm::Error);
  EXPECT_THROW(
    swm::decodeChannel(swm::ChannelCode::Repetition, std::vector<double>(79), 80), swm::Error);
  EXPECT_THROW(swm::decodeChannel(swm::ChannelCode::Repetition, {}, 0), swm::Error);
}

TEST(ChannelCode, TheLayoutInterleavesChannelBitsOverTheBand)
{
  swm::WatermarkLayout layout = codedLayout();
  const swm::Index length = layout.channelLength();
  ASSERT_EQ(length, 172);
  // Every channel bit gets its chips: 240 chips over 172 bits, one or two each.
  std::vector<swm::Index> chips(static_cast<size_t>(length), 0);
  std::set<swm::Index> firstRound;
  for (swm::Index k = 0; k < layout.bandLength(); ++k)
  {
    ++chips[layout.channelBitOfChip(k)];
    if (k < length)
    {
      firstRound.insert(layout.channelBitOfChip(k));
    }
  }
  EXPECT_EQ(static_cast<swm::Index>(firstRound.size()), length);
  swm::Index total = 0;
  for (swm::Index b = 0; b < length; ++b)
  {
    EXPECT_EQ(chips[b], layout.chipsOfChannelBit(b)) << "channel bit " << b;
    EXPECT_GE(chips[b], 1);
    EXPECT_LE(chips[b], 2);
    total += chips[b];
  }
  EXPECT_EQ(total, layout.bandLength());
  // Neighbours in the code lie far apart in the band.
  std::vector<swm::Index> position(static_cast<size_t>(length));
  for (swm::Index k = 0; k < length; ++k)
  {
    position[layout.channelBitOfChip(k)] = k;
  }
  for (swm::Index b = 0; b + 1 < length; ++b)
  {
    const swm::Index gap = std::abs(position[b + 1] - position[b]);
    EXPECT_GE(std::min(gap, length - gap), length / 4) << "channel bits " << b << " and " << b + 1;
  }
  // Repetition keeps its order: chip k carries payload bit k mod 80.
  layout.code = swm::ChannelCode::Repetition;
  EXPECT_EQ(layout.channelBitOfChip(83), 3);
  EXPECT_EQ(layout.chipsOfChannelBit(5), 3);
}

TEST(ChannelCode, TheLayoutRefusesABandTooShortForTheCode)
{
  swm::WatermarkLayout layout;
  layout.messageLength = 64;
  layout.checksumBits = swm::ChecksumBits;
  layout.chipRate = 2;
  layout.code = swm::ChannelCode::Convolutional;
  const std::vector<std::vector<swm::Index>> patches(1, std::vector<swm::Index>(2000));
  try
  {
    swm::checkCapacity(layout, patches);
    FAIL() << "a chip rate of 2 gives 160 chips for 172 channel bits";
  }
  catch (const swm::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("needs chip rate 3 or more"), std::string::npos)
      << e.what();
  }
  layout.chipRate = 3;
  EXPECT_NO_THROW(swm::checkCapacity(layout, patches));
  layout.departures = swm::Departures::of(swm::Method::Ohbuchi2002);
  layout.bandStart = 0;
  layout.checksumBits = 0;
  EXPECT_THROW(swm::checkCapacity(layout, patches), swm::Error);
}
