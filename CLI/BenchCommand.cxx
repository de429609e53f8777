#include "Bench.h"
#include "CommandSupport.h"
#include "Commands.h"

#include "vtkConnectivityResample.h"
#include "vtkMeshAlignPowell.h"
#include "vtkSpectralWatermarkEmbed.h"
#include "vtkSpectralWatermarkExtract.h"
#include "vtkWatermarkPatchFilter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"

#include <CLI/CLI.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace swmcli
{
namespace bench
{

namespace
{

double seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double peakResidentMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

} // namespace

/// Embed and extract wall times for the paper's horse case, at 1 and 2 threads.
nlohmann::json runTiming(const Settings& settings)
{
  namespace fs = std::filesystem;
  const std::string path = (fs::path(dataDirectory(settings.data)) / "horse.ply").string();
  vtkSmartPointer<vtkPolyData> horse = readMesh(path);
  nlohmann::json rows = nlohmann::json::array();
  for (const int threads : { 1, 2 })
  {
    std::vector<double> embedTimes;
    std::vector<double> extractTimes;
    int bitErrors = -1;
    for (int r = 0; r < settings.timingRepeats; ++r)
    {
      auto start = std::chrono::steady_clock::now();
      auto patches = vtkSmartPointer<vtkWatermarkPatchFilter>::New();
      patches->SetInputData(horse);
      patches->SetPatchSize(7000);
      auto embed = vtkSmartPointer<vtkSpectralWatermarkEmbed>::New();
      embed->SetInputConnection(patches->GetOutputPort());
      embed->SetKey("bench key");
      embed->SetMessage("0xdeadbeef");
      embed->SetChipRate(10);
      embed->SetStrength(0.001);
      embed->SetNumberOfThreads(threads);
      update(embed);
      embedTimes.push_back(seconds(start));

      // What `extract` does with a fresh reference: align, then (same cells) extract.
      start = std::chrono::steady_clock::now();
      auto align = vtkSmartPointer<vtkMeshAlignPowell>::New();
      align->SetSuspectData(embed->GetOutput(0));
      align->SetReferenceData(embed->GetOutput(1));
      align->SetNumberOfThreads(threads);
      update(align);
      auto extract = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
      extract->SetReferenceData(embed->GetOutput(1));
      extract->SetSuspectData(align->GetOutput());
      extract->SetKey("bench key");
      extract->SetExpectedMessage("0xdeadbeef");
      extract->SetNumberOfThreads(threads);
      update(extract);
      extractTimes.push_back(seconds(start));
      bitErrors =
        static_cast<int>(extract->GetOutput()->GetFieldData()->GetArray("BitErrors")->GetTuple1(0));
    }
    rows.push_back({ { "threads", threads }, { "embed_seconds", median(embedTimes) },
      { "extract_seconds", median(extractTimes) }, { "embed_runs", embedTimes },
      { "extract_runs", extractTimes }, { "bit_errors", bitErrors } });
    std::printf("horse, 5 patches of 7000, 32 bits: %d thread%s: embed %.2f s, extract %.2f s "
                "(medians of %d), %d bit errors\n",
      threads, threads > 1 ? "s" : "", median(embedTimes), median(extractTimes),
      settings.timingRepeats, bitErrors);
    std::fflush(stdout);
  }
  return { { "case", "horse, 5 patches of 7000 vertices, 32 bits, chip rate 10, beta 0.001" },
    { "rows", rows }, { "peak_rss_mb", peakResidentMegabytes() } };
}

} // namespace bench

namespace
{

struct BenchOptions
{
  bench::Settings settings;
  std::vector<std::string> only;
  bool timingOnly = false;
  bool seedsGiven = false;
};

/// The request as a command line, without folders (which are this machine's business).
std::string describe(const BenchOptions& options)
{
  const bench::Settings& s = options.settings;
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
  line += options.seedsGiven ? " --seeds " + std::to_string(s.seeds) : "";
  line += s.threads ? " --threads " + std::to_string(s.threads) : "";
  return line;
}

void runBench(BenchOptions& options)
{
  namespace fs = std::filesystem;
  bench::Settings& s = options.settings;
  if (options.timingOnly)
  {
    options.only.push_back("timing");
  }
  s.commandLine = describe(options);
  if (!options.only.empty())
  {
    s.paper = s.grid = s.timing = false;
    for (const std::string& part : options.only)
    {
      (part == "paper" ? s.paper : part == "grid" ? s.grid : s.timing) = true;
    }
  }
  else if (s.quick)
  {
    s.timing = false;
  }
  if (s.models.empty())
  {
    s.models = s.quick ? std::vector<std::string>{ "spot" }
                       : std::vector<std::string>{ "bunny", "horse", "elephant", "cow", "spot" };
  }
  if (s.quick && !options.seedsGiven)
  {
    s.seeds = 1;
  }
  std::error_code status;
  fs::create_directories(s.out, status);
  if (status)
  {
    throw CommandError("cannot create the folder " + s.out + ": " + status.message());
  }
  // Checked before the long run, so that a refusal costs nothing.
  for (const char* name : { "benchmark.md", "results.csv", "trials.csv", "embeddings.csv",
         "paper.csv", "summary.json", "timing.json" })
  {
    checkWritableFile((fs::path(s.out) / name).string(), s.force, {});
  }

  const auto start = std::chrono::steady_clock::now();
  std::vector<bench::PaperCase> paper;
  if (s.paper)
  {
    std::printf("== the paper's experiments\n");
    paper = bench::runPaperCases(s);
  }
  bench::GridResults grid;
  if (s.grid)
  {
    std::printf("== the attack grid of the 2010 benchmark\n");
    grid = bench::runGrid(s);
  }
  nlohmann::json timing;
  if (s.timing)
  {
    std::printf("== timings\n");
    timing = bench::runTiming(s);
  }
  bench::writeReport(s, paper, grid, timing);
  std::printf("benchmark finished in %.0f s\n",
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  int lost = 0;
  for (const bench::PaperCase& c : paper)
  {
    lost += c.found.bitErrors;
  }
  if (lost > 0)
  {
    throw CommandError(
      "the paper's experiments lost " + std::to_string(lost) + " bits; they must lose none");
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
  bench::Settings& s = options->settings;
  command->add_option("--out", s.out, "Folder for the report, tables and plots")
    ->capture_default_str();
  command
    ->add_option("--models", s.models,
      "Models of the grid: bunny horse elephant cow spot (default all; spot with --quick)")
    ->check(CLI::IsMember({ "bunny", "horse", "elephant", "cow", "spot" }));
  command->add_option("--seeds", s.seeds, "Seeds (messages and keys) per model and protocol")
    ->capture_default_str()
    ->check(CLI::Range(1, 100))
    ->each([options](const std::string&) { options->seedsGiven = true; });
  command->add_flag("--quick", s.quick,
    "The paper's experiments, and the grid on one small model and one seed (minutes)");
  command->add_option("--only", options->only, "Run only some parts: paper, grid, timing")
    ->check(CLI::IsMember({ "paper", "grid", "timing" }));
  command->add_flag("--timing", options->timingOnly,
    "Only the embed and extract times of the paper's horse case, with 1 and 2 threads");
  command->add_option("--repeats", s.timingRepeats, "Runs per timing; medians are reported")
    ->capture_default_str()
    ->check(CLI::Range(1, 100));
  command->add_option("--threads", s.threads, "Threads for the grid; 0 uses all cores")
    ->capture_default_str()
    ->check(CLI::Range(0, 1024));
  command->add_flag("--force", s.force, "Replace results already in the folder");
  command->add_option("--data", s.data, "Folder of the bundled meshes")
    ->check(CLI::ExistingDirectory);
  command->callback([options]() { runBench(*options); });
}

} // namespace swmcli
