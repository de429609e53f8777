// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/watermark/Extraction.h"

#include "swm/watermark/Embedding.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>

namespace swm
{

void removeShapeResponse(
  Eigen::MatrixXd& change, const Eigen::MatrixXd& shape, const Eigen::VectorXd& eigenvalues)
{
  const Index length = change.rows();
  // Enough equations per unknown that the fit cannot absorb much of a watermark.
  Index degree = ShapeResponseDegree;
  while (degree >= 0 && 3 * (degree + 1) * 8 > length)
  {
    --degree;
  }
  if (degree < 0)
  {
    return;
  }
  const double low = eigenvalues.minCoeff();
  const double high = eigenvalues.maxCoeff();
  Eigen::MatrixXd design(length, 3 * (degree + 1));
  for (Index k = 0; k < length; ++k)
  {
    // Chebyshev polynomials of the eigenvalue, mapped to [-1, 1].
    const double t = high > low ? 2.0 * (eigenvalues[k] - low) / (high - low) - 1.0 : 0.0;
    double previous = 1.0;
    double current = t;
    for (Index j = 0; j <= degree; ++j)
    {
      const double chebyshev = j == 0 ? 1.0 : (j == 1 ? t : 2.0 * t * current - previous);
      if (j >= 2)
      {
        previous = current;
        current = chebyshev;
      }
      for (int axis = 0; axis < 3; ++axis)
      {
        design(k, axis * (degree + 1) + j) = chebyshev * shape(k, axis);
      }
    }
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> fit(design);
  for (int axis = 0; axis < 3; ++axis)
  {
    change.col(axis) -= design * fit.solve(change.col(axis));
  }
}

double log10ChiSquareTailBound(double statistic, Index degrees)
{
  const double m = static_cast<double>(degrees);
  if (!(statistic > m))
  {
    return 0.0;
  }
  const double naturalLog = 0.5 * m * std::log(statistic / m) - 0.5 * (statistic - m);
  return std::min(0.0, naturalLog / std::log(10.0));
}

SpectralResidual measureSpectralResidual(const std::vector<Point3>& reference,
  const std::vector<Point3>& suspect, const MeshGraph& graph,
  const std::vector<std::vector<Index>>& patches, const std::vector<double>& sampled,
  const WatermarkLayout& layout, const ExtractionOptions& options, const Execution& execution,
  const SpectrumSolver& solver)
{
  if (suspect.size() != reference.size())
  {
    throw Error("the suspect has " + std::to_string(suspect.size()) + " points and the reference " +
      std::to_string(reference.size()));
  }
  if (!sampled.empty() && sampled.size() != reference.size())
  {
    throw Error("the sampling weights do not match the points");
  }
  checkCapacity(layout, patches);
  const Index length = layout.bandLength();
  const Index patchCount = static_cast<Index>(patches.size());
  if (options.spectra && options.spectra->size() != patchCount)
  {
    throw Error("the spectrum cache was prepared for another number of patches");
  }
  SpectralResidual residual;
  residual.coefficients.resize(patchCount);
  residual.coverage.assign(patchCount, 0.0);
  // A patch with no sampled vertex costs nothing, so it weighs nothing when the patches are
  // spread over processes.
  std::vector<double> costs(patchCount, 0.0);
  for (Index p = 0; p < patchCount; ++p)
  {
    double hits = 0.0;
    for (const Index v : patches[p])
    {
      hits += sampled.empty() ? 1.0 : sampled[v];
    }
    residual.coverage[p] = hits / static_cast<double>(patches[p].size());
    costs[p] = residual.coverage[p] > 0.0 ? static_cast<double>(patches[p].size()) : 0.0;
  }
  distributedFor(
    costs, execution,
    [&](Index p)
    {
      if (residual.coverage[p] <= 0.0)
      {
        return;
      }
      const std::vector<Index>& patch = patches[p];
      const auto compute = [&] { return patchSpectrum(graph, patch, layout, solver); };
      const std::shared_ptr<const Spectrum> kept = options.spectra
        ? options.spectra->get(p, compute)
        : std::make_shared<const Spectrum>(compute());
      const Spectrum& spectrum = *kept;
      Eigen::MatrixXd delta(static_cast<Index>(patch.size()), 3);
      Eigen::MatrixXd shape(static_cast<Index>(patch.size()), 3);
      for (Index i = 0; i < static_cast<Index>(patch.size()); ++i)
      {
        for (int axis = 0; axis < 3; ++axis)
        {
          delta(i, axis) = suspect[patch[i]][axis] - reference[patch[i]][axis];
          shape(i, axis) = reference[patch[i]][axis];
        }
      }
      const auto band = spectrum.vectors.middleCols(layout.bandStart, length);
      residual.coefficients[p] = band.transpose() * delta;
      if (options.removeShapeResponse && layout.departures.has(Departure::ShapeResponse))
      {
        removeShapeResponse(residual.coefficients[p], band.transpose() * shape,
          spectrum.values.segment(layout.bandStart, length));
      }
    },
    [&](Index p)
    {
      const Eigen::MatrixXd& c = residual.coefficients[p];
      return std::vector<double>(c.data(), c.data() + c.size());
    },
    [&](Index p, const std::vector<double>& values)
    {
      if (!values.empty() && static_cast<Index>(values.size()) != 3 * length)
      {
        throw Error("a process sent a spectral residual of another size than the band");
      }
      if (!values.empty())
      {
        residual.coefficients[p] = Eigen::Map<const Eigen::MatrixXd>(values.data(), length, 3);
      }
    });
  return residual;
}

namespace
{

/// A patch's weight: its coverage, times the share of its band's energy an intact watermark
/// would explain (alpha^2 per term), so that a patch drowned by its attack, or by a crop's
/// crosstalk, counts for less. Both depend on the data alone, never on the chips. The paper sums
/// its patches alike (eq. 10): without Departure::PatchWeights the coverage alone counts.
double patchWeight(const Eigen::MatrixXd& r, double coverage, const WatermarkLayout& layout)
{
  const double meanSquare = r.squaredNorm() / static_cast<double>(r.size());
  return meanSquare > 0.0 && layout.departures.has(Departure::PatchWeights)
    ? coverage * std::min(1.0, layout.alpha * layout.alpha / meanSquare)
    : coverage;
}

/// Per channel bit: the weighted correlation sum Q, its z-score and its normalised values.
struct ChannelReading
{
  std::vector<double> sum;
  std::vector<double> zScore;
  std::vector<double> correlation;
  std::vector<double> confidence;
  double statistic = 0.0;
};

/// Per patch and channel bit: the weighted correlation, the weighted sum of squares behind its
/// variance, and what an intact watermark would give.
struct ChannelSums
{
  std::vector<std::vector<double>> q;
  std::vector<std::vector<double>> energy;
  std::vector<std::vector<double>> intact;
};

ChannelReading readChannel(
  const ChannelSums& sums, const std::vector<double>& coverage, const WatermarkLayout& layout)
{
  const Index length = layout.channelLength();
  Index contributing = 0;
  for (const double c : coverage)
  {
    contributing += c > 0.0 ? 1 : 0;
  }
  // A channel bit has chipsOfChannelBit() chips on each of 3 axes in each contributing patch (one
  // term for the three axes when they share their chips).
  const double axisTerms = layout.departures.has(Departure::ChipsPerAxis) ? 3.0 : 1.0;
  ChannelReading reading;
  reading.sum.assign(length, 0.0);
  reading.zScore.assign(length, 0.0);
  reading.correlation.assign(length, 0.0);
  reading.confidence.assign(length, 0.0);
  for (Index b = 0; b < length; ++b)
  {
    double variance = 0.0;
    double intact = 0.0;
    for (size_t p = 0; p < coverage.size(); ++p)
    {
      reading.sum[b] += sums.q[p][b];
      variance += sums.energy[p][b];
      intact += sums.intact[p][b];
    }
    reading.correlation[b] = intact > 0.0 ? reading.sum[b] / intact : 0.0;
    if (variance > 0.0)
    {
      const double chipCount = static_cast<double>(layout.chipsOfChannelBit(b));
      reading.zScore[b] = reading.sum[b] / std::sqrt(variance);
      reading.confidence[b] = std::abs(reading.zScore[b]) /
        std::sqrt(axisTerms * chipCount * static_cast<double>(contributing));
    }
    reading.statistic += reading.zScore[b] * reading.zScore[b];
  }
  return reading;
}

/// Correlates each patch's coefficient changes with its chips (see extractWatermark()).
ChannelSums channelSums(
  const SpectralResidual& residual, const ChipSequence& chips, const WatermarkLayout& layout)
{
  const Index channelBits = layout.channelLength();
  const Index length = layout.bandLength();
  const Index patchCount = static_cast<Index>(residual.coverage.size());
  ChannelSums sums;
  sums.q.assign(patchCount, std::vector<double>(channelBits, 0.0));
  sums.energy = sums.q;
  sums.intact = sums.q;
  for (Index p = 0; p < patchCount; ++p)
  {
    if (residual.coverage[p] <= 0.0)
    {
      continue;
    }
    const Eigen::MatrixXd& r = residual.coefficients[p];
    const double weight = patchWeight(r, residual.coverage[p], layout);
    if (!layout.departures.has(Departure::ChipsPerAxis))
    {
      // One chip for the three axes (eq. 5): its term is the sum of the axes' changes.
      const std::vector<std::int8_t> sequence = chips.chips(p, layout.chipAxis(0), length);
      for (Index k = 0; k < length; ++k)
      {
        const Index b = layout.channelBitOfChip(k);
        const double term = weight * (r(k, 0) + r(k, 1) + r(k, 2));
        sums.q[p][b] += term * sequence[k];
        sums.energy[p][b] += term * term;
        sums.intact[p][b] += 3.0 * layout.alpha * weight;
      }
      continue;
    }
    for (int axis = 0; axis < 3; ++axis)
    {
      const std::vector<std::int8_t> sequence = chips.chips(p, axis, length);
      for (Index k = 0; k < length; ++k)
      {
        const Index b = layout.channelBitOfChip(k);
        const double term = weight * r(k, axis);
        sums.q[p][b] += term * sequence[k];
        sums.energy[p][b] += term * term;
        sums.intact[p][b] += layout.alpha * weight;
      }
    }
  }
  return sums;
}

/// The per-bit values of the payload: the channel's own under repetition. Under the
/// convolutional code, bit i's are those of the two channel bits the encoder emits at its step,
/// each signed by its agreement with the decoded codeword, and signed by the bit's value as a
/// repeated bit's are: an intact bit reads like a repeated one, and a step where the channel
/// disagrees with the decoded message reads with the opposite sign.
void readPayloadBits(const ChannelReading& channel, const Bits& codeword, ExtractionResult& result,
  const WatermarkLayout& layout)
{
  const Index m = layout.payloadLength();
  result.correlation.assign(m, 0.0);
  result.confidence.assign(m, 0.0);
  result.zScore.assign(m, 0.0);
  if (layout.code == ChannelCode::Repetition)
  {
    result.correlation = channel.correlation;
    result.confidence = channel.confidence;
    result.zScore = channel.zScore;
    return;
  }
  for (Index i = 0; i < m; ++i)
  {
    const double value = result.bits[i] ? 1.0 : -1.0;
    for (const Index j : { 2 * i, 2 * i + 1 })
    {
      const double agreement = codeword[j] ? 1.0 : -1.0;
      result.correlation[i] += 0.5 * value * agreement * channel.correlation[j];
      result.zScore[i] += value * agreement * channel.zScore[j] / std::sqrt(2.0);
      result.confidence[i] += 0.5 * channel.confidence[j];
    }
  }
}

/// 1 + 1/2 + ... + 1/n.
double harmonicNumber(Index n)
{
  double sum = 0.0;
  for (Index r = 1; r <= n; ++r)
  {
    sum += 1.0 / static_cast<double>(r);
  }
  return sum;
}

} // namespace

ExtractionResult correlateWatermark(const SpectralResidual& residual, const ChipSequence& chips,
  const WatermarkLayout& layout, double falseAlarmThreshold, Index listSize)
{
  if (!(layout.alpha > 0.0) || layout.messageLength <= 0 ||
    (layout.checksumBits != 0 && layout.checksumBits != ChecksumBits) ||
    layout.bandLength() < layout.channelLength())
  {
    throw Error("the watermark layout is invalid");
  }
  const Index m = layout.payloadLength();
  const Index channelBits = layout.channelLength();
  const Index patchCount = static_cast<Index>(residual.coverage.size());
  const ChannelSums sums = channelSums(residual, chips, layout);
  const ChannelReading channel = readChannel(sums, residual.coverage, layout);
  ExtractionResult result;
  // Q_b is proportional to the log-likelihood ratio of channel bit b when the noise is alike
  // over the band: its mean and its variance both grow with its chips.
  const std::vector<Bits> candidates =
    decodeChannelList(layout.code, channel.sum, m, layout.checksumBits > 0 ? listSize : 1);
  result.listRank = layout.checksumBits > 0 ? firstMatchingChecksum(candidates) : -1;
  result.bits = candidates[static_cast<size_t>(std::max<Index>(result.listRank, 0))];
  const Bits codeword = encodeChannel(layout.code, result.bits);
  readPayloadBits(channel, codeword, result, layout);
  result.patchCoverage = residual.coverage;
  result.patchCorrelation.assign(patchCount, 0.0);
  for (Index p = 0; p < patchCount; ++p)
  {
    double agreement = 0.0;
    double intact = 0.0;
    for (Index b = 0; b < channelBits; ++b)
    {
      agreement += (codeword[b] ? 1.0 : -1.0) * sums.q[p][b];
      intact += sums.intact[p][b];
    }
    result.patchCorrelation[p] = intact > 0.0 ? agreement / intact : 0.0;
  }
  result.statistic = channel.statistic;
  result.score = result.statistic / static_cast<double>(channelBits);
  const double log10Energy = log10ChiSquareTailBound(result.statistic, channelBits);
  const bool checksumOk = result.listRank >= 0;
  // With a checksum, detection is the union of two tests at half the threshold each: the energy
  // alone, and the energy with a checksum that matches at list rank r, which a mesh without the
  // watermark gives with probability at most 2^-checksumBits at each rank and any energy, so the
  // second test pays r H_L for looking down a list of L (see extractWatermark()).
  const double log10ListFactor = checksumOk
    ? std::log10(static_cast<double>(result.listRank + 1) * harmonicNumber(listSize))
    : 0.0;
  result.log10FalseAlarmProbability = layout.checksumBits == 0 ? log10Energy
    : checksumOk
    ? std::min(0.0,
        log10Energy + (1.0 - static_cast<double>(layout.checksumBits)) * std::log10(2.0) +
          log10ListFactor)
    : std::min(0.0, log10Energy + std::log10(2.0));
  result.falseAlarmProbability = std::pow(10.0, result.log10FalseAlarmProbability);
  result.detected = result.log10FalseAlarmProbability <= std::log10(falseAlarmThreshold);
  result.message.assign(result.bits.begin(), result.bits.begin() + layout.messageLength);
  result.verified = result.detected && checksumOk;
  return result;
}

ExtractionResult extractWatermark(const std::vector<Point3>& reference,
  const std::vector<Point3>& suspect, const MeshGraph& graph,
  const std::vector<std::vector<Index>>& patches, const std::vector<double>& sampled,
  const ChipSequence& chips, const WatermarkLayout& layout, double falseAlarmThreshold,
  const Execution& execution, const SpectrumSolver& solver)
{
  return correlateWatermark(measureSpectralResidual(reference, suspect, graph, patches, sampled,
                              layout, ExtractionOptions(), execution, solver),
    chips, layout, falseAlarmThreshold);
}

} // namespace swm
