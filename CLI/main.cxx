// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// spectral-watermark: the command-line program of SpectralWatermark.

#include "CommandSupport.h"
#include "Commands.h"
#include "ProgressDisplay.h"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdlib>
#include <iostream>

#if defined(__linux__) && defined(__GLIBC__)
#include <sys/auxv.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace
{

/// Set, with GLIBC_TUNABLES, in the environment of the restarted program alone.
constexpr const char* RestartMarker = "SPECTRAL_WATERMARK_RESTARTED_FOR_HUGE_PAGES";

/**
 * Starts the program again with glibc's large allocations on transparent huge pages
 * (GLIBC_TUNABLES=glibc.malloc.hugetlb=1) when its arguments name files of 64 MB or more in
 * all, and GLIBC_TUNABLES is not set already (set it, to anything, to keep glibc's default).
 * glibc reads its tunables only as a process starts; a scan's arrays then fault in 2 MB at a
 * time rather than 4 kB (the README's "Large meshes" gives the time it saves). The restarted
 * program takes both variables out of its environment, so that the programs it starts decide
 * for themselves. Where it cannot start again, it goes on as it is.
 */
void restartWithHugePagesForLargeFiles(int argc, char** argv)
{
#if defined(__linux__) && defined(__GLIBC__)
  if (std::getenv(RestartMarker))
  {
    ::unsetenv(RestartMarker);
    ::unsetenv("GLIBC_TUNABLES");
    return;
  }
  // Not when started through the dynamic loader (ld.so PROGRAM), whose own file /proc/self/exe is.
  if (std::getenv("GLIBC_TUNABLES") || ::getauxval(AT_BASE) == 0)
  {
    return;
  }
  std::uintmax_t bytes = 0;
  for (int i = 1; i < argc; ++i)
  {
    struct stat status;
    if (::stat(argv[i], &status) == 0 && S_ISREG(status.st_mode))
    {
      bytes += static_cast<std::uintmax_t>(status.st_size);
    }
  }
  if (bytes < (std::uintmax_t{ 64 } << 20))
  {
    return;
  }
  // This program's own file by its name, so that ps and pkill still know it.
  char self[4096];
  const ssize_t length = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (length <= 0)
  {
    return;
  }
  self[length] = '\0';
  ::setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 1);
  ::setenv(RestartMarker, "1", 1);
  ::execv(self, argv);
  ::unsetenv("GLIBC_TUNABLES");
  ::unsetenv(RestartMarker);
#else
  (void)argc;
  (void)argv;
#endif
}

} // namespace

int main(int argc, char** argv)
{
  restartWithHugePagesForLargeFiles(argc, argv);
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
