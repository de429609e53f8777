// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/watermark/Embedding.h"

#include "swm/metrics/SurfaceDistance.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace swm
{

std::vector<double> seamTaper(const MeshGraph& graph, const std::vector<Index>& patch)
{
  std::unordered_map<Index, Index> local;
  local.reserve(patch.size());
  for (Index i = 0; i < static_cast<Index>(patch.size()); ++i)
  {
    local.emplace(patch[i], i);
  }
  // Hops from the nearest vertex that has a neighbour outside the patch.
  std::vector<Index> hops(patch.size(), -1);
  std::vector<Index> front;
  for (Index i = 0; i < static_cast<Index>(patch.size()); ++i)
  {
    for (const MeshGraph::Neighbour& w : graph.neighbours(patch[i]))
    {
      if (local.find(w.vertex) == local.end())
      {
        hops[i] = 0;
        front.push_back(i);
        break;
      }
    }
  }
  for (Index ring = 1; !front.empty() && ring < SeamTaperRings; ++ring)
  {
    std::vector<Index> next;
    for (const Index i : front)
    {
      for (const MeshGraph::Neighbour& w : graph.neighbours(patch[i]))
      {
        const auto j = local.find(w.vertex);
        if (j != local.end() && hops[j->second] < 0)
        {
          hops[j->second] = ring;
          next.push_back(j->second);
        }
      }
    }
    front.swap(next);
  }
  std::vector<double> weights(patch.size(), 1.0);
  for (size_t i = 0; i < patch.size(); ++i)
  {
    if (hops[i] >= 0)
    {
      weights[i] = static_cast<double>(hops[i] + 1) / static_cast<double>(SeamTaperRings + 1);
    }
  }
  return weights;
}

Spectrum patchSpectrum(const MeshGraph& graph, const std::vector<Index>& patch,
  const WatermarkLayout& layout, const SpectrumSolver& solver)
{
  return solver.lowest(kirchhoffMatrix(graph, patch), layout.coefficientCount());
}

EmbeddingResult embedWatermark(const std::vector<Point3>& points, const MeshGraph& graph,
  const std::vector<std::vector<Index>>& patches, const Bits& message, const ChipSequence& chips,
  const WatermarkLayout& layout, const Execution& execution, const SpectrumSolver& solver)
{
  if (static_cast<Index>(message.size()) != layout.messageLength)
  {
    throw Error("the message has " + std::to_string(message.size()) + " bits, the layout " +
      std::to_string(layout.messageLength));
  }
  if (!(layout.alpha > 0.0))
  {
    throw Error("the watermark amplitude must be positive");
  }
  if (layout.checksumBits != 0 && layout.checksumBits != ChecksumBits)
  {
    throw Error("the checksum has " + std::to_string(ChecksumBits) + " bits or none");
  }
  checkCapacity(layout, patches);
  const Bits channel = layout.channelBits(message);
  checkPatchesConnected(graph, patches);

  EmbeddingResult result;
  result.points = points;
  result.patches.resize(patches.size());
  const Index length = layout.bandLength();
  // Each patch's displacement, kept apart until every patch has one: the patches may be spread
  // over processes, which send their displacements rather than their moved points.
  std::vector<Eigen::MatrixXd> displacements(patches.size());
  std::vector<double> costs;
  for (const std::vector<Index>& patch : patches)
  {
    costs.push_back(static_cast<double>(patch.size()));
  }
  distributedFor(
    costs, execution,
    [&](Index p)
    {
      const std::vector<Index>& patch = patches[p];
      const Spectrum spectrum = patchSpectrum(graph, patch, layout, solver);
      const auto band = spectrum.vectors.middleCols(layout.bandStart, length);
      // Windowed synthesis: the eigenvector combination fades out over the patch's outer rings
      // (the paper's plain eq. 7 has the window 1 everywhere).
      const std::vector<double> taper = layout.windowedSynthesis()
        ? seamTaper(graph, patch)
        : std::vector<double>(patch.size(), 1.0);
      const Eigen::Map<const Eigen::VectorXd> w(taper.data(), static_cast<Index>(taper.size()));
      Eigen::MatrixXd& displacement = displacements[p];
      displacement.resize(static_cast<Index>(patch.size()), 3);
      for (int axis = 0; axis < 3; ++axis)
      {
        const std::vector<std::int8_t> sequence = chips.chips(p, layout.chipAxis(axis), length);
        Eigen::VectorXd coefficients(length);
        for (Index k = 0; k < length; ++k)
        {
          const double bit = channel[layout.channelBitOfChip(k)] ? 1.0 : -1.0;
          coefficients[k] = layout.alpha * bit * sequence[k];
        }
        displacement.col(axis) = w.asDiagonal() * (band * coefficients);
      }
      result.patches[p].vertices = static_cast<Index>(patch.size());
      result.patches[p].highestEigenvalue = spectrum.values[spectrum.size() - 1];
    },
    [&](Index p)
    {
      std::vector<double> values(
        displacements[p].data(), displacements[p].data() + displacements[p].size());
      values.push_back(result.patches[p].highestEigenvalue);
      return values;
    },
    [&](Index p, const std::vector<double>& values)
    {
      const Index rows = static_cast<Index>(patches[p].size());
      if (static_cast<Index>(values.size()) != 3 * rows + 1)
      {
        throw Error("a process sent a displacement of another size than its patch");
      }
      displacements[p] = Eigen::Map<const Eigen::MatrixXd>(values.data(), rows, 3);
      result.patches[p].vertices = rows;
      result.patches[p].highestEigenvalue = values.back();
    });
  // Patches are disjoint, so the order in which they are added does not matter.
  for (size_t p = 0; p < patches.size(); ++p)
  {
    for (Index i = 0; i < static_cast<Index>(patches[p].size()); ++i)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        result.points[patches[p][i]][axis] += displacements[p](i, axis);
      }
    }
    displacements[p] = Eigen::MatrixXd();
  }
  return result;
}

std::vector<Point3> scaledDisplacement(
  const std::vector<Point3>& original, const std::vector<Point3>& watermarked, double scale)
{
  if (original.size() != watermarked.size())
  {
    throw Error("the watermarked mesh has another number of points than the original");
  }
  std::vector<Point3> result(original.size());
  for (size_t i = 0; i < original.size(); ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      result[i][a] = original[i][a] + scale * (watermarked[i][a] - original[i][a]);
    }
  }
  return result;
}

double scaleForTargetMRMS(const SurfaceMesh& original, const std::vector<Point3>& watermarked,
  double target, double tolerance, const Execution& execution)
{
  if (!(target > 0.0) || !std::isfinite(target))
  {
    throw Error("the target MRMS must be a positive fraction of the bounding-box diagonal");
  }
  if (original.points.size() != watermarked.size() ||
    std::equal(original.points.begin(), original.points.end(), watermarked.begin()))
  {
    throw Error("the watermark moves no vertex, so no strength reaches the target MRMS");
  }
  SurfaceDistanceOptions options;
  options.execution.threads = execution.threads;
  SurfaceMesh moved;
  moved.polygons = original.polygons;
  const auto mrmsAt = [&](double scale)
  {
    moved.points = scaledDisplacement(original.points, watermarked, scale);
    return surfaceDistance(original, moved, options).relativeMRMS();
  };
  double scale = 1.0;
  double value = mrmsAt(scale);
  // MRMS is nearly proportional to the scale: each step rescales by the remaining ratio.
  for (int step = 0; step < 6 && std::abs(value / target - 1.0) > tolerance; ++step)
  {
    scale *= target / value;
    value = mrmsAt(scale);
  }
  return scale;
}

} // namespace swm
