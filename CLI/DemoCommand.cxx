// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "CommandSupport.h"
#include "Commands.h"

#include "vtkConnectivityResample.h"
#include "vtkMeshAlignPowell.h"
#include "vtkSpectralWatermarkEmbed.h"
#include "vtkSpectralWatermarkExtract.h"
#include "vtkWatermarkPatchFilter.h"

#include "swmAttackTable.h"

#include "swm/Types.h"

#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkPolyData.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <utility>
#include <vector>

namespace swmcli
{

namespace
{

struct DemoOptions
{
  std::string data;
  std::string out = "spectral-watermark-demo";
};

const char* const DemoKey = "demo key: keep real keys secret"; // a real key stays out of code
const char* const DemoMessage = "0x5357a7e4c0ffee42";

/// One row of the demo's table.
struct DemoAttack
{
  const char* name;
  std::vector<swm::bridge::AttackStep> chain;
  const char* key;
};

/// The bunny's patches, the watermarked bunny and its reference, written into the folder.
vtkSmartPointer<vtkSpectralWatermarkEmbed> embedDemo(
  vtkPolyData* bunny, const std::string& source, const std::filesystem::path& folder)
{
  auto patches = vtkSmartPointer<vtkWatermarkPatchFilter>::New();
  patches->SetInputData(bunny);
  patches->SetPatchSize(500);
  update(patches);
  auto* sizes =
    vtkIdTypeArray::SafeDownCast(patches->GetOutput()->GetFieldData()->GetArray("PatchSizes"));
  std::printf("patches of at least 500 vertices, covering the bunny: %lld\n",
    static_cast<long long>(sizes->GetNumberOfValues()));
  const std::string patchFile = (folder / "bunny_patches.vtp").string();
  writeMesh(patches->GetOutput(), patchFile, true, { source });
  std::printf("wrote %s (colour it by PatchId in ParaView)\n", patchFile.c_str());

  auto embed = vtkSmartPointer<vtkSpectralWatermarkEmbed>::New();
  embed->SetInputConnection(patches->GetOutputPort());
  embed->SetKey(DemoKey);
  embed->SetMessage(DemoMessage);
  embed->SetChipRate(3);
  embed->SetStrength(0.002);
  update(embed);
  const Displacement moved = vertexDisplacement(bunny, embed->GetOutput(0));
  std::printf("embedded %s (64 bits, chip rate 3, strength 0.002): RMS vertex displacement "
              "%.4f%% of the diagonal, maximum %.4f%%\n",
    DemoMessage, moved.rmsPercent, moved.maximumPercent);
  const std::string watermarkedFile = (folder / "bunny_watermarked.ply").string();
  const std::string referenceFile = (folder / "bunny_reference.vtp").string();
  writeMesh(embed->GetOutput(0), watermarkedFile, true, { source });
  writeMesh(embed->GetOutput(1), referenceFile, true, { source });
  std::printf("wrote %s and %s\n\n", watermarkedFile.c_str(), referenceFile.c_str());
  return embed;
}

/// The watermarked mesh after the chain, back in the reference's frame and on its cells.
vtkSmartPointer<vtkPolyData> attacked(vtkPolyData* watermarked, vtkPolyData* reference,
  const std::vector<swm::bridge::AttackStep>& chain)
{
  vtkSmartPointer<vtkPolyData> suspect;
  try
  {
    swm::bridge::AttackChainRun run;
    run.seed = [](std::size_t) { return 2026; };
    run.update = update;
    suspect = swm::bridge::applyAttacks(watermarked, chain, run);
  }
  catch (const swm::Error& e)
  {
    throw CommandError(e.what());
  }
  bool moved = false;
  for (const swm::bridge::AttackStep& step : chain)
  {
    moved = moved || swm::bridge::attackNamed(step.attack).needsRegistration;
  }
  if (!moved)
  {
    return suspect;
  }
  auto align = vtkSmartPointer<vtkMeshAlignPowell>::New();
  align->SetSuspectData(suspect);
  align->SetReferenceData(reference);
  update(align);
  suspect = align->GetOutput();
  if (vtkConnectivityResample::HasSameCells(reference, suspect))
  {
    return suspect;
  }
  auto resample = vtkSmartPointer<vtkConnectivityResample>::New();
  resample->SetReferenceData(reference);
  resample->SetSuspectData(suspect);
  update(resample);
  vtkSmartPointer<vtkPolyData> resampled = resample->GetOutput();
  return resampled;
}

/// Extracts with `key` and prints the row: bit errors, verdict, false-alarm probability.
void printExtraction(
  const char* name, vtkPolyData* reference, vtkPolyData* suspect, const char* key)
{
  auto extract = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
  extract->SetReferenceData(reference);
  extract->SetSuspectData(suspect);
  extract->SetKey(key);
  extract->SetExpectedMessage(DemoMessage);
  update(extract);
  vtkFieldData* fields = extract->GetOutput(0)->GetFieldData();
  const double log10Probability = fields->GetArray("Log10FalseAlarmProbability")->GetTuple1(0);
  char probability[32];
  if (log10Probability < -300.0)
  {
    std::snprintf(probability, sizeof(probability), "1e%.0f", log10Probability);
  }
  else
  {
    std::snprintf(probability, sizeof(probability), "%.3g", std::pow(10.0, log10Probability));
  }
  std::printf("%-26s %7.0f/64 %9s %24s\n", name, fields->GetArray("BitErrors")->GetTuple1(0),
    fields->GetArray("Detected")->GetTuple1(0) != 0 ? "yes" : "no", probability);
}

void runDemo(const DemoOptions& options)
{
  namespace fs = std::filesystem;
  const fs::path mesh = fs::path(dataDirectory(options.data)) / "bunny_libigl_3485v.off";
  std::error_code status;
  fs::create_directories(options.out, status);
  if (status)
  {
    throw CommandError("cannot create the folder " + options.out + ": " + status.message());
  }
  std::printf("SpectralWatermark demo on %s\n", mesh.string().c_str());
  vtkSmartPointer<vtkPolyData> bunny = readMesh(mesh.string());
  std::printf("read %lld vertices, %lld polygons\n",
    static_cast<long long>(bunny->GetNumberOfPoints()),
    static_cast<long long>(bunny->GetNumberOfPolys()));
  vtkSmartPointer<vtkSpectralWatermarkEmbed> embed = embedDemo(bunny, mesh.string(), options.out);

  const DemoAttack attacks[] = {
    { "none", {}, DemoKey },
    { "uniform noise 0.1%", { { "noise", { { "amplitude", "0.001" } } } }, DemoKey },
    { "uniform noise 0.3%", { { "noise", { { "amplitude", "0.003" } } } }, DemoKey },
    { "Laplacian smoothing x10", { { "smooth", { { "iterations", "10" } } } }, DemoKey },
    { "Laplacian smoothing x30", { { "smooth", { { "iterations", "30" } } } }, DemoKey },
    { "quantisation, 10 bits", { { "quantize", { { "bits", "10" } } } }, DemoKey },
    { "similarity transform", { { "similarity", {} } }, DemoKey },
    { "simplified by half", { { "simplify", { { "ratio", "0.5" } } } }, DemoKey },
    { "20% cropped, similarity", { { "crop", { { "fraction", "0.2" } } }, { "similarity", {} } },
      DemoKey },
    { "none, but a wrong key", {}, "somebody else's key" },
  };
  std::printf(
    "%-26s %10s %9s %24s\n", "attack", "bit errors", "detected", "false-alarm probability");
  for (const DemoAttack& a : attacks)
  {
    const vtkSmartPointer<vtkPolyData> suspect =
      attacked(embed->GetOutput(0), embed->GetOutput(1), a.chain);
    printExtraction(a.name, embed->GetOutput(1), suspect, a.key);
  }
}

} // namespace

void addDemoCommand(CLI::App& app)
{
  auto options = std::make_shared<DemoOptions>();
  CLI::App* command = app.add_subcommand(
    "demo", "Run the whole pipeline on the bundled bunny and print what happens");
  command->add_option("--data", options->data, "Folder of the bundled meshes")
    ->check(CLI::ExistingDirectory);
  command->add_option("--out", options->out, "Folder for the files the demo writes")
    ->capture_default_str();
  command->callback([options]() { runDemo(*options); });
}

} // namespace swmcli
