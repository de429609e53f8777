// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// swm-bench-spectrum: times the lowest K eigenpairs of a Kirchhoff matrix, against Spectra's
// shift-invert Lanczos with a Krylov space of 2K + 20 and an LDL^T operator on the same matrix.
//
//   swm-bench-spectrum MESH K [--baseline] [--patch-size N] [--solver NAME] [--window W]
//                      [--threads T] [--repeats R] [--baseline-repeats B]
//
// Prints one JSON line: n, k, seconds, baseline_seconds, ratio, max_residual,
// max_orthogonality_error, baseline_max_residual, peak_rss_mb. With --repeats, both solves run R
// times (the baseline B times, default R) and the times are medians; peak_rss_mb is measured before
// the baseline runs.

#include "BenchSupport.h"
#include "swmVTKBridge.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "swm/patches/PatchLayout.h"
#include "swm/spectrum/Kirchhoff.h"
#include "swm/spectrum/Spectrum.h"

#include "swmJson.h"
#include <CLI/CLI.hpp>
#include <Eigen/SparseCholesky>
#include <Spectra/SymEigsShiftSolver.h>

#include <algorithm>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

/// The baseline of the performance issue, exactly: SymEigsShiftSolver, shift -1e-3, an LDL^T
/// operator, ncv = 2k + 20, converged to Spectra's default tolerance.
class BaselineOperator
{
public:
  using Scalar = double;
  explicit BaselineOperator(const swm::SparseMatrix& m)
    : Matrix(m)
  {
  }
  Eigen::Index rows() const { return this->Matrix.rows(); }
  Eigen::Index cols() const { return this->Matrix.cols(); }
  void set_shift(double shift)
  {
    swm::SparseMatrix shifted = this->Matrix;
    for (Eigen::Index i = 0; i < shifted.rows(); ++i)
    {
      shifted.coeffRef(i, i) -= shift;
    }
    this->Factor.compute(shifted);
  }
  void perform_op(const double* in, double* out) const
  {
    Eigen::Map<Eigen::VectorXd>(out, this->rows()) =
      this->Factor.solve(Eigen::Map<const Eigen::VectorXd>(in, this->rows()));
  }

private:
  const swm::SparseMatrix& Matrix;
  Eigen::SimplicialLDLT<swm::SparseMatrix> Factor;
};

swm::Spectrum baseline(const swm::SparseMatrix& k, swm::Index count)
{
  BaselineOperator op(k);
  const swm::Index ncv = std::min<swm::Index>(k.rows(), 2 * count + 20);
  Spectra::SymEigsShiftSolver<BaselineOperator> eigs(op, count, ncv, -1e-3);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn);
  swm::Spectrum s;
  s.values = eigs.eigenvalues();
  s.vectors = eigs.eigenvectors();
  return s;
}

/// What the command line asks for.
struct Options
{
  std::string path;
  swm::Index count = 0;
  bool withBaseline = false;
  swm::Index patchSize = 0;
  std::string solverName = "automatic";
  swm::Index window = 40;
  int threads = 1;
  int repeats = 1;
  int baselineRepeats = 0;
};

/// Adds the options to `app`; `options` receives them when it parses.
void addOptions(CLI::App& app, Options& options)
{
  app.add_option("MESH", options.path, "The mesh")->required();
  app.add_option("K", options.count, "Eigenpairs to compute")
    ->required()
    ->check(CLI::PositiveNumber);
  app.add_flag("--baseline", options.withBaseline, "Also time Spectra's shift-invert solver");
  app.add_option("--patch-size", options.patchSize,
    "Solve on the first patch of this many vertices; 0: the largest connected component");
  app.add_option("--solver", options.solverName, "sliced, shift-invert, dense or automatic")
    ->check(CLI::IsMember({ "sliced", "shift-invert", "dense", "automatic" }));
  app.add_option("--window", options.window, "Eigenpairs per slice of the sliced solver")
    ->check(CLI::Range(2, 1 << 20));
  app.add_option("--threads", options.threads, "Threads of the sliced solver")
    ->check(CLI::Range(1, 1024));
  app.add_option("--repeats", options.repeats, "Runs of each solve; the median is reported")
    ->check(CLI::Range(1, 1000));
  app.add_option("--baseline-repeats", options.baselineRepeats,
    "Runs of the baseline; default that of --repeats");
}

/// The Kirchhoff matrix of the mesh's first patch, or of its largest connected component.
swm::SparseMatrix benchmarkMatrix(const Options& options)
{
  vtkSmartPointer<vtkPolyData> mesh = swmbench::readMesh(options.path);
  std::vector<swm::Point3> points;
  std::string error;
  if (!swm::bridge::getFinitePoints(mesh, points, error))
  {
    throw std::runtime_error("cannot read " + options.path + ": " + error);
  }
  const swm::MeshGraph graph = swm::MeshGraph::fromPolygons(points, swm::bridge::getPolygons(mesh));
  std::vector<swm::Index> domain;
  if (options.patchSize > 0)
  {
    swm::PatchOptions patchOptions;
    patchOptions.patchSize = options.patchSize;
    patchOptions.maximumNumberOfPatches = 1;
    domain = swm::buildPatches(points, graph, patchOptions).vertices.at(0);
    std::sort(domain.begin(), domain.end());
    return swm::kirchhoffMatrix(graph, domain);
  }
  return swm::kirchhoffMatrix(graph, graph.largestComponent());
}

/// The median time of `repeats` solves, each run kept in `runs`; the last result in `result`.
template <typename Solve>
double timeSolves(int repeats, std::vector<double>& runs, swm::Spectrum& result, const Solve& solve)
{
  for (int r = 0; r < repeats; ++r)
  {
    const auto start = swmbench::Clock::now();
    result = solve();
    runs.push_back(swmbench::since(start));
  }
  return swmbench::median(runs);
}

int run(const Options& options)
{
  const swm::SparseMatrix k = benchmarkMatrix(options);
  if (options.count > k.rows())
  {
    std::cerr << "swm-bench-spectrum: K must be at most n = " << k.rows() << "\n";
    return 2;
  }
  const swm::SlicedSpectrumSolver sliced(options.window, options.threads);
  const swm::ShiftInvertSpectrumSolver shiftInvert;
  const swm::DenseSpectrumSolver dense;
  const swm::SpectrumSolver* solver = &swm::defaultSpectrumSolver();
  if (options.solverName == "sliced" || options.threads > 1 || options.window != 40)
  {
    solver = &sliced;
  }
  else if (options.solverName == "shift-invert")
  {
    solver = &shiftInvert;
  }
  else if (options.solverName == "dense")
  {
    solver = &dense;
  }

  nlohmann::json report;
  std::vector<double> runs;
  swm::Spectrum spectrum;
  report["seconds"] =
    timeSolves(options.repeats, runs, spectrum, [&] { return solver->lowest(k, options.count); });
  const double peakMegabytes = swmbench::peakResidentMegabytes();
  const swm::SpectrumAccuracy accuracy = swm::measureSpectrum(k, spectrum);
  report["mesh"] = options.path;
  report["n"] = k.rows();
  report["k"] = options.count;
  report["solver"] = solver->name();
  report["threads"] = solver == &sliced ? options.threads : 1;
  if (solver == &sliced)
  {
    report["fallbacks"] = sliced.fallbacks();
  }
  report["runs"] = runs;
  report["max_residual"] = accuracy.maximumResidual;
  report["max_orthogonality_error"] = accuracy.maximumOrthogonalityError;
  report["norm"] = swm::kirchhoffNorm(k);
  if (options.withBaseline)
  {
    std::vector<double> baselineRuns;
    swm::Spectrum reference;
    const double baselineSeconds =
      timeSolves(options.baselineRepeats > 0 ? options.baselineRepeats : options.repeats,
        baselineRuns, reference, [&] { return baseline(k, options.count); });
    Eigen::VectorXd sorted = reference.values;
    std::sort(sorted.data(), sorted.data() + sorted.size());
    report["baseline_seconds"] = baselineSeconds;
    report["baseline_runs"] = baselineRuns;
    report["ratio"] = baselineSeconds / report["seconds"].get<double>();
    report["baseline_max_residual"] = swm::measureSpectrum(k, reference).maximumResidual;
    report["max_eigenvalue_difference"] = (sorted - spectrum.values).cwiseAbs().maxCoeff();
  }
  report["peak_rss_mb"] = peakMegabytes;
  if (options.withBaseline)
  {
    report["baseline_peak_rss_mb"] = swmbench::peakResidentMegabytes();
  }
  std::cout << report.dump() << std::endl;
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  CLI::App app("swm-bench-spectrum: times the lowest K eigenpairs of a mesh's Kirchhoff matrix",
    "swm-bench-spectrum");
  Options options;
  addOptions(app, options);
  return swmcli::parseAndRun(app, argc, argv, "swm-bench-spectrum", [&] { return run(options); });
}
