// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/watermark/ChannelMeasurement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace swm
{

namespace
{

/// Sums over the uses of one part of the band: of r s, of r^2, and the count.
struct Sums
{
  double signal = 0.0;
  double energy = 0.0;
  Index uses = 0;

  void add(double r, double s)
  {
    signal += r * s;
    energy += r * r;
    ++uses;
  }
  Sums& operator+=(const Sums& other)
  {
    signal += other.signal;
    energy += other.energy;
    uses += other.uses;
    return *this;
  }
  /// g, then the noise variance and the SNR, each over alpha (or alpha^2).
  double gain(double alpha) const { return uses ? signal / (alpha * uses) : 0.0; }
  double noiseVariance(double alpha) const
  {
    const double g = this->gain(alpha);
    return uses ? std::max(0.0, energy / uses - g * g * alpha * alpha) : 0.0;
  }
  double snr(double alpha) const
  {
    const double g = this->gain(alpha);
    const double variance = this->noiseVariance(alpha);
    return variance > 0.0 ? g * g * alpha * alpha / variance
                          : std::numeric_limits<double>::infinity();
  }
};

} // namespace

double decibels(double ratio)
{
  return 10.0 * std::log10(ratio);
}

ChannelMeasurement measureChannel(const SpectralResidual& residual, const ChipSequence& chips,
  const WatermarkLayout& layout, const Bits& message)
{
  if (static_cast<Index>(message.size()) != layout.messageLength || !(layout.alpha > 0.0))
  {
    throw Error("the message to measure the channel with has " + std::to_string(message.size()) +
      " bits, and the watermark " + std::to_string(layout.messageLength));
  }
  const Bits channel = layout.channelBits(message);
  const Index length = layout.bandLength();
  std::vector<Sums> parts(ChannelBandParts);
  for (size_t p = 0; p < residual.coverage.size(); ++p)
  {
    if (residual.coverage[p] <= 0.0)
    {
      continue;
    }
    const Eigen::MatrixXd& r = residual.coefficients[p];
    for (int axis = 0; axis < 3; ++axis)
    {
      // As the embedding adds them: the axis's chips (one sequence for all three under the
      // paper's method) times the channel bit.
      const std::vector<std::int8_t> sequence =
        chips.chips(static_cast<Index>(p), layout.chipAxis(axis), length);
      for (Index k = 0; k < length; ++k)
      {
        const double sent = (channel[layout.channelBitOfChip(k)] ? 1.0 : -1.0) * sequence[k];
        parts[k * ChannelBandParts / length].add(r(k, axis), sent);
      }
    }
  }
  Sums all;
  ChannelMeasurement m;
  for (const Sums& part : parts)
  {
    all += part;
    m.partGain.push_back(part.gain(layout.alpha));
    m.partSnr.push_back(part.snr(layout.alpha));
  }
  if (all.uses == 0)
  {
    throw Error("no patch of the suspect was sampled, so there is no channel to measure");
  }
  m.uses = all.uses;
  m.gain = all.gain(layout.alpha);
  m.noise = std::sqrt(all.noiseVariance(layout.alpha)) / layout.alpha;
  m.snr = all.snr(layout.alpha);
  m.ebN0 = static_cast<double>(m.uses) * m.snr / (2.0 * static_cast<double>(layout.messageLength));
  m.capacityBits = 0.5 * static_cast<double>(m.uses) * std::log2(1.0 + m.snr);
  return m;
}

} // namespace swm
