// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// spectral-watermark: the command-line program of SpectralWatermark.

#include "CommandSupport.h"
#include "Commands.h"
#include "ProgressDisplay.h"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv)
{
  CLI::App app(
    "spectral-watermark: robust spectral watermarks for triangle meshes", "spectral-watermark");
  app.set_version_flag("--version", SWM_VERSION);
  app.require_subcommand(1);
  app.allow_extras(false);
  // Before or after the subcommand: its option callbacks run before any subcommand does.
  app.add_flag_callback(
    "-q,--quiet", [] { swmcli::ProgressDisplay::setQuiet(true); },
    "Show no progress bar (one is shown on standard error when it is a terminal)");
  app.fallthrough();
  swmcli::ProgressDisplay::handleInterrupts();
  swmcli::addPatchesCommand(app);
  swmcli::addEmbedCommand(app);
  swmcli::addBatchCommand(app);
  swmcli::addBatchExtractCommand(app);
  swmcli::addExtractCommand(app);
  swmcli::addAttackCommand(app);
  swmcli::addMetricsCommand(app);
  swmcli::addBenchCommand(app);
  swmcli::addDemoCommand(app);
  // Destroyed before `app`, whichever way main returns.
  struct KeyWiper
  {
    CLI::App& app;
    ~KeyWiper() { swmcli::wipeParsedKeys(this->app); }
  } keyWiper{ app };
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    // CLI11 prints the message (or the help, or the version, which succeed); every failure
    // exits 1, as the README promises, not with CLI11's own codes (105 for a missing file).
    return app.exit(e) == 0 ? 0 : 1;
  }
  catch (const swmcli::Interrupted& e)
  {
    std::cerr << "error: " << e.what() << "\n";
    return 130;
  }
  catch (const std::exception& e)
  {
    // CommandError, and anything else that escaped a subcommand: a message, never a crash.
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
