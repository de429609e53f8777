// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/alignment/Alignment.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace swm
{

namespace
{

Eigen::Vector3d vec(const Point3& p)
{
  return { p[0], p[1], p[2] };
}

Point3 point(const Eigen::Vector3d& v)
{
  return { v[0], v[1], v[2] };
}

/// A ray of the eq. 9 error: a Sobol point of the reference and its triangle's normal.
struct Ray
{
  Point3 origin;
  Point3 normal;
};

/// The distance from each of the first `count` samples, moved by `suspectToReference`, to the
/// nearest point of the reference.
std::vector<double> distancesToReference(const Matrix4& suspectToReference,
  const std::vector<SurfaceSample>& samples, Index count, const SurfaceQuery& reference,
  const Execution& threads)
{
  std::vector<double> distances(std::min<Index>(count, static_cast<Index>(samples.size())));
  parallelFor(static_cast<Index>(distances.size()), threads,
    [&](Index i)
    {
      distances[i] =
        reference.closestDistance(transformPoint(suspectToReference, samples[i].position));
    });
  return distances;
}

/// The fine step's error of a suspect-to-reference transform: the trimmed mean of squared
/// along-ray distances, or the paper's eq. 9 (unsquared point-to-plane, untrimmed) per ray.
class FineError
{
public:
  FineError(const std::vector<Ray>& rays, const SurfaceQuery& suspect, double radius,
    double trimFraction, int threads, bool equation9 = false)
    : Rays(rays)
    , Suspect(suspect)
    , Radius(radius)
    , TrimFraction(equation9 ? 0.0 : trimFraction)
    , Equation9(equation9)
    , Kept(std::max<size_t>(1,
        static_cast<size_t>(
          std::llround((1.0 - this->TrimFraction) * static_cast<double>(rays.size())))))
    , Costs(rays.size())
  {
    this->Threads.threads = threads;
  }

  /**
   * Adds the other direction: the squared distance from each of `points` (the suspect's, moved
   * by the transform) to the nearest point of the reference, the largest `trimFraction` left out
   * and none counted beyond the radius. A cropped suspect lies wholly on the reference, so this
   * side sees no gap: a transform that slides or grows the suspect over the missing part, to
   * catch more reference rays, moves its points off the reference and pays for it. The rays keep
   * the fit from shrinking the suspect onto a small part of the reference.
   */
  void addSuspectSide(
    const std::vector<SurfaceSample>& points, Index count, const SurfaceQuery& reference)
  {
    this->SuspectPoints = &points;
    this->SuspectCount = std::min<Index>(count, static_cast<Index>(points.size()));
    this->Reference = &reference;
    this->SuspectKept = std::max<size_t>(
      1, static_cast<size_t>((1.0 - this->TrimFraction) * static_cast<double>(this->SuspectCount)));
  }

  /**
   * Keeps the smallest (1 - trim) of the rays that hit at `start`, rather than of all rays:
   * the overlap of a cropped suspect is estimated once, as in trimmed ICP. Misses then only
   * count when a transform loses hits, and a transform gains nothing by catching rays of parts
   * the suspect lacks (a fit that counts every miss grows the suspect to catch more).
   *
   * With `areaRatio` (the suspect's area over the reference's, both unscaled), the overlap is
   * also at most that ratio times the start's squared scale: where a crop removed a part that
   * faces another (an arm beside a body), rays from the removed part hit the other, and only
   * the area says that they should not count.
   */
  void keepHitsOf(const Matrix4& start, double areaRatio = 1.0)
  {
    if (this->Equation9)
    {
      return; // eq. 9 sums over every ray
    }
    double hits = 0.0;
    (*this)(start, &hits);
    const double scale = similarityScale(start);
    const double overlap = std::min(hits, areaRatio * scale * scale);
    this->Kept = std::max<size_t>(std::min<size_t>(10, this->Rays.size()),
      static_cast<size_t>(
        (1.0 - this->TrimFraction) * overlap * static_cast<double>(this->Rays.size())));
  }

  /// Mean of the kept squared distances, of both sides with addSuspectSide(); also the share of
  /// rays that hit.
  double operator()(const Matrix4& suspectToReference, double* hitFraction = nullptr)
  {
    const Index hits = this->castRays(suspectToReference);
    double sum = keptSum(this->Costs, this->Kept);
    size_t kept = this->Kept;
    if (this->Reference)
    {
      std::vector<double> costs = distancesToReference(suspectToReference, *this->SuspectPoints,
        this->SuspectCount, *this->Reference, this->Threads);
      for (double& d : costs)
      {
        const double capped = std::min(this->Radius, d);
        d = capped * capped;
      }
      sum += keptSum(costs, this->SuspectKept);
      kept += this->SuspectKept;
    }
    if (hitFraction)
    {
      *hitFraction = static_cast<double>(hits) / static_cast<double>(this->Rays.size());
    }
    ++this->Evaluations;
    return sum / static_cast<double>(kept);
  }

  Index evaluations() const { return this->Evaluations; }

private:
  /// Sum of the `kept` smallest of `costs`.
  static double keptSum(const std::vector<double>& costs, size_t kept)
  {
    std::vector<double> sorted = costs;
    kept = std::min(kept, sorted.size());
    std::nth_element(sorted.begin(), sorted.begin() + kept, sorted.end());
    return std::accumulate(sorted.begin(), sorted.begin() + kept, 0.0);
  }

  /// Each ray's cost into Costs; returns the number of rays that hit.
  Index castRays(const Matrix4& suspectToReference)
  {
    const Matrix4 toSuspect = inverse(suspectToReference);
    const double scale = similarityScale(suspectToReference);
    const double length = this->Radius / scale;
    const Index chunks = std::min<Index>(64, static_cast<Index>(this->Rays.size()));
    const Index chunkSize = (static_cast<Index>(this->Rays.size()) + chunks - 1) / chunks;
    std::vector<Index> hitsPerChunk(chunks, 0);
    parallelFor(chunks, this->Threads,
      [&](Index chunk)
      {
        const Index end =
          std::min<Index>(static_cast<Index>(this->Rays.size()), (chunk + 1) * chunkSize);
        for (Index i = chunk * chunkSize; i < end; ++i)
        {
          const Point3 origin = transformPoint(toSuspect, this->Rays[i].origin);
          Eigen::Vector3d direction = vec(transformVector(toSuspect, this->Rays[i].normal));
          const double norm = direction.norm();
          double best = this->Radius;
          double nearest = this->Radius;
          bool hit = false;
          if (norm > 0.0)
          {
            direction *= length / norm;
            for (const double side : { 1.0, -1.0 })
            {
              double t = 0.0;
              Point3 normal{ 0.0, 0.0, 0.0 };
              const Point3 end = point(vec(origin) + side * direction);
              if (this->Suspect.intersectSegment(origin, end, t, normal) &&
                t * this->Radius < nearest)
              {
                // Along the ray, or (eq. 9) to the hit triangle's plane: the along-ray
                // distance times the cosine between the ray and that plane's normal.
                nearest = t * this->Radius;
                const double cosine = std::abs(vec(normal).dot(direction)) / length;
                best = nearest * (this->Equation9 ? cosine : 1.0);
                hit = true;
              }
            }
          }
          this->Costs[i] = this->Equation9 ? best : best * best;
          hitsPerChunk[chunk] += hit ? 1 : 0;
        }
      });
    return std::accumulate(hitsPerChunk.begin(), hitsPerChunk.end(), Index(0));
  }

  const std::vector<Ray>& Rays;
  const SurfaceQuery& Suspect;
  const double Radius;
  const double TrimFraction;
  const bool Equation9;
  size_t Kept;
  std::vector<double> Costs;
  const std::vector<SurfaceSample>* SuspectPoints = nullptr;
  Index SuspectCount = 0;
  const SurfaceQuery* Reference = nullptr;
  size_t SuspectKept = 0;
  Execution Threads;
  Index Evaluations = 0;
};

/// A similarity about `center`, from scaled parameters: rotation vector (radians), translation
/// (in diagonals) and log-scale, composed after `start`.
Matrix4 compose(const std::vector<double>& x, bool scaling, const Eigen::Vector3d& center,
  double diagonal, const Matrix4& start)
{
  const Eigen::Vector3d omega(x[0], x[1], x[2]);
  const double angle = omega.norm();
  const Eigen::Matrix3d rotation = angle > 0.0
    ? Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix()
    : Eigen::Matrix3d::Identity();
  const double scale = scaling ? std::exp(x[6]) : 1.0;
  const Eigen::Matrix3d linear = scale * rotation;
  const Eigen::Vector3d translation =
    center + diagonal * Eigen::Vector3d(x[3], x[4], x[5]) - linear * center;
  Matrix4 delta = identityMatrix();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      delta[4 * r + c] = linear(r, c);
    }
    delta[4 * r + 3] = translation[r];
  }
  return multiply(delta, start);
}

struct FineResult
{
  Matrix4 matrix;
  double value;
};

/// BOBYQA or PRAXIS on the fine error from `start`, within `bound` (scaled units) of it.
FineResult fineStep(FineError& error, const Matrix4& start, bool scaling,
  const Eigen::Vector3d& center, double diagonal, int evaluations, double tolerance,
  double rotationBound, double translationBound, nlopt::algorithm algorithm)
{
  const unsigned dimension = scaling ? 7 : 6;
  struct Context
  {
    FineError* error;
    const Matrix4* start;
    bool scaling;
    Eigen::Vector3d center;
    double diagonal;
    double best;
    std::vector<double> bestX;
  } context{ &error, &start, scaling, center, diagonal, error(start), std::vector<double>(7, 0.0) };
  const auto objective = [](const std::vector<double>& x, std::vector<double>&, void* data)
  {
    auto* c = static_cast<Context*>(data);
    std::vector<double> full(7, 0.0);
    std::copy(x.begin(), x.end(), full.begin());
    const double value = (*c->error)(compose(full, c->scaling, c->center, c->diagonal, *c->start));
    if (value < c->best)
    {
      c->best = value;
      c->bestX = full;
    }
    return value;
  };
  nlopt::opt optimizer(algorithm, dimension);
  std::vector<double> upper = { rotationBound, rotationBound, rotationBound, translationBound,
    translationBound, translationBound, 0.5 };
  upper.resize(dimension);
  std::vector<double> lower(dimension);
  std::transform(upper.begin(), upper.end(), lower.begin(), [](double b) { return -b; });
  std::vector<double> step = { 0.05, 0.05, 0.05, 0.01, 0.01, 0.01, 0.02 };
  step.resize(dimension);
  optimizer.set_lower_bounds(lower);
  optimizer.set_upper_bounds(upper);
  optimizer.set_initial_step(step);
  optimizer.set_xtol_abs(tolerance);
  optimizer.set_maxeval(std::max(2 * static_cast<int>(dimension) + 2, evaluations));
  optimizer.set_min_objective(objective, &context);
  std::vector<double> x(dimension, 0.0);
  double value = 0.0;
  // PRAXIS draws random steps from NLopt's generator, which is seeded from the clock unless set:
  // a fixed seed makes every alignment repeat exactly.
  if (algorithm == nlopt::LN_PRAXIS)
  {
    nlopt::srand(20020001);
  }
  try
  {
    optimizer.optimize(x, value);
  }
  catch (const std::exception&)
  {
    // Round-off or similar: the best point seen is kept below.
  }
  return { compose(context.bestX, scaling, center, diagonal, start), context.best };
}

/// Reference rays over the triangles `selected` (all when empty), spread by area.
std::vector<Ray> sampleRays(const SurfaceMesh& mesh, const TriangleSoup& soup, Index count,
  const std::vector<char>* selected = nullptr)
{
  TriangleSoup subset;
  for (size_t t = 0; t < soup.triangles.size(); ++t)
  {
    if (!selected || (*selected)[t])
    {
      subset.triangles.push_back(soup.triangles[t]);
      subset.polygon.push_back(soup.polygon[t]);
    }
  }
  std::vector<Ray> rays;
  for (const SurfaceSample& s : sampleSurface(mesh.points, subset, count))
  {
    if (s.normal[0] != 0.0 || s.normal[1] != 0.0 || s.normal[2] != 0.0)
    {
      rays.push_back({ s.position, s.normal });
    }
  }
  return rays;
}

/**
 * The rays of eq. 9: from the barycentre of each triangle of `selected` (all when empty) along
 * its normal. With `atMost` > 0, only every k-th triangle, so that there are at most `atMost`.
 */
std::vector<Ray> barycentreRays(const SurfaceMesh& mesh, const TriangleSoup& soup, Index atMost,
  const std::vector<char>* selected = nullptr)
{
  std::vector<size_t> chosen;
  for (size_t t = 0; t < soup.triangles.size(); ++t)
  {
    if (!selected || (*selected)[t])
    {
      chosen.push_back(t);
    }
  }
  const size_t stride = atMost > 0
    ? std::max<size_t>(1, (chosen.size() + atMost - 1) / static_cast<size_t>(atMost))
    : 1;
  std::vector<Ray> rays;
  for (size_t i = 0; i < chosen.size(); i += stride)
  {
    const std::array<Index, 3>& tri = soup.triangles[chosen[i]];
    const Point3 normal = triangleNormal(mesh.points, tri);
    if (normal[0] != 0.0 || normal[1] != 0.0 || normal[2] != 0.0)
    {
      const Eigen::Vector3d centre =
        (vec(mesh.points[tri[0]]) + vec(mesh.points[tri[1]]) + vec(mesh.points[tri[2]])) / 3.0;
      rays.push_back({ point(centre), normal });
    }
  }
  return rays;
}

/// The fine step's rays over `selected` triangles: Sobol points, or the barycentres of eq. 9
/// (all of them for a patch; for the global fit, at most `count`, which the paper lacks).
std::vector<Ray> referenceRays(const SurfaceMesh& mesh, const TriangleSoup& soup, Index count,
  const AlignmentOptions& options, const std::vector<char>* selected = nullptr)
{
  const bool equation9 = options.objective == AlignmentOptions::Objective::Equation9;
  return equation9 ? barycentreRays(mesh, soup, selected ? 0 : count, selected)
                   : sampleRays(mesh, soup, count, selected);
}

/// The minimiser of the fine step: PRAXIS for eq. 9, as the paper has it, else BOBYQA.
nlopt::algorithm fineAlgorithm(const AlignmentOptions& options)
{
  return options.objective == AlignmentOptions::Objective::Equation9 ? nlopt::LN_PRAXIS
                                                                     : nlopt::LN_BOBYQA;
}

/// AlignmentResult::error of a fine error's value.
double reportedError(double value, double diagonal, const AlignmentOptions& options)
{
  return (options.objective == AlignmentOptions::Objective::Equation9 ? value : std::sqrt(value)) /
    diagonal;
}

/// Directions spread over the sphere (a Fibonacci lattice).
std::vector<Eigen::Vector3d> sphereDirections(int count)
{
  std::vector<Eigen::Vector3d> directions;
  const double golden = std::acos(-1.0) * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i)
  {
    const double z = 1.0 - 2.0 * (i + 0.5) / count;
    const double r = std::sqrt(1.0 - z * z);
    directions.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return directions;
}

Matrix4 similarity(const Eigen::Matrix3d& linear, const Eigen::Vector3d& translation)
{
  Matrix4 m = identityMatrix();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m[4 * r + c] = linear(r, c);
    }
    m[4 * r + 3] = translation[r];
  }
  return m;
}

/// The 24 proper rotations taking the suspect's principal frame to the reference's, with the
/// scale and translation that match the moments.
void momentCandidates(
  const Moments& reference, const Moments& suspect, bool scaling, std::vector<Matrix4>& candidates)
{
  if (reference.count < 4 || suspect.count < 4)
  {
    return;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> r(reference.covariance);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> s(suspect.covariance);
  const double suspectTrace = suspect.covariance.trace();
  const double scale =
    scaling && suspectTrace > 0.0 ? std::sqrt(reference.covariance.trace() / suspectTrace) : 1.0;
  int permutation[3] = { 0, 1, 2 };
  do
  {
    for (int signs = 0; signs < 8; ++signs)
    {
      Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
      for (int i = 0; i < 3; ++i)
      {
        p(i, permutation[i]) = (signs >> i) & 1 ? -1.0 : 1.0;
      }
      const Eigen::Matrix3d rotation = r.eigenvectors() * p * s.eigenvectors().transpose();
      if (rotation.determinant() < 0.0)
      {
        continue;
      }
      candidates.push_back(
        similarity(scale * rotation, reference.centroid - scale * rotation * suspect.centroid));
    }
  } while (std::next_permutation(permutation, permutation + 3));
}

/// Trimmed mean squared distance from transformed suspect points to the reference.
double candidateScore(const Matrix4& m, const std::vector<SurfaceSample>& suspect, Index count,
  const SurfaceQuery& reference, const Execution& threads)
{
  std::vector<double> costs = distancesToReference(m, suspect, count, reference, threads);
  const Index n = static_cast<Index>(costs.size());
  for (double& d : costs)
  {
    d *= d;
  }
  std::sort(costs.begin(), costs.end());
  const Index kept = std::max<Index>(1, (3 * n) / 4);
  return std::accumulate(costs.begin(), costs.begin() + kept, 0.0) / static_cast<double>(kept);
}

double rotationAngle(const Matrix4& a, const Matrix4& b)
{
  Eigen::Matrix3d ra, rb;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      ra(r, c) = a[4 * r + c];
      rb(r, c) = b[4 * r + c];
    }
  }
  ra /= similarityScale(a);
  rb /= similarityScale(b);
  const double cosine = std::clamp(((ra * rb.transpose()).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(cosine);
}

/// Reports progress to the caller's function; throws Aborted when it asks to stop.
class Progress
{
public:
  explicit Progress(const Execution& execution)
    : Callbacks(execution)
  {
  }
  void operator()(double fraction) const
  {
    if (this->Callbacks.progress && !this->Callbacks.progress(fraction))
    {
      throw Aborted();
    }
  }

private:
  const Execution& Callbacks;
};

/// The surfaces' samples and frames that every step of the alignment uses.
struct AlignmentInputs
{
  double diagonal = 0.0; ///< of the reference's bounding box
  TriangleSoup referenceSoup;
  std::vector<SurfaceSample> referenceSamples;
  std::vector<SurfaceSample> suspectSamples;
  Moments referenceMoments;
  Eigen::Vector3d center; ///< the reference's centroid: rotations turn about it
  double areaRatio = 1.0; ///< the suspect's surface area over the reference's
  int threads = 1;
};

/// Checks the options and both surfaces, and samples them; throws swm::Error for what cannot
/// be aligned.
AlignmentInputs prepareInputs(const SurfaceMesh& suspect, const SurfaceMesh& reference,
  const AlignmentOptions& options, const Execution& execution)
{
  if (!(options.trimFraction >= 0.0 && options.trimFraction < 1.0))
  {
    throw Error("the trim fraction must be in [0, 1)");
  }
  if (options.numberOfSamples < 10)
  {
    throw Error("the alignment needs at least 10 samples");
  }
  if (!(options.searchRadius > 0.0))
  {
    throw Error("the search radius must be positive");
  }
  AlignmentInputs inputs;
  inputs.diagonal = boundingBoxDiagonal(reference.points);
  if (!(inputs.diagonal > 0.0) || !(boundingBoxDiagonal(suspect.points) > 0.0))
  {
    throw Error("a mesh without extent cannot be aligned");
  }
  inputs.referenceSoup = triangulate(reference.polygons);
  const TriangleSoup suspectSoup = triangulate(suspect.polygons);
  inputs.referenceSamples = sampleSurface(reference.points, inputs.referenceSoup, 4096);
  inputs.suspectSamples = sampleSurface(suspect.points, suspectSoup, 4096);
  if (inputs.referenceSamples.size() < 16 || inputs.suspectSamples.size() < 16)
  {
    throw Error("a mesh without surface area cannot be aligned");
  }
  inputs.referenceMoments = moments(inputs.referenceSamples);
  inputs.areaRatio =
    surfaceArea(suspect.points, suspectSoup) / surfaceArea(reference.points, inputs.referenceSoup);
  inputs.center = inputs.referenceMoments.centroid;
  inputs.threads = resolvedThreadCount(execution);
  return inputs;
}

/// Moment candidates of the whole reference and of the reference cut by planes of 26
/// directions keeping 30% to 90% of its samples, each against the suspect's moments.
std::vector<Matrix4> momentCandidatesOfCuts(const AlignmentInputs& inputs, bool scaling)
{
  const std::vector<SurfaceSample>& samples = inputs.referenceSamples;
  const Moments suspectMoments = moments(inputs.suspectSamples);
  std::vector<Matrix4> candidates;
  momentCandidates(inputs.referenceMoments, suspectMoments, scaling, candidates);
  std::vector<double> projection(samples.size());
  std::vector<char> keep(samples.size());
  for (const Eigen::Vector3d& direction : sphereDirections(26))
  {
    for (size_t i = 0; i < samples.size(); ++i)
    {
      projection[i] = vec(samples[i].position).dot(direction);
    }
    std::vector<double> sorted = projection;
    std::sort(sorted.begin(), sorted.end());
    for (const double kept : { 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9 })
    {
      const double cut = sorted[static_cast<size_t>(kept * (sorted.size() - 1))];
      for (size_t i = 0; i < projection.size(); ++i)
      {
        keep[i] = projection[i] <= cut;
      }
      momentCandidates(moments(samples, &keep), suspectMoments, scaling, candidates);
    }
  }
  return candidates;
}

/**
 * The coarse step's starts for the fine step: up to 12 distinct candidates, best first. Every
 * candidate is scored cheaply (48 suspect points), the best 40 again with 512, and a candidate
 * is kept when it differs from those kept in rotation, centre or scale.
 */
std::vector<Matrix4> momentStarts(const AlignmentInputs& inputs, const SurfaceQuery& reference,
  const AlignmentOptions& options, AlignmentResult& result, const Progress& report)
{
  const std::vector<Matrix4> candidates = momentCandidatesOfCuts(inputs, options.allowScaling);
  result.candidates = static_cast<Index>(candidates.size());
  Execution quiet;
  quiet.threads = inputs.threads;
  std::vector<std::pair<double, Index>> scored;
  for (Index c = 0; c < static_cast<Index>(candidates.size()); ++c)
  {
    scored.emplace_back(
      candidateScore(candidates[c], inputs.suspectSamples, 48, reference, quiet), c);
    if (c % 256 == 0)
    {
      report(0.3 * static_cast<double>(c) / static_cast<double>(candidates.size()));
    }
  }
  std::sort(scored.begin(), scored.end());
  scored.resize(std::min<size_t>(scored.size(), 40));
  for (auto& [score, c] : scored)
  {
    score = candidateScore(candidates[c], inputs.suspectSamples, 512, reference, quiet);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<Matrix4> starts;
  const Point3 center = point(inputs.center);
  for (const auto& [score, c] : scored)
  {
    bool distinct = true;
    for (const Matrix4& kept : starts)
    {
      const Point3 a = transformPoint(kept, center);
      const Point3 b = transformPoint(candidates[c], center);
      distinct = distinct &&
        (rotationAngle(kept, candidates[c]) > 0.3 ||
          (vec(a) - vec(b)).norm() > 0.05 * inputs.diagonal ||
          std::abs(std::log(similarityScale(kept) / similarityScale(candidates[c]))) > 0.1);
    }
    if (distinct)
    {
      starts.push_back(candidates[c]);
    }
    if (starts.size() == 12)
    {
      break;
    }
  }
  return starts;
}

/**
 * The fine step from the starts: a wide search radius first, so that a rough start still hits;
 * then the user's radius twice. Each fit keeps the hits of its start (FineError::keepHitsOf)
 * and, for the default objective, scores both sides (FineError::addSuspectSide), so that no
 * start wins by seeing parts that a crop removed. Sets the result's matrix, error, hit fraction
 * and evaluations.
 */
void fineFit(const std::vector<Ray>& rays, const SurfaceQuery& suspect,
  const SurfaceQuery& reference, const AlignmentInputs& inputs, const std::vector<Matrix4>& starts,
  const AlignmentOptions& options, AlignmentResult& result, const Progress& report)
{
  const double radius = options.searchRadius * inputs.diagonal;
  const bool equation9 = options.objective == AlignmentOptions::Objective::Equation9;
  const nlopt::algorithm algorithm = fineAlgorithm(options);
  FineError wide(rays, suspect, std::max(radius, 0.15 * inputs.diagonal), options.trimFraction,
    inputs.threads, equation9);
  FineError fine(rays, suspect, radius, options.trimFraction, inputs.threads, equation9);
  if (!equation9)
  {
    wide.addSuspectSide(inputs.suspectSamples, options.numberOfSamples, reference);
    fine.addSuspectSide(inputs.suspectSamples, options.numberOfSamples, reference);
  }
  FineResult best{ identityMatrix(), std::numeric_limits<double>::infinity() };
  for (size_t s = 0; s < starts.size(); ++s)
  {
    wide.keepHitsOf(starts[s], inputs.areaRatio);
    const FineResult trial = fineStep(wide, starts[s], options.allowScaling, inputs.center,
      inputs.diagonal, std::max(40, options.maximumIterations / 6), 1e-4, 0.8, 0.3, algorithm);
    if (trial.value < best.value)
    {
      best = trial;
    }
    report(0.35 + 0.25 * static_cast<double>(s + 1) / static_cast<double>(starts.size()));
  }
  fine.keepHitsOf(best.matrix, inputs.areaRatio);
  best = fineStep(fine, best.matrix, options.allowScaling, inputs.center, inputs.diagonal,
    options.maximumIterations, options.tolerance, 0.3, 0.1, algorithm);
  fine.keepHitsOf(best.matrix, inputs.areaRatio);
  best = fineStep(fine, best.matrix, options.allowScaling, inputs.center, inputs.diagonal,
    options.maximumIterations / 2, options.tolerance, 0.05, 0.02, algorithm);
  result.matrix = best.matrix;
  result.error = reportedError(fine(best.matrix, &result.hitFraction), inputs.diagonal, options);
  result.evaluations = wide.evaluations() + fine.evaluations();
}

/**
 * Each patch fitted on its own from the global result, with only its triangles' rays and
 * rotations about its own centre; a patch with too few rays, or that the suspect mostly
 * misses, keeps the global transform and error.
 */
void fitPatches(const SurfaceMesh& reference, const SurfaceQuery& suspect,
  const AlignmentInputs& inputs, const std::vector<Index>& patchIds, Index numberOfPatches,
  const AlignmentOptions& options, AlignmentResult& result, const Progress& report)
{
  const double radius = options.searchRadius * inputs.diagonal;
  const TriangleSoup& soup = inputs.referenceSoup;
  result.patchMatrices.assign(numberOfPatches, result.matrix);
  result.patchErrors.assign(numberOfPatches, result.error);
  for (Index p = 0; p < numberOfPatches; ++p)
  {
    std::vector<char> inPatch(soup.triangles.size(), 0);
    for (size_t t = 0; t < soup.triangles.size(); ++t)
    {
      const auto& tri = soup.triangles[t];
      inPatch[t] = patchIds[tri[0]] == p && patchIds[tri[1]] == p && patchIds[tri[2]] == p;
    }
    const std::vector<Ray> patchRays = referenceRays(
      reference, soup, std::max<Index>(300, options.numberOfSamples / 2), options, &inPatch);
    if (patchRays.size() < 30)
    {
      continue;
    }
    FineError patchError(patchRays, suspect, radius, options.trimFraction, inputs.threads,
      options.objective == AlignmentOptions::Objective::Equation9);
    double hits = 0.0;
    patchError(result.matrix, &hits);
    if (hits < 0.3)
    {
      continue; // mostly cropped away: keep the global fit
    }
    patchError.keepHitsOf(result.matrix);
    Eigen::Vector3d patchCenter = Eigen::Vector3d::Zero();
    for (const Ray& r : patchRays)
    {
      patchCenter += vec(r.origin) / static_cast<double>(patchRays.size());
    }
    const FineResult local =
      fineStep(patchError, result.matrix, options.allowScaling, patchCenter, inputs.diagonal,
        options.maximumIterations / 2, options.tolerance, 0.1, 0.02, fineAlgorithm(options));
    result.patchMatrices[p] = local.matrix;
    result.patchErrors[p] = reportedError(local.value, inputs.diagonal, options);
    result.evaluations += patchError.evaluations();
    report(0.8 + 0.2 * static_cast<double>(p + 1) / static_cast<double>(numberOfPatches));
  }
}

/// The share of the suspect's samples within AlignmentTrustRadius of the reference.
double inlierFraction(
  const Matrix4& suspectToReference, const AlignmentInputs& inputs, const SurfaceQuery& reference)
{
  const double reach = AlignmentTrustRadius * inputs.diagonal;
  Execution threads;
  threads.threads = inputs.threads;
  const std::vector<double> distances = distancesToReference(suspectToReference,
    inputs.suspectSamples, static_cast<Index>(inputs.suspectSamples.size()), reference, threads);
  return static_cast<double>(std::count_if(
           distances.begin(), distances.end(), [&](double d) { return d <= reach; })) /
    static_cast<double>(distances.size());
}

/**
 * AlignmentResult::equation9Error and equation9HitFraction of `matrix`. A miss costs eq. 9's
 * FineError exactly the radius, so the mean over the hits follows from its mean over all rays.
 */
void measureEquation9(const SurfaceMesh& reference, const AlignmentInputs& inputs,
  const SurfaceQuery& suspectSurface, const AlignmentOptions& options, AlignmentResult& result)
{
  const std::vector<Ray> rays = barycentreRays(reference, inputs.referenceSoup, Equation9Rays);
  const double radius = options.searchRadius * inputs.diagonal;
  FineError error(rays, suspectSurface, radius, 0.0, inputs.threads, true);
  double hitFraction = 0.0;
  const double mean = error(result.matrix, &hitFraction);
  result.equation9HitFraction = hitFraction;
  result.equation9Error = hitFraction > 0.0
    ? std::max(0.0, mean - (1.0 - hitFraction) * radius) / hitFraction / inputs.diagonal
    : std::nan("");
}

} // namespace

bool alignmentTrusted(const AlignmentResult& result)
{
  return result.suspectInlierFraction >= TrustedInlierFraction;
}

double alignmentError(const SurfaceMesh& reference, const SurfaceQuery& suspectSurface,
  const Matrix4& suspectToReference, const AlignmentOptions& options)
{
  const double diagonal = boundingBoxDiagonal(reference.points);
  const TriangleSoup soup = triangulate(reference.polygons);
  const std::vector<Ray> rays = referenceRays(reference, soup, options.numberOfSamples, options);
  FineError error(rays, suspectSurface, options.searchRadius * diagonal, options.trimFraction, 0,
    options.objective == AlignmentOptions::Objective::Equation9);
  return reportedError(error(suspectToReference), diagonal, options);
}

AlignmentResult alignSurfaces(const SurfaceMesh& suspect, const SurfaceQuery& suspectSurface,
  const SurfaceMesh& reference, const SurfaceQuery& referenceSurface,
  const std::vector<Index>& referencePatchIds, Index numberOfPatches,
  const AlignmentOptions& options, const Execution& execution)
{
  const AlignmentInputs inputs = prepareInputs(suspect, reference, options, execution);
  const Progress report(execution);
  AlignmentResult result;
  std::vector<Matrix4> starts;
  if (options.coarse == AlignmentOptions::Coarse::Initial)
  {
    starts.push_back(options.initialTransform);
  }
  else if (options.coarse == AlignmentOptions::Coarse::None)
  {
    starts.push_back(identityMatrix());
  }
  else
  {
    starts = momentStarts(inputs, referenceSurface, options, result, report);
  }
  report(0.35);
  const std::vector<Ray> rays =
    referenceRays(reference, inputs.referenceSoup, options.numberOfSamples, options);
  // The best 4 starts first; only when their fit cannot be trusted, the next 8, which a heavy
  // crop sometimes needs, and the fit that puts more of the suspect on the reference wins.
  const size_t first = std::min<size_t>(4, starts.size());
  fineFit(rays, suspectSurface, referenceSurface, inputs,
    std::vector<Matrix4>(starts.begin(), starts.begin() + first), options, result, report);
  const auto judge = [&](AlignmentResult& fit)
  {
    fit.suspectInlierFraction = inlierFraction(fit.matrix, inputs, referenceSurface);
    const double scale = similarityScale(fit.matrix);
    fit.overlap = inputs.areaRatio * scale * scale;
  };
  judge(result);
  if (!alignmentTrusted(result) && starts.size() > first)
  {
    const Index evaluations = result.evaluations;
    AlignmentResult retry = result;
    fineFit(rays, suspectSurface, referenceSurface, inputs,
      std::vector<Matrix4>(starts.begin() + first, starts.end()), options, retry, report);
    judge(retry);
    if (retry.suspectInlierFraction > result.suspectInlierFraction)
    {
      result = retry;
    }
    result.evaluations = evaluations + retry.evaluations;
  }
  report(0.8);
  if (options.alignPerPatch && numberOfPatches > 0)
  {
    fitPatches(reference, suspectSurface, inputs, referencePatchIds, numberOfPatches, options,
      result, report);
  }
  measureEquation9(reference, inputs, suspectSurface, options, result);
  report(1.0);
  return result;
}

} // namespace swm
