// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_Alignment_h
#define swm_Alignment_h

#include "swm/Parallel.h"
#include "swm/mesh/Geometry.h"
#include "swm/mesh/SurfaceQuery.h"

#include <vector>

namespace swm
{

/// What alignSurfaces() is asked for: the parameters of vtkMeshAlignPowell.
struct AlignmentOptions
{
  /// Where the fine search starts.
  enum class Coarse
  {
    /// From moments of inertia of the surfaces and of partial reference shapes.
    Moments,
    /// From `initialTransform`.
    Initial,
    /// From the identity.
    None
  };
  /// The coarse step.
  Coarse coarse = Coarse::Moments;
  /// Suspect-to-reference start for Coarse::Initial.
  Matrix4 initialTransform = identityMatrix();
  /// Fit a uniform scale as well as a rotation and translation.
  bool allowScaling = true;
  /// Objective evaluations of the fine step.
  int maximumIterations = 600;
  /// Stop when the parameters change by less than this: rotations in radians, translations in
  /// bounding-box diagonals, the scale as its logarithm.
  double tolerance = 1e-6;
  /// Reference triangles sampled for the error.
  Index numberOfSamples = 1500;
  /// Share of the largest distances left out of the error.
  double trimFraction = 0.1;
  /// Longest ray, as a fraction of the reference's bounding-box diagonal.
  double searchRadius = 0.05;
  /// Align each reference patch on its own after the global fit.
  bool alignPerPatch = false;
  /// The fine step's error and minimiser.
  enum class Objective
  {
    /// The trimmed mean of squared along-ray distances from Sobol points, by BOBYQA.
    TrimmedSquares,
    /// The paper's eq. 9, by PRAXIS (without Departure::TrimmedSquares): see alignSurfaces().
    Equation9
  };
  /// The fine step's objective.
  Objective objective = Objective::TrimmedSquares;
};

/// What alignSurfaces() found.
struct AlignmentResult
{
  /// Suspect-to-reference transform.
  Matrix4 matrix = identityMatrix();
  /// RMS of the kept distances over the reference's bounding-box diagonal; for
  /// Objective::Equation9, the eq. 9 sum over the number of rays and the diagonal.
  double error = 0.0;
  /// Share of the sample rays that hit the suspect.
  double hitFraction = 0.0;
  /// Share of the suspect's sample points within AlignmentTrustRadius of the reference.
  double suspectInlierFraction = 0.0;
  /// The suspect's surface area over the reference's, at the fitted scale: the share of the
  /// reference that the suspect can cover.
  double overlap = 0.0;
  ///@{
  /// The fit measured as the paper measures it, whatever the objective: eq. 9's unsquared
  /// distance from each reference triangle's barycentre, along its normal, to the plane of the
  /// suspect triangle hit, averaged over the rays that hit and divided by the reference's
  /// diagonal (the paper gives no cost to a miss), and the share of the rays that hit. Every
  /// triangle casts a ray, or an evenly strided Equation9Rays of them on larger meshes.
  double equation9Error = 0.0;
  double equation9HitFraction = 0.0;
  ///@}
  ///@{
  /// With alignPerPatch: each patch's suspect-to-reference transform and error (as `error`).
  std::vector<Matrix4> patchMatrices;
  std::vector<double> patchErrors;
  ///@}
  ///@{
  /// Coarse candidates scored, and objective evaluations of the fine steps (per-patch fits
  /// included).
  Index candidates = 0;
  Index evaluations = 0;
  ///@}
};

/**
 * Aligns a suspect surface to the reference: Ohbuchi et al. (2002), section 2.3, step 1.
 *
 * Coarse step. Points are spread over each surface in proportion to area by a Sobol sequence,
 * and their moments (centroid and covariance, the paper's eq. 8) give principal axes, a scale
 * (the square root of the ratio of the covariances' traces) and a translation. The sign and
 * order of the axes are ambiguous, so all 24 proper rotations between the two frames are
 * candidates. Beyond the paper, moments of partial reference shapes are tried as well (the
 * reference cut by planes of 26 directions keeping 30% to 90% of its area), so that a cropped
 * suspect finds the part of the reference it matches. Each candidate is scored by the trimmed
 * distance from suspect samples to the reference surface; the best few go on to the fine step,
 * and the one with the lowest fine error wins.
 *
 * Fine step, after the paper's eq. 9: from Sobol points spread over the reference by area (the
 * paper uses the barycentres of its triangles), the distance along the point's triangle normal,
 * both ways up to the search radius, to the suspect surface. The error is the mean of the
 * squared distances (the paper sums them unsquared) with the largest `trimFraction` left
 * out (a miss counts as the search radius), so that cropped-away parts and outliers do not pull
 * the fit; the rays kept are counted among those that hit at the start, and at most the
 * suspect's share of the reference's area. Beyond the paper, the squared distances from Sobol
 * points of the suspect to the nearest point of the reference (trimmed alike) join the mean: a
 * cropped suspect lies wholly on the reference, so that side sees no gap, and a fit that slides
 * or grows the suspect over the cropped-away part pays for it. It is minimised over rotation,
 * translation and, optionally, uniform scale with NLopt's BOBYQA, M. J. D. Powell's
 * derivative-free trust-region method. The best 4 coarse candidates are fitted; when that fit
 * is not trusted (alignmentTrusted()), the next 8 are, and the fit that puts more of the suspect
 * on the reference wins.
 *
 * With alignPerPatch, each patch of `referencePatchIds` is then fitted on its own from the global
 * result, using only its triangles; a patch that the suspect mostly misses keeps the global
 * transform.
 *
 * Objective::Equation9 is the paper's fine step as written: one ray from the barycentre of each
 * reference triangle (of the patch, per patch) along its normal, and the error is the sum, over
 * the rays, of the unsquared distance from the barycentre to the plane of the suspect triangle
 * the ray hits (to the foot of the perpendicular on it), with nothing trimmed. The paper does not
 * say what a miss costs; here it costs the search radius, since a free miss would let the fit
 * move the suspect away. It is minimised by NLopt's PRAXIS, Brent's version of Powell's
 * direction-set method, which the paper names, rather than BOBYQA, Powell's later trust-region
 * method: both are Powell's and derivative-free, but only PRAXIS is "Powell's method" as the
 * paper uses it.
 */
AlignmentResult alignSurfaces(const SurfaceMesh& suspect, const SurfaceQuery& suspectSurface,
  const SurfaceMesh& reference, const SurfaceQuery& referenceSurface,
  const std::vector<Index>& referencePatchIds, Index numberOfPatches,
  const AlignmentOptions& options, const Execution& execution = {});

/// Distance, in reference diagonals, within which a suspect point counts as lying on the
/// reference: 2.5 times the largest vertex MRMS at which the benchmark still reads a watermark
/// (0.0041 of the diagonal, windowed-sinc smoothing at pass band 0.02, Documentation/trials.csv),
/// and a fifth of the default search radius.
inline constexpr double AlignmentTrustRadius = 0.01;
/// Smallest share of the suspect's points on the reference for a trusted fit. A suspect is the
/// reference attacked, so after a right fit nearly all of it lies on the reference, whatever was
/// cropped; a fit that put a part on the wrong part of the reference leaves much of it off.
inline constexpr double TrustedInlierFraction = 0.9;

/// The most rays of AlignmentResult::equation9Error: enough for its third digit, and a bounded
/// cost on scans.
inline constexpr Index Equation9Rays = 50000;

/// Whether `result` can be trusted: at least TrustedInlierFraction of the suspect within
/// AlignmentTrustRadius of the reference.
bool alignmentTrusted(const AlignmentResult& result);

/// The fine step's error of a transform (as AlignmentResult::error), for tests and diagnostics.
double alignmentError(const SurfaceMesh& reference, const SurfaceQuery& suspectSurface,
  const Matrix4& suspectToReference, const AlignmentOptions& options);

} // namespace swm

#endif
