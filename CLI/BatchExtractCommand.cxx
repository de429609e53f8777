// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// `batch-extract`: which references each suspect of a folder carries.
#include "CommandSupport.h"
#include "Commands.h"
#include "Manifest.h"
#include "Reading.h"

#include "vtkSpectralWatermarkExtract.h"

#include "vtkFieldData.h"
#include "vtkPolyData.h"

#include "swm/watermark/KeyFile.h"

#include "swmJson.h"
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

namespace swmcli
{

namespace
{

namespace fs = std::filesystem;

struct BatchExtractOptions
{
  std::string suspects;
  std::string references;
  KeyOptions key;
  ReadSettings read;
  bool tryAll = false;
  bool json = false;
};

/// One suspect read against one reference.
struct Reading
{
  std::string reference; ///< relative to REFERENCES
  bool detected = false;
  bool verified = false;
  std::string message;
  double falseAlarm = std::nan("");
  /// Where in the decoder's list the checksum matched (see vtkSpectralWatermarkExtract).
  int listRank = -1;
  std::string error;
};

/// What one suspect carries.
struct SuspectReport
{
  std::string suspect;   ///< relative to SUSPECT_DIR
  std::string matchedBy; ///< "manifest" or "search"
  std::vector<Reading> readings;
};

/// Which references to read each suspect against: the manifest's for its path, else all; into
/// `suspectsOf`, each reference's suspects, by their index in the result.
std::vector<SuspectReport> plan(
  const BatchExtractOptions& options, std::map<std::string, std::vector<size_t>>& suspectsOf)
{
  const fs::path root(options.references);
  // With a manifest, the references of its finished files only: the folder also holds the
  // published meshes.
  std::map<std::string, std::string> byInput;
  std::vector<std::string> all;
  for (const auto& [input, entry] : readManifest(root / "manifest.json"))
  {
    if (entry.status == "ok")
    {
      byInput[input] = entry.reference;
      all.push_back(entry.reference);
    }
  }
  if (byInput.empty())
  {
    all = filesUnder(options.references,
      [](const std::string& path) { return fs::path(path).extension() == ".vtp"; });
  }
  if (all.empty())
  {
    throw CommandError("no reference (.vtp) under " + options.references);
  }
  std::vector<SuspectReport> reports;
  for (const std::string& suspect : filesUnder(options.suspects, isMeshFile))
  {
    SuspectReport report;
    report.suspect = suspect;
    const auto match = byInput.find(suspect);
    const bool matched = match != byInput.end() && !options.tryAll;
    report.matchedBy = matched ? "manifest" : "search";
    for (const std::string& reference : matched ? std::vector<std::string>{ match->second } : all)
    {
      suspectsOf[reference].push_back(reports.size());
    }
    reports.push_back(report);
  }
  return reports;
}

/// Reads each reference once, with one filter that keeps its spectra, against its suspects.
void readAll(const BatchExtractOptions& options, const std::string& key,
  const std::map<std::string, std::vector<size_t>>& suspectsOf, std::vector<SuspectReport>& reports)
{
  for (const auto& [reference, suspects] : suspectsOf)
  {
    vtkSmartPointer<vtkPolyData> mesh;
    std::string referenceError;
    try
    {
      mesh = readMesh((fs::path(options.references) / reference).string());
    }
    catch (const Interrupted&)
    {
      throw;
    }
    catch (const CommandError& error)
    {
      referenceError = error.what();
    }
    auto extract = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
    for (const size_t s : suspects)
    {
      Reading r;
      r.reference = reference;
      r.error = referenceError;
      try
      {
        if (r.error.empty())
        {
          vtkSmartPointer<vtkPolyData> suspect =
            readMesh((fs::path(options.suspects) / reports[s].suspect).string());
          Steps steps;
          const vtkSmartPointer<vtkPolyData> read =
            readWatermark(suspect, mesh, key, "", options.read, steps, extract);
          vtkFieldData* fields = read->GetFieldData();
          r.detected = numberField(fields, "Detected") != 0.0;
          r.verified = numberField(fields, "Verified") != 0.0;
          r.message = stringField(fields, "Message");
          r.falseAlarm = numberField(fields, "FalseAlarmProbability");
          r.listRank = static_cast<int>(numberField(fields, "ListRank"));
        }
      }
      catch (const Interrupted&)
      {
        throw;
      }
      catch (const CommandError& error)
      {
        r.error = error.what();
      }
      reports[s].readings.push_back(r);
    }
  }
}

/// Prints the reports; returns the number of suspects that could not be read at all.
int print(const BatchExtractOptions& options, const std::vector<SuspectReport>& reports)
{
  int unread = 0;
  nlohmann::json all = nlohmann::json::array();
  for (const SuspectReport& report : reports)
  {
    nlohmann::json readings = nlohmann::json::array();
    std::vector<std::string> carried;
    bool anyRead = false;
    for (const Reading& r : report.readings)
    {
      anyRead = anyRead || r.error.empty();
      readings.push_back({ { "reference", r.reference }, { "detected", r.detected },
        { "verified", r.verified }, { "message", r.message },
        { "false_alarm_probability",
          std::isnan(r.falseAlarm) ? nlohmann::json() : nlohmann::json(r.falseAlarm) },
        { "list_rank", r.listRank }, { "error", r.error } });
      if (r.detected)
      {
        char line[512];
        std::snprintf(line, sizeof(line), "%s (message %s%s, false-alarm probability %.3g)",
          r.reference.c_str(), r.message.c_str(), r.verified ? ", verified" : "", r.falseAlarm);
        carried.push_back(line);
      }
    }
    unread += anyRead ? 0 : 1;
    all.push_back({ { "suspect", report.suspect }, { "matched_by", report.matchedBy },
      { "readings", readings } });
    if (options.json)
    {
      continue;
    }
    if (!anyRead)
    {
      std::printf("%s: not read: %s\n", report.suspect.c_str(),
        report.readings.empty() ? "no reference" : report.readings.front().error.c_str());
    }
    else if (carried.empty())
    {
      std::printf("%s: carries none of the %zu references it was read against (%s)\n",
        report.suspect.c_str(), report.readings.size(), report.matchedBy.c_str());
    }
    for (const std::string& line : carried)
    {
      std::printf(
        "%s: carries %s (%s)\n", report.suspect.c_str(), line.c_str(), report.matchedBy.c_str());
    }
  }
  if (options.json)
  {
    std::cout << nlohmann::json({ { "suspects", all } }).dump(1) << "\n";
  }
  return unread;
}

void runBatchExtract(const BatchExtractOptions& options)
{
  swm::SecretKey key; // wiped on every way out of the command
  options.key.resolve(key);
  std::map<std::string, std::vector<size_t>> suspectsOf;
  std::vector<SuspectReport> reports = plan(options, suspectsOf);
  readAll(options, key.value, suspectsOf, reports);
  const int unread = print(options, reports);
  if (unread > 0)
  {
    throw CommandError(std::to_string(unread) + " of " + std::to_string(reports.size()) +
      " suspects could not be read against any reference");
  }
}

} // namespace

void addBatchExtractCommand(CLI::App& app)
{
  auto options = std::make_shared<BatchExtractOptions>();
  CLI::App* command = app.add_subcommand(
    "batch-extract", "Tell which references each suspect of a folder tree carries");
  command
    ->add_option("SUSPECT_DIR", options->suspects, "Folder of suspect meshes, searched recursively")
    ->required()
    ->check(CLI::ExistingDirectory);
  command
    ->add_option("REFERENCES", options->references,
      "Folder of references (.vtp, searched recursively), such as the OUTPUT_DIR of batch: "
      "with its manifest.json, a suspect at the path of one of its inputs is read against "
      "that input's reference alone, and any other against every reference")
    ->required()
    ->check(CLI::ExistingDirectory);
  options->key.addTo(command);
  command->add_flag("--try-all", options->tryAll,
    "Read every suspect against every reference, whatever the manifest says");
  command->add_flag("--json", options->json, "Print one JSON object instead of text");
  options->read.addTo(command);
  command->callback([options]() { runBatchExtract(*options); });
}

} // namespace swmcli
