// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/spectrum/Spectrum.h"

#include <Eigen/SparseCholesky>
#include <Spectra/SymEigsShiftSolver.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>

namespace swm
{

namespace
{

/// Residual bound of the contract, relative to ||K||.
constexpr double ResidualTolerance = 1e-8;
/// Eigenvalues closer than this, relative to ||K||, are one cluster.
constexpr double ClusterTolerance = 1e-9;

/// A fixed, platform-independent pseudo-random number in [-1, 1) (SplitMix64 of the indices).
double probe(Index row, Index member)
{
  std::uint64_t z = static_cast<std::uint64_t>(row) * 0x9E3779B97F4A7C15ull +
    static_cast<std::uint64_t>(member) * 0xD1B54A32D192ED03ull + 0x2545F4914F6CDD1Dull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

void sortAscending(Spectrum& spectrum)
{
  const Index m = spectrum.size();
  // Slicing returns its pairs in order already; the copy below costs n m doubles.
  if (std::is_sorted(spectrum.values.data(), spectrum.values.data() + m))
  {
    return;
  }
  std::vector<Index> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&](Index a, Index b) { return spectrum.values[a] < spectrum.values[b]; });
  Spectrum sorted;
  sorted.values.resize(m);
  sorted.vectors.resize(spectrum.vectors.rows(), m);
  for (Index j = 0; j < m; ++j)
  {
    sorted.values[j] = spectrum.values[order[j]];
    sorted.vectors.col(j) = spectrum.vectors.col(order[j]);
  }
  spectrum = std::move(sorted);
}

/// y = (K - shift I)^{-1} x, by a sparse Cholesky factorisation: Spectra's shift-solve
/// interface, which its own sparse operator implements with a slower LU factorisation.
class CholeskyShiftSolve
{
public:
  using Scalar = double;

  explicit CholeskyShiftSolve(const SparseMatrix& matrix)
    : Matrix(matrix)
  {
  }
  Eigen::Index rows() const { return this->Matrix.rows(); }
  Eigen::Index cols() const { return this->Matrix.cols(); }
  void set_shift(double shift)
  {
    SparseMatrix shifted = this->Matrix;
    for (Index i = 0; i < shifted.rows(); ++i)
    {
      shifted.coeffRef(i, i) -= shift;
    }
    this->Factor.compute(shifted);
    if (this->Factor.info() != Eigen::Success)
    {
      throw Error("the shifted Kirchhoff matrix could not be factorised");
    }
  }
  void perform_op(const double* in, double* out) const
  {
    Eigen::Map<Eigen::VectorXd>(out, this->rows()) =
      this->Factor.solve(Eigen::Map<const Eigen::VectorXd>(in, this->rows()));
  }

private:
  const SparseMatrix& Matrix;
  Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> Factor;
};

} // namespace

SpectrumAccuracy measureSpectrum(
  const SparseMatrix& kirchhoff, const Spectrum& spectrum, bool orthogonality)
{
  SpectrumAccuracy accuracy;
  // K V a block of columns at a time: the whole product would be another n x m matrix.
  constexpr Index Block = 64;
  Eigen::MatrixXd product;
  for (Index first = 0; first < spectrum.size(); first += Block)
  {
    const Index width = std::min(Block, spectrum.size() - first);
    product.noalias() = kirchhoff * spectrum.vectors.middleCols(first, width);
    for (Index j = 0; j < width; ++j)
    {
      accuracy.maximumResidual = std::max(accuracy.maximumResidual,
        (product.col(j) - spectrum.values[first + j] * spectrum.vectors.col(first + j)).norm());
    }
  }
  if (!orthogonality)
  {
    return accuracy;
  }
  const Eigen::MatrixXd gram = spectrum.vectors.transpose() * spectrum.vectors;
  accuracy.maximumOrthogonalityError =
    (gram - Eigen::MatrixXd::Identity(gram.rows(), gram.cols())).cwiseAbs().maxCoeff();
  return accuracy;
}

void canonicalizeSpectrum(Spectrum& spectrum, double clusterTolerance)
{
  const Index n = spectrum.vectors.rows();
  Index begin = 0;
  while (begin < spectrum.size())
  {
    Index end = begin + 1;
    while (
      end < spectrum.size() && spectrum.values[end] - spectrum.values[end - 1] <= clusterTolerance)
    {
      ++end;
    }
    const Index members = end - begin;
    Eigen::MatrixXd probes(n, members);
    for (Index j = 0; j < members; ++j)
    {
      for (Index i = 0; i < n; ++i)
      {
        probes(i, j) = probe(i, j);
      }
    }
    const auto basis = spectrum.vectors.middleCols(begin, members);
    Eigen::MatrixXd canonical = basis * (basis.transpose() * probes);
    // Modified Gram-Schmidt, in member order, twice for full orthogonality.
    for (Index j = 0; j < members; ++j)
    {
      for (int pass = 0; pass < 2; ++pass)
      {
        for (Index k = 0; k < j; ++k)
        {
          canonical.col(j) -= canonical.col(k).dot(canonical.col(j)) * canonical.col(k);
        }
      }
      canonical.col(j).normalize();
    }
    spectrum.vectors.middleCols(begin, members) = canonical;
    // Members of a cluster share its mean eigenvalue only in spirit; keep each one's own.
    begin = end;
  }
}

Spectrum SpectrumSolver::lowest(const SparseMatrix& kirchhoff, Index count) const
{
  const Index n = kirchhoff.rows();
  if (count <= 0 || count >= n)
  {
    throw Error("cannot take " + std::to_string(count) + " eigenpairs of a patch of " +
      std::to_string(n) + " vertices");
  }
  const double norm = kirchhoffNorm(kirchhoff);
  const double clusterTolerance = ClusterTolerance * norm;
  Index margin = std::max<Index>(8, count / 64);
  for (;;)
  {
    const Index requested = std::min(n - 1, count + margin);
    Spectrum spectrum = this->compute(kirchhoff, requested);
    sortAscending(spectrum);
    if (spectrum.size() < count)
    {
      throw Error(std::string("the ") + this->name() + " eigensolver returned " +
        std::to_string(spectrum.size()) + " of " + std::to_string(count) + " eigenpairs");
    }
    // The cluster of the last pair wanted must end before the last pair computed.
    Index end = count;
    while (
      end < spectrum.size() && spectrum.values[end] - spectrum.values[end - 1] <= clusterTolerance)
    {
      ++end;
    }
    if (end == spectrum.size() && spectrum.size() < n && requested < n - 1)
    {
      margin *= 2;
      continue;
    }
    spectrum.values.conservativeResize(end);
    spectrum.vectors.conservativeResize(Eigen::NoChange, end);
    canonicalizeSpectrum(spectrum, clusterTolerance);
    spectrum.values.conservativeResize(count);
    spectrum.vectors.conservativeResize(Eigen::NoChange, count);
    const SpectrumAccuracy accuracy = measureSpectrum(kirchhoff, spectrum, false);
    if (!(accuracy.maximumResidual <= ResidualTolerance * norm))
    {
      if (const SpectrumSolver* other = this->fallback())
      {
        return other->lowest(kirchhoff, count);
      }
      throw Error(std::string("the ") + this->name() +
        " eigensolver did not reach the required accuracy (residual " +
        std::to_string(accuracy.maximumResidual) + " against " +
        std::to_string(ResidualTolerance * norm) + ")");
    }
    return spectrum;
  }
}

namespace
{

Spectrum denseEigenpairs(const SparseMatrix& kirchhoff, Index count)
{
  const Eigen::MatrixXd dense(kirchhoff);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(dense);
  if (solver.info() != Eigen::Success)
  {
    throw Error("the dense eigensolver failed");
  }
  Spectrum spectrum;
  spectrum.values = solver.eigenvalues().head(count);
  spectrum.vectors = solver.eigenvectors().leftCols(count);
  return spectrum;
}

Spectrum shiftInvertEigenpairs(const SparseMatrix& kirchhoff, Index count)
{
  const Index n = kirchhoff.rows();
  // A small negative shift: K - shift I is positive definite, and the lowest eigenvalues,
  // which start at 0, are the ones nearest to it.
  const double shift = -1e-3;
  CholeskyShiftSolve op(kirchhoff);
  Index ncv = std::min(n, 2 * count + 20);
  for (int attempt = 0; attempt < 3; ++attempt)
  {
    Spectra::SymEigsShiftSolver<CholeskyShiftSolve> eigs(op, count, ncv, shift);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10, Spectra::SortRule::SmallestAlge);
    if (eigs.info() == Spectra::CompInfo::Successful)
    {
      Spectrum spectrum;
      spectrum.values = eigs.eigenvalues();
      spectrum.vectors = eigs.eigenvectors();
      return spectrum;
    }
    ncv = std::min(n, 2 * ncv);
  }
  throw Error("the shift-invert Lanczos eigensolver did not converge");
}

} // namespace

Spectrum DenseSpectrumSolver::compute(const SparseMatrix& kirchhoff, Index count) const
{
  return denseEigenpairs(kirchhoff, count);
}

Spectrum ShiftInvertSpectrumSolver::compute(const SparseMatrix& kirchhoff, Index count) const
{
  return shiftInvertEigenpairs(kirchhoff, count);
}

namespace
{

/// AutomaticSpectrumSolver's rule: dense where slicing cannot pay.
bool wantsDense(Index n, Index count)
{
  return n <= 400 || 2 * count + 20 >= n;
}

} // namespace

const SpectrumSolver& AutomaticSpectrumSolver::solverFor(Index n, Index count) const
{
  static const DenseSpectrumSolver dense;
  static const SlicedSpectrumSolver sliced;
  return wantsDense(n, count) ? static_cast<const SpectrumSolver&>(dense) : sliced;
}

Spectrum AutomaticSpectrumSolver::compute(const SparseMatrix& kirchhoff, Index count) const
{
  if (wantsDense(kirchhoff.rows(), count))
  {
    return denseEigenpairs(kirchhoff, count);
  }
  return SlicedSpectrumSolver().lowest(kirchhoff, count);
}

const SpectrumSolver& defaultSpectrumSolver()
{
  static const AutomaticSpectrumSolver solver;
  return solver;
}

} // namespace swm
