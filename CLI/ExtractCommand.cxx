// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "CommandSupport.h"
#include "Commands.h"

#include "vtkConnectivityResample.h"
#include "vtkMeshAlignPowell.h"
#include "vtkSpectralWatermarkExtract.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include "swm/alignment/Alignment.h"
#include "swm/watermark/KeyFile.h"

#include "swmJson.h"
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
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
  // The filters' own defaults, so that the command line states none of its own.
  double threshold = vtkNew<vtkSpectralWatermarkExtract>()->GetFalseAlarmThreshold();
  int threads = 0;
  bool json = false;
  bool noAlign = false;
  bool noResample = false;
  bool alignPerPatch = false;
  std::string preset;
  std::vector<double> initialTransform;
  double searchRadius = vtkNew<vtkConnectivityResample>()->GetSearchRadius();
};

std::string stringField(vtkFieldData* fields, const char* name)
{
  vtkAbstractArray* array = fields->GetAbstractArray(name);
  return array ? array->GetVariantValue(0).ToString() : std::string();
}

double numberField(vtkFieldData* fields, const char* name)
{
  vtkDataArray* array = fields->GetArray(name);
  return array ? array->GetTuple1(0) : std::nan("");
}

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// What each step of align -> resample -> extract did.
struct Steps
{
  std::vector<double> matrix = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  double alignmentError = 0.0;
  double inlierFraction = 1.0;
  double overlap = 1.0;
  bool alignmentTrusted = true;
  double alignSeconds = 0.0;
  bool sameConnectivity = false;
  bool resampled = false;
  double vertexCoverage = 1.0;
  double resampleSeconds = 0.0;
  double extractSeconds = 0.0;
};

/// The suspect in the reference's frame (vtkMeshAlignPowell), unless --no-align.
vtkSmartPointer<vtkPolyData> aligned(
  const ExtractOptions& options, vtkPolyData* suspect, vtkPolyData* reference, Steps& steps)
{
  if (options.noAlign)
  {
    return suspect;
  }
  const auto start = std::chrono::steady_clock::now();
  auto align = vtkSmartPointer<vtkMeshAlignPowell>::New();
  align->SetSuspectData(suspect);
  align->SetReferenceData(reference);
  align->SetAlignPerPatch(options.alignPerPatch);
  align->SetMethod(presetMethod(options.preset));
  align->SetNumberOfThreads(options.threads);
  if (!options.initialTransform.empty())
  {
    align->SetCoarseMode(vtkMeshAlignPowell::INITIAL);
    align->SetInitialTransform(options.initialTransform.data());
  }
  update(align);
  vtkSmartPointer<vtkPolyData> result = align->GetOutput();
  vtkDataArray* m = result->GetFieldData()->GetArray("AlignmentMatrix");
  for (int k = 0; k < 16; ++k)
  {
    steps.matrix[k] =
      m->GetComponent(k / m->GetNumberOfComponents(), k % m->GetNumberOfComponents());
  }
  vtkFieldData* fields = result->GetFieldData();
  steps.alignmentError = fields->GetArray("AlignmentError")->GetTuple1(0);
  steps.inlierFraction = fields->GetArray("AlignmentInlierFraction")->GetTuple1(0);
  steps.overlap = fields->GetArray("AlignmentOverlap")->GetTuple1(0);
  steps.alignmentTrusted = fields->GetArray("AlignmentTrusted")->GetTuple1(0) != 0.0;
  steps.alignSeconds = secondsSince(start);
  return result;
}

/// The suspect on the reference's connectivity (vtkConnectivityResample), unless --no-resample
/// or it has the reference's very cells: its vertices correspond already, and resampling would
/// only lose the tangential part of each displacement.
vtkSmartPointer<vtkPolyData> resampled(
  const ExtractOptions& options, vtkPolyData* suspect, vtkPolyData* reference, Steps& steps)
{
  steps.sameConnectivity = vtkConnectivityResample::HasSameCells(reference, suspect);
  steps.resampled = !options.noResample && !steps.sameConnectivity;
  if (!steps.resampled)
  {
    return suspect;
  }
  const auto start = std::chrono::steady_clock::now();
  auto resample = vtkSmartPointer<vtkConnectivityResample>::New();
  resample->SetReferenceData(reference);
  resample->SetSuspectData(suspect);
  resample->SetSearchRadius(options.searchRadius);
  resample->SetNumberOfThreads(options.threads);
  update(resample);
  vtkSmartPointer<vtkPolyData> result = resample->GetOutput();
  vtkDataArray* hits = result->GetPointData()->GetArray("ResampleHit");
  double sum = 0.0;
  for (vtkIdType i = 0; i < hits->GetNumberOfTuples(); ++i)
  {
    sum += hits->GetTuple1(i);
  }
  steps.vertexCoverage = hits->GetNumberOfTuples() ? sum / hits->GetNumberOfTuples() : 0.0;
  steps.resampleSeconds = secondsSince(start);
  return result;
}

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
  report["false_alarm_threshold"] = options.threshold;
  report["detection_score"] = numberField(fields, "DetectionScore");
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
  report["aligned"] = !options.noAlign;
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
  if (!options.noAlign)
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
  if (steps.sameConnectivity && !options.noResample)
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
      log10Probability, options.threshold);
  }
  else
  {
    std::printf("verdict: %s (false-alarm probability %.3g; threshold %g)\n", verdict,
      numberField(fields, "FalseAlarmProbability"), options.threshold);
  }
  if (detected)
  {
    std::printf("message %s\n",
      numberField(fields, "Verified") != 0.0
        ? "verified: its checksum matches, so every bit is right"
        : "not verified: the checksum does not match (or the reference has none), so some bits "
          "may be wrong; the detection still stands");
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
  if (!options.initialTransform.empty() && options.noAlign)
  {
    throw CommandError("--initial-transform starts the alignment, which --no-align skips");
  }
  swm::SecretKey key; // wiped on every way out of the command
  options.key.resolve(key);
  vtkSmartPointer<vtkPolyData> reference = readMesh(options.reference);
  vtkSmartPointer<vtkPolyData> suspect = readMesh(options.suspect);

  Steps steps;
  vtkSmartPointer<vtkPolyData> sampled =
    resampled(options, aligned(options, suspect, reference, steps), reference, steps);
  const auto start = std::chrono::steady_clock::now();
  auto extract = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
  extract->SetReferenceData(reference);
  extract->SetSuspectData(sampled);
  extract->SetKey(key.value.c_str());
  if (!options.expect.empty())
  {
    extract->SetExpectedMessage(options.expect.c_str());
  }
  extract->SetFalseAlarmThreshold(options.threshold);
  extract->SetMethod(presetMethod(options.preset));
  extract->SetNumberOfThreads(options.threads);
  update(extract);
  steps.extractSeconds = secondsSince(start);

  vtkFieldData* fields = extract->GetOutput(0)->GetFieldData();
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
  command
    ->add_option("--threshold", options->threshold,
      "Largest false-alarm probability at which a watermark counts as detected")
    ->capture_default_str()
    ->check(CLI::Range(0.0, 1.0));
  addPresetOption(command, options->preset,
    "The method the reference was made with; by default the one it records (naming the other "
    "fails)");
  command->add_option("--threads", options->threads, "Threads; 0 uses all cores")
    ->capture_default_str()
    ->check(CLI::Range(0, 1024));
  command->add_flag("--json", options->json, "Print one JSON object instead of text");
  command->add_flag("--no-align", options->noAlign,
    "The suspect is already in the reference's frame: skip alignment");
  command->add_flag("--no-resample", options->noResample,
    "The suspect already has the reference's points and cells: skip resampling");
  command
    ->add_option("--initial-transform", options->initialTransform,
      "Start the alignment from this suspect-to-reference matrix: 16 numbers, row-major, "
      "separated by commas")
    ->delimiter(',')
    ->expected(16);
  command->add_flag("--align-per-patch", options->alignPerPatch,
    "After the global fit, align each patch on its own (for crops of transformed meshes)");
  command
    ->add_option("--search-radius", options->searchRadius,
      "Resampling ray length, as a fraction of the reference's bounding-box diagonal")
    ->capture_default_str()
    ->check(CLI::Range(1e-6, 1.0));
  command->callback([options]() { runExtract(*options); });
}

} // namespace swmcli
