// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_Embedding_h
#define swm_Embedding_h

#include "swm/Parallel.h"
#include "swm/Types.h"
#include "swm/spectrum/Spectrum.h"
#include "swm/watermark/ChipSequence.h"
#include "swm/watermark/Message.h"
#include "swm/watermark/WatermarkLayout.h"

#include <vector>

namespace swm
{

/// What one embedding did to one patch.
struct PatchEmbedding
{
  /// The patch's vertex count.
  Index vertices = 0;
  /// Largest |lambda| of the band: how high a frequency the watermark reaches.
  double highestEigenvalue = 0.0;
};

/// What embedWatermark() made.
struct EmbeddingResult
{
  /// The watermarked points: moved inside patches, identical elsewhere.
  std::vector<Point3> points;
  /// One entry per patch, in patch order.
  std::vector<PatchEmbedding> patches;
};

/**
 * Spread-spectrum embedding of Ohbuchi et al. (2002), section 2.2, in every patch.
 *
 * For patch p with eigenvectors e_j of its Kirchhoff matrix (see SpectrumSolver), axis a, and
 * chip k of the band (see WatermarkLayout), the spectral coefficient j = bandStart + k of the
 * patch's coordinates along a changes by
 *
 *   alpha * b(layout.channelBitOfChip(k)) * p_k,   b = +1 for a 1 bit and -1 for a 0 bit,
 *
 * where b is a channel bit, the payload under the layout's code (encodeChannel()), and p_k is
 * chip k of ChipSequence::chips(p, layout.chipAxis(a), ...). Every patch carries the whole
 * message, and no vertex outside a patch moves.
 *
 * Synthesis is windowed (with Departure::SynthesisWindow; without it, the plain
 * combination, eq. 7). Adding the plain eigenvector combination E delta would move a patch's
 * border vertices more than its inside (Kirchhoff eigenvectors peak where degrees drop), and
 * leave a step to the unmoved vertices beyond. So the displacement is W E delta, where the
 * window W fades from 1/3 on the border ring through 2/3 to 1 (seamTaper()). The band
 * coefficients then change by E^T W E delta: delta, slightly attenuated where eigenvectors
 * reach the border, with a small crosstalk between chips. The seam step drops to about half the
 * inside displacement (it is 1.4 times it without the window).
 * Patches run in parallel, on threads and on the processes of execution.distribution (see
 * distributedFor()); the result depends on neither number.
 *
 * Throws swm::Error for a message that does not fit (checkCapacity()) or a disconnected patch.
 */
EmbeddingResult embedWatermark(const std::vector<Point3>& points, const MeshGraph& graph,
  const std::vector<std::vector<Index>>& patches, const Bits& message, const ChipSequence& chips,
  const WatermarkLayout& layout, const Execution& execution = {},
  const SpectrumSolver& solver = defaultSpectrumSolver());

/**
 * The factor by which to scale a watermark's displacement (`watermarked` minus the original's
 * points) for its MRMS, surfaceDistance().relativeMRMS() against `original`, to come within
 * `tolerance` (relative) of `target` (a fraction of the bounding-box diagonal). Embedding is
 * linear in alpha, so scaling the displacement is embedding at the scaled strength; MRMS grows
 * almost linearly with it, and secant steps on the measured value settle it in two or three
 * measurements. Throws swm::Error for a target that is not positive or a displacement of zero.
 */
double scaleForTargetMRMS(const SurfaceMesh& original, const std::vector<Point3>& watermarked,
  double target, double tolerance = 0.005, const Execution& execution = {});

/// The original's points plus `scale` times the displacement to `watermarked`.
std::vector<Point3> scaledDisplacement(
  const std::vector<Point3>& original, const std::vector<Point3>& watermarked, double scale);

/// Rings of a patch's border over which synthesis fades the displacement in.
constexpr Index SeamTaperRings = 2;

/// The synthesis window of a patch, per vertex in `patch` order: (hops from the patch's border
/// + 1) / (SeamTaperRings + 1), capped at 1. The border is the vertices with a neighbour outside.
std::vector<double> seamTaper(const MeshGraph& graph, const std::vector<Index>& patch);

/// The spectrum one patch's watermark lives in: its Kirchhoff matrix's lowest
/// layout.coefficientCount() eigenpairs. Embedding and extraction both use this.
Spectrum patchSpectrum(const MeshGraph& graph, const std::vector<Index>& patch,
  const WatermarkLayout& layout, const SpectrumSolver& solver);

} // namespace swm

#endif
