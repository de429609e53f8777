// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_ChannelCode_h
#define swm_ChannelCode_h

#include "swm/watermark/Message.h"

#include <string>
#include <vector>

namespace swm
{

/**
 * How the payload (the message and its checksum) becomes the channel bits that the chips carry.
 *
 * - Repetition: the channel bits are the payload; each is repeated over its chips, and read as
 *   the sign of its summed correlation. The paper's choice.
 * - Convolutional: the payload, followed by ConvolutionalTailBits zero bits that bring the
 *   encoder back to its start, goes through the rate-1/2, constraint-length-7 code with the
 *   generators 133 and 171 (octal; NASA's standard code, free distance 10). The chips repeat
 *   its twice as many channel bits, so at the same band each gets about half the chips, and
 *   decoding is a soft-decision Viterbi search over their summed correlations. It corrects t
 *   wrong and e erased channel bits with 2t + e < 10 within a stretch of the code, where
 *   repetition, reading each bit by its own sign, corrects none.
 */
enum class ChannelCode
{
  Repetition,
  Convolutional
};

/// "repetition" or "convolutional": the spelling of the CLI, Python and the README.
std::string channelCodeName(ChannelCode code);

/// The code of a name as channelCodeName() writes it (case-insensitive); throws swm::Error,
/// naming the known ones, for any other.
ChannelCode parseChannelCode(const std::string& name);

/// Zero bits that end a convolutional codeword: the constraint length less one.
constexpr Index ConvolutionalTailBits = 6;

/// The free distance of the convolutional code: the fewest channel bits in which two of its
/// codewords differ.
constexpr Index ConvolutionalFreeDistance = 10;

/// Channel bits of a payload of `payloadBits` bits.
Index channelLength(ChannelCode code, Index payloadBits);

/// The channel bits of a payload.
Bits encodeChannel(ChannelCode code, const Bits& payload);

/**
 * The payload of `payloadBits` bits most likely sent, given a soft value per channel bit:
 * positive for a 1, negative for a 0, in proportion to the log-likelihood ratio, and 0 for an
 * erased bit. Throws swm::Error when the number of soft values is not channelLength(). The first
 * of decodeChannelList().
 */
Bits decodeChannel(ChannelCode code, const std::vector<double>& soft, Index payloadBits);

/// The most payloads decodeChannelList() keeps.
constexpr Index MaximumListSize = 64;

/**
 * The `listSize` payloads most likely sent, most likely first (fewer when there are fewer
 * payloads). Under the convolutional code it is a list Viterbi search; under repetition, the
 * hard decisions and then those with the least reliable bits flipped. A checksum then picks the
 * first payload that passes it (CRC-aided list decoding), which reads a payload whose most
 * likely decoding is wrong in a few bits. Throws swm::Error as decodeChannel() does, and when
 * `listSize` is not 1 to MaximumListSize.
 */
std::vector<Bits> decodeChannelList(
  ChannelCode code, const std::vector<double>& soft, Index payloadBits, Index listSize);

} // namespace swm

#endif
