// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_Departures_h
#define swm_Departures_h

#include "swm/Method.h"

#include <string>
#include <vector>

namespace swm
{

/**
 * Each place where SpectralWatermark departs from Ohbuchi, Mukaiyama and Takahashi (2002),
 * switchable on its own so that each can be measured against the paper's choice (the
 * benchmark's ablation). Where each one is read:
 * - the layout (embedding and extraction, recorded in the reference): ChipInterleaving,
 *   ChipsPerAxis, SynthesisWindow (embedding only), BandSkipsConstant, Checksum, ChannelCode;
 * - the patches (vtkWatermarkPatchFilter; the reference keeps the patches themselves):
 *   PatchPartition, SeedDirection;
 * - extraction alone, which may turn them off for a reference that has them: ShapeResponse,
 *   PatchWeights, TrimmedSquares, GlobalAlignment.
 */
enum class Departure
{
  ChipInterleaving,  ///< channel bits interleaved across the band; the paper's eq. 4 is contiguous
  ChipsPerAxis,      ///< a chip sequence per patch and axis; eq. 5 has one for the three axes
  SynthesisWindow,   ///< the displacement fades in over a patch's border; eq. 7 is the plain sum
  BandSkipsConstant, ///< the band starts at coefficient 1; eq. 4 indexes it from the constant one
  Checksum,          ///< a checksum after the message; the paper's payload is the message alone
  ChannelCode,       ///< the convolutional code where the band holds it; the paper repeats bits
  PatchPartition,    ///< patches partition each component; the paper grows discs
  SeedDirection,     ///< the second seed sets only the lattice direction; the paper's is a centre
  ShapeResponse,     ///< the reference shape's response is removed before correlating
  PatchWeights,      ///< a patch counts by the watermark's share of its band's energy
  TrimmedSquares,    ///< the fine alignment's trimmed squares from Sobol points; the paper's eq. 9
  GlobalAlignment,   ///< one rigid fit for the whole model; the paper fits each patch
};

/// The number of departures.
constexpr int DepartureCount = static_cast<int>(Departure::GlobalAlignment) + 1;

/// A set of departures: which of the paper's choices the pipeline replaces by its own.
class Departures
{
public:
  /// All of them: Method::SpectralWatermark.
  static Departures all() { return Departures((1u << DepartureCount) - 1u); }
  /// None: the paper as written, Method::Ohbuchi2002.
  static Departures none() { return Departures(0u); }
  /// The preset of a method.
  static Departures of(Method method) { return method == Method::Ohbuchi2002 ? none() : all(); }
  /// The set of a mask(), throwing swm::Error for a bit that names no departure.
  static Departures fromMask(unsigned mask);

  /// Whether the set holds `departure`: the pipeline makes our choice there, not the paper's.
  bool has(Departure departure) const { return (this->Mask & bit(departure)) != 0u; }
  /// This set with `departure` present or absent.
  Departures with(Departure departure, bool present) const
  {
    return Departures(present ? this->Mask | bit(departure) : this->Mask & ~bit(departure));
  }
  /// One bit per departure, bit i for Departure i: how references record a set.
  unsigned mask() const { return this->Mask; }
  /// The departures of the layout, which a reference records: those but the patches'.
  Departures layoutPart() const
  {
    return Departures(
      this->Mask & ~(bit(Departure::PatchPartition) | bit(Departure::SeedDirection)));
  }
  ///@{
  /// Whether two sets hold the same departures.
  bool operator==(const Departures& other) const { return this->Mask == other.Mask; }
  bool operator!=(const Departures& other) const { return this->Mask != other.Mask; }
  ///@}

private:
  explicit Departures(unsigned mask)
    : Mask(mask)
  {
  }
  static unsigned bit(Departure departure) { return 1u << static_cast<unsigned>(departure); }
  unsigned Mask;
};

/// The spelling of a departure in the CLI, Python, ParaView and the reports, e.g.
/// "chip-interleaving".
std::string departureName(Departure departure);

/// What the departure replaces, in words (for the README's table and the reports).
std::string departureDescription(Departure departure);

/// Every departure, in order.
std::vector<Departure> allDepartures();

/**
 * `departures` without those that `paperChoices` names: a list of departureName()s separated by
 * commas or spaces, each meaning "follow the paper here". Throws swm::Error, listing the names,
 * for one it does not know.
 */
Departures withPaperChoices(Departures departures, const std::string& paperChoices);

/// The departureName()s of the departures that `departures` lacks, separated by commas: the
/// paper choices that turn Departures::all() into it.
std::string paperChoicesOf(Departures departures);

} // namespace swm

#endif
