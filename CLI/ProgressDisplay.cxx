// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ProgressDisplay.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <unistd.h>

namespace swmcli
{

namespace
{

std::atomic<bool> Quiet{ false };
volatile std::sig_atomic_t Interrupts = 0;

extern "C" void onInterrupt(int)
{
  if (Interrupts > 0)
  {
    // The second Ctrl-C: the user does not want to wait for the filter's next report.
    static const char message[] = "\nspectral-watermark: stopped\n";
    const ssize_t ignored = write(STDERR_FILENO, message, sizeof(message) - 1);
    static_cast<void>(ignored);
    _exit(130);
  }
  Interrupts = 1;
}

std::string clock(double seconds)
{
  const long whole = static_cast<long>(seconds + 0.5);
  char text[32];
  if (whole >= 3600)
  {
    std::snprintf(text, sizeof(text), "%ld:%02ld:%02ld", whole / 3600, whole / 60 % 60, whole % 60);
  }
  else
  {
    std::snprintf(text, sizeof(text), "%ld:%02ld", whole / 60, whole % 60);
  }
  return text;
}

std::string stageName(vtkAlgorithm* algorithm)
{
  if (const char* text = algorithm->GetProgressText())
  {
    return text;
  }
  std::string name = algorithm->GetClassName();
  return name.rfind("vtk", 0) == 0 ? name.substr(3) : name;
}

} // namespace

ProgressDisplay::ProgressDisplay(vtkAlgorithm* algorithm)
  : Showing(!Quiet && isatty(STDERR_FILENO) != 0)
  , Command(vtkSmartPointer<vtkCallbackCommand>::New())
{
  this->Command->SetCallback(&ProgressDisplay::onProgress);
  this->Command->SetClientData(this);
  this->watch(algorithm);
}

ProgressDisplay::~ProgressDisplay()
{
  for (const auto& [algorithm, tag] : this->Observed)
  {
    algorithm->RemoveObserver(tag);
  }
  std::lock_guard<std::mutex> lock(this->Drawing);
  this->clear();
}

bool ProgressDisplay::interrupted()
{
  return Interrupts != 0;
}

void ProgressDisplay::setQuiet(bool quiet)
{
  Quiet = quiet;
}

void ProgressDisplay::handleInterrupts()
{
  struct sigaction action = {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
}

void ProgressDisplay::watch(vtkAlgorithm* algorithm)
{
  const bool seen = std::any_of(this->Observed.begin(), this->Observed.end(),
    [algorithm](const auto& observed) { return observed.first == algorithm; });
  if (!algorithm || seen)
  {
    return;
  }
  this->Observed.emplace_back(
    algorithm, algorithm->AddObserver(vtkCommand::ProgressEvent, this->Command));
  for (int port = 0; port < algorithm->GetNumberOfInputPorts(); ++port)
  {
    for (int i = 0; i < algorithm->GetNumberOfInputConnections(port); ++i)
    {
      this->watch(algorithm->GetInputAlgorithm(port, i));
    }
  }
}

void ProgressDisplay::onProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* self = static_cast<ProgressDisplay*>(clientData);
  auto* algorithm = vtkAlgorithm::SafeDownCast(caller);
  if (!algorithm)
  {
    return;
  }
  if (Interrupts != 0)
  {
    // The filter stops at its next check, and reports that it was aborted.
    algorithm->SetAbortExecute(1);
  }
  if (self->Showing)
  {
    self->draw(algorithm, callData ? *static_cast<double*>(callData) : algorithm->GetProgress());
  }
}

void ProgressDisplay::draw(vtkAlgorithm* algorithm, double fraction)
{
  // Filters may report from their worker threads.
  std::lock_guard<std::mutex> lock(this->Drawing);
  const auto now = std::chrono::steady_clock::now();
  if (algorithm != this->Stage)
  {
    this->Stage = algorithm;
    this->StageStart = now;
    this->StageShown = false;
  }
  // A stage shows once it has run a quarter of a second, so that quick ones do not flicker.
  if ((!this->StageShown && now - this->StageStart < std::chrono::milliseconds(250)) ||
    (this->StageShown && now - this->LastDrawn < std::chrono::milliseconds(100) && fraction < 1.0))
  {
    return;
  }
  this->StageShown = true;
  this->LastDrawn = now;
  this->Drawn = true;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const double elapsed = std::chrono::duration<double>(now - this->StageStart).count();
  constexpr int Width = 24;
  const int filled = static_cast<int>(fraction * Width);
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(Width - filled), '-');
  std::string left = "";
  if (fraction > 0.02 && fraction < 1.0 && elapsed > 0.5)
  {
    left = ", " + clock(elapsed * (1.0 - fraction) / fraction) + " left";
  }
  std::fprintf(stderr, "\r\033[K%s [%s] %3d%%  %s elapsed%s", stageName(algorithm).c_str(),
    bar.c_str(), static_cast<int>(100.0 * fraction), clock(elapsed).c_str(), left.c_str());
  std::fflush(stderr);
}

void ProgressDisplay::clear()
{
  if (this->Drawn)
  {
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
    this->Drawn = false;
  }
}

} // namespace swmcli
