// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_Method_h
#define swm_Method_h

#include <string>

namespace swm
{

/**
 * Which method's choices the pipeline follows: a preset of the places where SpectralWatermark
 * departs from Ohbuchi, Mukaiyama and Takahashi (2002), each of which swm::Departures can also
 * switch alone (Departures::of(), and the README's table).
 *
 * - SpectralWatermark, the default: chips interleaved across the band, a chip sequence per patch
 *   and axis, windowed synthesis, the band from coefficient 1, the shape response removed
 *   before correlating, a trimmed mean of squared along-ray distances from Sobol points
 *   minimised by BOBYQA, one global fit, and a second seed that sets only the lattice
 *   direction.
 * - Ohbuchi2002, the paper as written: contiguous chips (eq. 4), one sequence for the three axes
 *   (eq. 5), plain synthesis (eq. 7), the band from the first coefficient (the constant
 *   eigenvector, which translates the patch), no shape-response removal, eq. 9 (the sum of
 *   unsquared distances from the barycentres of the reference's triangles to the planes of the
 *   suspect's triangles their normals hit) minimised by Powell's direction-set method (NLopt's
 *   PRAXIS), per patch, and both seed vertices as the centres of the first two patches.
 */
enum class Method
{
  SpectralWatermark,
  Ohbuchi2002
};

/// "spectralwatermark" or "ohbuchi2002": the spelling of references, the CLI and Python.
std::string methodName(Method method);

/// The method of a name as methodName() writes it (case-insensitive); throws swm::Error,
/// naming the known ones, for any other.
Method parseMethod(const std::string& name);

} // namespace swm

#endif
