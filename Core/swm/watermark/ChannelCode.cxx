// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/watermark/ChannelCode.h"

#include <algorithm>
#include <array>
#include <bitset>
#include <cctype>
#include <limits>

namespace swm
{

namespace
{

/// The generators 133 and 171 (octal), newest bit in the lowest place of the 7-bit register.
constexpr std::array<unsigned int, 2> Generators = { 0x6d, 0x4f };
constexpr unsigned int StateCount = 1U << ConvolutionalTailBits;

bool parityOf(unsigned int value)
{
  return (std::bitset<32>(value).count() & 1U) != 0;
}

/// The two channel bits the encoder emits when `bit` enters a register holding `state`.
std::array<bool, 2> encoderOutput(unsigned int state, bool bit)
{
  const unsigned int reg = (state << 1) | (bit ? 1U : 0U);
  return { parityOf(reg & Generators[0]), parityOf(reg & Generators[1]) };
}

/**
 * Maximum-likelihood decoding over the 64-state trellis, from state 0 to state 0 (the tail).
 * The branch metric is the correlation sum of the soft values with the branch's +-1 outputs,
 * which is the log-likelihood for Gaussian noise. Written here rather than taken from libfec,
 * the decoder Debian packages: it quantises soft values to 8 bits, keeps its branch table in a
 * global, and starts every other state with a penalty of 63, less than one wrong 8-bit symbol,
 * so its first bits are not maximum-likelihood (measured: with six of the ten channel bits that
 * tell payload bit 0 apart flipped, it still decoded the sent payload). At 64 states and about a
 * hundred steps the search costs microseconds.
 */
Bits viterbiDecode(const std::vector<double>& soft, Index payloadBits)
{
  const Index steps = payloadBits + ConvolutionalTailBits;
  const double unreachable = -std::numeric_limits<double>::infinity();
  std::vector<double> metric(StateCount, unreachable);
  metric[0] = 0.0;
  // The bit that entered each state at each step, and the state it came from.
  std::vector<std::array<unsigned char, StateCount>> from(static_cast<size_t>(steps));
  for (Index step = 0; step < steps; ++step)
  {
    std::vector<double> next(StateCount, unreachable);
    const double s0 = soft[2 * step];
    const double s1 = soft[2 * step + 1];
    for (unsigned int state = 0; state < StateCount; ++state)
    {
      if (metric[state] == unreachable)
      {
        continue;
      }
      // In the tail only zeros enter.
      for (const bool bit : { false, true })
      {
        if (bit && step >= payloadBits)
        {
          continue;
        }
        const std::array<bool, 2> out = encoderOutput(state, bit);
        const double candidate = metric[state] + (out[0] ? s0 : -s0) + (out[1] ? s1 : -s1);
        const unsigned int target = ((state << 1) | (bit ? 1U : 0U)) & (StateCount - 1);
        // Ties go to the lower predecessor, so the result never depends on rounding order.
        if (candidate > next[target])
        {
          next[target] = candidate;
          from[step][target] = static_cast<unsigned char>(state);
        }
      }
    }
    metric.swap(next);
  }
  Bits payload(static_cast<size_t>(payloadBits));
  unsigned int state = 0;
  for (Index step = steps - 1; step >= 0; --step)
  {
    if (step < payloadBits)
    {
      payload[step] = (state & 1U) != 0;
    }
    state = from[step][state];
  }
  return payload;
}

} // namespace

std::string channelCodeName(ChannelCode code)
{
  return code == ChannelCode::Convolutional ? "convolutional" : "repetition";
}

ChannelCode parseChannelCode(const std::string& name)
{
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const ChannelCode code : { ChannelCode::Repetition, ChannelCode::Convolutional })
  {
    if (lower == channelCodeName(code))
    {
      return code;
    }
  }
  throw Error("unknown code '" + name + "': the codes are repetition and convolutional");
}

Index channelLength(ChannelCode code, Index payloadBits)
{
  return code == ChannelCode::Convolutional ? 2 * (payloadBits + ConvolutionalTailBits)
                                            : payloadBits;
}

Bits encodeChannel(ChannelCode code, const Bits& payload)
{
  if (code == ChannelCode::Repetition)
  {
    return payload;
  }
  const Index length = static_cast<Index>(payload.size());
  Bits channel;
  channel.reserve(static_cast<size_t>(channelLength(code, length)));
  unsigned int state = 0;
  for (Index i = 0; i < length + ConvolutionalTailBits; ++i)
  {
    const bool bit = i < length && payload[i];
    const std::array<bool, 2> out = encoderOutput(state, bit);
    channel.push_back(out[0]);
    channel.push_back(out[1]);
    state = ((state << 1) | (bit ? 1U : 0U)) & (StateCount - 1);
  }
  return channel;
}

Bits decodeChannel(ChannelCode code, const std::vector<double>& soft, Index payloadBits)
{
  if (payloadBits <= 0 || static_cast<Index>(soft.size()) != channelLength(code, payloadBits))
  {
    throw Error("a payload of " + std::to_string(payloadBits) + " bits has " +
      std::to_string(channelLength(code, payloadBits)) + " channel bits, not " +
      std::to_string(soft.size()));
  }
  if (code == ChannelCode::Convolutional)
  {
    return viterbiDecode(soft, payloadBits);
  }
  Bits payload(soft.size());
  for (size_t b = 0; b < soft.size(); ++b)
  {
    payload[b] = soft[b] > 0.0;
  }
  return payload;
}

} // namespace swm
