// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/Departures.h"
#include "swm/Types.h"
#include "swm/watermark/WatermarkLayout.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

using swm::Departure;
using swm::Departures;

TEST(Departures, ThePresetsAreAllAndNone)
{
  EXPECT_EQ(Departures::of(swm::Method::SpectralWatermark), Departures::all());
  EXPECT_EQ(Departures::of(swm::Method::Ohbuchi2002), Departures::none());
  EXPECT_EQ(Departures::all().mask(), (1u << swm::DepartureCount) - 1u);
  for (const Departure d : swm::allDepartures())
  {
    EXPECT_TRUE(Departures::all().has(d));
    EXPECT_FALSE(Departures::none().has(d));
    EXPECT_FALSE(Departures::all().with(d, false).has(d));
    EXPECT_EQ(Departures::all().with(d, false).with(d, true), Departures::all());
  }
  // The layout's part, which references record, leaves out the patches' two.
  const Departures layout = Departures::all().layoutPart();
  EXPECT_FALSE(layout.has(Departure::PatchPartition));
  EXPECT_FALSE(layout.has(Departure::SeedDirection));
  EXPECT_TRUE(layout.has(Departure::ChipInterleaving));
  EXPECT_TRUE(layout.has(Departure::GlobalAlignment));
  EXPECT_EQ(Departures::fromMask(layout.mask()), layout);
  EXPECT_THROW(Departures::fromMask(1u << swm::DepartureCount), swm::Error);
}

TEST(Departures, NamesAreDistinctAndPaperChoicesRoundTrip)
{
  std::set<std::string> names;
  for (const Departure d : swm::allDepartures())
  {
    names.insert(swm::departureName(d));
    EXPECT_FALSE(swm::departureDescription(d).empty());
    // Each name alone turns exactly its departure off.
    const Departures one = swm::withPaperChoices(Departures::all(), swm::departureName(d));
    EXPECT_EQ(one, Departures::all().with(d, false));
    EXPECT_EQ(swm::paperChoicesOf(one), swm::departureName(d));
  }
  EXPECT_EQ(names.size(), static_cast<size_t>(swm::DepartureCount));
  EXPECT_EQ(swm::withPaperChoices(Departures::all(), swm::paperChoicesOf(Departures::none())),
    Departures::none());
  EXPECT_EQ(swm::withPaperChoices(Departures::all(), ""), Departures::all());
  // Commas or spaces separate, case does not matter, and an unknown name lists the known ones.
  const Departures two = swm::withPaperChoices(Departures::all(), " Checksum, synthesis-window ");
  EXPECT_FALSE(two.has(Departure::Checksum));
  EXPECT_FALSE(two.has(Departure::SynthesisWindow));
  EXPECT_TRUE(two.has(Departure::ChipInterleaving));
  try
  {
    swm::withPaperChoices(Departures::all(), "chip-interleaving,windowing");
    FAIL() << "an unknown name was accepted";
  }
  catch (const swm::Error& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("'windowing'"), std::string::npos) << what;
    EXPECT_NE(what.find("global-alignment"), std::string::npos) << what;
  }
}

TEST(Departures, EachLayoutChoiceIsSwitchedAlone)
{
  swm::WatermarkLayout layout;
  layout.messageLength = 4;
  layout.chipRate = 3;
  // Ours: interleaved chips (chip k carries bit k mod 4) on each axis's own sequence.
  EXPECT_EQ(layout.channelBitOfChip(1), 1);
  EXPECT_EQ(layout.chipAxis(2), 2);
  EXPECT_TRUE(layout.windowedSynthesis());
  // Contiguous chips alone: chip k carries bit k div 3, the axes keep their own sequences.
  layout.departures = Departures::all().with(Departure::ChipInterleaving, false);
  EXPECT_EQ(layout.channelBitOfChip(1), 0);
  EXPECT_EQ(layout.channelBitOfChip(3), 1);
  EXPECT_EQ(layout.chipsOfChannelBit(0), 3);
  EXPECT_EQ(layout.chipAxis(2), 2);
  // One sequence for the three axes alone.
  layout.departures = Departures::all().with(Departure::ChipsPerAxis, false);
  EXPECT_EQ(layout.channelBitOfChip(1), 1);
  EXPECT_EQ(layout.chipAxis(2), 0);
  // Plain synthesis alone.
  layout.departures = Departures::all().with(Departure::SynthesisWindow, false);
  EXPECT_FALSE(layout.windowedSynthesis());
  EXPECT_EQ(layout.chipAxis(2), 2);
  // The constant coefficient is allowed only without band-skips-constant, and the code only with
  // channel-code.
  const std::vector<std::vector<swm::Index>> patches(1, std::vector<swm::Index>(200));
  layout.bandStart = 0;
  layout.departures = Departures::all();
  EXPECT_THROW(swm::checkCapacity(layout, patches), swm::Error);
  layout.departures = Departures::all().with(Departure::BandSkipsConstant, false);
  EXPECT_NO_THROW(swm::checkCapacity(layout, patches));
  layout.code = swm::ChannelCode::Convolutional;
  layout.chipRate = 6; // the code's 20 channel bits of a 4-bit payload need 20 chips
  layout.departures = Departures::all().with(Departure::BandSkipsConstant, false);
  EXPECT_NO_THROW(swm::checkCapacity(layout, patches));
  // Contiguous chips under the code: its 20 channel bits share the 24 chips in runs of 1 or 2.
  layout.departures = Departures::all().with(Departure::ChipInterleaving, false);
  swm::Index chips = 0;
  for (swm::Index bit = 0; bit < layout.channelLength(); ++bit)
  {
    const swm::Index run = layout.chipsOfChannelBit(bit);
    EXPECT_GE(run, 1);
    for (swm::Index k = chips; k < chips + run; ++k)
    {
      EXPECT_EQ(layout.channelBitOfChip(k), bit) << "chip " << k;
    }
    chips += run;
  }
  EXPECT_EQ(chips, layout.bandLength());
  layout.departures = layout.departures.with(Departure::ChannelCode, false);
  EXPECT_THROW(swm::checkCapacity(layout, patches), swm::Error);
}
