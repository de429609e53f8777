// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "Reading.h"

#include "vtkConnectivityResample.h"
#include "vtkMeshAlignPowell.h"
#include "vtkSpectralWatermarkExtract.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkVariant.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>

namespace swmcli
{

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

namespace
{

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The suspect in the reference's frame (vtkMeshAlignPowell), unless --no-align.
vtkSmartPointer<vtkPolyData> aligned(
  const ReadSettings& options, vtkPolyData* suspect, vtkPolyData* reference, Steps& steps)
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
  align->SetPaperChoices(options.paperChoices.c_str());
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
  steps.equation9Error = numberField(fields, "AlignmentEquation9Error");
  steps.equation9HitFraction = numberField(fields, "AlignmentEquation9HitFraction");
  steps.alignSeconds = secondsSince(start);
  return result;
}

/// The suspect on the reference's connectivity (vtkConnectivityResample), unless --no-resample
/// or it has the reference's very cells: its vertices correspond already, and resampling would
/// only lose the tangential part of each displacement.
vtkSmartPointer<vtkPolyData> resampled(
  const ReadSettings& options, vtkPolyData* suspect, vtkPolyData* reference, Steps& steps)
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

} // namespace

ReadSettings::ReadSettings()
  // The filters' own defaults, so that the command line states none of its own.
  : threshold(vtkNew<vtkSpectralWatermarkExtract>()->GetFalseAlarmThreshold())
  , listSize(vtkNew<vtkSpectralWatermarkExtract>()->GetListSize())
  , searchRadius(vtkNew<vtkConnectivityResample>()->GetSearchRadius())
{
}

void ReadSettings::addTo(CLI::App* command)
{
  command
    ->add_option("--threshold", this->threshold,
      "Largest false-alarm probability at which a watermark counts as detected")
    ->capture_default_str()
    ->check(CLI::Range(0.0, 1.0));
  command
    ->add_option("--list-size", this->listSize,
      "Most likely payloads the decoder lists for the checksum to choose from; 1 reads the most "
      "likely alone")
    ->capture_default_str()
    ->check(CLI::Range(1, 64));
  addPresetOption(command, this->preset, this->paperChoices,
    "The method the reference was made with; by default the one it records (naming the other "
    "fails)");
  addThreadsOption(command, this->threads);
  command->add_flag(
    "--no-align", this->noAlign, "The suspect is already in the reference's frame: skip alignment");
  command->add_flag("--no-resample", this->noResample,
    "The suspect already has the reference's points and cells: skip resampling");
  command
    ->add_option("--initial-transform", this->initialTransform,
      "Start the alignment from this suspect-to-reference matrix: 16 numbers, row-major, "
      "separated by commas")
    ->delimiter(',')
    ->expected(16);
  command->add_flag("--align-per-patch", this->alignPerPatch,
    "After the global fit, align each patch on its own (for crops of transformed meshes)");
  command
    ->add_option("--search-radius", this->searchRadius,
      "Resampling ray length, as a fraction of the reference's bounding-box diagonal")
    ->capture_default_str()
    ->check(CLI::Range(1e-6, 1.0));
}

vtkSmartPointer<vtkPolyData> readWatermark(vtkPolyData* suspect, vtkPolyData* reference,
  const std::string& key, const std::string& expect, const ReadSettings& settings, Steps& steps,
  vtkSpectralWatermarkExtract* reused)
{
  if (!settings.initialTransform.empty() && settings.noAlign)
  {
    throw CommandError("--initial-transform starts the alignment, which --no-align skips");
  }
  vtkSmartPointer<vtkPolyData> sampled =
    resampled(settings, aligned(settings, suspect, reference, steps), reference, steps);
  const auto start = std::chrono::steady_clock::now();
  vtkSmartPointer<vtkSpectralWatermarkExtract> extract = reused;
  if (!extract)
  {
    extract = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
  }
  extract->SetReferenceData(reference);
  extract->SetSuspectData(sampled);
  extract->SetKey(key.c_str());
  if (!expect.empty())
  {
    extract->SetExpectedMessage(expect.c_str());
  }
  extract->SetFalseAlarmThreshold(settings.threshold);
  extract->SetListSize(settings.listSize);
  extract->SetMethod(presetMethod(settings.preset));
  extract->SetPaperChoices(settings.paperChoices.c_str());
  extract->SetNumberOfThreads(settings.threads);
  update(extract);
  steps.extractSeconds = secondsSince(start);
  // A copy: a reused filter's output changes with its next suspect.
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(extract->GetOutput(0));
  return result;
}

} // namespace swmcli
