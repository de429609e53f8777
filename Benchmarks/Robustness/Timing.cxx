// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "BenchSupport.h"
#include "Experiments.h"

#include "vtkMeshAlignPowell.h"
#include "vtkSpectralWatermarkEmbed.h"
#include "vtkSpectralWatermarkExtract.h"
#include "vtkWatermarkPatchFilter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"

#include <cstdio>
#include <filesystem>

namespace swmbench
{

nlohmann::json runTiming(const Settings& settings)
{
  namespace fs = std::filesystem;
  // The paper's horse when it is given; otherwise the bundled mesh nearest its size, with the
  // horse case's settings.
  const bool onHorse = !settings.horse.empty();
  const std::string path =
    onHorse ? settings.horse : (fs::path(settings.data) / "bunny_closed_34835v.off").string();
  vtkSmartPointer<vtkPolyData> horse = readMesh(path);
  const std::string model = std::string(onHorse ? "horse" : "bunny") + " (" +
    std::to_string(horse->GetNumberOfPoints()) + " vertices)";
  nlohmann::json rows = nlohmann::json::array();
  for (const int threads : { 1, 2 })
  {
    std::vector<double> embedTimes;
    std::vector<double> extractTimes;
    int bitErrors = -1;
    for (int r = 0; r < settings.timingRepeats; ++r)
    {
      auto start = Clock::now();
      auto patches = vtkSmartPointer<vtkWatermarkPatchFilter>::New();
      patches->SetInputData(horse);
      patches->SetPatchSize(7000);
      patches->SetNumberOfThreads(threads);
      auto embed = vtkSmartPointer<vtkSpectralWatermarkEmbed>::New();
      embed->SetInputConnection(patches->GetOutputPort());
      embed->SetKey("bench key");
      embed->SetMessage("0xdeadbeef");
      embed->SetChipRate(10);
      embed->SetStrength(0.001);
      embed->SetNumberOfThreads(threads);
      update(embed);
      embedTimes.push_back(since(start));

      // What `extract` does with a fresh reference: align, then (same cells) extract.
      start = Clock::now();
      auto align = vtkSmartPointer<vtkMeshAlignPowell>::New();
      align->SetSuspectData(embed->GetOutput(0));
      align->SetReferenceData(embed->GetOutput(1));
      align->SetNumberOfThreads(threads);
      update(align);
      auto extract = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
      extract->SetReferenceData(embed->GetOutput(1));
      extract->SetSuspectData(align->GetOutput());
      extract->SetKey("bench key");
      extract->SetExpectedMessage("0xdeadbeef");
      extract->SetNumberOfThreads(threads);
      update(extract);
      extractTimes.push_back(since(start));
      bitErrors =
        static_cast<int>(extract->GetOutput()->GetFieldData()->GetArray("BitErrors")->GetTuple1(0));
    }
    rows.push_back({ { "threads", threads }, { "embed_seconds", median(embedTimes) },
      { "extract_seconds", median(extractTimes) }, { "embed_runs", embedTimes },
      { "extract_runs", extractTimes }, { "bit_errors", bitErrors } });
    std::printf("%s, patches of 7000, 32 bits: %d thread%s: embed %.2f s, extract %.2f s "
                "(medians of %d), %d bit errors\n",
      model.c_str(), threads, threads > 1 ? "s" : "", median(embedTimes), median(extractTimes),
      settings.timingRepeats, bitErrors);
    std::fflush(stdout);
  }
  return { { "case", model + ", patches of 7000 vertices, 32 bits, chip rate 10, beta 0.001" },
    { "rows", rows }, { "peak_rss_mb", peakResidentMegabytes() } };
}

} // namespace swmbench
