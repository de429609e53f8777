// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmcli_Manifest_h
#define swmcli_Manifest_h

// The manifest that `batch` keeps in OUTPUT_DIR/manifest.json and `batch-extract` reads: one
// entry per input file.

#include "swmJson.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

namespace swmcli
{

/// The status of an entry whose files are being written.
inline constexpr const char* Writing = "writing";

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

/// An entry as the manifest's JSON holds it, and back (missing fields left empty): also what MPI
/// ranks send each other.
nlohmann::json toJson(const Entry& e);
Entry fromJson(const nlohmann::json& j);

/// The entries of the manifest at `path`, by input; none when there is no file. Throws
/// CommandError when it is not a manifest `batch` wrote.
std::map<std::string, Entry> readManifest(const std::filesystem::path& path);

/// Writes the manifest whole to a sibling file and renames it over the old one, so that a run
/// killed at any moment leaves a manifest that reads.
void writeManifest(const std::filesystem::path& path, const std::filesystem::path& inputDir,
  const std::map<std::string, Entry>& entries);

} // namespace swmcli

#endif
