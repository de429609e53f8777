// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/watermark/ChannelCode.h"

#include <algorithm>
#include <array>
#include <bitset>
#include <cctype>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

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

/// A path into a trellis state: its metric, and the state and rank it came from.
struct Survivor
{
  double metric = 0.0;
  unsigned char state = 0;
  unsigned char rank = 0;
};

/**
 * The `listSize` most likely payloads over the 64-state trellis, from state 0 to state 0 (the
 * tail), most likely first: the parallel list Viterbi search, which keeps the best `listSize`
 * paths into every state instead of one. The branch metric is the correlation sum of the soft
 * values with the branch's +-1 outputs, which is the log-likelihood for Gaussian noise. Written
 * here rather than taken from libfec, the decoder Debian packages: it has no list search, it
 * quantises soft values to 8 bits, and it starts every other state with a penalty of 63, less
 * than one wrong 8-bit symbol, so its first bits are not maximum-likelihood (measured: with six
 * of the ten channel bits that tell payload bit 0 apart flipped, it still decoded the sent
 * payload). At 64 states, 16 paths and about a hundred steps the search costs well under a
 * millisecond.
 */
std::vector<Bits> listViterbiDecode(
  const std::vector<double>& soft, Index payloadBits, Index listSize)
{
  const Index steps = payloadBits + ConvolutionalTailBits;
  const auto width = static_cast<size_t>(listSize);
  // The survivors into each state, best first, at state * width + rank; count[state] of them.
  std::vector<Survivor> paths(StateCount * width);
  std::vector<size_t> count(StateCount, 0);
  paths[0] = Survivor();
  count[0] = 1;
  std::vector<Survivor> next(StateCount * width);
  std::vector<size_t> nextCount(StateCount);
  std::vector<Survivor> merged;
  merged.reserve(2 * width);
  // Each step's survivors' predecessors, state * width + rank, for the traceback.
  std::vector<std::vector<unsigned short>> from(
    static_cast<size_t>(steps), std::vector<unsigned short>(StateCount * width));
  for (Index step = 0; step < steps; ++step)
  {
    const double s0 = soft[2 * step];
    const double s1 = soft[2 * step + 1];
    std::fill(nextCount.begin(), nextCount.end(), 0);
    for (unsigned int target = 0; target < StateCount; ++target)
    {
      const bool bit = (target & 1U) != 0;
      // In the tail only zeros enter.
      if (bit && step >= payloadBits)
      {
        continue;
      }
      // The two predecessors' lists, merged. Ties go to the lower predecessor, then to the
      // better rank, so that equal metrics always keep the same paths.
      merged.clear();
      for (const unsigned int state : { target >> 1, (target >> 1) | (StateCount >> 1) })
      {
        const std::array<bool, 2> out = encoderOutput(state, bit);
        for (size_t rank = 0; rank < count[state]; ++rank)
        {
          // Summed in the order of the one-path search this replaced, so that a list of 1
          // rounds as it did and reads the same payloads.
          merged.push_back(
            { paths[state * width + rank].metric + (out[0] ? s0 : -s0) + (out[1] ? s1 : -s1),
              static_cast<unsigned char>(state), static_cast<unsigned char>(rank) });
        }
      }
      const size_t kept = std::min(merged.size(), width);
      std::partial_sort(merged.begin(), merged.begin() + static_cast<std::ptrdiff_t>(kept),
        merged.end(),
        [](const Survivor& a, const Survivor& b)
        {
          return a.metric != b.metric ? a.metric > b.metric
                                      : (a.state != b.state ? a.state < b.state : a.rank < b.rank);
        });
      for (size_t rank = 0; rank < kept; ++rank)
      {
        next[target * width + rank] = merged[rank];
        from[step][target * width + rank] =
          static_cast<unsigned short>(merged[rank].state * width + merged[rank].rank);
      }
      nextCount[target] = kept;
    }
    paths.swap(next);
    count.swap(nextCount);
  }
  std::vector<Bits> payloads;
  for (size_t end = 0; end < count[0]; ++end)
  {
    Bits payload(static_cast<size_t>(payloadBits));
    unsigned int state = 0;
    size_t rank = end;
    for (Index step = steps - 1; step >= 0; --step)
    {
      if (step < payloadBits)
      {
        payload[step] = (state & 1U) != 0;
      }
      const size_t back = from[step][state * width + rank];
      state = static_cast<unsigned int>(back / width);
      rank = back % width;
    }
    payloads.push_back(std::move(payload));
  }
  return payloads;
}

/**
 * The `listSize` most likely payloads when each bit is read on its own: the hard decisions,
 * then those with the least reliable bits flipped, in increasing order of the log-likelihood
 * they give up (twice the sum of the flipped bits' |soft|). Each set of flips is reached once:
 * from a set whose last flip is the i-th least reliable bit, the next sets add the (i+1)-th or
 * move the i-th flip to it.
 */
std::vector<Bits> repetitionListDecode(const std::vector<double>& soft, Index listSize)
{
  Bits hard(soft.size());
  std::vector<size_t> order(soft.size());
  for (size_t b = 0; b < soft.size(); ++b)
  {
    hard[b] = soft[b] > 0.0;
    order[b] = b;
  }
  std::stable_sort(order.begin(), order.end(),
    [&soft](size_t a, size_t b) { return std::abs(soft[a]) < std::abs(soft[b]); });
  // A set of flips, as positions in `order`, and its cost; the queue pops the cheapest first,
  // and among equal costs the lexicographically first, so the list is deterministic.
  using Flips = std::pair<double, std::vector<size_t>>;
  std::priority_queue<Flips, std::vector<Flips>, std::greater<>> queue;
  std::vector<Bits> payloads{ hard };
  if (!soft.empty())
  {
    queue.push({ std::abs(soft[order[0]]), { 0 } });
  }
  while (static_cast<Index>(payloads.size()) < listSize && !queue.empty())
  {
    const Flips flips = queue.top();
    queue.pop();
    Bits payload = hard;
    for (const size_t position : flips.second)
    {
      payload[order[position]] = !payload[order[position]];
    }
    payloads.push_back(std::move(payload));
    const size_t last = flips.second.back();
    if (last + 1 < order.size())
    {
      const double nextCost = std::abs(soft[order[last + 1]]);
      Flips added = flips;
      added.first += nextCost;
      added.second.push_back(last + 1);
      queue.push(std::move(added));
      Flips moved = flips;
      moved.first += nextCost - std::abs(soft[order[last]]);
      moved.second.back() = last + 1;
      queue.push(std::move(moved));
    }
  }
  return payloads;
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

std::vector<Bits> decodeChannelList(
  ChannelCode code, const std::vector<double>& soft, Index payloadBits, Index listSize)
{
  if (payloadBits <= 0 || static_cast<Index>(soft.size()) != channelLength(code, payloadBits))
  {
    throw Error("a payload of " + std::to_string(payloadBits) + " bits has " +
      std::to_string(channelLength(code, payloadBits)) + " channel bits, not " +
      std::to_string(soft.size()));
  }
  if (listSize < 1 || listSize > MaximumListSize)
  {
    throw Error("the list decoder keeps 1 to " + std::to_string(MaximumListSize) +
      " payloads, not " + std::to_string(listSize));
  }
  return code == ChannelCode::Convolutional ? listViterbiDecode(soft, payloadBits, listSize)
                                            : repetitionListDecode(soft, listSize);
}

Bits decodeChannel(ChannelCode code, const std::vector<double>& soft, Index payloadBits)
{
  return decodeChannelList(code, soft, payloadBits, 1).front();
}

} // namespace swm
