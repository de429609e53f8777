// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// swm-bench-code: repetition against the convolutional code at the same number of chips, on a
// simulated channel where every chip carries +-1 and Gaussian noise, as a watermark's band does
// when its noise is alike over the band.
//
//   swm-bench-code [--bits 64] [--chip-rate 3] [--trials 2000] [--seed 1] [--json]
//
// With --json, each point is one JSON object on its own line.
//
// The payload is the message and its 16-bit checksum, laid out as vtkSpectralWatermarkEmbed
// lays it (swm::WatermarkLayout), and each channel bit's soft value is the sum of its chips, as
// extraction's is. For each Eb/N0 (energy per payload bit over the noise density, from the
// chips' amplitude and noise) it prints the share of payload bits and of payloads decoded wrong
// under each code, with the same noise for both. Extraction estimates a suspect's Eb/N0 as
// (DetectionScore - 1) / 2 for a repetition watermark, so a suspect's score says which code
// would read it better.

#include "swm/watermark/ChannelCode.h"
#include "swm/watermark/WatermarkLayout.h"

// No VTK here, so the system's JSON library (see swmJson.h).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>

namespace
{

struct Rates
{
  double bitErrorRate = 0.0;
  double payloadErrorRate = 0.0;
};

/// Decodes `trials` random payloads under `layout` at chip noise `sigma`.
Rates simulate(const swm::WatermarkLayout& layout, double sigma, int trials, unsigned seed)
{
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  const swm::Index m = layout.payloadLength();
  long long wrongBits = 0;
  long long wrongPayloads = 0;
  for (int trial = 0; trial < trials; ++trial)
  {
    swm::Bits payload(static_cast<size_t>(m));
    for (auto&& bit : payload)
    {
      bit = (random() & 1U) != 0;
    }
    const swm::Bits channel = swm::encodeChannel(layout.code, payload);
    std::vector<double> soft(channel.size(), 0.0);
    for (swm::Index k = 0; k < layout.bandLength(); ++k)
    {
      const swm::Index b = layout.channelBitOfChip(k);
      soft[b] += (channel[b] ? 1.0 : -1.0) + noise(random);
    }
    const swm::Bits decoded = swm::decodeChannel(layout.code, soft, m);
    long long errors = 0;
    for (swm::Index i = 0; i < m; ++i)
    {
      errors += decoded[i] != payload[i] ? 1 : 0;
    }
    wrongBits += errors;
    wrongPayloads += errors > 0 ? 1 : 0;
  }
  return { static_cast<double>(wrongBits) / static_cast<double>(trials * m),
    static_cast<double>(wrongPayloads) / static_cast<double>(trials) };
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
  app.add_option("--bits", bits, "Message bits (a 16-bit checksum follows)")
    ->capture_default_str()
    ->check(CLI::Range(1, 4096));
  app.add_option("--chip-rate", chipRate, "Chips per payload bit")
    ->capture_default_str()
    ->check(CLI::Range(3, 1000));
  app.add_option("--trials", trials, "Payloads per point")
    ->capture_default_str()
    ->check(CLI::Range(1, 10000000));
  app.add_option("--seed", seed, "Seed of the noise")->capture_default_str();
  app.add_flag("--json", json, "Print a JSON object per point instead of a table");
  CLI11_PARSE(app, argc, argv);

  swm::WatermarkLayout layout;
  layout.messageLength = bits;
  layout.checksumBits = swm::ChecksumBits;
  layout.chipRate = chipRate;
  layout.alpha = 1.0;
  if (!json)
  {
    std::printf("%d message bits and a %d-bit checksum, chip rate %d (%lld chips), %d payloads "
                "per point\n",
      bits, swm::ChecksumBits, chipRate, static_cast<long long>(layout.bandLength()), trials);
    std::printf("%8s %14s %14s %14s %14s\n", "Eb/N0 dB", "BER repeat", "BER conv", "wrong repeat",
      "wrong conv");
  }
  for (int tenths = -20; tenths <= 80; tenths += 5)
  {
    const double ebn0 = std::pow(10.0, tenths / 100.0);
    // Eb = chips per payload bit (chip energy 1), N0 = 2 sigma^2.
    const double sigma = std::sqrt(static_cast<double>(chipRate) / (2.0 * ebn0));
    layout.code = swm::ChannelCode::Repetition;
    const Rates repeated = simulate(layout, sigma, trials, seed);
    layout.code = swm::ChannelCode::Convolutional;
    const Rates coded = simulate(layout, sigma, trials, seed);
    if (json)
    {
      const nlohmann::json row = { { "ebn0_db", tenths / 10.0 },
        { "ber_repetition", repeated.bitErrorRate }, { "ber_convolutional", coded.bitErrorRate },
        { "payload_error_repetition", repeated.payloadErrorRate },
        { "payload_error_convolutional", coded.payloadErrorRate } };
      std::cout << row.dump() << "\n";
    }
    else
    {
      std::printf("%8.1f %14.3g %14.3g %14.3g %14.3g\n", tenths / 10.0, repeated.bitErrorRate,
        coded.bitErrorRate, repeated.payloadErrorRate, coded.payloadErrorRate);
    }
  }
  return 0;
}
