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
  parallelFor(patchCount, execution,
    [&](Index p)
    {
      const std::vector<Index>& patch = patches[p];
      double hits = 0.0;
      for (const Index v : patch)
      {
        hits += sampled.empty() ? 1.0 : sampled[v];
      }
      residual.coverage[p] = hits / static_cast<double>(patch.size());
      if (residual.coverage[p] <= 0.0)
      {
        return;
      }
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
      if (options.removeShapeResponse && layout.method != Method::Ohbuchi2002)
      {
        removeShapeResponse(residual.coefficients[p], band.transpose() * shape,
          spectrum.values.segment(layout.bandStart, length));
      }
    });
  return residual;
}

namespace
{

/// Each patch's weight: its coverage, times the share of its band's energy an intact watermark
/// would explain (alpha^2 per term), so that a patch drowned by its attack, or by a crop's
/// crosstalk, counts for less. Both depend on the data alone, never on the chips. The paper sums
/// its patches alike (eq. 10): its method keeps the coverage alone.
std::vector<double> patchWeights(const std::vector<double>& coverage,
  const std::vector<std::vector<double>>& energy, const WatermarkLayout& layout)
{
  const Index terms = (layout.method == Method::Ohbuchi2002 ? 1 : 3) * layout.bandLength();
  std::vector<double> weight(coverage.size(), 0.0);
  for (size_t p = 0; p < coverage.size(); ++p)
  {
    double total = 0.0;
    for (const double e : energy[p])
    {
      total += e;
    }
    const double meanSquare = total / static_cast<double>(terms);
    const double explained = meanSquare > 0.0 && layout.method != Method::Ohbuchi2002
      ? std::min(1.0, layout.alpha * layout.alpha / meanSquare)
      : 1.0;
    weight[p] = coverage[p] * explained;
  }
  return weight;
}

} // namespace

ExtractionResult correlateWatermark(const SpectralResidual& residual, const ChipSequence& chips,
  const WatermarkLayout& layout, double falseAlarmThreshold)
{
  if (!(layout.alpha > 0.0) || layout.messageLength <= 0 ||
    (layout.checksumBits != 0 && layout.checksumBits != ChecksumBits))
  {
    throw Error("the watermark layout is invalid");
  }
  const Index m = layout.payloadLength();
  const Index length = layout.bandLength();
  const Index patchCount = static_cast<Index>(residual.coverage.size());
  const std::vector<double>& coverage = residual.coverage;
  // Per patch: the bit correlations q and the sums of squares behind their variance.
  std::vector<std::vector<double>> q(patchCount, std::vector<double>(m, 0.0));
  std::vector<std::vector<double>> energy(patchCount, std::vector<double>(m, 0.0));
  for (Index p = 0; p < patchCount; ++p)
  {
    if (coverage[p] <= 0.0)
    {
      continue;
    }
    const Eigen::MatrixXd& r = residual.coefficients[p];
    if (layout.method == Method::Ohbuchi2002)
    {
      // One chip for the three axes (eq. 5): its term is the sum of the axes' changes.
      const std::vector<std::int8_t> sequence = chips.chips(p, layout.chipAxis(0), length);
      for (Index k = 0; k < length; ++k)
      {
        const Index b = layout.bitOfChip(k);
        const double term = r(k, 0) + r(k, 1) + r(k, 2);
        q[p][b] += term * sequence[k];
        energy[p][b] += term * term;
      }
      continue;
    }
    for (int axis = 0; axis < 3; ++axis)
    {
      const std::vector<std::int8_t> sequence = chips.chips(p, axis, length);
      for (Index k = 0; k < length; ++k)
      {
        const Index b = layout.bitOfChip(k);
        q[p][b] += r(k, axis) * sequence[k];
        energy[p][b] += r(k, axis) * r(k, axis);
      }
    }
  }

  ExtractionResult result;
  result.bits.assign(m, false);
  result.correlation.assign(m, 0.0);
  result.confidence.assign(m, 0.0);
  result.zScore.assign(m, 0.0);
  result.patchCoverage = coverage;
  result.patchCorrelation.assign(patchCount, 0.0);
  const std::vector<double> weight = patchWeights(coverage, energy, layout);
  double weightSum = 0.0;
  Index contributing = 0;
  for (Index p = 0; p < patchCount; ++p)
  {
    weightSum += weight[p];
    contributing += coverage[p] > 0.0 ? 1 : 0;
  }
  // Every bit has chipRate chips on each of 3 axes in each contributing patch (one term for the
  // three axes under the paper's method).
  const Index axisTerms = layout.method == Method::Ohbuchi2002 ? 1 : 3;
  const double terms = static_cast<double>(axisTerms * layout.chipRate * contributing);
  const double intact = layout.alpha * 3.0 * static_cast<double>(layout.chipRate) * weightSum;
  for (Index b = 0; b < m; ++b)
  {
    double sum = 0.0;
    double variance = 0.0;
    for (Index p = 0; p < patchCount; ++p)
    {
      sum += weight[p] * q[p][b];
      variance += weight[p] * weight[p] * energy[p][b];
    }
    result.bits[b] = sum > 0.0;
    result.correlation[b] = intact > 0.0 ? sum / intact : 0.0;
    if (variance > 0.0)
    {
      result.zScore[b] = sum / std::sqrt(variance);
      result.confidence[b] = std::abs(result.zScore[b]) / std::sqrt(terms);
    }
    result.statistic += result.zScore[b] * result.zScore[b];
  }
  for (Index p = 0; p < patchCount; ++p)
  {
    double agreement = 0.0;
    for (Index b = 0; b < m; ++b)
    {
      agreement += (result.bits[b] ? 1.0 : -1.0) * q[p][b];
    }
    result.patchCorrelation[p] =
      agreement / (layout.alpha * 3.0 * static_cast<double>(layout.chipRate * m));
  }
  result.score = result.statistic / static_cast<double>(m);
  result.log10FalseAlarmProbability = log10ChiSquareTailBound(result.statistic, m);
  result.falseAlarmProbability = std::pow(10.0, result.log10FalseAlarmProbability);
  result.detected = result.log10FalseAlarmProbability <= std::log10(falseAlarmThreshold);
  result.message.assign(result.bits.begin(), result.bits.begin() + layout.messageLength);
  result.verified = result.detected && layout.checksumBits > 0 && checksumMatches(result.bits);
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
