// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmcli_ProgressDisplay_h
#define swmcli_ProgressDisplay_h

#include "vtkSmartPointer.h"

#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkCallbackCommand;
class vtkObject;

namespace swmcli
{

/**
 * Shows an update's progress on standard error, when standard error is a terminal and the
 * command was not given --quiet: the stage (the algorithm's progress text, or its class), the
 * percentage, the time elapsed and the time left, redrawn at most ten times a second on one
 * line that is cleared when the update ends. It also turns Ctrl-C (SIGINT) into an abort: the
 * running filter is told to stop at its next progress report, as ParaView's cancel does, and
 * interrupted() says so, so that the command stops before it writes anything more. A second
 * Ctrl-C ends the process at once.
 */
class ProgressDisplay
{
public:
  /// Watches `algorithm` and every algorithm upstream of it for the length of this object.
  explicit ProgressDisplay(vtkAlgorithm* algorithm);
  ~ProgressDisplay();
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  /// Whether Ctrl-C was pressed since the command started.
  static bool interrupted();
  /// --quiet: no progress is shown, whatever standard error is.
  static void setQuiet(bool quiet);
  /// Installs the Ctrl-C handler; main() calls it once, before any subcommand runs.
  static void handleInterrupts();

private:
  static void onProgress(vtkObject* caller, unsigned long event, void* clientData, void* callData);
  void watch(vtkAlgorithm* algorithm);
  void draw(vtkAlgorithm* algorithm, double fraction);
  void clear();

  bool Showing;
  vtkSmartPointer<vtkCallbackCommand> Command;
  std::vector<std::pair<vtkSmartPointer<vtkAlgorithm>, unsigned long>> Observed;
  std::mutex Drawing;
  vtkAlgorithm* Stage = nullptr;
  std::chrono::steady_clock::time_point StageStart;
  std::chrono::steady_clock::time_point LastDrawn;
  bool StageShown = false;
  bool Drawn = false; ///< a line is on the terminal
};

} // namespace swmcli

#endif
