// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/Departures.h"

#include "swm/Types.h"

#include <algorithm>
#include <cctype>

namespace swm
{

namespace
{

struct DepartureText
{
  const char* name;
  const char* description;
};

// In the order of enum class Departure.
const DepartureText Texts[DepartureCount] = {
  { "chip-interleaving", "channel bits interleaved across the band (eq. 4: contiguous)" },
  { "chips-per-axis", "a chip sequence per patch and axis (eq. 5: one for the three axes)" },
  { "synthesis-window", "windowed synthesis over the patch border (eq. 7: the plain sum)" },
  { "band-skips-constant", "the band from coefficient 1 (eq. 4: from the constant one, 0)" },
  { "checksum", "a checksum after the message (the paper: the message alone)" },
  { "channel-code", "the convolutional code where the band holds it (the paper: repetition)" },
  { "patch-partition", "patches that partition each component (the paper: discs)" },
  { "seed-direction", "the second seed sets the lattice direction (the paper: a centre)" },
  { "shape-response", "the reference shape's response removed (the paper: not)" },
  { "patch-weights", "patches weighted by the watermark's energy share (eq. 10: alike)" },
  { "trimmed-squares", "trimmed squares from Sobol points, by BOBYQA (eq. 9, by PRAXIS)" },
  { "global-alignment", "one fit for the whole model (the paper: one per patch)" },
};

} // namespace

Departures Departures::fromMask(unsigned mask)
{
  if ((mask & ~all().mask()) != 0u)
  {
    throw Error("the departure set " + std::to_string(mask) + " names departures this build " +
      "does not know");
  }
  return Departures(mask);
}

std::string departureName(Departure departure)
{
  return Texts[static_cast<int>(departure)].name;
}

std::string departureDescription(Departure departure)
{
  return Texts[static_cast<int>(departure)].description;
}

std::vector<Departure> allDepartures()
{
  std::vector<Departure> departures;
  for (int d = 0; d < DepartureCount; ++d)
  {
    departures.push_back(static_cast<Departure>(d));
  }
  return departures;
}

Departures withPaperChoices(Departures departures, const std::string& paperChoices)
{
  std::string name;
  const auto apply = [&]
  {
    if (name.empty())
    {
      return;
    }
    for (const Departure departure : allDepartures())
    {
      if (name == departureName(departure))
      {
        departures = departures.with(departure, false);
        name.clear();
        return;
      }
    }
    std::string known;
    for (const Departure departure : allDepartures())
    {
      known += (known.empty() ? "" : ", ") + departureName(departure);
    }
    throw Error("unknown paper choice '" + name + "': the departures are " + known);
  };
  for (const char c : paperChoices)
  {
    if (c == ',' || std::isspace(static_cast<unsigned char>(c)))
    {
      apply();
    }
    else
    {
      name += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  apply();
  return departures;
}

std::string paperChoicesOf(Departures departures)
{
  std::string names;
  for (const Departure departure : allDepartures())
  {
    if (!departures.has(departure))
    {
      names += (names.empty() ? "" : ",") + departureName(departure);
    }
  }
  return names;
}

} // namespace swm
