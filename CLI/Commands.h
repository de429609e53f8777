// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmcli_Commands_h
#define swmcli_Commands_h

// Each subcommand of spectral-watermark registers itself on the application.

namespace CLI
{
class App;
}

namespace swmcli
{

void addPatchesCommand(CLI::App& app);
void addEmbedCommand(CLI::App& app);
void addBatchCommand(CLI::App& app);
void addBatchExtractCommand(CLI::App& app);
void addExtractCommand(CLI::App& app);
void addAttackCommand(CLI::App& app);
void addMetricsCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);
void addDemoCommand(CLI::App& app);

} // namespace swmcli

#endif
