// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "BenchSupport.h"
#include "Experiments.h"

#include "swmAttackTable.h"

#include "swm/Types.h"

#include "vtkPolyData.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>

namespace swmbench
{

namespace
{

/// "0.3%" for 0.3.
std::string percent(double value)
{
  char level[16];
  std::snprintf(level, sizeof(level), "%g%%", value);
  return level;
}

} // namespace

std::vector<GridAttack> gridAttacks()
{
  std::vector<GridAttack> attacks;
  const auto add = [&](const std::string& family, const std::string& level, double strength,
                     std::vector<AttackStep> steps) {
    attacks.push_back({ family, level, strength, std::move(steps) });
  };
  for (const char* distribution : { "uniform", "gaussian" })
  {
    const std::string family =
      std::string("noise (") + (distribution[0] == 'u' ? "uniform" : "Gaussian") + ")";
    for (const double amplitude : { 0.05, 0.1, 0.3, 0.5 })
    {
      add(family, percent(amplitude), amplitude,
        { { "noise",
          { { "amplitude", exactText(amplitude / 100.0) }, { "distribution", distribution } } } });
    }
  }
  for (const int iterations : { 5, 10, 30, 50 })
  {
    add("Laplacian smoothing", std::to_string(iterations), iterations,
      { { "smooth", { { "iterations", std::to_string(iterations) } } } });
  }
  for (const double band : { 0.1, 0.05, 0.02 })
  {
    add("windowed-sinc smoothing", exactText(band), band,
      { { "sinc", { { "passband", exactText(band) } } } });
  }
  for (const int bits : { 11, 10, 9, 8, 7 })
  {
    add("quantization", std::to_string(bits), bits,
      { { "quantize", { { "bits", std::to_string(bits) } } } });
  }
  add("similarity", "random", 1, { { "similarity", {} } });
  for (const int removed : { 10, 30, 50, 70, 90, 95 })
  {
    add("simplification", std::to_string(removed) + "%", removed,
      { { "simplify", { { "ratio", exactText(removed / 100.0) } } } });
  }
  add("subdivision", "midpoint", 1, { { "subdivide", { { "scheme", "midpoint" } } } });
  add("subdivision", "Loop", 2, { { "subdivide", { { "scheme", "loop" } } } });
  add("subdivision", "butterfly", 3, { { "subdivide", { { "scheme", "butterfly" } } } });
  for (const int cropped : { 10, 30, 50 })
  {
    add("cropping", std::to_string(cropped) + "%", cropped,
      { { "crop", { { "fraction", exactText(cropped / 100.0) } } } });
  }
  add("implicit remeshing", "1x vertices", 1.0, { { "remesh", { { "vertex-ratio", "1" } } } });
  add("implicit remeshing", "0.5x vertices", 0.5, { { "remesh", { { "vertex-ratio", "0.5" } } } });
  add("chain", "simplify 50% + crop 10% + similarity", 1,
    { { "simplify", { { "ratio", "0.5" } } }, { "crop", { { "fraction", "0.1" } } },
      { "similarity", {} } });
  return attacks;
}

std::string cellName(const GridAttack& attack)
{
  return attack.family + " " + attack.level;
}

std::vector<GridAttack> selectedAttacks(const Settings& settings)
{
  const std::vector<GridAttack> all = gridAttacks();
  if (settings.attacks.empty())
  {
    return all;
  }
  std::vector<GridAttack> selected;
  for (const std::string& name : settings.attacks)
  {
    const auto found = std::find_if(
      all.begin(), all.end(), [&](const GridAttack& a) { return cellName(a) == name; });
    if (found == all.end())
    {
      std::string known;
      for (const GridAttack& a : all)
      {
        known += (known.empty() ? "" : ", ") + cellName(a);
      }
      throw CommandError("the grid has no attack '" + name + "'; it has " + known);
    }
    selected.push_back(*found);
  }
  return selected;
}

vtkSmartPointer<vtkPolyData> applyAttack(
  vtkPolyData* mesh, const std::vector<AttackStep>& steps, int seed)
{
  swm::bridge::AttackChainRun run;
  run.seed = [seed](std::size_t k) { return seed * 16 + static_cast<int>(k); };
  run.update = update;
  try
  {
    return swm::bridge::applyAttacks(mesh, steps, run);
  }
  catch (const swm::Error& e)
  {
    throw CommandError(e.what()); // what the benchmark records
  }
}

} // namespace swmbench
