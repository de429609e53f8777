#ifndef swmcli_Bench_h
#define swmcli_Bench_h

// The robustness and speed benchmark of `spectral-watermark bench`: the paper's experiments,
// the attack grid of the 3D mesh watermarking benchmark of Wang, Lavoue, Denis and Baskurt
// (2010) under its geometric and perceptual protocols, and timings.

#include "vtkSmartPointer.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

class vtkPolyData;
class vtkSpectralWatermarkExtract;

namespace swmcli
{
namespace bench
{

struct Settings
{
  std::string data;
  std::string out;
  std::vector<std::string> models;
  std::string commandLine;
  int seeds = 5;
  int threads = 0;
  int timingRepeats = 3;
  bool quick = false;
  bool paper = true;
  bool grid = true;
  bool timing = true;
  bool force = false;
};

/// One attack of a chain. `parameter` is the level in the filter's own unit; `variant` picks
/// the noise distribution or the subdivision scheme.
struct AttackStep
{
  int type = 0;
  double parameter = 0.0;
  int variant = 0;
};

/// One attack of the grid at one level.
struct GridAttack
{
  std::string family;
  std::string level; ///< as printed, e.g. "0.3%" or "50"
  double strength;   ///< the x coordinate of the plots; for unordered levels, their rank
  std::vector<AttackStep> steps;
};
std::vector<GridAttack> gridAttacks();

/// Applies the steps in turn; random steps draw from `seed`. Throws CommandError on failure.
vtkSmartPointer<vtkPolyData> applyAttack(
  vtkPolyData* mesh, const std::vector<AttackStep>& steps, int seed);

/// What the align -> resample -> extract pipeline of `spectral-watermark extract` found.
struct Extraction
{
  int bitErrors = -1;
  int bits = 0;
  bool detected = false;
  double score = 0.0;
  double seconds = 0.0;
  std::string error; ///< the pipeline failed; the bits count as lost
};
/// Reuse `extract` across suspects of one reference: it keeps the reference's spectra.
Extraction extractWatermark(vtkPolyData* reference, vtkPolyData* suspect,
  vtkSpectralWatermarkExtract* extract, const std::string& expected, int threads,
  bool alignPerPatch = false);

/// A case of the paper's section 4, reproduced.
struct PaperCase
{
  std::string name;
  long long vertices = 0; ///< of the suspect
  Extraction found;
};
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
  long long patchSize = 0;
  int chipRate = 0;
  double strength = 0.0; ///< beta, set by the protocol
  std::vector<double> mrms;
  std::vector<double> msdm2;
  std::vector<double> embedSeconds;
  std::vector<double> coldExtractSeconds; ///< first extraction: computes the spectra
  std::vector<double> warmExtractSeconds; ///< later extractions of the same reference
};

struct GridResults
{
  std::vector<Embedding> embeddings;
  std::vector<Trial> trials;
};
GridResults runGrid(const Settings& settings);

nlohmann::json runTiming(const Settings& settings);

/// Writes the CSV files, the Markdown report and summary.json, and draws the plots.
void writeReport(const Settings& settings, const std::vector<PaperCase>& paper,
  const GridResults& grid, const nlohmann::json& timing);

double median(std::vector<double> values);
double mean(const std::vector<double>& values);

} // namespace bench
} // namespace swmcli

#endif
