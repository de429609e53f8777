// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_ChannelMeasurement_h
#define swm_ChannelMeasurement_h

#include "swm/watermark/ChipSequence.h"
#include "swm/watermark/Extraction.h"
#include "swm/watermark/Message.h"
#include "swm/watermark/WatermarkLayout.h"

#include <vector>

namespace swm
{

/// Quarters of the band that measureChannel() reports apart, lowest frequencies first.
constexpr Index ChannelBandParts = 4;

/**
 * The watermark's channel, measured with the message known: how much of what was embedded an
 * attack left, and how much noise it added, on the band's coefficients. This is the capacity
 * argument of a (mesh, attack) cell: when the capacity is below the message's bits, no channel
 * code on this band, at this strength, reads it reliably.
 *
 * Each band coefficient k of each measured patch and axis is one use of a real channel
 * r_k = g alpha s_k + n_k, where s_k = +-1 is what the embedding added (the channel bit times
 * the chip) and r_k the measured change.
 */
struct ChannelMeasurement
{
  /// Channel uses: band coefficients of the patches with sampled vertices, times 3 axes.
  Index uses = 0;
  /// g, by least squares: below 1 even on an untouched mesh, since the synthesis window keeps
  /// part (0.66 on the tests' torus with patches of 400, 0.74 on the bunny with patches of 400,
  /// 0.93 to 0.95 on whole small meshes after 0.05% noise), less as an attack removes the
  /// watermark, and negative when it is reversed.
  double gain = 0.0;
  /// The spread of what g does not explain, sqrt(mean n_k^2), over alpha.
  double noise = 0.0;
  /// (g alpha)^2 over the noise variance: the signal-to-noise ratio per use.
  double snr = 0.0;
  /// The energy per message bit over the noise density, Eb/N0 = uses snr / (2 message bits):
  /// the matched filter's SNR shared by the message's bits. No code reads a message below the
  /// Shannon limit, ln 2 (-1.59 dB), on a Gaussian channel.
  double ebN0 = 0.0;
  /// (uses / 2) log2(1 + snr): the bits a Gaussian channel with this gain and noise carries over
  /// these uses, with any code.
  double capacityBits = 0.0;
  ///@{
  /// g and the SNR per use over each of ChannelBandParts equal parts of the band (by coefficient
  /// index, lowest first): which frequencies survived.
  std::vector<double> partGain;
  std::vector<double> partSnr;
  ///@}
};

/**
 * Measures the channel that carried `message` (WatermarkLayout::messageLength bits; its
 * checksum and channel code are added as the embedding adds them) to `residual`, with the key's
 * chips. Throws swm::Error when the message has the wrong length or nothing was measured.
 */
ChannelMeasurement measureChannel(const SpectralResidual& residual, const ChipSequence& chips,
  const WatermarkLayout& layout, const Bits& message);

/// 10 log10(x): the decibels of a power ratio (-inf for 0).
double decibels(double ratio);

} // namespace swm

#endif
