// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "CommandSupport.h"
#include "Commands.h"

#include "vtkWatermarkPatchFilter.h"

#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkPolyData.h"

#include "swm/Method.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace swmcli
{

namespace
{

struct PatchesOptions
{
  std::string input;
  std::string output;
  PatchOptions patches;
  std::string preset = swm::methodName(swm::Method::SpectralWatermark);
  std::string paperChoices;
  int threads = 0;
  bool force = false;
};

void runPatches(const PatchesOptions& options)
{
  const std::string extension = std::filesystem::path(options.output).extension().string();
  if (extension != ".vtp" && extension != ".vtk")
  {
    throw CommandError("the output must be .vtp or .vtk, the formats that keep PatchId and "
                       "PatchCenterIds; got " +
      options.output);
  }
  checkWritable(options.output, options.force, { options.input });
  vtkSmartPointer<vtkPolyData> mesh = readMesh(options.input);

  auto patches = vtkSmartPointer<vtkWatermarkPatchFilter>::New();
  patches->SetInputData(mesh);
  options.patches.configure(patches);
  patches->SetMethod(presetMethod(options.preset));
  patches->SetPaperChoices(options.paperChoices.c_str());
  patches->SetNumberOfThreads(options.threads);
  update(patches);
  vtkPolyData* output = patches->GetOutput();
  writeMesh(output, options.output, options.force, { options.input });

  auto* centers = vtkIdTypeArray::SafeDownCast(output->GetFieldData()->GetArray("PatchCenterIds"));
  auto* sizes = vtkIdTypeArray::SafeDownCast(output->GetFieldData()->GetArray("PatchSizes"));
  vtkIdType covered = 0;
  for (vtkIdType p = 0; p < sizes->GetNumberOfValues(); ++p)
  {
    covered += sizes->GetValue(p);
  }
  const vtkIdType n = output->GetNumberOfPoints();
  std::printf("%lld patches cover %lld of %lld vertices (%.1f%%)\n",
    static_cast<long long>(sizes->GetNumberOfValues()), static_cast<long long>(covered),
    static_cast<long long>(n),
    n ? 100.0 * static_cast<double>(covered) / static_cast<double>(n) : 0.0);
  std::printf("%6s %10s %10s\n", "patch", "centre", "vertices");
  for (vtkIdType p = 0; p < sizes->GetNumberOfValues(); ++p)
  {
    std::printf("%6lld %10lld %10lld\n", static_cast<long long>(p),
      static_cast<long long>(centers->GetValue(p)), static_cast<long long>(sizes->GetValue(p)));
  }
  std::printf("wrote %s\n", options.output.c_str());
}

} // namespace

void addPatchesCommand(CLI::App& app)
{
  auto options = std::make_shared<PatchesOptions>();
  CLI::App* command = app.add_subcommand("patches",
    "Partition a mesh into watermark patches and write it with PatchId and PatchCenterIds");
  command->add_option("INPUT", options->input, "Mesh to partition (.ply .obj .stl .vtp .vtk .off)")
    ->required()
    ->check(CLI::ExistingFile);
  command->add_option("OUTPUT", options->output, "Partitioned mesh to write (.vtp or .vtk)")
    ->required();
  options->patches.addTo(command);
  addPresetOption(command, options->preset, options->paperChoices,
    "Whose layout: spectralwatermark, or ohbuchi2002, where both --seeds are the first two "
    "patch centres and their distance is the lattice spacing");
  addThreadsOption(command, options->threads,
    "Threads (the layout tries several lattice spacings at once); 0 uses all cores");
  command->add_flag("--force", options->force, "Replace OUTPUT if it exists");
  command->callback([options]() { runPatches(*options); });
}

} // namespace swmcli
