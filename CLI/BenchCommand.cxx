// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "CommandSupport.h"
#include "Commands.h"
#include "Experiments.h"
#include "ProgressDisplay.h"
#include "Robustness.h"

#include <CLI/CLI.hpp>

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <thread>

extern char** environ;

namespace swmcli
{

namespace
{

struct BenchOptions
{
  swmbench::Settings settings;
  bool force = false;
  std::vector<std::string> only;
  bool timingOnly = false;
  bool seedsGiven = false;
  std::string code = defaultChannelCodeName();
};

std::vector<std::string> modelNames()
{
  std::vector<std::string> names;
  for (const auto& model : swmbench::gridModels())
  {
    names.push_back(model.first);
  }
  return names;
}

/// The request as a command line, without folders (which are this machine's business).
std::string describe(const BenchOptions& options)
{
  const swmbench::Settings& s = options.settings;
  std::string line = "spectral-watermark bench";
  line += s.quick ? " --quick" : "";
  for (const std::string& part : options.only)
  {
    line += " --only " + part;
  }
  if (!s.models.empty())
  {
    line += " --models";
    for (const std::string& m : s.models)
    {
      line += " " + m;
    }
  }
  for (const std::string& a : s.attacks)
  {
    line += " --attacks '" + a + "'";
  }
  for (const std::string& p : s.protocols)
  {
    line += " --protocols " + p;
  }
  line += options.seedsGiven ? " --seeds " + std::to_string(s.seeds) : "";
  line += s.threads ? " --threads " + std::to_string(s.threads) : "";
  line += options.code != defaultChannelCodeName() ? " --code " + options.code : "";
  // Only the file's name: where it lies is this machine's business.
  line += s.horse.empty() ? "" : " --horse " + std::filesystem::path(s.horse).filename().string();
  return line;
}

/**
 * `--only scale`: Benchmarks/Scale/scale_benchmark.py (or its installed copy), which times each
 * step as its own process of this program under /usr/bin/time -v. On the horse after 2, 3 and
 * 4 Loop steps (775,730 to 12.4 million vertices) with --horse, else on the bundled 34,835-vertex
 * bunny after 2 to 4 steps; with --quick, the bunny after 2 steps alone (557,058 vertices) and
 * no run without the carrier. Run without a shell, so that no path is ever interpreted.
 */
void runScaleBenchmark(const BenchOptions& options)
{
  namespace fs = std::filesystem;
  const swmbench::Settings& s = options.settings;
  std::error_code status;
  const std::string self = fs::read_symlink("/proc/self/exe", status).string();
  if (status || self.empty())
  {
    throw CommandError("cannot find this program's own path (/proc/self/exe), which the scale "
                       "benchmark runs for each step");
  }
  const std::string source = s.horse.empty()
    ? (fs::path(dataDirectory(s.data)) / "bunny_closed_34835v.off").string()
    : s.horse;
  checkWritableFile((fs::path(s.out) / "scale.md").string(), options.force, {});
  const char* python = std::getenv("SWM_PYTHON") ? std::getenv("SWM_PYTHON") : "/usr/bin/python3";
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::string> words = { python,
    installedResource("scale_benchmark.py", SWM_SOURCE_SCALE_SCRIPT), "--cli", self, "--source",
    source, "--work", (fs::path(s.out) / "scale-work").string(), "--out", s.out, "--threads",
    std::to_string(s.threads > 0 ? static_cast<unsigned>(s.threads) : cores), "--steps" };
  for (const char* step :
    s.quick ? std::vector<const char*>{ "2" } : std::vector<const char*>{ "2", "3", "4" })
  {
    words.emplace_back(step);
  }
  if (s.quick)
  {
    words.insert(words.end(), { "--baseline-up-to", "0", "--suspects", "1" });
  }
  std::vector<char*> arguments;
  for (std::string& word : words)
  {
    arguments.push_back(word.data());
  }
  arguments.push_back(nullptr);
  pid_t child = 0;
  const int spawned = posix_spawnp(&child, python, nullptr, nullptr, arguments.data(), environ);
  if (spawned != 0)
  {
    throw CommandError(std::string("cannot run ") + python + ": " + std::strerror(spawned));
  }
  int result = -1;
  // Ctrl-C interrupts the wait (the program's handler does not restart calls); the script and
  // its steps get the same signal from the terminal, so the wait goes on until they end.
  while (waitpid(child, &result, 0) == -1 && errno == EINTR)
  {
  }
  if (ProgressDisplay::interrupted())
  {
    throw Interrupted("interrupted (Ctrl-C): the scale benchmark stopped");
  }
  if (!(WIFEXITED(result) && WEXITSTATUS(result) == 0))
  {
    throw CommandError(
      "the scale benchmark failed (" + words[0] + " " + words[1] + "); its messages are above");
  }
}

void runBench(BenchOptions& options)
{
  namespace fs = std::filesystem;
  swmbench::Settings& s = options.settings;
  if (std::find(options.only.begin(), options.only.end(), "scale") != options.only.end())
  {
    if (options.only.size() != 1)
    {
      throw CommandError("--only scale runs alone: it times separate processes");
    }
    fs::create_directories(s.out);
    runScaleBenchmark(options);
    return;
  }
  if (options.timingOnly)
  {
    options.only.push_back("timing");
  }
  s.channelCode = channelCodeProperty(options.code);
  s.commandLine = describe(options);
  if (!options.only.empty())
  {
    s.paper = s.grid = s.null = s.timing = false;
    for (const std::string& part : options.only)
    {
      (part == "paper"         ? s.paper
          : part == "grid"     ? s.grid
          : part == "null"     ? s.null
          : part == "ablation" ? s.ablation
                               : s.timing) = true;
    }
  }
  else if (s.quick)
  {
    s.null = s.timing = false;
  }
  if (s.models.empty())
  {
    s.models = modelNames();
    if (s.quick)
    {
      s.models = { s.models.back() };
    }
  }
  if (options.seedsGiven)
  {
    s.ablationSeeds = s.seeds;
  }
  if (s.quick && !options.seedsGiven)
  {
    s.seeds = 1;
  }
  // Checked before the long run, so that a refusal costs nothing.
  swmbench::selectedAttacks(s);
  std::error_code status;
  if (fs::is_directory(s.out, status))
  {
    for (const std::string& name : swmbench::reportFiles())
    {
      checkWritableFile((fs::path(s.out) / name).string(), options.force, {});
    }
  }
  s.data = dataDirectory(s.data);
  s.plotScript = installedResource("plot_benchmark.py", SWM_SOURCE_PLOT_SCRIPT);
  const int shortfall = swmbench::runBenchmark(s);
  if (shortfall > 0)
  {
    throw CommandError("in the paper's experiments the default method lost " +
      std::to_string(shortfall) +
      " bits more than the paper's method; case by case, it must lose no more");
  }
}

} // namespace

void addBenchCommand(CLI::App& app)
{
  auto options = std::make_shared<BenchOptions>();
  options->settings.out = "spectral-watermark-bench";
  CLI::App* command = app.add_subcommand("bench",
    "Robustness and speed: the paper's experiments, the attack grid of the 2010 benchmark under "
    "its geometric and perceptual protocols, and timings");
  swmbench::Settings& s = options->settings;
  command->add_option("--out", s.out, "Folder for the report, tables and plots")
    ->capture_default_str();
  command
    ->add_option("--models", s.models, "Models of the grid (default all; the last with --quick)")
    ->check(CLI::IsMember(modelNames()));
  command->add_option("--seeds", s.seeds, "Seeds (messages and keys) per model and protocol")
    ->capture_default_str()
    ->check(CLI::Range(1, 100))
    ->each([options](const std::string&) { options->seedsGiven = true; });
  command->add_flag("--quick", s.quick,
    "The paper's experiments, and the grid on one small model and one seed (minutes)");
  command
    ->add_option("--only", options->only,
      "Run only some parts: paper, grid, null (unmarked meshes read with the right key), timing, "
      "ablation (each departure from the paper against the paper's choice, on 3 seeds unless "
      "--seeds is given; hours, and never run unless asked for), scale (embedding and "
      "extraction on the horse, or the bundled bunny, after 2 to 4 Loop steps, each step a "
      "process under /usr/bin/time -v; alone, and never run unless asked for)")
    ->check(CLI::IsMember({ "paper", "grid", "null", "timing", "ablation", "scale" }));
  command->add_option("--attacks", s.attacks,
    "Only these attacks of the grid and the null part, each as its family and level, as the "
    "report names them (\"cropping 50%\", \"subdivision Loop\")");
  command->add_option("--protocols", s.protocols, "Only these protocols of the grid")
    ->check(CLI::IsMember({ "geometric", "perceptual" }));
  command->add_flag("--timing", options->timingOnly,
    "Only the embed and extract times of the paper's horse case (on --horse, or on the bunny), "
    "with 1 and 2 threads");
  command->add_option("--repeats", s.timingRepeats, "Runs per timing; medians are reported")
    ->capture_default_str()
    ->check(CLI::Range(1, 100));
  addChannelCodeOption(command, options->code,
    "The grid's channel code (the paper's experiments keep the paper's repetition)");
  addThreadsOption(command, s.threads, "Threads for the grid; 0 uses all cores");
  command->add_flag("--force", options->force, "Replace results already in the folder");
  command->add_option("--data", s.data, "Folder of the bundled meshes")
    ->check(CLI::ExistingDirectory);
  command
    ->add_option("--horse", s.horse,
      "The paper's Cyberware horse (horse.ply, 48,485 vertices): its experiments and the timings "
      "run on it. It is not bundled, since its terms of use are unknown")
    ->check(CLI::ExistingFile);
  command->callback([options]() { runBench(*options); });
}

} // namespace swmcli
