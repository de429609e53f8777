// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "CommandSupport.h"
#include "Commands.h"
#include "Reading.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"

#include "swm/alignment/Alignment.h"
#include "swm/watermark/KeyFile.h"

#include "swmJson.h"
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace swmcli
{

namespace
{

struct ExtractOptions
{
  std::string suspect;
  std::string reference;
  std::string expect;
  KeyOptions key;
  ReadSettings read;
  bool json = false;
};

void printJSON(const ExtractOptions& options, vtkFieldData* fields, const Steps& steps)
{
  vtkDataArray* correlation = fields->GetArray("PatchCorrelation");
  vtkDataArray* coverage = fields->GetArray("PatchCoverage");
  nlohmann::json report;
  report["detected"] = numberField(fields, "Detected") != 0.0;
  report["verified"] = numberField(fields, "Verified") != 0.0;
  report["message"] = stringField(fields, "Message");
  report["bits"] = stringField(fields, "Bits");
  report["false_alarm_probability"] = numberField(fields, "FalseAlarmProbability");
  report["log10_false_alarm_probability"] = numberField(fields, "Log10FalseAlarmProbability");
  report["false_alarm_threshold"] = options.read.threshold;
  report["detection_score"] = numberField(fields, "DetectionScore");
  report["list_rank"] = static_cast<int>(numberField(fields, "ListRank"));
  if (fields->GetArray("BitErrors"))
  {
    report["bit_errors"] = static_cast<int>(numberField(fields, "BitErrors"));
  }
  if (fields->GetArray("ChannelGain"))
  {
    const auto values = [fields](const char* name)
    {
      std::vector<double> v;
      vtkDataArray* array = fields->GetArray(name);
      for (vtkIdType i = 0; array && i < array->GetNumberOfTuples(); ++i)
      {
        v.push_back(array->GetTuple1(i));
      }
      return v;
    };
    report["channel"] = { { "gain", numberField(fields, "ChannelGain") },
      { "noise", numberField(fields, "ChannelNoise") },
      { "eb_n0_db", numberField(fields, "ChannelEbN0dB") },
      { "capacity_bits", numberField(fields, "ChannelCapacityBits") },
      { "part_gain", values("ChannelPartGain") }, { "part_snr", values("ChannelPartSNR") } };
  }
  nlohmann::json patches = nlohmann::json::array();
  for (vtkIdType p = 0; correlation && p < correlation->GetNumberOfTuples(); ++p)
  {
    patches.push_back(
      { { "correlation", correlation->GetTuple1(p) }, { "coverage", coverage->GetTuple1(p) } });
  }
  report["patches"] = patches;
  report["aligned"] = !options.read.noAlign;
  report["resampled"] = steps.resampled;
  report["alignment_error"] = steps.alignmentError;
  report["alignment_ok"] = steps.alignmentTrusted;
  report["alignment_inliers"] = steps.inlierFraction;
  report["alignment_overlap"] = steps.overlap;
  report["alignment_matrix"] = steps.matrix;
  report["coverage"] = steps.vertexCoverage;
  report["seconds"] = { { "align", steps.alignSeconds }, { "resample", steps.resampleSeconds },
    { "extract", steps.extractSeconds } };
  std::cout << report.dump(2) << "\n";
}

void printText(const ExtractOptions& options, vtkFieldData* fields, const Steps& steps)
{
  const std::vector<double>& m = steps.matrix;
  if (!options.read.noAlign)
  {
    std::printf("aligned: error %.3g of the bounding-box diagonal, scale %.4g (%.2f s)\n",
      steps.alignmentError,
      std::cbrt(m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
        m[2] * (m[4] * m[9] - m[5] * m[8])),
      steps.alignSeconds);
    if (!steps.alignmentTrusted)
    {
      std::printf("alignment failed: error %.3g of the diagonal, and only %.0f%% of the suspect "
                  "lies within %g diagonals of the reference (a right fit puts at least %.0f%% "
                  "there); the bits below are read from a misplaced suspect\n",
        steps.alignmentError, 100.0 * steps.inlierFraction, swm::AlignmentTrustRadius,
        100.0 * swm::TrustedInlierFraction);
    }
  }
  if (steps.sameConnectivity && !options.read.noResample)
  {
    std::printf("resampled: not needed, the suspect has the reference's cells\n");
  }
  else if (steps.resampled)
  {
    std::printf("resampled: %.1f%% of the reference's vertices hit the suspect (%.2f s)\n",
      100.0 * steps.vertexCoverage, steps.resampleSeconds);
  }
  const std::string bits = stringField(fields, "Bits");
  const bool detected = numberField(fields, "Detected") != 0.0;
  const double log10Probability = numberField(fields, "Log10FalseAlarmProbability");
  std::printf("message: %s\n", stringField(fields, "Message").c_str());
  std::printf("bits:    %s\n", bits.c_str());
  const char* verdict = detected ? "WATERMARK DETECTED" : "no watermark detected";
  if (log10Probability < -300.0)
  {
    std::printf("verdict: %s (false-alarm probability 1e%.0f; threshold %g)\n", verdict,
      log10Probability, options.read.threshold);
  }
  else
  {
    std::printf("verdict: %s (false-alarm probability %.3g; threshold %g)\n", verdict,
      numberField(fields, "FalseAlarmProbability"), options.read.threshold);
  }
  if (detected)
  {
    std::string verification = "not verified: the checksum does not match (or the reference "
                               "has none), so some bits may be wrong; the detection still stands";
    if (numberField(fields, "Verified") != 0.0)
    {
      verification = numberField(fields, "ListRank") > 0.0
        ? "verified: the checksum of a payload further down the decoder's list matches, so every "
          "bit is right (with a list of " +
          std::to_string(options.read.listSize) +
          ", a wrong one passes with a chance of about 1 in " +
          std::to_string((1 << 16) / options.read.listSize) + ")"
        : "verified: its checksum matches, so every bit is right";
    }
    std::printf("message %s\n", verification.c_str());
  }
  std::printf("score:   %.4g (mean squared normalised bit correlation; 1 on average without "
              "this key's watermark)\n",
    numberField(fields, "DetectionScore"));
  if (fields->GetArray("BitErrors"))
  {
    std::printf(
      "bit errors: %d of %zu\n", static_cast<int>(numberField(fields, "BitErrors")), bits.size());
  }
  if (fields->GetArray("ChannelGain"))
  {
    const double capacity = numberField(fields, "ChannelCapacityBits");
    std::printf("channel: %.2f of the embedded amplitude left, Eb/N0 %.1f dB, capacity %.0f bits "
                "for a %zu-bit message%s\n",
      numberField(fields, "ChannelGain"), numberField(fields, "ChannelEbN0dB"), capacity,
      bits.size(),
      capacity < static_cast<double>(bits.size())
        ? ": out of reach, no code reads it reliably at this strength and band"
        : "");
  }
  vtkDataArray* correlation = fields->GetArray("PatchCorrelation");
  vtkDataArray* coverage = fields->GetArray("PatchCoverage");
  std::printf("%6s %12s %10s\n", "patch", "correlation", "coverage");
  for (vtkIdType p = 0; correlation && p < correlation->GetNumberOfTuples(); ++p)
  {
    std::printf("%6lld %12.4f %10.3f\n", static_cast<long long>(p), correlation->GetTuple1(p),
      coverage->GetTuple1(p));
  }
}

void runExtract(const ExtractOptions& options)
{
  swm::SecretKey key; // wiped on every way out of the command
  options.key.resolve(key);
  vtkSmartPointer<vtkPolyData> reference = readMesh(options.reference);
  vtkSmartPointer<vtkPolyData> suspect = readMesh(options.suspect);

  Steps steps;
  vtkSmartPointer<vtkPolyData> read =
    readWatermark(suspect, reference, key.value, options.expect, options.read, steps);
  vtkFieldData* fields = read->GetFieldData();
  (options.json ? printJSON : printText)(options, fields, steps);
}

} // namespace

void addExtractCommand(CLI::App& app)
{
  auto options = std::make_shared<ExtractOptions>();
  CLI::App* command = app.add_subcommand(
    "extract", "Read the watermark of a suspect mesh and tell whether it carries one");
  command
    ->add_option("SUSPECT", options->suspect, "The suspect mesh (.ply .obj .stl .vtp .vtk .off)")
    ->required()
    ->check(CLI::ExistingFile);
  command->add_option("--reference", options->reference, "The reference .vtp written by embed")
    ->required()
    ->check(CLI::ExistingFile);
  options->key.addTo(command);
  command->add_option("--expect", options->expect, "The message expected; prints the bit errors");
  command->add_flag("--json", options->json, "Print one JSON object instead of text");
  options->read.addTo(command);
  command->callback([options]() { runExtract(*options); });
}

} // namespace swmcli
