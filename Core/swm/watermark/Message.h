// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_Message_h
#define swm_Message_h

#include "swm/Types.h"

#include <string>
#include <vector>

namespace swm
{

/// Message bits, first bit first.
using Bits = std::vector<bool>;

/**
 * Parses a message: `0x` followed by hexadecimal digits, 4 bits a digit with the most
 * significant bit first ("0xA" is 1010), or `0b` followed by binary digits. Upper and lower case
 * are accepted. Throws swm::Error, saying what is wrong, for anything else.
 */
Bits parseMessage(const std::string& text);

/// The bits as `0x` hexadecimal; when their number is not a multiple of 4, the first digit is
/// padded with leading zero bits.
std::string formatHex(const Bits& bits);

/// The bits as a string of 0 and 1.
std::string formatBits(const Bits& bits);

/// Bits of the checksum embedded after every message (Departure::Checksum).
constexpr int ChecksumBits = 16;

/// The CRC-16/CCITT (polynomial 0x1021, initial value 0xFFFF) of the bits, processed one bit at
/// a time, so messages of any length are covered; as ChecksumBits bits, most significant first.
Bits checksum(const Bits& bits);

/// The message followed by its checksum(): the payload with Departure::Checksum.
Bits withChecksum(const Bits& message);

/**
 * Whether the last ChecksumBits bits of `payload` are the checksum() of the bits before them.
 * A CRC-16 catches every error of up to three bits and every burst of up to 16, and lets a
 * random payload through with probability 2^-16; it guards against decoding errors, not against
 * forgery, which the key does.
 */
bool checksumMatches(const Bits& payload);

/// Where the first payload whose checksum matches is in `payloads` (a decoder's list, most likely
/// first), or -1 when none does: the checksum's choice in CRC-aided list decoding.
Index firstMatchingChecksum(const std::vector<Bits>& payloads);

} // namespace swm

#endif
