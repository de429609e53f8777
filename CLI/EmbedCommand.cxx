// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "CommandSupport.h"
#include "Commands.h"
#include "Embedding.h"

#include "vtkMeshDistortion.h"
#include "vtkSpectralWatermarkEmbed.h"

#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkPolyData.h"

#include "swm/watermark/ChannelCode.h"
#include "swm/watermark/KeyFile.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace swmcli
{

namespace
{

struct EmbedOptions
{
  std::string input;
  std::string output;
  std::string reference;
  std::string message;
  KeyOptions key;
  EmbedSettings settings;
  bool force = false;
  bool skipMetrics = false;
};

void runEmbed(const EmbedOptions& options)
{
  namespace fs = std::filesystem;
  if (fs::path(options.reference).extension() != ".vtp")
  {
    throw CommandError("the reference must be a .vtp file, got " + options.reference);
  }
  if (fs::absolute(options.reference) == fs::absolute(options.output))
  {
    throw CommandError("OUTPUT and the reference must be different files");
  }
  checkWritable(options.output, options.force, { options.input });
  checkWritable(options.reference, options.force, { options.input });
  swm::SecretKey key; // wiped on every way out of the command
  options.key.resolve(key);

  vtkSmartPointer<vtkPolyData> mesh = readMesh(options.input);
  std::printf("read %s: %lld vertices, %lld polygons\n", options.input.c_str(),
    static_cast<long long>(mesh->GetNumberOfPoints()),
    static_cast<long long>(mesh->GetNumberOfPolys()));

  const Embedded embedded = embedMessage(mesh, key.value, options.message, options.settings);
  const double seconds = embedded.seconds;

  vtkPolyData* watermarked = embedded.watermarked;
  vtkPolyData* reference = embedded.reference;
  auto* sizes = vtkIdTypeArray::SafeDownCast(reference->GetFieldData()->GetArray("PatchSizes"));
  const long long patchCount = sizes ? static_cast<long long>(sizes->GetNumberOfValues()) : 0;
  const double bits = reference->GetFieldData()->GetArray("WatermarkMessageLength")->GetTuple1(0);
  const double alpha = reference->GetFieldData()->GetArray("WatermarkAlpha")->GetTuple1(0);
  const int bandStart =
    static_cast<int>(reference->GetFieldData()->GetArray("WatermarkBandStart")->GetTuple1(0));
  if (reference->GetNumberOfPoints() != mesh->GetNumberOfPoints())
  {
    std::printf("carrier: %lld vertices, on the mesh's surface (the reference holds it, and "
                "the watermark lives in its spectrum)\n",
      static_cast<long long>(reference->GetNumberOfPoints()));
  }
  long long smallest = 0;
  long long largest = 0;
  for (long long p = 0; p < patchCount; ++p)
  {
    smallest = p == 0 ? sizes->GetValue(p) : std::min<long long>(smallest, sizes->GetValue(p));
    largest = std::max<long long>(largest, sizes->GetValue(p));
  }
  if (smallest == largest)
  {
    std::printf("patches: %lld of %lld vertices\n", patchCount, smallest);
  }
  else
  {
    std::printf("patches: %lld of %lld to %lld vertices\n", patchCount, smallest, largest);
  }
  vtkFieldData* fields = reference->GetFieldData();
  const double checksumBits = fields->GetArray("WatermarkChecksumBits")
    ? fields->GetArray("WatermarkChecksumBits")->GetTuple1(0)
    : 0.0;
  const double bandLength = fields->GetArray("WatermarkBandLength")->GetTuple1(0);
  const int chipRate = static_cast<int>(fields->GetArray("WatermarkChipRate")->GetTuple1(0));
  std::printf("message: %.0f bits%s, chip rate %d, coefficients %d to %.0f, strength %.4g "
              "(alpha %.4g)%s\n",
    bits,
    checksumBits > 0
      ? (" and a " + std::to_string(static_cast<int>(checksumBits)) + "-bit checksum").c_str()
      : "",
    chipRate, bandStart, bandStart + bandLength - 1,
    fields->GetArray("WatermarkStrength")->GetTuple1(0), alpha,
    options.settings.targetMRMSPercent > 0 ? ", for the target MRMS" : "");
  const bool convolutional = fields->GetArray("WatermarkChannelCode") &&
    fields->GetArray("WatermarkChannelCode")->GetTuple1(0) ==
      vtkSpectralWatermarkEmbed::CHANNEL_CODE_CONVOLUTIONAL;
  const std::string code = convolutional ? " as the " +
      std::to_string(swm::channelLength(
        swm::ChannelCode::Convolutional, static_cast<swm::Index>(bits + checksumBits))) +
      " channel bits of the convolutional code"
                                         : std::string(", each repeated");
  std::printf("carried: every patch holds all %.0f bits%s; %.0f chips in all (%.0f bits x %d x "
              "3 axes x %lld patches)\n",
    bits + checksumBits, code.c_str(), bandLength * 3 * patchCount, bits + checksumBits, chipRate,
    patchCount);
  const Displacement moved = vertexDisplacement(mesh, watermarked);
  std::printf("distortion: RMS vertex displacement %.4f%% of the bounding-box diagonal, "
              "maximum %.4f%%\n",
    moved.rmsPercent, moved.maximumPercent);
  std::printf("embedded in %.2f s\n", seconds);
  if (!options.skipMetrics)
  {
    auto metrics = vtkSmartPointer<vtkMeshDistortion>::New();
    metrics->SetReferenceData(mesh);
    metrics->SetDistortedData(watermarked);
    metrics->SetNumberOfThreads(options.settings.threads);
    update(metrics);
    vtkFieldData* values = metrics->GetOutput()->GetFieldData();
    std::printf("distortion: MRMS %.5f%% and Hausdorff %.5f%% of the diagonal, vertex SNR "
                "%.1f dB, MSDM2 %.4f\n",
      100.0 * values->GetArray("MRMS")->GetTuple1(0),
      100.0 * values->GetArray("Hausdorff")->GetTuple1(0),
      values->GetArray("VertexSNR")->GetTuple1(0), values->GetArray("MSDM2")->GetTuple1(0));
  }

  writeMesh(watermarked, options.output, options.force, { options.input });
  writeMesh(reference, options.reference, options.force, { options.input });
  std::printf("wrote %s (publish it) and %s (keep it, with the key)\n", options.output.c_str(),
    options.reference.c_str());
}

} // namespace

void addEmbedCommand(CLI::App& app)
{
  auto options = std::make_shared<EmbedOptions>();
  CLI::App* command = app.add_subcommand(
    "embed", "Embed a keyed watermark; write the mesh to publish and the reference to keep");
  command->add_option("INPUT", options->input, "Mesh to watermark (.ply .obj .stl .vtp .vtk .off)")
    ->required()
    ->check(CLI::ExistingFile);
  command->add_option("OUTPUT", options->output, "Watermarked mesh to write, in any format")
    ->required();
  command
    ->add_option("--reference", options->reference,
      "Reference to write (.vtp): the original mesh, or its carrier, with the patches and "
      "parameters")
    ->required();
  command->add_option("--message", options->message, "0x and hexadecimal digits, or 0b and bits")
    ->required();
  options->key.addTo(command);
  options->settings.addTo(command);
  command->add_flag("--force", options->force, "Replace OUTPUT and the reference if they exist");
  command->add_flag("--no-metrics", options->skipMetrics,
    "Skip the distortion metrics (MRMS, Hausdorff, vertex SNR, MSDM2) after embedding");
  command->callback([options]() { runEmbed(*options); });
}

} // namespace swmcli
