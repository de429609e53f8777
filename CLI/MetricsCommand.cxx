// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "CommandSupport.h"
#include "Commands.h"

#include "vtkMeshDistortion.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"

#include "swmJson.h"
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <memory>

namespace swmcli
{

namespace
{

struct MetricsOptions
{
  std::string reference;
  std::string distorted;
  std::string map;
  bool json = false;
  bool skipMSDM2 = false;
  bool force = false;
  int threads = 0;
};

/// A metric of the filter's output, or NaN when it was not computed.
double metric(vtkMeshDistortion* filter, const char* name)
{
  vtkDataArray* array = filter->GetOutput()->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : std::nan("");
}

void runMetrics(const MetricsOptions& options)
{
  if (!options.map.empty())
  {
    checkWritable(options.map, options.force, { options.reference, options.distorted });
  }
  vtkSmartPointer<vtkPolyData> reference = readMesh(options.reference);
  vtkSmartPointer<vtkPolyData> distorted = readMesh(options.distorted);
  auto filter = vtkSmartPointer<vtkMeshDistortion>::New();
  filter->SetReferenceData(reference);
  filter->SetDistortedData(distorted);
  filter->SetComputeMSDM2(!options.skipMSDM2);
  filter->SetNumberOfThreads(options.threads);
  update(filter);

  const double snr = metric(filter, "VertexSNR");
  const double msdm2 = metric(filter, "MSDM2");
  if (options.json)
  {
    nlohmann::json report;
    report["mrms"] = metric(filter, "MRMS");
    report["hausdorff"] = metric(filter, "Hausdorff");
    report["mrms_absolute"] = metric(filter, "MRMSAbsolute");
    report["hausdorff_absolute"] = metric(filter, "HausdorffAbsolute");
    report["diagonal"] = metric(filter, "Diagonal");
    // JSON has no infinity or NaN: identical points and uncomputed metrics are null.
    report["vertex_snr_db"] = std::isfinite(snr) ? nlohmann::json(snr) : nlohmann::json();
    report["same_cells"] = !std::isnan(snr);
    report["msdm2"] = std::isnan(msdm2) ? nlohmann::json() : nlohmann::json(msdm2);
    std::printf("%s\n", report.dump().c_str());
  }
  else
  {
    std::printf("MRMS        %.6f%% of the bounding-box diagonal (%.6g model units)\n",
      100.0 * metric(filter, "MRMS"), metric(filter, "MRMSAbsolute"));
    std::printf("Hausdorff   %.6f%% of the bounding-box diagonal (%.6g model units)\n",
      100.0 * metric(filter, "Hausdorff"), metric(filter, "HausdorffAbsolute"));
    if (std::isnan(snr))
    {
      std::printf("vertex SNR  not defined: the meshes have different cells\n");
    }
    else
    {
      std::printf("vertex SNR  %.2f dB\n", snr);
    }
    if (!std::isnan(msdm2))
    {
      std::printf("MSDM2       %.5f\n", msdm2);
    }
  }
  if (!options.map.empty())
  {
    writeMesh(
      filter->GetOutput(), options.map, options.force, { options.reference, options.distorted });
    if (!options.json)
    {
      std::printf("wrote %s\n", options.map.c_str());
    }
  }
}

} // namespace

void addMetricsCommand(CLI::App& app)
{
  auto options = std::make_shared<MetricsOptions>();
  CLI::App* command = app.add_subcommand(
    "metrics", "Distortion of a mesh against a reference: MRMS, Hausdorff, vertex SNR and MSDM2");
  command->add_option("REFERENCE", options->reference, "The original mesh")
    ->required()
    ->check(CLI::ExistingFile);
  command->add_option("DISTORTED", options->distorted, "The watermarked or attacked mesh")
    ->required()
    ->check(CLI::ExistingFile);
  command->add_flag("--json", options->json, "Print one JSON line");
  command->add_flag("--no-msdm2", options->skipMSDM2, "Skip the perceptual metric, the slowest");
  command->add_option("--map", options->map,
    "Write DISTORTED with the per-vertex MSDM2 and distance arrays (.vtp or .vtk keep them)");
  command->add_flag("--force", options->force, "Replace the --map file if it exists");
  addThreadsOption(command, options->threads);
  command->callback([options]() { runMetrics(*options); });
}

} // namespace swmcli
