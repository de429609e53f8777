// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// `batch`: watermarks every mesh of a folder tree, with a manifest that makes a run resumable.
#include "CommandSupport.h"
#include "Commands.h"
#include "Embedding.h"

#include "vtkPolyData.h"

#include "swm/watermark/KeyFile.h"
#include "swm/watermark/Message.h"

#include "swmJson.h"
#include <CLI/CLI.hpp>
#include <sodium.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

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

/// The status of an entry whose files are being written.
const char* const Writing = "writing";

/// What the manifest says of one input file. Paths are relative: `input` to INPUT_DIR, the
/// others to OUTPUT_DIR.
struct Entry
{
  std::string input;
  std::string output;
  std::string reference;
  std::string inputHash;
  std::string outputHash;
  std::string referenceHash;
  std::string message;
  std::string status; ///< "ok", "failed", or Writing while its files are written
  std::string error;
  double seconds = 0.0;
  double mrms = std::nan(""); ///< over the diagonal
};

nlohmann::json toJson(const Entry& e)
{
  return { { "input", e.input }, { "output", e.output }, { "reference", e.reference },
    { "input_sha256", e.inputHash }, { "output_sha256", e.outputHash },
    { "reference_sha256", e.referenceHash }, { "message", e.message }, { "status", e.status },
    { "error", e.error }, { "seconds", e.seconds },
    { "mrms", std::isnan(e.mrms) ? nlohmann::json() : nlohmann::json(e.mrms) } };
}

Entry fromJson(const nlohmann::json& j)
{
  Entry e;
  const auto text = [&](const char* name)
  { return j.contains(name) && j[name].is_string() ? j[name].get<std::string>() : ""; };
  e.input = text("input");
  e.output = text("output");
  e.reference = text("reference");
  e.inputHash = text("input_sha256");
  e.outputHash = text("output_sha256");
  e.referenceHash = text("reference_sha256");
  e.message = text("message");
  e.status = text("status");
  e.error = text("error");
  e.seconds = j.contains("seconds") && j["seconds"].is_number() ? j["seconds"].get<double>() : 0.0;
  e.mrms = j.contains("mrms") && j["mrms"].is_number() ? j["mrms"].get<double>() : std::nan("");
  return e;
}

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

/// The meshes under `root` that readMesh() reads, by their paths relative to it, in order.
std::vector<std::string> findMeshes(const fs::path& root)
{
  static const std::vector<std::string> extensions = { ".ply", ".obj", ".stl", ".vtp", ".vtk",
    ".off" };
  std::vector<std::string> found;
  for (const fs::directory_entry& item : fs::recursive_directory_iterator(root))
  {
    std::string extension = item.path().extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
      [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (item.is_regular_file() &&
      std::find(extensions.begin(), extensions.end(), extension) != extensions.end())
    {
      found.push_back(fs::relative(item.path(), root).generic_string());
    }
  }
  std::sort(found.begin(), found.end());
  return found;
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

std::map<std::string, Entry> readManifest(const fs::path& path)
{
  std::map<std::string, Entry> entries;
  std::ifstream file(path);
  if (!file)
  {
    return entries;
  }
  nlohmann::json manifest;
  try
  {
    manifest = nlohmann::json::parse(file);
  }
  catch (const nlohmann::json::exception& error)
  {
    throw CommandError(path.string() + " is not a manifest this command wrote (" + error.what() +
      "); move it away to start anew");
  }
  for (const nlohmann::json& j : manifest.value("files", nlohmann::json::array()))
  {
    const Entry e = fromJson(j);
    entries[e.input] = e;
  }
  return entries;
}

/// The manifest, written whole to a sibling file and renamed over the old one, so that a run
/// killed at any moment leaves a manifest that reads.
void writeManifest(
  const fs::path& path, const fs::path& inputDir, std::map<std::string, Entry>& entries)
{
  nlohmann::json files = nlohmann::json::array();
  for (const auto& [input, entry] : entries)
  {
    files.push_back(toJson(entry));
  }
  const nlohmann::json manifest = { { "manifest", "spectral-watermark batch" }, { "version", 1 },
    { "input_dir", fs::absolute(inputDir).lexically_normal().string() }, { "files", files } };
  const fs::path partial = path.string() + ".partial";
  {
    std::ofstream file(partial);
    file << manifest.dump(1) << "\n";
    if (!file)
    {
      throw CommandError("cannot write " + partial.string());
    }
  }
  fs::rename(partial, path);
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
void watermark(Entry& e, const fs::path& in, const fs::path& out, const std::string& key,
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
    writeMesh(embedded.watermarked, output.string(), true, { (in / e.input).string() });
    writeMesh(embedded.reference, reference.string(), true, { (in / e.input).string() });
    e.outputHash = fileDigest(output);
    e.referenceHash = fileDigest(reference);
    e.status = "ok";
    e.error.clear();
  }
  catch (const std::exception& error)
  {
    e.error = error.what();
    e.outputHash.clear();
    e.referenceHash.clear();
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

void runBatch(const BatchOptions& options)
{
  const fs::path in(options.inputDir);
  const fs::path out(options.outputDir);
  checkFolders(in, out);
  if (options.message.empty() == options.messagesFile.empty())
  {
    throw CommandError("give either --message or --messages");
  }
  swm::SecretKey key; // wiped on every way out of the command
  options.key.resolve(key);
  std::map<std::string, std::string> messages;
  if (!options.messagesFile.empty())
  {
    messages = readMessages(options.messagesFile);
  }
  else
  {
    swm::parseMessage(options.message);
  }
  const std::vector<std::string> inputs = findMeshes(in);
  for (const auto& [input, message] : messages)
  {
    if (!std::binary_search(inputs.begin(), inputs.end(), input))
    {
      throw CommandError(
        options.messagesFile + " names " + input + ", which is not a mesh of " + options.inputDir);
    }
  }
  fs::create_directories(out);
  const fs::path manifestPath = out / "manifest.json";
  const std::map<std::string, Entry> previous = readManifest(manifestPath);
  std::map<std::string, Entry> entries;
  int done = 0;
  int skipped = 0;
  int failed = 0;
  for (const std::string& input : inputs)
  {
    Entry e;
    e.input = input;
    e.output = "published/" + input;
    e.reference = "references/" + input + ".vtp";
    const auto message = messages.find(input);
    e.message = options.message.empty()
      ? (message != messages.end() ? message->second : std::string())
      : options.message;
    const auto before = previous.find(input);
    const Entry* last = before != previous.end() ? &before->second : nullptr;
    if (last && stillComplete(*last, in, out, e.message))
    {
      entries[input] = *last;
      ++skipped;
      std::printf("%s: already watermarked, unchanged\n", input.c_str());
      continue;
    }
    e.status = "failed";
    try
    {
      if (e.message.empty())
      {
        throw CommandError("no message for it in " + options.messagesFile);
      }
      checkReplaceable(e, out, options.force, last);
      // Said before the files are written: a run killed while writing them lets the next
      // replace them.
      Entry writing = e;
      writing.status = Writing;
      entries[input] = writing;
      writeManifest(manifestPath, in, entries);
      watermark(e, in, out, key.value, options);
    }
    catch (const CommandError& error)
    {
      e.error = error.what();
    }
    (e.status == "ok" ? done : failed) += 1;
    if (e.status == "ok")
    {
      std::printf("%s: watermarked, MRMS %.4f%% of the diagonal (%.1f s)\n", input.c_str(),
        100.0 * e.mrms, e.seconds);
    }
    else
    {
      std::printf("%s: failed: %s\n", input.c_str(), e.error.c_str());
    }
    std::fflush(stdout);
    entries[input] = e;
    writeManifest(manifestPath, in, entries); // after every file, so that a rerun resumes
  }
  writeManifest(manifestPath, in, entries);
  std::printf("batch: %zu meshes: %d watermarked, %d already done, %d failed; wrote %s\n",
    inputs.size(), done, skipped, failed, manifestPath.string().c_str());
  if (failed > 0)
  {
    throw CommandError(std::to_string(failed) + " of " + std::to_string(inputs.size()) +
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
