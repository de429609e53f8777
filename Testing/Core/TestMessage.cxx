// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/watermark/Message.h"

#include <gtest/gtest.h>

TEST(Message, HexAndBinary)
{
  EXPECT_EQ(swm::formatBits(swm::parseMessage("0xA5")), "10100101");
  EXPECT_EQ(swm::formatBits(swm::parseMessage("0Xa5")), "10100101");
  EXPECT_EQ(swm::formatBits(swm::parseMessage("0b101")), "101");
  EXPECT_EQ(swm::parseMessage("0xdeadbeefcafef00d").size(), 64u);
  EXPECT_EQ(swm::formatHex(swm::parseMessage("0xdeadbeefcafef00d")), "0xdeadbeefcafef00d");
  EXPECT_EQ(swm::formatHex(swm::parseMessage("0b101")), "0x5");
  EXPECT_EQ(swm::formatHex(swm::parseMessage("0b10110")), "0x16");
}

TEST(Message, BadMessagesAreErrors)
{
  for (const char* bad : { "", "0x", "0b", "1234", "x12", "0xg1", "0b012", "0x12 ", "deadbeef" })
  {
    EXPECT_THROW(swm::parseMessage(bad), swm::Error) << "'" << bad << "'";
  }
  try
  {
    swm::parseMessage("0x12z4");
  }
  catch (const swm::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("'z' at position 4"), std::string::npos) << e.what();
  }
}

TEST(Message, TheChecksumCatchesEveryErrorOfUpToThreeBits)
{
  const swm::Bits message = swm::parseMessage("0x0123456789abcdef");
  const swm::Bits payload = swm::withChecksum(message);
  ASSERT_EQ(payload.size(), 64u + swm::ChecksumBits);
  EXPECT_TRUE(swm::checksumMatches(payload));
  // CRC-16/CCITT-FALSE of the ASCII "123456789" is 0x29B1, its published check value.
  swm::Bits ascii;
  for (const char c : std::string("123456789"))
  {
    for (int i = 7; i >= 0; --i)
    {
      ascii.push_back((c >> i) & 1);
    }
  }
  EXPECT_EQ(swm::formatHex(swm::checksum(ascii)), "0x29b1");
  const size_t n = payload.size();
  size_t missed = 0;
  for (size_t a = 0; a < n; ++a)
  {
    for (size_t b = a; b < n; ++b)
    {
      for (size_t c = b; c < n; ++c)
      {
        // a == b == c is one flipped bit, a < b == c two, and a < b < c three.
        if (a == b && b != c)
        {
          continue;
        }
        swm::Bits changed = payload;
        changed[a] = !changed[a];
        if (b != a)
        {
          changed[b] = !changed[b];
        }
        if (c != b)
        {
          changed[c] = !changed[c];
        }
        missed += swm::checksumMatches(changed) ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(missed, 0u);
  EXPECT_FALSE(swm::checksumMatches(swm::Bits(swm::ChecksumBits, true)));
}

TEST(Message, TheChecksumChoosesTheFirstPayloadOfAListThatPassesIt)
{
  const swm::Bits right = swm::withChecksum(swm::parseMessage("0xc0ffee"));
  swm::Bits wrong = right;
  wrong[5] = !wrong[5];
  const swm::Bits other = swm::withChecksum(swm::parseMessage("0xbadbad"));
  EXPECT_EQ(swm::firstMatchingChecksum({ wrong, right, other }), 1);
  EXPECT_EQ(swm::firstMatchingChecksum({ other, right }), 0);
  EXPECT_EQ(swm::firstMatchingChecksum({ wrong, wrong }), -1);
  EXPECT_EQ(swm::firstMatchingChecksum({}), -1);
}
