// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// swm-bench-code: repetition against the convolutional code at the same number of chips, on a
// simulated channel where every chip carries +-1 and Gaussian noise, as a watermark's band does
// when its noise is alike over the band.
//
//   swm-bench-code [--bits 64] [--chip-rate 3] [--trials 2000] [--list-size 16] [--seed 1]
//                  [--json]
//
// With --json, each point is one JSON object on its own line.
//
// The payload is a random message and its 16-bit checksum, laid out as
// vtkSpectralWatermarkEmbed lays it (swm::WatermarkLayout), and each channel bit's soft value is
// the sum of its chips, as extraction's is. For each Eb/N0 (energy per payload bit over the noise
// density, from the chips' amplitude and noise) it prints, under each code and with the same
// noise for all, the share of payload bits and of payloads decoded wrong, and of payloads
// decoded wrong whose checksum matched (a wrong message extraction would call verified). Each
// code is read by its most likely payload alone, and as extraction reads it: the first of the
// decoder's --list-size most likely payloads whose checksum matches.

#include "swm/watermark/ChannelCode.h"
#include "swm/watermark/Extraction.h"
#include "swm/watermark/Message.h"
#include "swm/watermark/WatermarkLayout.h"

// No VTK here, so the system's JSON library (see swmJson.h).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{

struct Rates
{
  double bitErrorRate = 0.0;
  double payloadErrorRate = 0.0;
  /// Payloads read wrong whose checksum matched: a wrong message reported as verified.
  double wrongVerifiedRate = 0.0;
};

/// Decodes `trials` random messages with their checksums under `layout` at chip noise `sigma`,
/// as extraction does: the first of the decoder's `listSize` payloads whose checksum matches,
/// and the most likely one when none does.
Rates simulate(
  const swm::WatermarkLayout& layout, double sigma, int trials, unsigned seed, swm::Index listSize)
{
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  const swm::Index m = layout.payloadLength();
  long long wrongBits = 0;
  long long wrongPayloads = 0;
  long long wrongVerified = 0;
  for (int trial = 0; trial < trials; ++trial)
  {
    swm::Bits message(static_cast<size_t>(layout.messageLength));
    for (auto&& bit : message)
    {
      bit = (random() & 1U) != 0;
    }
    const swm::Bits payload = layout.checksumBits > 0 ? swm::withChecksum(message) : message;
    const swm::Bits channel = swm::encodeChannel(layout.code, payload);
    std::vector<double> soft(channel.size(), 0.0);
    for (swm::Index k = 0; k < layout.bandLength(); ++k)
    {
      const swm::Index b = layout.channelBitOfChip(k);
      soft[b] += (channel[b] ? 1.0 : -1.0) + noise(random);
    }
    const std::vector<swm::Bits> list = swm::decodeChannelList(layout.code, soft, m, listSize);
    const swm::Index matching = swm::firstMatchingChecksum(list);
    const swm::Bits& decoded = list[static_cast<size_t>(std::max<swm::Index>(matching, 0))];
    long long errors = 0;
    for (swm::Index i = 0; i < m; ++i)
    {
      errors += decoded[i] != payload[i] ? 1 : 0;
    }
    wrongBits += errors;
    wrongPayloads += errors > 0 ? 1 : 0;
    wrongVerified += errors > 0 && matching >= 0 ? 1 : 0;
  }
  const auto share = [trials](long long count)
  { return static_cast<double>(count) / static_cast<double>(trials); };
  return { static_cast<double>(wrongBits) / static_cast<double>(trials * m), share(wrongPayloads),
    share(wrongVerified) };
}

} // namespace

int main(int argc, char** argv)
{
  CLI::App app("Repetition against the convolutional code, at the same chips, on a simulated "
               "Gaussian channel");
  int bits = 64;
  int chipRate = 3;
  int trials = 2000;
  unsigned seed = 1;
  bool json = false;
  swm::Index listSize = swm::DefaultListSize;
  app.add_option("--bits", bits, "Message bits (a 16-bit checksum follows)")
    ->capture_default_str()
    ->check(CLI::Range(1, 4096));
  app.add_option("--chip-rate", chipRate, "Chips per payload bit")
    ->capture_default_str()
    ->check(CLI::Range(3, 1000));
  app.add_option("--trials", trials, "Payloads per point")
    ->capture_default_str()
    ->check(CLI::Range(1, 10000000));
  app.add_option("--list-size", listSize, "Payloads the decoder lists for the checksum")
    ->capture_default_str()
    ->check(CLI::Range(static_cast<swm::Index>(1), swm::MaximumListSize));
  app.add_option("--seed", seed, "Seed of the noise")->capture_default_str();
  app.add_flag("--json", json, "Print a JSON object per point instead of a table");
  CLI11_PARSE(app, argc, argv);

  swm::WatermarkLayout layout;
  layout.messageLength = bits;
  layout.checksumBits = swm::ChecksumBits;
  layout.chipRate = chipRate;
  layout.alpha = 1.0;
  // Each code read by its most likely payload alone (a list of 1), then with the list that
  // extraction uses, the checksum choosing.
  struct Reading
  {
    swm::ChannelCode code;
    swm::Index listSize;
    std::string name;
  };
  const std::vector<Reading> readings = { { swm::ChannelCode::Repetition, 1, "repeat" },
    { swm::ChannelCode::Convolutional, 1, "conv" },
    { swm::ChannelCode::Repetition, listSize, "repeat L" + std::to_string(listSize) },
    { swm::ChannelCode::Convolutional, listSize, "conv L" + std::to_string(listSize) } };
  if (!json)
  {
    std::printf("%d message bits and a %d-bit checksum, chip rate %d (%lld chips), %d payloads "
                "per point; L: the checksum picks from a list of L payloads\n",
      bits, swm::ChecksumBits, chipRate, static_cast<long long>(layout.bandLength()), trials);
    std::printf("%8s", "Eb/N0 dB");
    for (const char* what : { "BER", "wrong", "verified wrong" })
    {
      for (const Reading& reading : readings)
      {
        std::printf(
          " %*s", what[0] == 'v' ? 25 : 17, (std::string(what) + " " + reading.name).c_str());
      }
    }
    std::printf("\n");
  }
  for (int tenths = -20; tenths <= 80; tenths += 5)
  {
    const double ebn0 = std::pow(10.0, tenths / 100.0);
    // Eb = chips per payload bit (chip energy 1), N0 = 2 sigma^2.
    const double sigma = std::sqrt(static_cast<double>(chipRate) / (2.0 * ebn0));
    std::vector<Rates> rates;
    for (const Reading& reading : readings)
    {
      layout.code = reading.code;
      rates.push_back(simulate(layout, sigma, trials, seed, reading.listSize));
    }
    if (json)
    {
      nlohmann::json row = { { "ebn0_db", tenths / 10.0 } };
      for (size_t r = 0; r < readings.size(); ++r)
      {
        row["readings"].push_back({ { "code", swm::channelCodeName(readings[r].code) },
          { "list_size", readings[r].listSize }, { "ber", rates[r].bitErrorRate },
          { "payload_error", rates[r].payloadErrorRate },
          { "wrong_verified", rates[r].wrongVerifiedRate } });
      }
      std::cout << row.dump() << "\n";
      continue;
    }
    std::printf("%8.1f", tenths / 10.0);
    for (const Rates& r : rates)
    {
      std::printf(" %17.3g", r.bitErrorRate);
    }
    for (const Rates& r : rates)
    {
      std::printf(" %17.3g", r.payloadErrorRate);
    }
    for (const Rates& r : rates)
    {
      std::printf(" %25.3g", r.wrongVerifiedRate);
    }
    std::printf("\n");
  }
  return 0;
}
