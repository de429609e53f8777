// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/watermark/Message.h"

#include <boost/crc.hpp>

#include <algorithm>
#include <cctype>

namespace swm
{

Bits parseMessage(const std::string& text)
{
  if (text.size() < 3 || text[0] != '0' ||
    (std::tolower(static_cast<unsigned char>(text[1])) != 'x' &&
      std::tolower(static_cast<unsigned char>(text[1])) != 'b'))
  {
    throw Error("the message '" + text.substr(0, 40) +
      "' must be 0x followed by hexadecimal digits or 0b followed by bits");
  }
  const bool hex = std::tolower(static_cast<unsigned char>(text[1])) == 'x';
  Bits bits;
  for (size_t i = 2; i < text.size(); ++i)
  {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (hex)
    {
      if (!std::isxdigit(c))
      {
        throw Error("the message has '" + std::string(1, static_cast<char>(c)) + "' at position " +
          std::to_string(i) + ", which is not a hexadecimal digit");
      }
      const int value = std::isdigit(c) ? c - '0' : std::tolower(c) - 'a' + 10;
      for (int b = 3; b >= 0; --b)
      {
        bits.push_back((value >> b) & 1);
      }
    }
    else
    {
      if (c != '0' && c != '1')
      {
        throw Error("the message has '" + std::string(1, static_cast<char>(c)) + "' at position " +
          std::to_string(i) + ", which is not a bit");
      }
      bits.push_back(c == '1');
    }
  }
  return bits;
}

std::string formatHex(const Bits& bits)
{
  static const char digits[] = "0123456789abcdef";
  std::string text = "0x";
  const size_t padding = (4 - bits.size() % 4) % 4;
  int value = 0;
  for (size_t i = 0; i < bits.size() + padding; ++i)
  {
    value = (value << 1) | (i >= padding && bits[i - padding] ? 1 : 0);
    if (i % 4 == 3)
    {
      text += digits[value];
      value = 0;
    }
  }
  return text;
}

std::string formatBits(const Bits& bits)
{
  std::string text;
  for (const bool b : bits)
  {
    text += b ? '1' : '0';
  }
  return text;
}

Bits checksum(const Bits& bits)
{
  boost::crc_basic<ChecksumBits> crc(0x1021, 0xFFFF, 0, false, false);
  for (const bool bit : bits)
  {
    crc.process_bit(bit);
  }
  const unsigned value = crc.checksum();
  Bits result(ChecksumBits);
  for (int i = 0; i < ChecksumBits; ++i)
  {
    result[i] = (value >> (ChecksumBits - 1 - i)) & 1u;
  }
  return result;
}

Bits withChecksum(const Bits& message)
{
  Bits payload = message;
  const Bits crc = checksum(message);
  payload.insert(payload.end(), crc.begin(), crc.end());
  return payload;
}

bool checksumMatches(const Bits& payload)
{
  if (payload.size() <= static_cast<size_t>(ChecksumBits))
  {
    return false;
  }
  const Bits message(payload.begin(), payload.end() - ChecksumBits);
  return checksum(message) == Bits(payload.end() - ChecksumBits, payload.end());
}

Index firstMatchingChecksum(const std::vector<Bits>& payloads)
{
  const auto match = std::find_if(payloads.begin(), payloads.end(), checksumMatches);
  return match == payloads.end() ? -1 : static_cast<Index>(match - payloads.begin());
}

} // namespace swm
