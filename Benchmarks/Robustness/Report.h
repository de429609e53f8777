// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmbench_Report_h
#define swmbench_Report_h

#include "Experiments.h"

#include "swmJson.h"

#include <vector>

namespace swmbench
{

/// What the benchmark found, part by part; a part not run is empty.
struct BenchmarkResults
{
  PaperResults paper;
  GridResults grid;
  std::vector<NullTrial> null;
  nlohmann::json timing;
};

/// Writes the CSV files, the Markdown report and summary.json into settings.out, and draws the
/// plots (with settings.plotScript); timing.json too when there are timings. With the paper's
/// part alone, only writePaperReport()'s files.
void writeReport(const Settings& settings, const BenchmarkResults& results);

/// The paper's report: paper.md, and paper.csv, paper_spectra.csv and paper_fig5.csv beside it.
void writePaperReport(const Settings& settings, const PaperResults& paper);

/// The ablation's report: ablation.md, with ablation.csv (every trial) and ablation_summary.csv
/// (each departure's totals) beside it.
void writeAblationReport(const Settings& settings, const std::vector<AblationTrial>& trials);

/// The paper's experiments' outcome per method, for benchmark.md's summary: "The paper's
/// experiments with the method M: C of N cases read with no bit error." lines, with their
/// counts in `summary` (ours under plain keys, the paper's method's suffixed with its name).
std::string paperSummary(const PaperResults& paper, nlohmann::json& summary);

} // namespace swmbench

#endif
