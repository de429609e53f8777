// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// The eigen-solve times of the paper's Tables 1 and 2, on this machine.
#include "BenchSupport.h"
#include "Experiments.h"

#include "vtkPolyData.h"

#include "swm/mesh/MeshGraph.h"
#include "swm/spectrum/Kirchhoff.h"
#include "swm/spectrum/Spectrum.h"
#include "swmVTKBridge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace swmbench
{

SpectrumTiming timeSpectrum(const std::string& table, const std::string& meshName,
  vtkPolyData* mesh, long long pairs, const swm::SpectrumSolver& solver)
{
  std::vector<swm::Point3> points;
  std::string error;
  if (!swm::bridge::getFinitePoints(mesh, points, error))
  {
    throw CommandError("cannot time the eigen-solve: " + error);
  }
  const swm::MeshGraph graph = swm::MeshGraph::fromPolygons(points, swm::bridge::getPolygons(mesh));
  const swm::SparseMatrix kirchhoff = swm::kirchhoffMatrix(graph, graph.largestComponent());
  SpectrumTiming t;
  t.table = table;
  t.mesh = meshName;
  t.vertices = kirchhoff.rows();
  t.pairs = std::min<long long>(pairs, t.vertices - 1);
  // A solver that chooses is timed as the one it chooses, and named by it.
  const swm::SpectrumSolver& used = solver.solverFor(t.vertices, t.pairs);
  t.solver = used.name();
  const auto start = Clock::now();
  const swm::Spectrum spectrum = used.lowest(kirchhoff, t.pairs);
  t.seconds = since(start);
  t.residual = swm::measureSpectrum(kirchhoff, spectrum, false).maximumResidual /
    swm::kirchhoffNorm(kirchhoff);
  std::printf("  %s, %lld vertices, %lld pairs by %s: %.2f s (residual %.1e ||K||)\n",
    t.table.c_str(), t.vertices, t.pairs, t.solver.c_str(), t.seconds, t.residual);
  std::fflush(stdout);
  return t;
}

std::vector<SpectrumTiming> runPaperSpectra(const Settings& settings)
{
  std::vector<SpectrumTiming> timings;
  const swm::DenseSpectrumSolver dense;
  const swm::SlicedSpectrumSolver sliced; // one thread
  const swm::AutomaticSpectrumSolver automatic;
  vtkSmartPointer<vtkPolyData> full =
    readMesh((std::filesystem::path(settings.data) / "bunny_closed_34835v.off").string());
  const auto simplified = [&](double vertices)
  { return applyAttack(full, { simplifyTo(full, vertices) }, 1); };
  // Table 1: every pair of the smallest mesh but the highest (a partial solver needs fewer
  // pairs than rows), by a dense solver (Eigen's Householder tridiagonalisation and implicit
  // QR; the paper's was Householder and Jacobi) and by ours.
  vtkSmartPointer<vtkPolyData> smallest = simplified(2218);
  const std::string smallestName = "bunny simplified to 2218 vertices";
  const long long all = smallest->GetNumberOfPoints();
  for (const swm::SpectrumSolver* solver : { static_cast<const swm::SpectrumSolver*>(&dense),
         static_cast<const swm::SpectrumSolver*>(&sliced) })
  {
    timings.push_back(timeSpectrum("Table 1", smallestName, smallest, all, *solver));
  }
  // Table 2: 500, 1000 and 1500 pairs of each size, by the solver the filters use (one
  // thread), named by what it chose.
  const std::vector<double> sizes =
    settings.quick ? std::vector<double>{ 2218 } : std::vector<double>{ 2218, 7565, 18957 };
  for (const double vertices : sizes)
  {
    vtkSmartPointer<vtkPolyData> mesh = vertices == 2218 ? smallest : simplified(vertices);
    const std::string name =
      "bunny simplified to " + std::to_string(static_cast<long long>(vertices)) + " vertices";
    for (const long long pairs : { 500, 1000, 1500 })
    {
      SpectrumTiming t = timeSpectrum("Table 2", name, mesh, pairs, automatic);
      // The one time of the paper's Table 2 that this project quotes (its README, Performance).
      t.paperSeconds = vertices == 18957 && pairs == 1000 ? 2125.0 : std::nan("");
      timings.push_back(t);
    }
  }
  return timings;
}

} // namespace swmbench
