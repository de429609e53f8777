// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmcli_CommandSupport_h
#define swmcli_CommandSupport_h

// What every subcommand of spectral-watermark, and the benchmark's harness, share: errors, mesh
// files, VTK's messages and the installed data.

#include "vtkSmartPointer.h"

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;
class vtkWatermarkPatchFilter;

namespace CLI
{
class App;
class Option;
}

namespace swm
{
struct SecretKey;
}

namespace swmcli
{

/// A failure to report to the user; main() prints it and exits with status 1.
class CommandError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Ctrl-C stopped the command (see ProgressDisplay); main() exits with status 130, as a shell
/// does. Loops over files rethrow it rather than count it as one file's failure.
class Interrupted : public CommandError
{
public:
  using CommandError::CommandError;
};

/// Runs the algorithm, showing its progress (see ProgressDisplay); prints its warnings as
/// "warning: ..." and throws CommandError with its errors, so the user sees VTK's messages
/// without VTK's file and line decorations, and Interrupted after a Ctrl-C.
void update(vtkAlgorithm* algorithm);

/// Reads a mesh of any supported format; throws CommandError naming the file on failure.
vtkSmartPointer<vtkPolyData> readMesh(const std::string& path);

/// The files under `root`, searched recursively, that `keep` accepts (it gets each path), by
/// their paths relative to `root` with '/' between folders, in order.
std::vector<std::string> filesUnder(
  const std::string& root, const std::function<bool(const std::string&)>& keep);

/// Whether readMesh() reads the file at `path`, by its extension.
bool isMeshFile(const std::string& path);

/// Writes a mesh by extension. Refuses to write over any of `inputs`, and over an existing
/// file unless `force`; the file appears whole or not at all.
void writeMesh(
  vtkPolyData* mesh, const std::string& path, bool force, const std::vector<std::string>& inputs);

/// Throws CommandError unless `path` can be written by writeMesh() (same rules), so that a
/// command fails before its work rather than after it.
void checkWritable(const std::string& path, bool force, const std::vector<std::string>& inputs);

/// The same rules for a file of any kind (reports, tables).
void checkWritableFile(const std::string& path, bool force, const std::vector<std::string>& inputs);

/// The secret key, from --key, --key-file or the SPECTRAL_WATERMARK_KEY environment variable.
/// Every copy made of it here is wiped when it goes: the option's value, the command-line
/// parser's copy of it, and the resolved key.
struct KeyOptions
{
  KeyOptions() = default;
  KeyOptions(const KeyOptions&) = delete;
  KeyOptions& operator=(const KeyOptions&) = delete;
  ~KeyOptions();

  std::string key;
  std::string keyFile;

  /// Adds --key and --key-file to a subcommand.
  void addTo(CLI::App* command);
  /// The key from exactly one source into `resolved`, which wipes it when it goes, whatever
  /// path the command leaves by; throws CommandError otherwise. It is never printed.
  void resolve(swm::SecretKey& resolved) const;
};

/// Parses the command line into `app`, then calls `run`, for the benchmark programs: a parse
/// error exits 1 after CLI11's message (help exits 0), and an exception from `run` is printed
/// after `program` and exits 1.
int parseAndRun(
  CLI::App& app, int argc, char** argv, const char* program, const std::function<int()>& run);

/// Wipes the text CLI11 kept of every subcommand's --key. Call it before `app` goes, on every
/// path out of the program.
void wipeParsedKeys(CLI::App& app);

/// Options shared by the commands that make patches.
struct PatchOptions
{
  PatchOptions();

  // vtkWatermarkPatchFilter's defaults (CommandSupport.cxx).
  long long patchSize;
  long long maximumPatches;
  std::vector<long long> seeds;

  void addTo(CLI::App* command);
  void configure(vtkWatermarkPatchFilter* filter) const;
};

/**
 * The `--preset NAME` option (spectralwatermark or ohbuchi2002, see swm::Method) into `preset`,
 * and `--paper-choices LIST` (departure names, see swm::Departure) into `paperChoices`, the
 * filters' PaperChoices. `what` says what the preset does for this command.
 */
void addPresetOption(
  CLI::App* command, std::string& preset, std::string& paperChoices, const std::string& what);

/// The `--threads T` option into `threads` (0 to 1024, 0 for every core); `what` is its help.
void addThreadsOption(
  CLI::App* command, int& threads, const std::string& what = "Threads; 0 uses all cores");

/// The filters' `Method` value of a preset name: -1 (from the reference) for an empty one.
int presetMethod(const std::string& preset);

/// The `--code` value that leaves the choice to vtkSpectralWatermarkEmbed.
constexpr const char* AutomaticChannelCode = "automatic";

/// The `--code NAME` option (automatic, repetition or convolutional, see swm::ChannelCode) into
/// `code`, whose value on entry is the default shown.
void addChannelCodeOption(CLI::App* command, std::string& code, const std::string& what);

/// vtkSpectralWatermarkEmbed's `ChannelCode` value of a code name.
int channelCodeProperty(const std::string& code);

/// The code name of vtkSpectralWatermarkEmbed's default `ChannelCode`.
std::string defaultChannelCodeName();

/// RMS and maximum distance between corresponding points of two meshes with the same points,
/// as percentages of the first one's bounding-box diagonal.
struct Displacement
{
  double rmsPercent = 0.0;
  double maximumPercent = 0.0;
};
Displacement vertexDisplacement(vtkPolyData* original, vtkPolyData* moved);

/// A file or folder installed in PREFIX/share/SpectralWatermark, beside PREFIX/bin where the
/// program is; `source`, its copy in the source tree, when the program runs from the build.
std::string installedResource(const std::string& name, const std::string& source);

/// The folder of bundled meshes: `override` when given, else the installed or source copy.
std::string dataDirectory(const std::string& override);

} // namespace swmcli

#endif
