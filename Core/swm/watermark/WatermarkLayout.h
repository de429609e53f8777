// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_WatermarkLayout_h
#define swm_WatermarkLayout_h

#include "swm/Departures.h"
#include "swm/mesh/MeshGraph.h"
#include "swm/watermark/ChannelCode.h"

#include <string>
#include <vector>

namespace swm
{

/**
 * Where the message sits in each patch's spectrum: everything extraction needs to know, and
 * the reference keeps, besides the key.
 *
 * The payload is the message followed by checksumBits bits of its checksum (see withChecksum()),
 * and the channel bits are the payload under the layout's code (see encodeChannel()). Chip k
 * (0 <= k < payloadLength() * chipRate) of every patch and axis modulates spectral coefficient
 * bandStart + k and carries channel bit channelBitOfChip(k). With Departure::ChipInterleaving
 * (Method::SpectralWatermark) the channel bits are interleaved across the band, so every
 * channel bit gets low and high frequencies alike and neighbours in the code lie far apart in
 * frequency; without it chip k carries bit k div chipRate, as the paper's eq. 4 has it. With
 * Departure::BandSkipsConstant coefficient 0, the constant eigenvector, which only translates a
 * patch, is never used; without Departure::ChannelCode the code is repetition.
 */
struct WatermarkLayout
{
  /// The number of message bits.
  Index messageLength = 0;
  /// Bits of the message's checksum after it: ChecksumBits with Departure::Checksum, 0 for the
  /// paper, whose payload is the message alone, and for references made before checksums.
  Index checksumBits = 0;
  /// Chips per bit, in every patch and along every axis.
  Index chipRate = 1;
  /// The band's first spectral coefficient, counting the constant one as 0.
  Index bandStart = 1;
  /// The amplitude of each chip: strength times the longest bounding-box edge of the model.
  double alpha = 0.0;
  /// Whose choices: the paper's, or where and how far we depart from them (see Departure).
  Departures departures = Departures::all();
  /// How the payload becomes channel bits; always repetition without Departure::ChannelCode.
  ChannelCode code = ChannelCode::Repetition;

  /// The bits embedded, m: the message and its checksum.
  Index payloadLength() const { return this->messageLength + this->checksumBits; }
  /// Chips per patch and axis: payloadLength() * chipRate, whatever the code, so that the codes
  /// are compared at the same number of coefficients.
  Index bandLength() const { return this->payloadLength() * this->chipRate; }
  /// Eigenpairs each patch must provide: the constant one, any skipped, and the band.
  Index coefficientCount() const { return this->bandStart + this->bandLength(); }
  /// The channel bits the chips carry: the payload's, under the code.
  Index channelLength() const { return swm::channelLength(this->code, this->payloadLength()); }
  /// The channel bits the chips carry for `message`: the message, with its checksum when the
  /// layout has one, through the code.
  Bits channelBits(const Bits& message) const;
  /// The channel bit that chip `chip` carries: in contiguous runs without
  /// Departure::ChipInterleaving (eq. 4: chip div chipRate under repetition), else chip mod
  /// channelLength() under repetition, and a golden-ratio interleaving of that under the
  /// convolutional code (see WatermarkLayout).
  Index channelBitOfChip(Index chip) const;
  /// The chips that carry channel bit `bit`, per patch and axis: bandLength() / channelLength(),
  /// or one more for the bits the band's last partial round reaches.
  Index chipsOfChannelBit(Index bit) const;
  /// The chip sequence that axis `axis` uses: its own, or the x one for all three (eq. 5).
  int chipAxis(int axis) const { return this->departures.has(Departure::ChipsPerAxis) ? axis : 0; }
  /// Whether synthesis fades the displacement in over a patch's border (see embedWatermark()).
  bool windowedSynthesis() const { return this->departures.has(Departure::SynthesisWindow); }
};

/// The vertices of each patch, in ascending vertex order, from a per-vertex patch id (-1 for
/// none). Throws swm::Error when an id is out of range or a patch is empty.
std::vector<std::vector<Index>> patchVertexLists(
  const std::vector<Index>& patchIds, Index numberOfPatches);

/// Throws swm::Error unless every patch is connected in `graph`.
void checkPatchesConnected(const MeshGraph& graph, const std::vector<std::vector<Index>>& patches);

/**
 * Throws swm::Error, with the largest message (and chip rate) that would fit, when some patch
 * has too few vertices for the layout's band, when the band starts at coefficient 0 with
 * Departure::BandSkipsConstant, when the band has fewer chips than the code has channel bits, or
 * when a layout without Departure::ChannelCode has another code than repetition: a patch of n
 * vertices has n
 * eigenpairs, of which coefficientCount() are needed and one more is kept in reserve.
 */
void checkCapacity(const WatermarkLayout& layout, const std::vector<std::vector<Index>>& patches);

/**
 * The chip rate a layout gets when the user gives none: the payload's chips fill about the
 * lowest 5% of the smallest patch's spectrum, with 3 to 10 chips a bit, and never more than fit
 * (checkCapacity()). The lowest frequencies survive smoothing, simplification and remeshing
 * best, and at a fixed visibility more chips only spread the same energy over higher
 * frequencies; but at a fixed strength fewer chips carry less energy, and 3 is what a patch of
 * any size gets at least (the chip rate's default before it was chosen from the mesh).
 */
Index automaticChipRate(Index smallestPatch, Index payloadBits, Index bandStart = 1);

/// The longest edge of the axis-aligned bounding box of the points.
double longestBoundingBoxEdge(const std::vector<Point3>& points);

} // namespace swm

#endif
