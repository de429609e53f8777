// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmbench_BenchSupport_h
#define swmbench_BenchSupport_h

// What every part of the robustness benchmark shares: clocks and the statistics of the report.
// Running pipelines and reading meshes are the command line's (CommandSupport.h): a pipeline
// error throws swmcli::CommandError, which the benchmark records, or reports when it cannot go
// on.

#include "CommandSupport.h"

#include <chrono>
#include <string>
#include <vector>

class vtkPolyData;

/// The robustness and speed benchmark of `spectral-watermark bench`.
namespace swmbench
{

using swmcli::CommandError;
using swmcli::readMesh;
using swmcli::update;

/// The clock of every timing.
using Clock = std::chrono::steady_clock;

/// Seconds since `start`.
double since(Clock::time_point start);

/// The most memory this process has held, in MiB.
double peakResidentMegabytes();

/// The median of the values; NaN for none.
double median(std::vector<double> values);

/// The mean of the values; NaN for none.
double mean(const std::vector<double>& values);

/// A value as the command line writes it: the shortest text that reads back exactly.
std::string exactText(double value);

/// Writes `text` into the file at `path`, replacing it; throws CommandError on failure.
void writeText(const std::string& path, const std::string& text);

/// The first value of a one-value field array of `mesh`, or NaN when there is none.
double field(vtkPolyData* mesh, const char* name);

} // namespace swmbench

#endif
