// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmcli_Embedding_h
#define swmcli_Embedding_h

// The embedding that `embed` runs on one mesh and `batch` on each of a folder's: its options,
// and the patch and embed filters they configure.

#include "CommandSupport.h"

#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;

namespace CLI
{
class App;
}

namespace swmcli
{

/// Everything but the key and the message: vtkWatermarkPatchFilter's and
/// vtkSpectralWatermarkEmbed's properties, with the filters' own defaults.
struct EmbedSettings
{
  EmbedSettings();

  PatchOptions patches;
  double strength;
  double targetMRMSPercent = 0.0; ///< 0: embed at `strength`
  int chipRate;
  int bandStart;
  std::string preset;
  std::string paperChoices;
  std::string code;
  long long carrierSize; ///< vtkWatermarkCarrier's TargetNumberOfPoints; 0: the mesh itself
  int threads = 0;

  /// Adds --patch-size, --max-patches, --seeds, --strength, --target-mrms, --chip-rate,
  /// --band-start, --code, --preset, --carrier-size and --threads to a subcommand.
  void addTo(CLI::App* command);
};

/// A watermarked mesh and its reference.
struct Embedded
{
  vtkSmartPointer<vtkPolyData> watermarked;
  /// The mesh's carrier (the mesh itself below twice the carrier size) with the patches and
  /// the layout.
  vtkSmartPointer<vtkPolyData> reference;
  double seconds = 0.0; ///< carrier, patches and embedding
};

/// Makes the carrier of `mesh` (vtkWatermarkCarrier), patches it, embeds `message` under `key`
/// and carries the watermark over to `mesh` (vtkWatermarkCarrierTransfer); throws CommandError
/// on failure.
Embedded embedMessage(vtkPolyData* mesh, const std::string& key, const std::string& message,
  const EmbedSettings& settings);

/// The MRMS distance of `watermarked` from `original`, over the diagonal (vtkMeshDistortion).
double watermarkMRMS(vtkPolyData* original, vtkPolyData* watermarked, int threads);

} // namespace swmcli

#endif
