// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_Extraction_h
#define swm_Extraction_h

#include "swm/Parallel.h"
#include "swm/spectrum/Spectrum.h"
#include "swm/spectrum/SpectrumCache.h"
#include "swm/watermark/ChipSequence.h"
#include "swm/watermark/Message.h"
#include "swm/watermark/WatermarkLayout.h"

#include <vector>

namespace swm
{

/// What extraction found.
struct ExtractionResult
{
  /// The decoded payload, the message and its checksum (WatermarkLayout::payloadLength() bits):
  /// under repetition bit b is the sign of its summed correlation. The per-bit vectors below
  /// follow it; under the convolutional code each bit's values are those of the two channel bits
  /// the encoder emits at its step, signed by their agreement with the decoded codeword and by
  /// the bit's value, so that an intact coded bit reads like a repeated one.
  Bits bits;
  /// The message: the payload's first WatermarkLayout::messageLength bits.
  Bits message;
  /// Per bit: the summed correlation over the value an intact watermark gives (about +-0.9
  /// for an untouched mesh, the rest lost to the synthesis window; it shrinks under attack).
  std::vector<double> correlation;
  /// Per bit: the normalised correlation |cos| between the chips and the coefficient changes,
  /// in [0, 1].
  std::vector<double> confidence;
  /// Per bit: the summed correlation over its standard deviation under the null hypothesis.
  std::vector<double> zScore;
  /// The detection statistic T: the sum of the channel bits' squared z-scores (the payload bits'
  /// under repetition).
  double statistic = 0.0;
  /// T over the number of channel bits: 1 on average without a watermark.
  double score = 0.0;
  ///@{
  /// An upper bound on the probability that a mesh without this key's watermark is detected at
  /// this result's level: from T and, with a checksum, whether it matches (see
  /// extractWatermark()); its base-10 logarithm is kept as well, since it underflows for strong
  /// watermarks.
  double falseAlarmProbability = 1.0;
  double log10FalseAlarmProbability = 0.0;
  ///@}
  /// Whether the false-alarm bound is at most the threshold asked for.
  bool detected = false;
  /// Whether the watermark is detected and the decoded checksum matches the decoded message, so
  /// the message can be trusted bit for bit: a wrong payload passes the CRC-16 with probability
  /// about 2^-16, and the checksum tries up to L of them for a list of L (see
  /// correlateWatermark()); errors of up to three bits and bursts of up to 16 never pass. Always
  /// false without a checksum. A detection that is not verified is still evidence of the key's
  /// watermark; its message may hold errors.
  bool verified = false;
  /// Where in the decoder's list the payload whose checksum matches was found: 0 for the most
  /// likely payload, -1 when none matched (`bits` is then the most likely one) or the layout has
  /// no checksum.
  Index listRank = -1;
  ///@{
  /// Per patch: its agreement with the decoded message (about 0.9 intact, 0 for noise), and
  /// the share of its vertices that were sampled.
  std::vector<double> patchCorrelation;
  std::vector<double> patchCoverage;
  ///@}
};

/// The changes of the band's spectral coefficients, suspect minus reference: all extraction
/// needs from the meshes. Computing them takes the eigen-solves; correlating them with a key's
/// chips is cheap, so trying many keys costs one measurement.
struct SpectralResidual
{
  /// Per patch, a bandLength x 3 matrix: coefficient k of axis a in row k, column a. Empty for
  /// a patch with no sampled vertex.
  std::vector<Eigen::MatrixXd> coefficients;
  /// Per patch, the mean of the sampling weights over its vertices.
  std::vector<double> coverage;
};

/// How the coefficient changes are measured.
struct ExtractionOptions
{
  /// Remove the part of the change that the reference's own shape explains (see
  /// removeShapeResponse()); only with Departure::ShapeResponse.
  bool removeShapeResponse = true;
  /// Spectra kept from earlier extractions with the same reference and patches, or nullptr.
  /// It must have been reset() for this number of patches.
  SpectrumCache* spectra = nullptr;
};

/// Projects suspect - reference onto each patch's band (see extractWatermark()). The patches run
/// on threads and on the processes of execution.distribution (see distributedFor()); the result
/// depends on neither number, and options.spectra then keeps this process's patches alone.
SpectralResidual measureSpectralResidual(const std::vector<Point3>& reference,
  const std::vector<Point3>& suspect, const MeshGraph& graph,
  const std::vector<std::vector<Index>>& patches, const std::vector<double>& sampled,
  const WatermarkLayout& layout, const ExtractionOptions& options = {},
  const Execution& execution = {}, const SpectrumSolver& solver = defaultSpectrumSolver());

/// Polynomial degree, in the eigenvalue, of the shape response removeShapeResponse() fits.
constexpr Index ShapeResponseDegree = 4;

/**
 * Removes from the band's coefficient changes (`change`, bandLength x 3) what a linear filter of
 * the reference's own shape explains. Smoothing, a residual rotation or scale, and most other
 * whole-shape operations change coefficient k of axis a by sum_b beta_ab(lambda_k) x_bk, where
 * x is the reference's coefficients (`shape`) and beta varies smoothly with the eigenvalue. That
 * change is far larger than the watermark and correlates with no key, but it inflates the
 * noise. It is fitted by least squares, with each beta_ab a Chebyshev polynomial of degree up to
 * ShapeResponseDegree in lambda, and subtracted. The fit uses the data alone, never the chips, so
 * the false-alarm bound stays exact; it has few unknowns (the degree is lowered until there are
 * eight equations per unknown), so it absorbs little of a watermark: on average the share of
 * its energy that the unknowns span, 3 (degree + 1) / bandLength.
 */
void removeShapeResponse(
  Eigen::MatrixXd& change, const Eigen::MatrixXd& shape, const Eigen::VectorXd& eigenvalues);

/// Payloads the decoder lists for the checksum to choose from by default (see
/// correlateWatermark()).
constexpr Index DefaultListSize = 16;

/**
 * Correlates a residual with a key's chips and decides (see extractWatermark()). With a
 * checksum, the payload is the first of the decoder's `listSize` most likely payloads
 * (decodeChannelList()) whose checksum matches, and the most likely one when none does. A
 * list of 1 is plain maximum-likelihood decoding.
 */
ExtractionResult correlateWatermark(const SpectralResidual& residual, const ChipSequence& chips,
  const WatermarkLayout& layout, double falseAlarmThreshold = 1e-6,
  Index listSize = DefaultListSize);

/**
 * Extraction and detection, Ohbuchi et al. (2002), section 2.3, for a suspect with the
 * reference's connectivity.
 *
 * For patch p, axis a and chip k, r = e_(bandStart+k) . (suspect - reference) is the change
 * of the spectral coefficient (e from the reference's spectrum, the same as at embedding). Each
 * channel bit b (WatermarkLayout::channelBitOfChip()) sums q_pb = sum over its chips and the
 * three axes of r p_k (the paper's eq. 10), and the patches add up as Q_b = sum_p w_p q_pb. The
 * weight w_p is the patch's coverage (the mean of `sampled` over its vertices, 1 for all when
 * `sampled` is empty) times min(1, alpha^2 / the mean square of the patch's r): the share of its
 * band's energy an intact watermark would explain, so that a patch drowned by its attack, or by
 * the crosstalk of a crop through it, counts for less (without Departure::PatchWeights the
 * coverage alone, the paper summing its patches alike). A patch with no sampled vertex counts for
 * nothing. The payload is decodeChannel() of the Q_b: under repetition bit b is 1 when Q_b > 0,
 * and under the convolutional code the Q_b are the soft values of a Viterbi search (Q_b is
 * proportional to the log-likelihood ratio when the noise is alike over the band, its mean and
 * its variance both growing with its chips).
 *
 * Detection. Without this key's watermark (no watermark, or another key's), the chips are
 * independent fair +-1 signs given the data (the weights depend on the data alone), so Q_b has
 * mean 0 and variance exactly V_b = sum_p w_p^2 sum s^2 over its chips, where s is the chip's
 * term: r for a chip of one axis, and the sum of the three axes' r without
 * Departure::ChipsPerAxis, whose axes share each chip, and z_b = Q_b / sqrt(V_b) is sub-Gaussian
 * with variance proxy 1 (Hoeffding). The channel bits use disjoint chips, so T = sum_b z_b^2 is
 * dominated by a chi-square variable with m = channelLength() degrees of freedom, and the Chernoff
 * bound P(T >= t) <= (t/m)^(m/2) exp(-(t - m)/2) for t > m is an honest false-alarm probability
 * p_T: it needs no model of the attack, since the noise level is measured from the data.
 *
 * With a checksum, the checksum is evidence too. Flipping the chips of channel bit b flips the
 * sign of Q_b and nothing else, so under the null the signs of the Q_b are fair coins
 * independent of their sizes, and so of T; both decoders commute with flipping the signs of a
 * codeword, so each payload of the decoder's list is uniform and its checksum matches with
 * probability 2^-checksumBits, whatever T is (for soft values without exact ties, which only
 * a suspect with nothing sampled gives, and T is then 0). Detection is then the union of two tests
 * at half the threshold each: p_T alone, and a checksum that matches at list rank r (1 for the most
 * likely payload) with p_T r H_L 2^-checksumBits small, where H_L = 1 + 1/2 + ... + 1/L for a
 * list of L: summed over the ranks, its probability under the null is at most the threshold it
 * is held to. The false-alarm probability reported is the smallest threshold at which the union
 * detects: p_T r H_L 2^(1 - checksumBits) when a checksum matches and 2 p_T when none does (p_T
 * itself without a checksum). The watermark is detected when it is at most
 * `falseAlarmThreshold`, and verified when it is detected and the checksum matches.
 */
ExtractionResult extractWatermark(const std::vector<Point3>& reference,
  const std::vector<Point3>& suspect, const MeshGraph& graph,
  const std::vector<std::vector<Index>>& patches, const std::vector<double>& sampled,
  const ChipSequence& chips, const WatermarkLayout& layout, double falseAlarmThreshold = 1e-6,
  const Execution& execution = {}, const SpectrumSolver& solver = defaultSpectrumSolver());

/// log10 of the Chernoff bound on P(X >= statistic) for X chi-square with `degrees` degrees of
/// freedom; 0 (probability 1) when statistic <= degrees.
double log10ChiSquareTailBound(double statistic, Index degrees);

} // namespace swm

#endif
