// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "CommandSupport.h"

#include "ProgressDisplay.h"

#include "vtkMeshFileReader.h"
#include "vtkMeshFileWriter.h"

#include "vtkAlgorithm.h"
#include "vtkMath.h"
#include "vtkMessageCollector.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSpectralWatermarkEmbed.h"
#include "vtkWatermarkPatchFilter.h"

#include "swm/Departures.h"
#include "swm/Method.h"
#include "swm/Types.h"
#include "swm/watermark/ChannelCode.h"
#include "swm/watermark/KeyFile.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace swmcli
{

namespace
{

bool sameFile(const fs::path& a, const fs::path& b)
{
  std::error_code status;
  return fs::exists(a, status) && fs::exists(b, status) && fs::equivalent(a, b, status);
}

} // namespace

void update(vtkAlgorithm* algorithm)
{
  // Every stage upstream is watched: a failure there leaves this one with nothing to run on.
  vtkNew<vtkMessageCollector> messages;
  bool succeeded = false;
  {
    const ProgressDisplay progress(algorithm);
    succeeded = messages->Update(algorithm);
  }
  if (ProgressDisplay::interrupted())
  {
    throw Interrupted("interrupted (Ctrl-C): stopped before writing anything more");
  }
  messages->WriteWarnings(std::cerr);
  if (!succeeded)
  {
    throw CommandError(messages->GetErrors());
  }
}

vtkSmartPointer<vtkPolyData> readMesh(const std::string& path)
{
  auto reader = vtkSmartPointer<vtkMeshFileReader>::New();
  reader->SetFileName(path.c_str());
  update(reader);
  vtkSmartPointer<vtkPolyData> mesh = reader->GetOutput();
  return mesh;
}

std::vector<std::string> filesUnder(
  const std::string& root, const std::function<bool(const std::string&)>& keep)
{
  namespace fs = std::filesystem;
  std::vector<std::string> found;
  for (const fs::directory_entry& item : fs::recursive_directory_iterator(root))
  {
    if (item.is_regular_file() && keep(item.path().string()))
    {
      // Lexically: fs::relative() resolves links, so a linked file's path would lead out of the
      // folder, and the outputs mirrored on it out of OUTPUT_DIR.
      found.push_back(item.path().lexically_relative(root).generic_string());
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

bool isMeshFile(const std::string& path)
{
  return vtkMeshFileReader::IsSupportedFileName(path.c_str());
}

void checkWritable(const std::string& path, bool force, const std::vector<std::string>& inputs)
{
  if (!vtkMeshFileWriter::IsSupportedFileName(path.c_str()))
  {
    throw CommandError("cannot write " + path + ": its extension is none of " +
      vtkMeshFileWriter::GetSupportedExtensions());
  }
  checkWritableFile(path, force, inputs);
}

void checkWritableFile(const std::string& path, bool force, const std::vector<std::string>& inputs)
{
  for (const std::string& input : inputs)
  {
    if (sameFile(path, input))
    {
      throw CommandError("refusing to write " + path + ": it is an input of this command");
    }
  }
  std::error_code status;
  if (fs::is_directory(path, status))
  {
    throw CommandError("cannot write " + path + ": it is a directory");
  }
  if (!force && fs::exists(path, status))
  {
    throw CommandError(path + " exists; pass --force to replace it");
  }
  const fs::path folder = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : ".";
  if (!fs::is_directory(folder, status))
  {
    throw CommandError(
      "cannot write " + path + ": the folder " + folder.string() + " does not exist");
  }
  if (access(folder.c_str(), W_OK) != 0)
  {
    throw CommandError(
      "cannot write " + path + ": the folder " + folder.string() + " is not writable");
  }
}

void writeMesh(
  vtkPolyData* mesh, const std::string& path, bool force, const std::vector<std::string>& inputs)
{
  checkWritable(path, force, inputs);
  auto writer = vtkSmartPointer<vtkMeshFileWriter>::New();
  writer->SetFileName(path.c_str());
  writer->SetOverwrite(force);
  writer->SetInputData(mesh);
  update(writer);
}

KeyOptions::~KeyOptions()
{
  swm::wipe(this->key);
}

int parseAndRun(
  CLI::App& app, int argc, char** argv, const char* program, const std::function<int()>& run)
{
  try
  {
    app.parse(argc, argv);
    return run();
  }
  catch (const CLI::ParseError& error)
  {
    return app.exit(error) == 0 ? 0 : 1;
  }
  catch (const std::exception& error)
  {
    std::cerr << program << ": " << error.what() << "\n";
    return 1;
  }
}

void wipeParsedKeys(CLI::App& app)
{
  // CLI11 keeps the text of each option it parsed, and --key's is the key. Its strings are not
  // const objects, only handed out as const references.
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; }))
  {
    if (CLI::Option* option = command->get_option_no_throw("--key"))
    {
      for (const std::string& copy : option->results())
      {
        swm::wipe(const_cast<std::string&>(copy));
      }
    }
  }
}

void KeyOptions::addTo(CLI::App* command)
{
  command->add_option("--key", this->key,
    "The secret key (it may show in the shell history: prefer --key-file or the "
    "SPECTRAL_WATERMARK_KEY environment variable)");
  command
    ->add_option(
      "--key-file", this->keyFile, "Read the key from this file (one trailing newline is dropped)")
    ->check(CLI::ExistingFile);
}

void KeyOptions::resolve(swm::SecretKey& resolved) const
{
  const char* environment = std::getenv("SPECTRAL_WATERMARK_KEY");
  if (!this->key.empty() && !this->keyFile.empty())
  {
    throw CommandError("give the key once: --key or --key-file, not both");
  }
  if (!this->keyFile.empty())
  {
    try
    {
      resolved.value = swm::readKeyFile(this->keyFile);
    }
    catch (const swm::Error& e)
    {
      throw CommandError(e.what());
    }
  }
  else if (!this->key.empty())
  {
    resolved.value = this->key;
  }
  else if (environment && *environment)
  {
    resolved.value = environment;
  }
  else
  {
    throw CommandError(
      "no key: give it with --key, --key-file or the SPECTRAL_WATERMARK_KEY environment variable");
  }
}

PatchOptions::PatchOptions()
  : patchSize(vtkNew<vtkWatermarkPatchFilter>()->GetPatchSize())
  , maximumPatches(vtkNew<vtkWatermarkPatchFilter>()->GetMaximumNumberOfPatches())
{
}

void PatchOptions::addTo(CLI::App* command)
{
  command
    ->add_option("--patch-size", this->patchSize,
      "Fewest vertices per patch; 0 chooses from the mesh: each connected component of up to "
      "10,000 vertices whole, larger ones cut into patches of at least 10,000")
    ->capture_default_str()
    ->check(CLI::IsMember({ 0LL }) | CLI::Range(3LL, 1LL << 40));
  command
    ->add_option("--max-patches", this->maximumPatches, "Most patches to make; 0: all that fit")
    ->capture_default_str()
    ->check(CLI::NonNegativeNumber);
  command->add_option("--seeds", this->seeds, "Two seed vertex ids I,J of the centre lattice")
    ->delimiter(',')
    ->expected(2);
}

void PatchOptions::configure(vtkWatermarkPatchFilter* filter) const
{
  filter->SetPatchSize(this->patchSize);
  filter->SetMaximumNumberOfPatches(this->maximumPatches);
  if (this->seeds.size() == 2)
  {
    filter->SetSeedIds(this->seeds[0], this->seeds[1]);
  }
}

void addThreadsOption(CLI::App* command, int& threads, const std::string& what)
{
  command->add_option("--threads", threads, what)
    ->capture_default_str()
    ->check(CLI::Range(0, 1024));
}

void addPresetOption(
  CLI::App* command, std::string& preset, std::string& paperChoices, const std::string& what)
{
  std::string names;
  for (const swm::Departure departure : swm::allDepartures())
  {
    names += (names.empty() ? "" : ", ") + swm::departureName(departure);
  }
  command->add_option("--paper-choices", paperChoices,
    "Follow the paper in these choices only, separated by commas (the README's departures): " +
      names);
  command->add_option("--preset", preset, what)
    ->check(CLI::IsMember({ swm::methodName(swm::Method::SpectralWatermark),
                            swm::methodName(swm::Method::Ohbuchi2002) },
      CLI::ignore_case));
}

int presetMethod(const std::string& preset)
{
  return preset.empty() ? -1 : static_cast<int>(swm::parseMethod(preset));
}

void addChannelCodeOption(CLI::App* command, std::string& code, const std::string& what)
{
  command->add_option("--code", code, what)
    ->capture_default_str()
    ->check(CLI::IsMember(
      { std::string(AutomaticChannelCode), swm::channelCodeName(swm::ChannelCode::Repetition),
        swm::channelCodeName(swm::ChannelCode::Convolutional) },
      CLI::ignore_case));
}

int channelCodeProperty(const std::string& code)
{
  std::string lower = code;
  std::transform(lower.begin(), lower.end(), lower.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == AutomaticChannelCode)
  {
    return vtkSpectralWatermarkEmbed::CHANNEL_CODE_AUTOMATIC;
  }
  return swm::parseChannelCode(lower) == swm::ChannelCode::Convolutional
    ? vtkSpectralWatermarkEmbed::CHANNEL_CODE_CONVOLUTIONAL
    : vtkSpectralWatermarkEmbed::CHANNEL_CODE_REPETITION;
}

std::string defaultChannelCodeName()
{
  switch (vtkNew<vtkSpectralWatermarkEmbed>()->GetChannelCode())
  {
    case vtkSpectralWatermarkEmbed::CHANNEL_CODE_REPETITION:
      return swm::channelCodeName(swm::ChannelCode::Repetition);
    case vtkSpectralWatermarkEmbed::CHANNEL_CODE_CONVOLUTIONAL:
      return swm::channelCodeName(swm::ChannelCode::Convolutional);
    default:
      return AutomaticChannelCode;
  }
}

Displacement vertexDisplacement(vtkPolyData* original, vtkPolyData* moved)
{
  Displacement result;
  const vtkIdType n = original->GetNumberOfPoints();
  double sum = 0.0;
  double largest = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double a[3], b[3];
    original->GetPoint(i, a);
    moved->GetPoint(i, b);
    const double d2 = vtkMath::Distance2BetweenPoints(a, b);
    sum += d2;
    largest = std::max(largest, d2);
  }
  const double diagonal = original->GetLength();
  if (n > 0 && diagonal > 0.0)
  {
    result.rmsPercent = 100.0 * std::sqrt(sum / static_cast<double>(n)) / diagonal;
    result.maximumPercent = 100.0 * std::sqrt(largest) / diagonal;
  }
  return result;
}

std::string installedResource(const std::string& name, const std::string& source)
{
  std::error_code status;
  const fs::path executable = fs::read_symlink("/proc/self/exe", status);
  if (!status)
  {
    const fs::path installed =
      executable.parent_path().parent_path() / "share" / "SpectralWatermark" / name;
    if (fs::exists(installed, status))
    {
      return installed.string();
    }
  }
  return source;
}

std::string dataDirectory(const std::string& override)
{
  return override.empty() ? installedResource("Data", SWM_SOURCE_DATA_DIR) : override;
}

} // namespace swmcli
