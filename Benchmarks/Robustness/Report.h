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
  std::vector<PaperCase> paper;
  GridResults grid;
  std::vector<NullTrial> null;
  nlohmann::json timing;
};

/// Writes the CSV files, the Markdown report and summary.json into settings.out, and draws the
/// plots (with settings.plotScript); timing.json too when there are timings.
void writeReport(const Settings& settings, const BenchmarkResults& results);

} // namespace swmbench

#endif
