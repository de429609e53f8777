// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "Embedding.h"

#include "vtkMeshDistortion.h"
#include "vtkSpectralWatermarkEmbed.h"
#include "vtkWatermarkCarrier.h"
#include "vtkWatermarkCarrierTransfer.h"
#include "vtkWatermarkPatchFilter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include "swm/Method.h"

#include <CLI/CLI.hpp>

#include <chrono>

namespace swmcli
{

EmbedSettings::EmbedSettings()
  // The filter's own defaults, so that the command line states none of its own.
  : strength(vtkNew<vtkSpectralWatermarkEmbed>()->GetStrength())
  , chipRate(vtkNew<vtkSpectralWatermarkEmbed>()->GetChipRate())
  , bandStart(vtkNew<vtkSpectralWatermarkEmbed>()->GetBandStart())
  , preset(swm::methodName(swm::Method::SpectralWatermark))
  , code(defaultChannelCodeName())
  , carrierSize(vtkNew<vtkWatermarkCarrier>()->GetTargetNumberOfPoints())
{
}

void EmbedSettings::addTo(CLI::App* command)
{
  this->patches.addTo(command);
  CLI::Option* strengthOption =
    command
      ->add_option("--strength", this->strength,
        "Chip amplitude as a fraction of the longest bounding-box edge (the paper's beta)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command
    ->add_option("--target-mrms", this->targetMRMSPercent,
      "Embed at this visibility instead of --strength: the MRMS of the watermarked mesh, in "
      "percent of the bounding-box diagonal (0.019 is the benchmark's geometric protocol), met "
      "to 0.5% by scaling the watermark")
    ->check(CLI::Range(1e-9, 100.0))
    ->excludes(strengthOption);
  command
    ->add_option("--chip-rate", this->chipRate,
      "Coefficients per bit, axis and patch; 0 chooses from the smallest patch (the payload in "
      "about the lowest 5% of its spectrum, 3 to 10 a bit)")
    ->capture_default_str()
    ->check(CLI::Range(0, 1 << 20));
  command->add_option("--band-start", this->bandStart, "First spectral coefficient used")
    ->capture_default_str()
    ->check(CLI::Range(1, 1 << 20));
  addChannelCodeOption(command, this->code,
    "How the payload becomes the bits the chips carry: repetition, or the rate-1/2 "
    "convolutional code with soft Viterbi decoding over the same coefficients (chip rate 3 or "
    "more); automatic takes the code when the band holds it; not used with --preset "
    "ohbuchi2002");
  addPresetOption(command, this->preset, this->paperChoices,
    "Whose choices: spectralwatermark, or ohbuchi2002 for the paper as written (contiguous "
    "chips, one sequence for the three axes, plain synthesis, the band from coefficient 0, both "
    "seeds as patch centres); the reference records it");
  command
    ->add_option("--carrier-size", this->carrierSize,
      "A mesh of more than twice this many vertices is watermarked through a carrier of about "
      "this many (a simplification lying on it), which the reference then holds; 0 watermarks "
      "every mesh itself")
    ->capture_default_str()
    ->check(CLI::Range(0LL, 1LL << 40));
  addThreadsOption(command, this->threads);
}

Embedded embedMessage(vtkPolyData* mesh, const std::string& key, const std::string& message,
  const EmbedSettings& settings)
{
  const auto start = std::chrono::steady_clock::now();
  auto carrier = vtkSmartPointer<vtkWatermarkCarrier>::New();
  carrier->SetInputData(mesh);
  carrier->SetTargetNumberOfPoints(settings.carrierSize);
  carrier->SetNumberOfThreads(settings.threads);
  auto patches = vtkSmartPointer<vtkWatermarkPatchFilter>::New();
  patches->SetInputConnection(carrier->GetOutputPort());
  settings.patches.configure(patches);
  patches->SetMethod(presetMethod(settings.preset));
  patches->SetPaperChoices(settings.paperChoices.c_str());
  patches->SetNumberOfThreads(settings.threads);
  auto embed = vtkSmartPointer<vtkSpectralWatermarkEmbed>::New();
  embed->SetInputConnection(patches->GetOutputPort());
  embed->SetKey(key.c_str());
  embed->SetMessage(message.c_str());
  embed->SetStrength(settings.strength);
  embed->SetTargetMRMS(settings.targetMRMSPercent / 100.0);
  embed->SetChipRate(settings.chipRate);
  embed->SetBandStart(settings.bandStart);
  embed->SetMethod(presetMethod(settings.preset));
  embed->SetPaperChoices(settings.paperChoices.c_str());
  embed->SetChannelCode(channelCodeProperty(settings.code));
  embed->SetNumberOfThreads(settings.threads);
  auto transfer = vtkSmartPointer<vtkWatermarkCarrierTransfer>::New();
  transfer->SetMeshData(mesh);
  transfer->SetCarrierConnection(embed->GetOutputPort(1));
  transfer->SetWatermarkedCarrierConnection(embed->GetOutputPort(0));
  transfer->SetNumberOfThreads(settings.threads);
  update(transfer);
  Embedded result;
  result.watermarked = transfer->GetOutput();
  result.reference = embed->GetOutput(1);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

double watermarkMRMS(vtkPolyData* original, vtkPolyData* watermarked, int threads)
{
  auto metrics = vtkSmartPointer<vtkMeshDistortion>::New();
  metrics->SetReferenceData(original);
  metrics->SetDistortedData(watermarked);
  metrics->SetComputeMSDM2(false);
  metrics->SetNumberOfThreads(threads);
  update(metrics);
  return metrics->GetOutput()->GetFieldData()->GetArray("MRMS")->GetTuple1(0);
}

} // namespace swmcli
