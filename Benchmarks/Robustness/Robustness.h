// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmbench_Robustness_h
#define swmbench_Robustness_h

// The robustness and speed benchmark of `spectral-watermark bench`: the paper's experiments,
// the attack grid of the 3D mesh watermarking benchmark of Wang, Lavoue, Denis and Baskurt
// (2010) under its geometric and perceptual protocols, and timings. The command line parses
// the options into Settings and calls runBenchmark().

#include <string>
#include <utility>
#include <vector>

namespace swmbench
{

/// What to run, and where the results go.
struct Settings
{
  /// The folder of the bundled meshes.
  std::string data;
  /// The Cyberware horse of the paper's Fig. 6 (48,485 vertices), or empty. Its terms of use are
  /// unknown, so it is not bundled: its experiments and the timings run on it only when given.
  std::string horse;
  /// The folder the report, tables and plots are written into.
  std::string out;
  /// The plotting script (Utilities/plot_benchmark.py, or its installed copy).
  std::string plotScript;
  /// The grid's models (bunny, boot, human, elephant, spot).
  std::vector<std::string> models;
  /// The grid's cells to run, as cellName() prints them ("cropping 50%"); empty runs them all.
  std::vector<std::string> attacks;
  /// The grid's protocols to run (geometric, perceptual); empty runs both.
  std::vector<std::string> protocols;
  /// The request as a command line, for the report.
  std::string commandLine;
  int seeds = 5;
  int threads = 0;
  /// The grid's channel code (vtkSpectralWatermarkEmbed::ChannelCodes, automatic by default);
  /// the paper's cases always repeat.
  int channelCode = -1;
  int timingRepeats = 3;
  bool quick = false;
  ///@{
  /// The parts to run.
  bool paper = true;
  bool grid = true;
  /// Unmarked meshes read with the right key: each model's original under each attack.
  bool null = true;
  bool timing = true;
  /// Each departure against the paper's choice (hours; only when asked for).
  bool ablation = false;
  ///@}
  /// The ablation's seeds: 3, or --seeds when given.
  int ablationSeeds = 3;
};

/// The grid's models: each name, and its file among the bundled meshes. The grid runs them all
/// by default; --quick runs the last, the smallest.
const std::vector<std::pair<std::string, std::string>>& gridModels();

/// The files runBenchmark() writes into Settings::out.
const std::vector<std::string>& reportFiles();

/// Runs the parts asked for and writes the report; returns shortfall() of the paper's
/// experiments. Throws CommandError when it cannot go on.
int runBenchmark(const Settings& settings);

struct PaperResults;
/// The bits of the paper's experiments that our method lost beyond what the paper's own method,
/// run here on the same suspects' attacks, lost case by case: our floor, which must be 0. (The
/// paper's own outcomes were measured with its remesher, MeshToSS, which is not available.)
int shortfall(const PaperResults& paper);

} // namespace swmbench

#endif
