// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_Spectrum_h
#define swm_Spectrum_h

#include "swm/spectrum/Kirchhoff.h"

#include <Eigen/Dense>

#include <atomic>
#include <memory>

namespace swm
{

/// The lowest eigenpairs of a patch's Kirchhoff matrix: its mesh spectrum.
struct Spectrum
{
  /// Eigenvalues in ascending order.
  Eigen::VectorXd values;
  /// Orthonormal eigenvectors, one column per eigenvalue.
  Eigen::MatrixXd vectors;

  /// The number of eigenpairs.
  Index size() const { return static_cast<Index>(this->values.size()); }
};

/// How good a spectrum is: what the tests and the benchmark assert.
struct SpectrumAccuracy
{
  /// max over pairs of ||K v - lambda v||.
  double maximumResidual = 0.0;
  /// max over entries of |V^T V - I|.
  double maximumOrthogonalityError = 0.0;
};

/// With `orthogonality` false only the residuals are measured (the Gram matrix costs n k^2).
SpectrumAccuracy measureSpectrum(
  const SparseMatrix& kirchhoff, const Spectrum& spectrum, bool orthogonality = true);

/**
 * Computes the lowest eigenpairs of a Kirchhoff matrix. Subclasses compute raw eigenpairs;
 * lowest() adds what makes the result usable as a watermark basis:
 *
 * - the eigenvalues come in ascending order and every pair meets
 *   ||K v - lambda v|| <= 1e-8 ||K||, or lowest() throws swm::Error; the vectors are orthonormal
 *   by construction (to 1e-10, which the tests and the benchmark measure);
 * - the basis is canonical: it depends on K alone, not on the solver, its start vector or
 *   rounding. Each eigenvector's sign, and the basis of each cluster of (numerically) equal
 *   eigenvalues, is fixed by projecting fixed probe vectors onto the eigenspace and
 *   orthonormalising them in order (see canonicalizeSpectrum()). Degenerate eigenvalues, as on
 *   symmetric patches, therefore give the same basis at embedding and at extraction, on any
 *   machine. A cluster that straddles the last requested pair is computed whole before the
 *   spectrum is cut.
 */
class SpectrumSolver
{
public:
  virtual ~SpectrumSolver() = default;

  /// The `count` lowest eigenpairs of K, which must be a Kirchhoff matrix (symmetric, positive
  /// semi-definite). Requires count < K.rows().
  Spectrum lowest(const SparseMatrix& kirchhoff, Index count) const;

  /// A short name of the method, for error messages and benchmark reports.
  virtual const char* name() const = 0;
  /// The solver that computes `count` pairs of an n-row matrix: this one, or the one a solver
  /// that chooses (AutomaticSpectrumSolver) would use; for timing and naming it.
  virtual const SpectrumSolver& solverFor(Index n, Index count) const
  {
    (void)n;
    (void)count;
    return *this;
  }

protected:
  /// At least the `count` lowest eigenpairs of K, in any order and orientation.
  virtual Spectrum compute(const SparseMatrix& kirchhoff, Index count) const = 0;

  /// A solver to use instead when this one's result fails the accuracy check; none by default.
  virtual const SpectrumSolver* fallback() const { return nullptr; }
};

/// All eigenpairs by Eigen's dense symmetric solver; for small patches.
class DenseSpectrumSolver : public SpectrumSolver
{
public:
  const char* name() const override { return "dense"; }

protected:
  Spectrum compute(const SparseMatrix& kirchhoff, Index count) const override;
};

/**
 * Spectra's shift-invert Lanczos method (SymEigsShiftSolver) around a small negative shift, so
 * that K - shift I is positive definite and a sparse Cholesky factorisation (Eigen's
 * SimplicialLLT with AMD ordering) applies it. The Krylov space has 2 count + 20 vectors.
 */
class ShiftInvertSpectrumSolver : public SpectrumSolver
{
public:
  const char* name() const override { return "shift-invert Lanczos"; }

protected:
  Spectrum compute(const SparseMatrix& kirchhoff, Index count) const override;
};

/**
 * Spectrum slicing: the band-by-band shift-invert method of Vallet and Levy (2008), with the
 * windows checked by Sylvester's law of inertia.
 *
 * The spectrum is cut into windows of about WindowSize eigenpairs (40 by default: measured
 * fastest on a 7000-vertex horse patch, 1.5 s for 500 pairs against 2.1 s with 120). Each window is
 * one shift-invert Lanczos run around its own shift sigma, with a Krylov space of twice the window,
 * on an LDL^T factorisation of K - sigma I; the cost of orthogonalisation therefore grows with the
 * window, not with the whole count. The number of negative pivots of that factorisation is the
 * number of eigenvalues below sigma, so the eigenpairs gathered between two shifts are counted
 * exactly: none is lost or found twice, even at clustered or repeated eigenvalues, whose windows
 * are cut in gaps between them. Vectors from different windows are orthogonalised against each
 * other at the end. Any check that fails falls back on ShiftInvertSpectrumSolver.
 */
class SlicedSpectrumSolver : public SpectrumSolver
{
public:
  /// `threads` windows are solved at once (patches already run in parallel in the filters).
  explicit SlicedSpectrumSolver(Index windowSize = 40, int threads = 1)
    : WindowSize(windowSize)
    , Threads(threads)
  {
  }
  const char* name() const override { return "sliced shift-invert Lanczos"; }

  /// How often this solver gave up on slicing and used the plain shift-invert solver.
  Index fallbacks() const { return this->Fallbacks.load(); }

protected:
  Spectrum compute(const SparseMatrix& kirchhoff, Index count) const override;
  const SpectrumSolver* fallback() const override;

private:
  /// The plain shift-invert solver's answer, counted as a fallback.
  Spectrum plain(const SparseMatrix& kirchhoff, Index count) const;

  Index WindowSize;
  int Threads;
  mutable std::atomic<Index> Fallbacks{ 0 };
};

/// Dense for small patches or nearly full spectra, spectrum slicing otherwise.
class AutomaticSpectrumSolver : public SpectrumSolver
{
public:
  const char* name() const override { return "automatic"; }

  /// Dense when n <= 400 or the Krylov space of 2 count + 20 vectors would reach n, spectrum
  /// slicing otherwise.
  const SpectrumSolver& solverFor(Index n, Index count) const override;

protected:
  Spectrum compute(const SparseMatrix& kirchhoff, Index count) const override;
};

/**
 * Makes a spectrum canonical. Eigenvalues closer than `clusterTolerance` form a cluster; the
 * cluster's basis is replaced by the projections onto its span of fixed pseudo-random probe
 * vectors (one per member, a function of row index and member only), orthonormalised in order.
 * For a simple eigenvalue this just fixes the sign. Expects ascending eigenvalues.
 */
void canonicalizeSpectrum(Spectrum& spectrum, double clusterTolerance);

/// The solver the filters use.
const SpectrumSolver& defaultSpectrumSolver();

} // namespace swm

#endif
