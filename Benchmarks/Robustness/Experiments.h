// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmbench_Experiments_h
#define swmbench_Experiments_h

// The experiments of the benchmark: the paper's cases, the attack grid and the timings, and the
// results they give the report.

#include "Robustness.h"
#include "swmAttackTable.h"

#include "vtkSmartPointer.h"

#include "swmJson.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

class vtkPolyData;
class vtkSpectralWatermarkExtract;

namespace swmbench
{

/// One attack of a chain, as the attack table describes it.
using AttackStep = swm::bridge::AttackStep;

/// One attack of the grid at one level.
struct GridAttack
{
  std::string family;
  std::string level; ///< as printed, e.g. "0.3%" or "50"
  double strength;   ///< the x coordinate of the plots; for unordered levels, their rank
  std::vector<AttackStep> steps;
};

/// The grid: the attacks of the 2010 benchmark, and a few more, at their levels.
std::vector<GridAttack> gridAttacks();

/// An attack's name in the grid: its family and its level, as in "cropping 50%".
std::string cellName(const GridAttack& attack);

/// The grid's attacks that Settings::attacks names (all when it names none). Throws
/// CommandError for a name the grid does not have, listing those it has.
std::vector<GridAttack> selectedAttacks(const Settings& settings);

/// Applies the steps in turn; step k of a random attack draws from seed 16 `seed` + k. Throws
/// CommandError on failure.
vtkSmartPointer<vtkPolyData> applyAttack(
  vtkPolyData* mesh, const std::vector<AttackStep>& steps, int seed);

/// What the align -> resample -> extract pipeline of `spectral-watermark extract` found.
struct Extraction
{
  int bitErrors = -1;
  int bits = 0;
  bool detected = false;
  bool verified = false; ///< the checksum matched
  double score = 0.0;
  double log10FalseAlarm = 0.0;
  ///@{
  /// The channel the expected message went through (vtkSpectralWatermarkExtract's Channel
  /// fields; NaN when nothing was sampled): the amplitude's share left, the energy per message
  /// bit over the noise density, the Gaussian channel's capacity, and the gain per quarter of
  /// the band, lowest first.
  double channelGain = std::nan("");
  double ebN0dB = std::nan("");
  double capacityBits = std::nan("");
  std::vector<double> partGain;
  ///@}
  double seconds = 0.0;
  std::string error; ///< the pipeline failed; the bits count as lost
};

/// Reuse `extract` across suspects of one reference: it keeps the reference's spectra.
Extraction extractWatermark(vtkPolyData* reference, vtkPolyData* suspect,
  vtkSpectralWatermarkExtract* extract, const std::string& expected, int threads,
  bool alignPerPatch = false);

/// A case of the paper's section 3 (its experiments), reproduced.
struct PaperCase
{
  std::string name;
  std::string method;     ///< swm::methodName() of the method embedded and read with
  long long vertices = 0; ///< of the suspect
  Extraction found;
};
/// Every case twice: with our method and with the paper's (swm::Method::Ohbuchi2002).
std::vector<PaperCase> runPaperCases(const Settings& settings);

/// One attack of one seed of one protocol on one model.
struct Trial
{
  std::string model;
  std::string protocol;
  int seed = 0;
  std::string family;
  std::string level;
  double strength = 0.0;
  double attackMRMS = 0.0; ///< attacked against watermarked, relative to the diagonal
  Extraction found;
};

/// The watermark a model got under one protocol, over the seeds.
struct Embedding
{
  std::string model;
  std::string protocol;
  long long vertices = 0;
  long long patches = 0;
  long long smallestPatch = 0; ///< vertices
  long long largestPatch = 0;  ///< vertices
  int chipRate = 0;
  double strength = 0.0; ///< beta, set by the protocol
  std::vector<double> mrms;
  std::vector<double> msdm2;
  std::vector<double> embedSeconds;
  std::vector<double> coldExtractSeconds; ///< first extraction: computes the spectra
  std::vector<double> warmExtractSeconds; ///< later extractions of the same reference
};

/// Everything the grid found.
struct GridResults
{
  std::vector<Embedding> embeddings;
  std::vector<Trial> trials;
};
GridResults runGrid(const Settings& settings);

/// An unmarked mesh read with the right key: one model's original under one attack.
struct NullTrial
{
  std::string model;
  int seed = 0;
  std::string family;
  std::string level;
  Extraction found;
};

/// Each model's original, attacked by every attack of the grid with each seed, and read
/// against a reference of that model watermarked at the geometric protocol's strength (taken
/// from `grid` when it has it, calibrated otherwise), with that reference's key.
std::vector<NullTrial> runNull(const Settings& settings, const GridResults& grid);

/// Embed and extract wall times for the paper's horse case, at 1 and 2 threads.
nlohmann::json runTiming(const Settings& settings);

} // namespace swmbench

#endif
