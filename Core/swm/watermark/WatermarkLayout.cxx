// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/watermark/WatermarkLayout.h"

#include "swm/mesh/Geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

namespace swm
{

std::vector<std::vector<Index>> patchVertexLists(
  const std::vector<Index>& patchIds, Index numberOfPatches)
{
  std::vector<std::vector<Index>> patches(numberOfPatches);
  for (Index v = 0; v < static_cast<Index>(patchIds.size()); ++v)
  {
    const Index p = patchIds[v];
    if (p < -1 || p >= numberOfPatches)
    {
      throw Error("vertex " + std::to_string(v) + " has patch id " + std::to_string(p) +
        ", but there are " + std::to_string(numberOfPatches) + " patches");
    }
    if (p >= 0)
    {
      patches[p].push_back(v);
    }
  }
  for (Index p = 0; p < numberOfPatches; ++p)
  {
    if (patches[p].empty())
    {
      throw Error("patch " + std::to_string(p) + " has no vertices");
    }
  }
  return patches;
}

void checkPatchesConnected(const MeshGraph& graph, const std::vector<std::vector<Index>>& patches)
{
  std::vector<Index> owner(graph.numberOfVertices(), -1);
  for (Index p = 0; p < static_cast<Index>(patches.size()); ++p)
  {
    for (const Index v : patches[p])
    {
      owner[v] = p;
    }
  }
  std::vector<char> seen(graph.numberOfVertices(), 0);
  std::vector<Index> stack;
  for (Index p = 0; p < static_cast<Index>(patches.size()); ++p)
  {
    Index reached = 1;
    stack.assign(1, patches[p].front());
    seen[patches[p].front()] = 1;
    while (!stack.empty())
    {
      const Index v = stack.back();
      stack.pop_back();
      for (const MeshGraph::Neighbour& w : graph.neighbours(v))
      {
        if (owner[w.vertex] == p && !seen[w.vertex])
        {
          seen[w.vertex] = 1;
          ++reached;
          stack.push_back(w.vertex);
        }
      }
    }
    if (reached != static_cast<Index>(patches[p].size()))
    {
      throw Error("patch " + std::to_string(p) + " is not connected: " + std::to_string(reached) +
        " of its " + std::to_string(patches[p].size()) + " vertices are reachable from its first");
    }
  }
}

namespace
{

/// The interleaver's step: the number coprime to `length` nearest length / golden ratio, so
/// that channel bits next to each other in the code, which one stretch of bad coefficients must
/// not take together, lie far apart in the band, and no two coincide.
Index interleaverStep(Index length)
{
  const Index target =
    static_cast<Index>(std::lround(0.6180339887498949 * static_cast<double>(length)));
  for (Index offset = 0; offset < length; ++offset)
  {
    for (const Index step : { target - offset, target + offset })
    {
      if (step >= 1 && step < length && std::gcd(step, length) == 1)
      {
        return step;
      }
    }
  }
  return 1;
}

/// x with (a x) mod m = 1, for a coprime to m.
Index modularInverse(Index a, Index m)
{
  Index previous = 0;
  Index current = 1;
  Index r0 = m;
  Index r1 = a % m;
  while (r1 != 0)
  {
    const Index quotient = r0 / r1;
    std::tie(previous, current) = std::make_tuple(current, previous - quotient * current);
    std::tie(r0, r1) = std::make_tuple(r1, r0 - quotient * r1);
  }
  return ((previous % m) + m) % m;
}

/// Where channel bit `bit` sits in each round of channelLength() chips.
Index channelBitPosition(const WatermarkLayout& layout, Index bit)
{
  const Index length = layout.channelLength();
  return layout.code == ChannelCode::Convolutional ? (bit * interleaverStep(length)) % length : bit;
}

} // namespace

Bits WatermarkLayout::channelBits(const Bits& message) const
{
  return encodeChannel(this->code, this->checksumBits > 0 ? withChecksum(message) : message);
}

Index WatermarkLayout::channelBitOfChip(Index chip) const
{
  if (!this->departures.has(Departure::ChipInterleaving))
  {
    // Contiguous runs of chips, as eq. 4 has them: chip k carries bit k div chipRate under
    // repetition, and the code's channel bits share the band in runs alike.
    return chip * this->channelLength() / this->bandLength();
  }
  const Index length = this->channelLength();
  const Index position = chip % length;
  return this->code == ChannelCode::Convolutional
    ? (position * modularInverse(interleaverStep(length), length)) % length
    : position;
}

Index WatermarkLayout::chipsOfChannelBit(Index bit) const
{
  if (!this->departures.has(Departure::ChipInterleaving))
  {
    // The chips k with k * channelLength() div bandLength() = bit.
    const Index length = this->channelLength();
    const auto firstChip = [&](Index b) { return (b * this->bandLength() + length - 1) / length; };
    return firstChip(bit + 1) - firstChip(bit);
  }
  const Index length = this->channelLength();
  return this->bandLength() / length +
    (channelBitPosition(*this, bit) < this->bandLength() % length ? 1 : 0);
}

void checkCapacity(const WatermarkLayout& layout, const std::vector<std::vector<Index>>& patches)
{
  if (layout.messageLength <= 0)
  {
    throw Error("the message is empty");
  }
  if (layout.chipRate <= 0)
  {
    throw Error("the chip rate must be at least 1");
  }
  if (!layout.departures.has(Departure::ChannelCode) && layout.code != ChannelCode::Repetition)
  {
    throw Error("without the channel-code departure each bit is repeated: there is no other code");
  }
  const Index firstAllowed = layout.departures.has(Departure::BandSkipsConstant) ? 1 : 0;
  if (layout.bandStart < firstAllowed)
  {
    throw Error(firstAllowed == 1
        ? "the band must start at coefficient 1 or later: coefficient 0 only translates"
        : "the band cannot start before coefficient 0");
  }
  if (layout.bandLength() < layout.channelLength())
  {
    const Index rate =
      (layout.channelLength() + layout.payloadLength() - 1) / layout.payloadLength();
    throw Error("the " + channelCodeName(layout.code) + " code makes " +
      std::to_string(layout.channelLength()) + " channel bits of the " +
      std::to_string(layout.payloadLength()) + "-bit payload, more than the " +
      std::to_string(layout.bandLength()) + " chips of chip rate " +
      std::to_string(layout.chipRate) + "; it needs chip rate " + std::to_string(rate) +
      " or more");
  }
  if (patches.empty())
  {
    throw Error("the mesh has no patches to carry a watermark");
  }
  Index smallest = 0;
  for (Index p = 1; p < static_cast<Index>(patches.size()); ++p)
  {
    if (patches[p].size() < patches[smallest].size())
    {
      smallest = p;
    }
  }
  const Index n = static_cast<Index>(patches[smallest].size());
  // Coefficients bandStart .. bandStart + bandLength - 1 must exist, with one spare.
  const Index usable = n - 1 - layout.bandStart;
  if (layout.bandLength() <= usable)
  {
    return;
  }
  const std::string checksum = layout.checksumBits > 0
    ? " (and " + std::to_string(layout.checksumBits) + " of its checksum)"
    : std::string();
  std::string message = "a message of " + std::to_string(layout.messageLength) + " bits" +
    checksum + " at chip rate " + std::to_string(layout.chipRate) + " needs " +
    std::to_string(layout.bandLength()) + " spectral coefficients in every patch, but patch " +
    std::to_string(smallest) + " has " + std::to_string(n) + " vertices and offers " +
    std::to_string(std::max<Index>(usable, 0)) + "; ";
  const Index bits =
    std::max<Index>(std::max<Index>(usable, 0) / layout.chipRate - layout.checksumBits, 0);
  const Index rate = std::max<Index>(usable, 0) / layout.payloadLength();
  message += "at most " + std::to_string(bits) + " bits fit at this chip rate";
  if (rate >= 1)
  {
    message += ", or " + std::to_string(layout.messageLength) + " bits at chip rate " +
      std::to_string(rate) + " or less";
  }
  throw Error(message + " (larger patches carry more)");
}

Index automaticChipRate(Index smallestPatch, Index payloadBits, Index bandStart)
{
  if (payloadBits <= 0)
  {
    throw Error("the message is empty");
  }
  const Index share = static_cast<Index>(0.05 * static_cast<double>(smallestPatch)) / payloadBits;
  const Index fits = std::max<Index>(smallestPatch - 1 - bandStart, 0) / payloadBits;
  return std::max<Index>(1, std::min({ std::clamp<Index>(share, 3, 10), fits }));
}

double longestBoundingBoxEdge(const std::vector<Point3>& points)
{
  return points.empty() ? 0.0 : boundingBox(points).longestSide();
}

} // namespace swm
