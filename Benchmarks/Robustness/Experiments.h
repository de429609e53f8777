// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmbench_Experiments_h
#define swmbench_Experiments_h

// The experiments of the benchmark: the paper's cases, the attack grid and the timings, and the
// results they give the report.

#include "Robustness.h"
#include "swmAttackTable.h"

#include "swm/Departures.h"
#include "swm/Method.h"

#include "vtkSmartPointer.h"

#include "swmJson.h"

#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

class vtkPolyData;
class vtkSpectralWatermarkExtract;

namespace swm
{
class SpectrumSolver;
}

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

/// Quadric simplification of `mesh` to about `vertices` vertices.
AttackStep simplifyTo(vtkPolyData* mesh, double vertices);

/// Implicit remeshing at the mesh's own resolution: every vertex moved, the connectivity new.
extern const AttackStep FullRemesh;

/// The paper's remeshing, as near as this project can come to MeshToSS, which fits a
/// subdivision surface and samples it anew: FullRemesh, then quadric simplification to
/// `vertices` of the mesh that FullRemesh made, `remeshed`.
std::vector<AttackStep> remeshTo(vtkPolyData* remeshed, double vertices);

/// A random similarity transform (the attack table's "similarity").
extern const AttackStep Similarity;

/// A crop of `fraction` of the area.
AttackStep crop(const char* fraction);

/// The transform that undoes the similarity an attack chain ended with: the paper's manual
/// coarse alignment, done perfectly. Throws CommandError when the chain ended otherwise.
std::array<double, 16> undoSimilarity(vtkPolyData* attacked);

/// A 64-bit message drawn from the seed, as 0x and 16 hexadecimal digits.
std::string randomMessage(int seed);

/// Applies the steps in turn; step k of a random attack draws from seed 16 `seed` + k. Throws
/// CommandError on failure.
vtkSmartPointer<vtkPolyData> applyAttack(
  vtkPolyData* mesh, const std::vector<AttackStep>& steps, int seed);

/// A watermarked mesh, its reference, and how long the embedding took.
struct Watermarked
{
  vtkSmartPointer<vtkPolyData> mesh;
  vtkSmartPointer<vtkPolyData> reference;
  double seconds = 0.0;
};

/// What an embedding follows besides the method: the paper choices of both filters
/// (PaperChoices), and an MRMS to scale the strength to (TargetMRMS; 0 keeps the strength).
struct EmbedChoice
{
  std::string paperChoices;
  double targetMRMS = 0.0;
};

/// Patches, then the embedding, as `spectral-watermark embed` runs them; PatchSize and ChipRate
/// 0 choose them from the mesh. Throws CommandError on failure.
Watermarked embed(vtkPolyData* mesh, long long patchSize, long long maximumPatches,
  const std::string& key, const std::string& message, int chipRate, double strength, int threads,
  int channelCode, swm::Method method = swm::Method::SpectralWatermark,
  const EmbedChoice& choice = {});

/// The distortion of a mesh against its original (vtkMeshDistortion).
struct Distortion
{
  double mrms = 0.0;
  double msdm2 = std::nan(""); ///< only when asked for
};
Distortion measure(vtkPolyData* reference, vtkPolyData* distorted, bool perceptual, int threads,
  double samplesPerTriangle = 10.0);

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
  ///@{
  /// The alignment's fit (vtkMeshAlignPowell's fields): its own error, and the paper's eq. 9
  /// error over the rays that hit, with the share that hit; NaN where the pipeline failed first.
  double alignmentError = std::nan("");
  double equation9Error = std::nan("");
  double equation9HitFraction = std::nan("");
  ///@}
  double seconds = 0.0;
  std::string error; ///< the pipeline failed; the bits count as lost
};

/// How extractWatermark() aligns: by default as `spectral-watermark extract` does.
struct AlignmentChoice
{
  bool perPatch = false;
  /// Start the fine step from this suspect-to-reference transform (CoarseMode INITIAL, the
  /// paper's manual coarse alignment) rather than from the moments.
  const std::array<double, 16>* initialTransform = nullptr;
  /// The align and extract filters' PaperChoices (see swm::Departure).
  std::string paperChoices;
};

/// Reuse `extract` across suspects of one reference: it keeps the reference's spectra.
Extraction extractWatermark(vtkPolyData* reference, vtkPolyData* suspect,
  vtkSpectralWatermarkExtract* extract, const std::string& expected, int threads,
  const AlignmentChoice& alignment = {});

/// A case of the paper's section 3 (its experiments), reproduced.
struct PaperCase
{
  std::string figure; ///< the paper's figure it reproduces, or where it goes beyond the paper
  std::string name;
  std::string method;     ///< swm::methodName() of the method embedded and read with
  long long vertices = 0; ///< of the suspect
  Extraction found;
  std::string paperResult; ///< what the paper reports for the case, where this project has it
};

/// One eigen-solve of the paper's Table 1 or Table 2, or of its Fig. 5 domain, on this machine
/// at one thread (the paper's machine had one CPU).
struct SpectrumTiming
{
  std::string table;      ///< "Table 1", "Table 2" or "Fig. 5"
  std::string mesh;       ///< how the matrix's mesh was made
  long long vertices = 0; ///< the matrix's rows
  long long pairs = 0;
  std::string solver; ///< swm::SpectrumSolver::name()
  double seconds = 0.0;
  double residual = 0.0;              ///< max ||K v - lambda v|| / ||K|| over the pairs
  double paperSeconds = std::nan(""); ///< the paper's time on its machine, where it is known
};

/// The paper's Fig. 5: one domain of the simplified horse, watermarked at one strength and read
/// back untouched.
struct DomainEmbedding
{
  std::string method;
  double strength = 0.0;
  long long vertices = 0;
  long long patches = 0;
  int chipRate = 0;
  double mrms = 0.0;
  double msdm2 = 0.0;
  double embedSeconds = 0.0;
  Extraction found;
};

/// Everything the paper's part found.
struct PaperResults
{
  std::vector<PaperCase> cases;
  std::vector<SpectrumTiming> spectra;
  std::vector<DomainEmbedding> domain;
};

/// The paper's experiments: every case and Fig. 5 twice, with our method and with the paper's
/// (swm::Method::Ohbuchi2002), and the eigen-solve times of its Tables 1 and 2.
PaperResults runPaper(const Settings& settings);

/// The eigen-solves of the paper's Tables 1 and 2 on the bundled bunny simplified to the
/// paper's sizes (only the smallest under --quick).
std::vector<SpectrumTiming> runPaperSpectra(const Settings& settings);

/// The eigen-solve of the `pairs` lowest pairs (at most all but one) of the Kirchhoff matrix of
/// `mesh`'s largest connected component by `solver`, timed and printed.
SpectrumTiming timeSpectrum(const std::string& table, const std::string& meshName,
  vtkPolyData* mesh, long long pairs, const swm::SpectrumSolver& solver);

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

/// One case of the ablation, read once with every departure and once with one of them replaced
/// by the paper's choice.
struct AblationTrial
{
  /// The swm::departureName() replaced by the paper's choice; empty for the default, which has
  /// every departure.
  std::string departure;
  std::string group; ///< the embedding: "Fig. 6 horse", "Fig. 7 bunny", "grid spot", ...
  std::string attack;
  int seed = 0;
  long long vertices = 0; ///< of the suspect
  double mrms = 0.0;      ///< the watermarked mesh's, against the original
  double embedSeconds = 0.0;
  Extraction found;
};

/// The departures the ablation replaces one at a time (all but seed-direction, which acts only
/// on seeds given by the user, and no case gives any).
std::vector<swm::Departure> ablatedDepartures();

/// The ablation: the paper's Fig. 6 and 7 cases and seven cells of the grid at the geometric
/// protocol's MRMS, on the horse (when given), the bunny and spot, for each of
/// Settings::ablationSeeds seeds, with the default and with each of ablatedDepartures() replaced
/// by the paper's choice.
std::vector<AblationTrial> runAblation(const Settings& settings);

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
