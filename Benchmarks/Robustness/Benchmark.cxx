// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "BenchSupport.h"
#include "Experiments.h"
#include "Report.h"
#include "Robustness.h"

#include "swm/Method.h"

#include <cstdio>
#include <filesystem>

namespace swmbench
{

const std::vector<std::string>& reportFiles()
{
  static const std::vector<std::string> files = { "benchmark.md", "results.csv", "trials.csv",
    "embeddings.csv", "paper.csv", "null.csv", "summary.json", "timing.json" };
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
    results.paper = runPaperCases(settings);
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
  writeReport(settings, results);
  std::printf("benchmark finished in %.0f s\n", since(start));
  // Our method must lose no bit of the paper's cases; the paper's own is measured, not held to it.
  int lost = 0;
  for (const PaperCase& c : results.paper)
  {
    lost += c.method == swm::methodName(swm::Method::SpectralWatermark) ? c.found.bitErrors : 0;
  }
  return lost;
}

} // namespace swmbench
