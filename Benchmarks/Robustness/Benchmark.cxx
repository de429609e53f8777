// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "BenchSupport.h"
#include "Experiments.h"
#include "Report.h"
#include "Robustness.h"

#include "swm/Method.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace swmbench
{

const std::vector<std::string>& reportFiles()
{
  static const std::vector<std::string> files = { "benchmark.md", "results.csv", "trials.csv",
    "embeddings.csv", "null.csv", "summary.json", "timing.json", "paper.md", "paper.csv",
    "paper_spectra.csv", "paper_fig5.csv", "ablation.md", "ablation.csv", "ablation_summary.csv" };
  return files;
}

int runBenchmark(const Settings& settings)
{
  std::error_code status;
  std::filesystem::create_directories(settings.out, status);
  if (status)
  {
    throw CommandError("cannot create the folder " + settings.out + ": " + status.message());
  }
  const auto start = Clock::now();
  BenchmarkResults results;
  if (settings.paper)
  {
    std::printf("== the paper's experiments\n");
    results.paper = runPaper(settings);
  }
  if (settings.grid)
  {
    std::printf("== the attack grid of the 2010 benchmark\n");
    results.grid = runGrid(settings);
  }
  if (settings.null)
  {
    std::printf("== unmarked meshes, read with the right key\n");
    results.null = runNull(settings, results.grid);
  }
  if (settings.timing)
  {
    std::printf("== timings\n");
    results.timing = runTiming(settings);
  }
  if (settings.ablation)
  {
    std::printf("== the ablation: each departure against the paper's choice\n");
    writeAblationReport(settings, runAblation(settings));
  }
  writeReport(settings, results);
  std::printf("benchmark finished in %.0f s\n", since(start));
  return shortfall(results.paper);
}

int shortfall(const PaperResults& paper)
{
  // Both methods run the cases in one order; pair each of ours with the paper's.
  std::vector<int> ours;
  std::vector<int> theirs;
  for (const PaperCase& c : paper.cases)
  {
    (c.method == swm::methodName(swm::Method::SpectralWatermark) ? ours : theirs)
      .push_back(c.found.bitErrors);
  }
  int missing = 0;
  for (size_t i = 0; i < ours.size(); ++i)
  {
    missing += std::max(0, ours[i] - (i < theirs.size() ? theirs[i] : 0));
  }
  return missing;
}

} // namespace swmbench
