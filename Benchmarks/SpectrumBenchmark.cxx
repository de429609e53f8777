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

#include "vtkMeshFileReader.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "swm/Kirchhoff.h"
#include "swm/PatchLayout.h"
#include "swm/Spectrum.h"

#include <Eigen/SparseCholesky>
#include <Spectra/SymEigsShiftSolver.h>
#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iostream>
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

double peakResidentMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

double median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t half = values.size() / 2;
  return values.size() % 2 ? values[half] : 0.5 * (values[half - 1] + values[half]);
}

long long integerArgument(const std::string& text, const std::string& what)
{
  std::size_t used = 0;
  long long value = 0;
  try
  {
    value = std::stoll(text, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used == 0 || used != text.size())
  {
    throw std::invalid_argument(what + " must be an integer, not '" + text + "'");
  }
  return value;
}

int run(int argc, char** argv)
{
  if (argc < 3)
  {
    std::cerr << "usage: swm-bench-spectrum MESH K [--baseline] [--patch-size N] "
                 "[--solver sliced|shift-invert|dense|automatic] [--window W] [--threads T] "
                 "[--repeats R] [--baseline-repeats B]\n";
    return 2;
  }
  const std::string path = argv[1];
  const swm::Index count = integerArgument(argv[2], "K");
  bool withBaseline = false;
  swm::Index patchSize = 0;
  std::string solverName = "automatic";
  swm::Index window = 40;
  int threads = 1;
  int repeats = 1;
  int baselineRepeats = 0;
  for (int i = 3; i < argc; ++i)
  {
    const std::string option = argv[i];
    if (option == "--baseline")
    {
      withBaseline = true;
    }
    else if (option == "--patch-size" && i + 1 < argc)
    {
      patchSize = integerArgument(argv[++i], option);
    }
    else if (option == "--solver" && i + 1 < argc)
    {
      solverName = argv[++i];
    }
    else if (option == "--window" && i + 1 < argc)
    {
      window = integerArgument(argv[++i], option);
    }
    else if (option == "--threads" && i + 1 < argc)
    {
      threads = static_cast<int>(integerArgument(argv[++i], option));
    }
    else if (option == "--baseline-repeats" && i + 1 < argc)
    {
      baselineRepeats = static_cast<int>(integerArgument(argv[++i], option));
    }
    else if (option == "--repeats" && i + 1 < argc)
    {
      repeats = static_cast<int>(integerArgument(argv[++i], option));
    }
    else
    {
      std::cerr << "swm-bench-spectrum: unknown option " << option << "\n";
      return 2;
    }
  }

  auto reader = vtkSmartPointer<vtkMeshFileReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  if (mesh->GetNumberOfPoints() == 0)
  {
    std::cerr << "swm-bench-spectrum: cannot read " << path << "\n";
    return 1;
  }
  std::vector<swm::Point3> points(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoint(i, points[i].data());
  }
  swm::PolygonList polygons;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    polygons.connectivity.insert(polygons.connectivity.end(), ids, ids + size);
    polygons.offsets.push_back(static_cast<swm::Index>(polygons.connectivity.size()));
  }
  const swm::MeshGraph graph = swm::MeshGraph::fromPolygons(points, polygons);
  std::vector<swm::Index> domain;
  if (patchSize > 0)
  {
    swm::PatchOptions options;
    options.patchSize = patchSize;
    options.maximumNumberOfPatches = 1;
    domain = swm::buildPatches(points, graph, options).vertices.at(0);
    std::sort(domain.begin(), domain.end());
  }
  else
  {
    // The whole mesh: its largest connected component.
    swm::Index components = 0;
    const std::vector<swm::Index> label = graph.componentLabels(&components);
    std::vector<swm::Index> size(components, 0);
    for (const swm::Index l : label)
    {
      ++size[l];
    }
    const swm::Index largest = std::max_element(size.begin(), size.end()) - size.begin();
    for (swm::Index v = 0; v < graph.numberOfVertices(); ++v)
    {
      if (label[v] == largest)
      {
        domain.push_back(v);
      }
    }
  }
  const swm::SparseMatrix k = swm::kirchhoffMatrix(graph, domain);

  const swm::SlicedSpectrumSolver sliced(window, threads);
  const swm::ShiftInvertSpectrumSolver shiftInvert;
  const swm::DenseSpectrumSolver dense;
  const swm::SpectrumSolver* solver = &swm::defaultSpectrumSolver();
  if (solverName == "sliced" || threads > 1 || window != 40)
  {
    solver = &sliced;
  }
  else if (solverName == "shift-invert")
  {
    solver = &shiftInvert;
  }
  else if (solverName == "dense")
  {
    solver = &dense;
  }
  else if (solverName != "automatic")
  {
    std::cerr << "swm-bench-spectrum: unknown solver " << solverName << "\n";
    return 2;
  }

  if (count < 1 || count > k.rows() || threads < 1 || repeats < 1 || window < 2)
  {
    std::cerr << "swm-bench-spectrum: need 1 <= K <= n (n = " << k.rows()
              << "), T >= 1, R >= 1 and W >= 2\n";
    return 2;
  }
  using Clock = std::chrono::steady_clock;
  const auto since = [](Clock::time_point start)
  { return std::chrono::duration<double>(Clock::now() - start).count(); };

  std::vector<double> runs;
  swm::Spectrum spectrum;
  for (int r = 0; r < repeats; ++r)
  {
    const auto start = Clock::now();
    spectrum = solver->lowest(k, count);
    runs.push_back(since(start));
  }
  const double seconds = median(runs);
  const double peakMegabytes = peakResidentMegabytes();
  const swm::SpectrumAccuracy accuracy = swm::measureSpectrum(k, spectrum);

  nlohmann::json report;
  report["mesh"] = path;
  report["n"] = k.rows();
  report["k"] = count;
  report["solver"] = solver->name();
  report["threads"] = solver == &sliced ? threads : 1;
  if (solver == &sliced)
  {
    report["fallbacks"] = sliced.fallbacks();
  }
  report["seconds"] = seconds;
  report["runs"] = runs;
  report["max_residual"] = accuracy.maximumResidual;
  report["max_orthogonality_error"] = accuracy.maximumOrthogonalityError;
  report["norm"] = swm::kirchhoffNorm(k);
  if (withBaseline)
  {
    std::vector<double> baselineRuns;
    swm::Spectrum reference;
    for (int r = 0; r < (baselineRepeats > 0 ? baselineRepeats : repeats); ++r)
    {
      const auto start = Clock::now();
      reference = baseline(k, count);
      baselineRuns.push_back(since(start));
    }
    const double baselineSeconds = median(baselineRuns);
    const swm::SpectrumAccuracy baselineAccuracy = swm::measureSpectrum(k, reference);
    Eigen::VectorXd sorted = reference.values;
    std::sort(sorted.data(), sorted.data() + sorted.size());
    report["baseline_seconds"] = baselineSeconds;
    report["baseline_runs"] = baselineRuns;
    report["ratio"] = baselineSeconds / seconds;
    report["baseline_max_residual"] = baselineAccuracy.maximumResidual;
    report["max_eigenvalue_difference"] = (sorted - spectrum.values).cwiseAbs().maxCoeff();
  }
  report["peak_rss_mb"] = peakMegabytes;
  if (withBaseline)
  {
    report["baseline_peak_rss_mb"] = peakResidentMegabytes();
  }
  std::cout << report.dump() << std::endl;
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    return run(argc, argv);
  }
  catch (const std::exception& error)
  {
    std::cerr << "swm-bench-spectrum: " << error.what() << "\n";
    return 1;
  }
}
