// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// `batch`: watermarks every mesh of a folder tree, with a manifest that makes a run resumable.
#include "CommandSupport.h"
#include "Commands.h"
#include "Embedding.h"
#include "Manifest.h"

#include "vtkPolyData.h"

#include "swm/watermark/KeyFile.h"
#include "swm/watermark/Message.h"

#include "swmJson.h"
#include <CLI/CLI.hpp>
#include <sodium.h>

#ifdef SWM_HAVE_MPI
#include "vtkMPICommunicator.h"
#include "vtkMPIController.h"
#include "vtkMultiProcessStream.h"
#include "vtkNew.h"

#include <mpi.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <thread>

namespace swmcli
{

namespace
{

namespace fs = std::filesystem;

struct BatchOptions
{
  std::string inputDir;
  std::string outputDir;
  std::string message;
  std::string messagesFile;
  KeyOptions key;
  EmbedSettings settings;
  bool force = false;
};

/// The SHA-256 of a file's bytes, in hexadecimal; empty when it cannot be read.
std::string fileDigest(const fs::path& path)
{
  std::ifstream file(path, std::ios::binary);
  if (!file)
  {
    return "";
  }
  crypto_hash_sha256_state state;
  crypto_hash_sha256_init(&state);
  std::vector<char> buffer(1 << 20);
  while (file)
  {
    file.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    crypto_hash_sha256_update(&state, reinterpret_cast<const unsigned char*>(buffer.data()),
      static_cast<unsigned long long>(file.gcount()));
  }
  if (!file.eof())
  {
    return "";
  }
  unsigned char digest[crypto_hash_sha256_BYTES];
  crypto_hash_sha256_final(&state, digest);
  char hex[2 * crypto_hash_sha256_BYTES + 1];
  sodium_bin2hex(hex, sizeof(hex), digest, sizeof(digest));
  return hex;
}

/// A CSV file of `input,message` lines after that header: each input relative to INPUT_DIR.
std::map<std::string, std::string> readMessages(const std::string& path)
{
  std::ifstream file(path);
  if (!file)
  {
    throw CommandError("cannot read " + path);
  }
  std::map<std::string, std::string> messages;
  std::string line;
  int number = 0;
  while (std::getline(file, line))
  {
    ++number;
    line.erase(std::remove(line.begin(), line.end(), '\r'), line.end());
    const size_t comma = line.rfind(',');
    if (line.empty() || (number == 1 && line == "input,message"))
    {
      continue;
    }
    if (comma == std::string::npos || comma == 0)
    {
      throw CommandError(
        path + ", line " + std::to_string(number) + ": expected INPUT,MESSAGE, got '" + line + "'");
    }
    const std::string input = line.substr(0, comma);
    const std::string message = line.substr(comma + 1);
    swm::parseMessage(message); // throws, naming what is wrong with it
    if (!messages.emplace(input, message).second)
    {
      throw CommandError(path + ": " + input + " is given twice");
    }
  }
  return messages;
}

/// Whether a previous run finished this file and nothing has changed since.
bool stillComplete(
  const Entry& e, const fs::path& in, const fs::path& out, const std::string& message)
{
  return e.status == "ok" && e.message == message && !e.inputHash.empty() &&
    fileDigest(in / e.input) == e.inputHash && fileDigest(out / e.output) == e.outputHash &&
    fileDigest(out / e.reference) == e.referenceHash;
}

/// Throws CommandError when a file of `e` is already there and this command may not replace
/// it: only what the manifest says that this command wrote, or was writing when a run stopped,
/// is replaced without --force.
void checkReplaceable(const Entry& e, const fs::path& out, bool force, const Entry* previous)
{
  const bool interrupted = previous && previous->status == Writing;
  for (const auto& [path, hash] :
    { std::make_pair(out / e.output, previous ? previous->outputHash : ""),
      std::make_pair(out / e.reference, previous ? previous->referenceHash : "") })
  {
    if (fs::exists(path) && !force && !interrupted && (hash.empty() || fileDigest(path) != hash))
    {
      throw CommandError(path.string() +
        " exists and the manifest does not say that this command wrote it; --force replaces it");
    }
  }
}

/// Watermarks one file into `e` (whose paths are set); a failure is recorded, not thrown.
void watermarkFile(Entry& e, const fs::path& in, const fs::path& out, const std::string& key,
  const BatchOptions& options)
{
  const auto start = std::chrono::steady_clock::now();
  e.status = "failed";
  try
  {
    const fs::path output = out / e.output;
    const fs::path reference = out / e.reference;
    e.inputHash = fileDigest(in / e.input);
    vtkSmartPointer<vtkPolyData> mesh = readMesh((in / e.input).string());
    const Embedded embedded = embedMessage(mesh, key, e.message, options.settings);
    e.mrms = watermarkMRMS(mesh, embedded.watermarked, options.settings.threads);
    fs::create_directories(output.parent_path());
    fs::create_directories(reference.parent_path());
    // Each hash right after its file, so that a failed entry still vouches for what this
    // command wrote, and a rerun may replace it.
    writeMesh(embedded.watermarked, output.string(), true, { (in / e.input).string() });
    e.outputHash = fileDigest(output);
    writeMesh(embedded.reference, reference.string(), true, { (in / e.input).string() });
    e.referenceHash = fileDigest(reference);
    e.status = "ok";
    e.error.clear();
  }
  catch (const Interrupted&)
  {
    throw; // the entry stays "writing", so that the next run redoes it
  }
  catch (const std::exception& error)
  {
    e.error = error.what();
  }
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Refuses folders that hold each other: the outputs would be read as inputs, or the inputs
/// written over.
void checkFolders(const fs::path& in, const fs::path& out)
{
  const fs::path a = fs::weakly_canonical(in);
  const fs::path b = fs::weakly_canonical(out);
  const auto within = [](const fs::path& inner, const fs::path& outer)
  {
    const auto [end, rest] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
    return end == outer.end();
  };
  if (within(b, a) || within(a, b))
  {
    throw CommandError("INPUT_DIR and OUTPUT_DIR must not lie inside each other");
  }
}

/// One run of the command: what it found to do, and the manifest it keeps.
class BatchRun
{
public:
  BatchRun(const BatchOptions& options, const std::string& key)
    : Options(options)
    , Key(key)
    , In(options.inputDir)
    , Out(options.outputDir)
    , ManifestPath(fs::path(options.outputDir) / "manifest.json")
  {
    checkFolders(this->In, this->Out);
    if (options.message.empty() == options.messagesFile.empty())
    {
      throw CommandError("give either --message or --messages");
    }
    if (!options.messagesFile.empty())
    {
      this->Messages = readMessages(options.messagesFile);
    }
    else
    {
      swm::parseMessage(options.message);
    }
    this->Inputs = filesUnder(options.inputDir, isMeshFile);
    for (const auto& [input, message] : this->Messages)
    {
      if (!std::binary_search(this->Inputs.begin(), this->Inputs.end(), input))
      {
        throw CommandError(options.messagesFile + " names " + input + ", which is not a mesh of " +
          options.inputDir);
      }
    }
    this->Previous = readManifest(this->ManifestPath);
  }

  /// The inputs still to do, largest first (the first to start are the longest), after
  /// recording those a previous run finished.
  std::vector<Entry> pending()
  {
    std::vector<std::pair<std::uintmax_t, Entry>> sized;
    for (const std::string& input : this->Inputs)
    {
      Entry e;
      e.input = input;
      e.output = "published/" + input;
      e.reference = "references/" + input + ".vtp";
      const auto message = this->Messages.find(input);
      e.message = !this->Options.message.empty() ? this->Options.message
        : message != this->Messages.end()        ? message->second
                                                 : std::string();
      const Entry* last = this->previous(input);
      if (last && stillComplete(*last, this->In, this->Out, e.message))
      {
        this->Entries[input] = *last;
        ++this->Skipped;
        std::printf("%s: already watermarked, unchanged\n", input.c_str());
        continue;
      }
      std::error_code status;
      sized.emplace_back(fs::file_size(this->In / input, status), e);
    }
    std::stable_sort(
      sized.begin(), sized.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<Entry> entries;
    for (auto& [size, e] : sized)
    {
      entries.push_back(std::move(e));
    }
    return entries;
  }

  /// Whether `e` may be watermarked now; if so, the manifest says first that its files are
  /// being written, so that a run killed while writing them lets the next replace them.
  bool start(Entry& e)
  {
    e.status = "failed";
    try
    {
      if (e.message.empty())
      {
        throw CommandError("no message for it in " + this->Options.messagesFile);
      }
      checkReplaceable(e, this->Out, this->Options.force, this->previous(e.input));
    }
    catch (const CommandError& error)
    {
      e.error = error.what();
      this->record(e, 0);
      return false;
    }
    Entry writing = e;
    writing.status = Writing;
    this->Entries[e.input] = writing;
    writeManifest(this->ManifestPath, this->In, this->Entries);
    return true;
  }

  void watermark(Entry& e) const
  {
    watermarkFile(e, this->In, this->Out, this->Key, this->Options);
  }

  /// Records a finished file (done on `rank`), and writes the manifest.
  void record(const Entry& e, int rank)
  {
    (e.status == "ok" ? this->Done : this->Failed) += 1;
    const std::string on = rank > 0 ? " on rank " + std::to_string(rank) : "";
    if (e.status == "ok")
    {
      std::printf("%s: watermarked%s, MRMS %.4f%% of the diagonal (%.1f s)\n", e.input.c_str(),
        on.c_str(), 100.0 * e.mrms, e.seconds);
    }
    else
    {
      std::printf("%s: failed%s: %s\n", e.input.c_str(), on.c_str(), e.error.c_str());
    }
    std::fflush(stdout);
    this->Entries[e.input] = e;
    writeManifest(this->ManifestPath, this->In, this->Entries);
  }

  /// Prints the outcome; returns the number of files that failed.
  int finish()
  {
    writeManifest(this->ManifestPath, this->In, this->Entries);
    std::printf("batch: %zu meshes: %d watermarked, %d already done, %d failed; wrote %s\n",
      this->Inputs.size(), this->Done, this->Skipped, this->Failed,
      this->ManifestPath.string().c_str());
    return this->Failed;
  }

  size_t size() const { return this->Inputs.size(); }

private:
  const Entry* previous(const std::string& input) const
  {
    const auto found = this->Previous.find(input);
    return found != this->Previous.end() ? &found->second : nullptr;
  }

  const BatchOptions& Options;
  const std::string& Key;
  const fs::path In;
  const fs::path Out;
  const fs::path ManifestPath;
  std::vector<std::string> Inputs;
  std::map<std::string, std::string> Messages;
  std::map<std::string, Entry> Previous;
  std::map<std::string, Entry> Entries;
  int Done = 0;
  int Skipped = 0;
  int Failed = 0;
};

/// What a run left undone: the files that failed, of how many.
struct Outcome
{
  int failed = 0;
  size_t files = 0;
};

/// One process does every file in turn.
void runSerially(BatchRun& run)
{
  for (Entry& e : run.pending())
  {
    if (run.start(e))
    {
      run.watermark(e);
      run.record(e, 0);
    }
  }
}

/// The ranks of an MPI launch, from what mpirun's launcher (Open MPI's, or a PMI one such as
/// MPICH's Hydra) puts in the environment: 1 when the command was not launched by one, and then
/// MPI is never initialised.
int launchedRanks()
{
  for (const char* name : { "OMPI_COMM_WORLD_SIZE", "PMI_SIZE" })
  {
    if (const char* value = std::getenv(name))
    {
      return std::max(1, std::atoi(value));
    }
  }
  return 1;
}

#ifdef SWM_HAVE_MPI
/// The tags of the messages between rank 0 and the others.
enum BatchTag
{
  ReadyTag = 7301,  ///< to rank 0: the entry of the file just done ("" at first)
  AssignTag = 7302, ///< from rank 0: the entry of the next file ("" when there is none)
};

std::string receiveText(vtkMultiProcessController* controller, int source, int tag)
{
  vtkMultiProcessStream stream;
  controller->Receive(stream, source, tag);
  std::string text;
  stream >> text;
  return text;
}

void sendText(vtkMultiProcessController* controller, const std::string& text, int target, int tag)
{
  vtkMultiProcessStream stream;
  stream << text;
  controller->Send(stream, target, tag);
}

/**
 * Rank 0 hands the files out one at a time, the largest first, to whichever rank asks, and
 * does files itself in between, the smallest first, so that a rank waiting for it waits little;
 * it alone writes the manifest.
 */
void coordinate(BatchRun& run, vtkMPIController* controller)
{
  auto* communicator = vtkMPICommunicator::SafeDownCast(controller->GetCommunicator());
  std::vector<Entry> queue = run.pending();
  size_t front = 0;
  size_t back = queue.size();
  const auto startNext = [&](bool largest) -> Entry*
  {
    while (front < back)
    {
      Entry& e = largest ? queue[front++] : queue[--back];
      if (run.start(e))
      {
        return &e;
      }
    }
    return nullptr;
  };
  int working = controller->GetNumberOfProcesses() - 1;
  while (working > 0 || front < back)
  {
    int waiting = 0;
    int source = 0;
    communicator->Iprobe(vtkMultiProcessController::ANY_SOURCE, ReadyTag, &waiting, &source);
    if (waiting)
    {
      const std::string done = receiveText(controller, source, ReadyTag);
      if (!done.empty())
      {
        run.record(fromJson(nlohmann::json::parse(done)), source);
      }
      Entry* next = startNext(true);
      sendText(controller, next ? toJson(*next).dump() : std::string(), source, AssignTag);
      working -= next ? 0 : 1;
    }
    else if (Entry* mine = startNext(false))
    {
      run.watermark(*mine);
      run.record(*mine, 0);
    }
    else
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
}

/// The other ranks watermark what rank 0 hands them, and tell it each outcome.
void work(const BatchRun& run, vtkMPIController* controller)
{
  std::string done;
  for (;;)
  {
    sendText(controller, done, 0, ReadyTag);
    const std::string assigned = receiveText(controller, 0, AssignTag);
    if (assigned.empty())
    {
      return;
    }
    Entry e = fromJson(nlohmann::json::parse(assigned));
    run.watermark(e);
    done = toJson(e).dump();
  }
}

/// Under mpirun: every rank checks the request alike, then rank 0 coordinates and the others
/// work. An error on one rank after that ends them all (MPI_Abort, which VTK does not wrap),
/// rather than leaving the others waiting for it.
Outcome runOnRanks(const BatchOptions& options, const std::string& key)
{
  vtkNew<vtkMPIController> controller;
  int argc = 0;
  char** argv = nullptr;
  controller->Initialize(&argc, &argv, 0);
  const int rank = controller->GetLocalProcessId();
  Outcome outcome;
  try
  {
    BatchRun run(options, key);
    if (rank == 0)
    {
      fs::create_directories(options.outputDir);
    }
    controller->Barrier();
    try
    {
      if (rank == 0)
      {
        coordinate(run, controller);
        outcome = { run.finish(), run.size() };
      }
      else
      {
        work(run, controller);
      }
    }
    catch (const std::exception& error)
    {
      std::fprintf(stderr, "error on rank %d: %s\n", rank, error.what());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
  }
  catch (...)
  {
    controller->Finalize();
    throw;
  }
  controller->Finalize();
  // Rank 0 alone reports; mpirun fails when it does.
  return outcome;
}
#endif

/// Runs the batch on the ranks of an MPI launch, or in this process alone; returns what failed
/// (on rank 0; the other ranks report nothing).
Outcome runDistributed(const BatchOptions& options, const std::string& key)
{
  if (launchedRanks() > 1)
  {
#ifdef SWM_HAVE_MPI
    return runOnRanks(options, key);
#else
    // Every rank would do every file, into the same folder.
    throw CommandError("this build has no MPI (its VTK lacks ParallelMPI): run batch without "
                       "mpirun");
#endif
  }
  BatchRun run(options, key);
  fs::create_directories(options.outputDir);
  runSerially(run);
  return { run.finish(), run.size() };
}

void runBatch(const BatchOptions& options)
{
  swm::SecretKey key; // wiped on every way out of the command
  options.key.resolve(key);
  const Outcome outcome = runDistributed(options, key.value);
  if (outcome.failed > 0)
  {
    throw CommandError(std::to_string(outcome.failed) + " of " + std::to_string(outcome.files) +
      " meshes failed; manifest.json gives each reason");
  }
}

} // namespace

void addBatchCommand(CLI::App& app)
{
  auto options = std::make_shared<BatchOptions>();
  CLI::App* command = app.add_subcommand("batch",
    "Watermark every mesh of a folder tree: the published meshes, their references and a "
    "manifest, resumable");
  command->add_option("INPUT_DIR", options->inputDir, "Folder of meshes, searched recursively")
    ->required()
    ->check(CLI::ExistingDirectory);
  command
    ->add_option("OUTPUT_DIR", options->outputDir,
      "Folder for published/ (the watermarked meshes, mirroring INPUT_DIR), references/ (each "
      "mesh's reference, NAME.vtp: keep them with the key) and manifest.json")
    ->required();
  CLI::Option* one = command->add_option("--message", options->message,
    "One message for every mesh: 0x and hexadecimal digits, or 0b and bits");
  command
    ->add_option("--messages", options->messagesFile,
      "A message per mesh: a CSV file of input,message lines, each input relative to INPUT_DIR")
    ->check(CLI::ExistingFile)
    ->excludes(one);
  options->key.addTo(command);
  options->settings.addTo(command);
  command->add_flag("--force", options->force,
    "Replace published meshes and references that the manifest does not say this command wrote");
  command->callback([options]() { runBatch(*options); });
}

} // namespace swmcli
