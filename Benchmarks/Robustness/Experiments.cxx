// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "Experiments.h"

#include "BenchSupport.h"
#include "Reading.h"

#include "vtkMeshDistortion.h"
#include "vtkSpectralWatermarkEmbed.h"
#include "vtkSpectralWatermarkExtract.h"
#include "vtkWatermarkPatchFilter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "swm/Method.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

namespace swmbench
{

Watermarked embed(vtkPolyData* mesh, long long patchSize, long long maximumPatches,
  const std::string& key, const std::string& message, int chipRate, double strength, int threads,
  int channelCode, swm::Method method, const EmbedChoice& choice)
{
  const auto start = Clock::now();
  auto patches = vtkSmartPointer<vtkWatermarkPatchFilter>::New();
  patches->SetInputData(mesh);
  patches->SetPatchSize(patchSize);
  patches->SetMaximumNumberOfPatches(maximumPatches);
  patches->SetMethod(static_cast<int>(method));
  patches->SetPaperChoices(choice.paperChoices.c_str());
  patches->SetNumberOfThreads(threads);
  auto filter = vtkSmartPointer<vtkSpectralWatermarkEmbed>::New();
  filter->SetMethod(static_cast<int>(method));
  filter->SetPaperChoices(choice.paperChoices.c_str());
  filter->SetTargetMRMS(choice.targetMRMS);
  filter->SetInputConnection(patches->GetOutputPort());
  filter->SetKey(key.c_str());
  filter->SetMessage(message.c_str());
  filter->SetChipRate(chipRate);
  filter->SetChannelCode(channelCode);
  filter->SetStrength(strength);
  filter->SetNumberOfThreads(threads);
  update(filter);
  Watermarked result;
  result.mesh = filter->GetOutput(0);
  result.reference = filter->GetOutput(1);
  result.seconds = since(start);
  return result;
}

Distortion measure(vtkPolyData* reference, vtkPolyData* distorted, bool perceptual, int threads,
  double samplesPerTriangle)
{
  auto filter = vtkSmartPointer<vtkMeshDistortion>::New();
  filter->SetReferenceData(reference);
  filter->SetDistortedData(distorted);
  filter->SetComputeMSDM2(perceptual);
  filter->SetSamplesPerTriangle(samplesPerTriangle);
  filter->SetNumberOfThreads(threads);
  update(filter);
  Distortion d;
  d.mrms = field(filter->GetOutput(), "MRMS");
  if (perceptual)
  {
    d.msdm2 = field(filter->GetOutput(), "MSDM2");
  }
  return d;
}

std::string randomMessage(int seed)
{
  std::mt19937_64 random(0x5eed0000u + static_cast<unsigned>(seed));
  char text[19];
  std::snprintf(text, sizeof(text), "0x%016llx", static_cast<unsigned long long>(random()));
  return text;
}

namespace
{

/// The input's points moved `scale` times as far as in `moved`: since the embedding is linear
/// in its strength, this is the watermark at `scale` times the strength.
vtkSmartPointer<vtkPolyData> scaledDisplacement(
  vtkPolyData* original, vtkPolyData* moved, double scale)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(original->GetNumberOfPoints());
  for (vtkIdType i = 0; i < original->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    original->GetPoint(i, a);
    moved->GetPoint(i, b);
    points->SetPoint(
      i, a[0] + scale * (b[0] - a[0]), a[1] + scale * (b[1] - a[1]), a[2] + scale * (b[2] - a[2]));
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(moved);
  result->SetPoints(points);
  return result;
}

/// A bundled mesh of the grid.
struct Model
{
  std::string name;
  std::string file;
  vtkSmartPointer<vtkPolyData> mesh;
};

/// PatchSize and ChipRate 0: the filters choose them from the mesh, as `embed` does by default.
constexpr int FromTheMesh = 0;

/// A bundled mesh, watermarked with the library's defaults: the patches and the chip rate
/// that vtkWatermarkPatchFilter and vtkSpectralWatermarkEmbed choose from the mesh.
Model model(const std::string& name, const std::string& data)
{
  for (const auto& [known, file] : gridModels())
  {
    if (known == name)
    {
      Model m;
      m.name = name;
      m.file = file;
      m.mesh = readMesh((std::filesystem::path(data) / file).string());
      return m;
    }
  }
  throw CommandError("unknown model '" + name + "'");
}

/// The strength that gives the protocol's distortion, found on the first seed's watermark
/// scaled: MRMS 0.019% of the diagonal (the protocol's bound is 0.02%), or MSDM2 0.2.
double calibrate(const Model& m, const std::string& protocol, int threads, int channelCode)
{
  const double probe = 0.001;
  const Watermarked w = embed(m.mesh, FromTheMesh, 0, "bench key 1", randomMessage(1), FromTheMesh,
    probe, threads, channelCode);
  const auto distortionAt = [&](double scale, bool perceptual)
  {
    vtkSmartPointer<vtkPolyData> scaled = scaledDisplacement(m.mesh, w.mesh, scale);
    return measure(m.mesh, scaled, perceptual, threads);
  };
  // MRMS is nearly proportional to the strength: two secant steps settle it.
  const double target = 0.00019;
  double scale = 1.0;
  for (int step = 0; step < 3; ++step)
  {
    scale *= target / distortionAt(scale, false).mrms;
  }
  if (protocol == "geometric")
  {
    return probe * scale;
  }
  // MSDM2 grows monotonically but not linearly: bracket 0.2, then bisect in log scale.
  double low = scale;
  double high = scale;
  double value = distortionAt(high, true).msdm2;
  for (int step = 0; step < 20 && value < 0.2; ++step)
  {
    low = high;
    high *= 2.0;
    value = distortionAt(high, true).msdm2;
  }
  for (int step = 0; step < 14 && std::abs(value - 0.2) > 0.002; ++step)
  {
    const double middle = std::sqrt(low * high);
    value = distortionAt(middle, true).msdm2;
    (value < 0.2 ? low : high) = middle;
  }
  return probe * std::sqrt(low * high);
}

} // namespace

Extraction extractWatermark(vtkPolyData* reference, vtkPolyData* suspect,
  vtkSpectralWatermarkExtract* extract, const std::string& expected, int threads,
  const AlignmentChoice& alignment)
{
  Extraction result;
  const auto start = Clock::now();
  try
  {
    // The reading of `spectral-watermark extract`, with the filters' defaults.
    swmcli::ReadSettings read;
    read.threads = threads;
    read.alignPerPatch = alignment.perPatch;
    read.paperChoices = alignment.paperChoices;
    if (alignment.initialTransform)
    {
      read.initialTransform.assign(
        alignment.initialTransform->begin(), alignment.initialTransform->end());
    }
    swmcli::Steps steps;
    const std::string key = extract->GetKey() ? extract->GetKey() : "";
    const vtkSmartPointer<vtkPolyData> out =
      swmcli::readWatermark(suspect, reference, key, expected, read, steps, extract);
    result.alignmentError = steps.alignmentError;
    result.equation9Error = steps.equation9Error;
    result.equation9HitFraction = steps.equation9HitFraction;
    result.bitErrors = static_cast<int>(field(out, "BitErrors"));
    result.detected = field(out, "Detected") != 0.0;
    result.verified = field(out, "Verified") != 0.0;
    result.score = field(out, "DetectionScore");
    result.log10FalseAlarm = field(out, "Log10FalseAlarmProbability");
    result.channelGain = field(out, "ChannelGain");
    result.ebN0dB = field(out, "ChannelEbN0dB");
    result.capacityBits = field(out, "ChannelCapacityBits");
    if (vtkDataArray* parts = out->GetFieldData()->GetArray("ChannelPartGain"))
    {
      for (vtkIdType i = 0; i < parts->GetNumberOfTuples(); ++i)
      {
        result.partGain.push_back(parts->GetTuple1(i));
      }
    }
  }
  catch (const CommandError& error)
  {
    result.error = error.what();
  }
  result.bits = 4 * static_cast<int>(expected.size() - 2);
  if (!result.error.empty())
  {
    result.bitErrors = result.bits / 2; // a failed extraction tells nothing: chance level
  }
  result.seconds = since(start);
  return result;
}

const std::vector<std::pair<std::string, std::string>>& gridModels()
{
  static const std::vector<std::pair<std::string, std::string>> models = {
    { "bunny", "bunny_closed_34835v.off" }, { "boot", "boot.obj" },
    { "human", "human_neutral.obj" }, { "elephant", "elephant_cgal_2775v.off" },
    { "spot", "spot_triangulated.obj" }
  };
  return models;
}

namespace
{

std::vector<std::string> selectedProtocols(const Settings& settings)
{
  return settings.protocols.empty() ? std::vector<std::string>{ "geometric", "perceptual" }
                                    : settings.protocols;
}

} // namespace

GridResults runGrid(const Settings& settings)
{
  GridResults results;
  const std::vector<GridAttack> attacks = selectedAttacks(settings);
  for (const std::string& name : settings.models)
  {
    const Model m = model(name, settings.data);
    for (const std::string& protocol : selectedProtocols(settings))
    {
      const auto calibrationStart = Clock::now();
      const double strength = calibrate(m, protocol, settings.threads, settings.channelCode);
      Embedding e;
      e.model = m.name;
      e.protocol = protocol;
      e.vertices = m.mesh->GetNumberOfPoints();
      e.strength = strength;
      std::printf("%s, %s protocol: beta %.4g (calibrated in %.1f s), %d seeds x %zu attacks\n",
        m.name.c_str(), protocol.c_str(), strength, since(calibrationStart), settings.seeds,
        attacks.size());
      for (int seed = 1; seed <= settings.seeds; ++seed)
      {
        const std::string key = "bench key " + std::to_string(seed);
        const std::string message = randomMessage(seed);
        const Watermarked w = embed(m.mesh, FromTheMesh, 0, key, message, FromTheMesh, strength,
          settings.threads, settings.channelCode);
        auto* sizes =
          vtkIdTypeArray::SafeDownCast(w.reference->GetFieldData()->GetArray("PatchSizes"));
        e.patches = sizes ? sizes->GetNumberOfValues() : 0;
        e.chipRate = static_cast<int>(field(w.reference, "WatermarkChipRate"));
        for (vtkIdType p = 0; p < e.patches; ++p)
        {
          const long long size = sizes->GetValue(p);
          e.smallestPatch = p == 0 ? size : std::min(e.smallestPatch, size);
          e.largestPatch = std::max(e.largestPatch, size);
        }
        e.embedSeconds.push_back(w.seconds);
        const Distortion d = measure(m.mesh, w.mesh, true, settings.threads);
        e.mrms.push_back(d.mrms);
        e.msdm2.push_back(d.msdm2);
        auto extract = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
        extract->SetKey(key.c_str());
        int lost = 0;
        for (size_t a = 0; a < attacks.size(); ++a)
        {
          Trial t;
          t.model = m.name;
          t.protocol = protocol;
          t.seed = seed;
          t.family = attacks[a].family;
          t.level = attacks[a].level;
          t.strength = attacks[a].strength;
          vtkSmartPointer<vtkPolyData> attacked;
          try
          {
            attacked = applyAttack(w.mesh, attacks[a].steps, seed);
            t.attackMRMS = measure(w.mesh, attacked, false, settings.threads, 2.0).mrms;
            t.found = extractWatermark(w.reference, attacked, extract, message, settings.threads);
          }
          catch (const CommandError& error)
          {
            t.found.error = error.what();
            t.found.bits = 64;
            t.found.bitErrors = 32;
          }
          (a == 0 ? e.coldExtractSeconds : e.warmExtractSeconds).push_back(t.found.seconds);
          lost += t.found.bitErrors;
          results.trials.push_back(t);
        }
        std::printf("  seed %d: MRMS %.4f%%, MSDM2 %.3f, embedded in %.1f s; %d bits lost over "
                    "%zu attacks\n",
          seed, 100.0 * d.mrms, d.msdm2, w.seconds, lost, attacks.size());
        std::fflush(stdout);
      }
      results.embeddings.push_back(e);
    }
  }
  return results;
}

std::vector<NullTrial> runNull(const Settings& settings, const GridResults& grid)
{
  std::vector<NullTrial> trials;
  const std::vector<GridAttack> attacks = selectedAttacks(settings);
  for (const std::string& name : settings.models)
  {
    const Model m = model(name, settings.data);
    const auto calibrated = std::find_if(grid.embeddings.begin(), grid.embeddings.end(),
      [&](const Embedding& e) { return e.model == name && e.protocol == "geometric"; });
    const double strength = calibrated != grid.embeddings.end()
      ? calibrated->strength
      : calibrate(m, "geometric", settings.threads, settings.channelCode);
    const std::string key = "bench key 1";
    const std::string message = randomMessage(1);
    const Watermarked w = embed(m.mesh, FromTheMesh, 0, key, message, FromTheMesh, strength,
      settings.threads, settings.channelCode);
    auto extract = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
    extract->SetKey(key.c_str());
    int detected = 0;
    int verified = 0;
    double smallest = 0.0;
    for (int seed = 1; seed <= settings.seeds; ++seed)
    {
      for (const GridAttack& a : attacks)
      {
        NullTrial t{ m.name, seed, a.family, a.level, {} };
        try
        {
          // The original, never watermarked: its seeds differ from the grid's.
          const vtkSmartPointer<vtkPolyData> attacked = applyAttack(m.mesh, a.steps, 1000 + seed);
          t.found = extractWatermark(w.reference, attacked, extract, message, settings.threads);
        }
        catch (const CommandError& error)
        {
          t.found.error = error.what();
        }
        detected += t.found.detected ? 1 : 0;
        verified += t.found.verified ? 1 : 0;
        smallest = std::min(smallest, t.found.log10FalseAlarm);
        trials.push_back(t);
      }
    }
    std::printf("%s: %d unmarked meshes (beta %.4g), %d detected, %d verified, smallest "
                "false-alarm probability 10^%.2f\n",
      m.name.c_str(), settings.seeds * static_cast<int>(attacks.size()), strength, detected,
      verified, smallest);
    std::fflush(stdout);
  }
  return trials;
}

} // namespace swmbench
