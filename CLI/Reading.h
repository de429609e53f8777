// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmcli_Reading_h
#define swmcli_Reading_h

// The reading that `extract` runs on one suspect, and `batch-extract` and the benchmark on
// many: align, resample, extract, with their options.

#include "CommandSupport.h"

#include "vtkSmartPointer.h"

#include <cmath>
#include <string>
#include <vector>

class vtkFieldData;
class vtkPolyData;
class vtkSpectralWatermarkExtract;

namespace CLI
{
class App;
}

namespace swmcli
{

/// vtkMeshAlignPowell's, vtkConnectivityResample's and vtkSpectralWatermarkExtract's
/// properties, with the filters' own defaults.
struct ReadSettings
{
  ReadSettings();

  double threshold;
  int listSize;
  int threads = 0;
  bool noAlign = false;
  bool noResample = false;
  bool alignPerPatch = false;
  std::string preset;
  std::string paperChoices;
  std::vector<double> initialTransform;
  double searchRadius;

  /// Adds --threshold, --list-size, --preset, --threads, --no-align, --no-resample,
  /// --initial-transform, --align-per-patch and --search-radius to a subcommand.
  void addTo(CLI::App* command);
};

/// What each step of align -> resample -> extract did.
struct Steps
{
  std::vector<double> matrix = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  double alignmentError = 0.0;
  double inlierFraction = 1.0;
  double overlap = 1.0;
  bool alignmentTrusted = true;
  ///@{
  /// The paper's eq. 9 error of the fit, over the diagonal, and the share of its rays that hit
  /// (vtkMeshAlignPowell's AlignmentEquation9Error and AlignmentEquation9HitFraction); NaN
  /// without alignment.
  double equation9Error = std::nan("");
  double equation9HitFraction = std::nan("");
  ///@}
  double alignSeconds = 0.0;
  bool sameConnectivity = false;
  bool resampled = false;
  double vertexCoverage = 1.0;
  double resampleSeconds = 0.0;
  double extractSeconds = 0.0;
};

/// The watermark of `suspect` read against `reference` under `key`: vtkSpectralWatermarkExtract's
/// output, after alignment and resampling as `settings` ask; with `expect`, its bit errors too.
/// Pass the same `extract` for suspects of one reference: it keeps the reference's spectra.
/// Throws CommandError on failure.
vtkSmartPointer<vtkPolyData> readWatermark(vtkPolyData* suspect, vtkPolyData* reference,
  const std::string& key, const std::string& expect, const ReadSettings& settings, Steps& steps,
  vtkSpectralWatermarkExtract* extract = nullptr);

/// The first value of a field array as text, or empty when there is none.
std::string stringField(vtkFieldData* fields, const char* name);
/// The first value of a numeric field array, or NaN when there is none.
double numberField(vtkFieldData* fields, const char* name);

} // namespace swmcli

#endif
