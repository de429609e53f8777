// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "Manifest.h"

#include "CommandSupport.h"

#include <fstream>

namespace swmcli
{

namespace fs = std::filesystem;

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
    throw CommandError(path.string() + " is not a manifest that batch wrote (" + error.what() +
      "); move it away to start anew");
  }
  for (const nlohmann::json& j : manifest.value("files", nlohmann::json::array()))
  {
    const Entry e = fromJson(j);
    entries[e.input] = e;
  }
  return entries;
}

void writeManifest(
  const fs::path& path, const fs::path& inputDir, const std::map<std::string, Entry>& entries)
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

} // namespace swmcli
