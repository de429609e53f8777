// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshAttack
 * @brief   Applies one seeded, deterministic attack to a mesh, to test a watermark's robustness.
 *
 * vtkMeshAttack implements the geometric attacks of the 3D mesh watermarking benchmark of
 * Wang, Lavoue, Denis and Baskurt (2010). The attack is chosen with SetAttackType:
 *
 * - Noise: adds independent noise to every coordinate, uniform in [-a, a] or Gaussian with
 *   standard deviation a, where a = Amplitude times the mean distance from the vertices to their
 *   centroid (0.001 is the benchmark's 0.1%).
 * - Smoothing: Laplacian smoothing with the umbrella operator,
 *   v += Lambda (mean of neighbours - v), Iterations times.
 * - Quantization: each coordinate rounded to 2^QuantizationBits levels over the bounding box.
 * - Similarity: a uniformly random rotation, a uniform scale drawn log-uniformly from
 *   [MinimumScale, MaximumScale], and a translation of up to TranslationFraction of the
 *   bounding-box diagonal along each axis. The matrix is kept as field data `AttackMatrix`
 *   (16 values, row-major).
 *
 * - Simplification: vtkQuadricDecimation removing TargetReduction of the triangles.
 * - Subdivision: one step of vtkLinearSubdivisionFilter (midpoint), vtkLoopSubdivisionFilter or
 *   vtkButterflySubdivisionFilter (SubdivisionScheme).
 * - Crop: removes CropFraction of the surface area with a plane, cut perpendicular to a random
 *   direction drawn from Seed (vtkClipPolyData; the plane's offset is placed at the area
 *   quantile of the triangle centroids).
 * - WindowedSincSmoothing: vtkWindowedSincPolyDataFilter with PassBand, SincIterations times, on
 *   normalised coordinates, boundaries kept.
 * - ImplicitRemeshing: the "function-space" attack. The signed distance to the mesh is sampled
 *   on a regular grid whose spacing gives about RemeshVertexRatio times the input's vertex
 *   count, and the zero level set is extracted again with vtkFlyingEdges3D. On an open mesh,
 *   the cells with a vertex farther than half a grid step from the input, which the open
 *   border creates, are dropped.
 *
 * Noise, smoothing, quantization and similarity move points only: the output has the input's
 * cells and arrays. Random attacks draw from Seed, so the same seed gives the same output.
 *
 * Every attack and its parameters are described once, in the attack table (Filters/
 * swmAttackTable.cxx): the names the command line and the Python helpers use ("noise",
 * "amplitude"), the ParaView proxies made from it, and help. SelectAttack() and
 * SetAttackParameter() set the filter by those names, and check the values against the ranges
 * of the Set methods below, which, with the defaults of the members, the table reads from here.
 *
 * @sa vtkSpectralWatermarkExtract
 */

#ifndef vtkMeshAttack_h
#define vtkMeshAttack_h

#include "SpectralWatermarkFiltersModule.h" // For export macro
#include "vtkSpectralWatermarkAlgorithm.h"

#include <string> // For SelectAttack()

class SPECTRALWATERMARKFILTERS_EXPORT vtkMeshAttack : public vtkSpectralWatermarkAlgorithm
{
public:
  ///@{
  /**
   * Standard methods for instantiation, type information, and printing.
   */
  static vtkMeshAttack* New();
  vtkTypeMacro(vtkMeshAttack, vtkSpectralWatermarkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  /**
   * The attacks of SetAttackType, described in the class description.
   */
  enum AttackTypes
  {
    NOISE = 0,
    SMOOTHING = 1,
    QUANTIZATION = 2,
    SIMILARITY = 3,
    SIMPLIFICATION = 4,
    SUBDIVISION = 5,
    CROP = 6,
    WINDOWED_SINC_SMOOTHING = 7,
    IMPLICIT_REMESHING = 8
  };

  /**
   * Subdivision: vtkLinearSubdivisionFilter, vtkLoopSubdivisionFilter or
   * vtkButterflySubdivisionFilter.
   */
  enum SubdivisionSchemes
  {
    LINEAR = 0,
    LOOP = 1,
    BUTTERFLY = 2
  };

  /**
   * Noise: uniform in [-a, a], or Gaussian with standard deviation a.
   */
  enum NoiseDistributions
  {
    UNIFORM = 0,
    GAUSSIAN = 1
  };

  ///@{
  /**
   * The attack. Default NOISE.
   */
  vtkSetClampMacro(AttackType, int, NOISE, IMPLICIT_REMESHING);
  vtkGetMacro(AttackType, int);
  void SetAttackTypeToNoise() { this->SetAttackType(NOISE); }
  void SetAttackTypeToSmoothing() { this->SetAttackType(SMOOTHING); }
  void SetAttackTypeToQuantization() { this->SetAttackType(QUANTIZATION); }
  void SetAttackTypeToSimilarity() { this->SetAttackType(SIMILARITY); }
  void SetAttackTypeToSimplification() { this->SetAttackType(SIMPLIFICATION); }
  void SetAttackTypeToSubdivision() { this->SetAttackType(SUBDIVISION); }
  void SetAttackTypeToCrop() { this->SetAttackType(CROP); }
  void SetAttackTypeToWindowedSincSmoothing() { this->SetAttackType(WINDOWED_SINC_SMOOTHING); }
  void SetAttackTypeToImplicitRemeshing() { this->SetAttackType(IMPLICIT_REMESHING); }
  ///@}

  /**
   * Selects the attack by its name in the attack table (noise, smooth, quantize, similarity,
   * simplify, subdivide, crop, sinc or remesh) and sets its parameters to their defaults.
   * Returns an empty string, or what is wrong; nothing changes then.
   */
  std::string SelectAttack(const char* name);

  ///@{
  /**
   * Sets a parameter of the selected attack by its name in the attack table ("amplitude",
   * "distribution", ...), from text as the command line gives it ("0.002", "gaussian") or from
   * a number. A parameter the attack does not take, text that is not a value of the parameter
   * and a value outside its range are refused. Returns an empty string, or what is wrong;
   * nothing changes then.
   */
  std::string SetAttackParameter(const char* name, const char* value);
  std::string SetAttackParameter(const char* name, double value);
  ///@}

  /**
   * The attacks and their parameters, with their meanings and defaults, as `spectral-watermark
   * attack --help` lists them.
   */
  static std::string GetAttackTableHelp();

  ///@{
  /**
   * Seed of the random attacks. Default 1.
   */
  vtkSetClampMacro(Seed, int, 0, VTK_INT_MAX);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * Noise: amplitude relative to the mean distance to the centroid (default 0.001), and
   * distribution (default UNIFORM).
   */
  vtkSetClampMacro(Amplitude, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Amplitude, double);
  vtkSetClampMacro(NoiseDistribution, int, UNIFORM, GAUSSIAN);
  vtkGetMacro(NoiseDistribution, int);
  ///@}

  ///@{
  /**
   * Laplacian smoothing: relaxation factor (default 0.03) and steps (default 10).
   */
  vtkSetClampMacro(Lambda, double, 0.0, 1.0);
  vtkGetMacro(Lambda, double);
  vtkSetClampMacro(Iterations, int, 0, VTK_INT_MAX);
  vtkGetMacro(Iterations, int);
  ///@}

  ///@{
  /**
   * Windowed-sinc smoothing: the pass band, between 0 and 2, lower smoothing more (default
   * 0.1), and the filter's steps (default 20, as vtkWindowedSincPolyDataFilter's).
   */
  vtkSetClampMacro(PassBand, double, 0.0, 2.0);
  vtkGetMacro(PassBand, double);
  vtkSetClampMacro(SincIterations, int, 0, VTK_INT_MAX);
  vtkGetMacro(SincIterations, int);
  ///@}

  ///@{
  /**
   * Implicit remeshing: the wanted output vertex count relative to the input's. Default 1.
   */
  vtkSetClampMacro(RemeshVertexRatio, double, 0.01, 100.0);
  vtkGetMacro(RemeshVertexRatio, double);
  ///@}

  ///@{
  /**
   * Quantization: bits per coordinate (default 10).
   */
  vtkSetClampMacro(QuantizationBits, int, 1, 52);
  vtkGetMacro(QuantizationBits, int);
  ///@}

  ///@{
  /**
   * Similarity: scale range (default 0.5 to 2) and translation bound as a fraction of the
   * bounding-box diagonal (default 0.5).
   */
  vtkSetClampMacro(MinimumScale, double, 1e-6, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumScale, double);
  vtkSetClampMacro(MaximumScale, double, 1e-6, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumScale, double);
  vtkSetClampMacro(TranslationFraction, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TranslationFraction, double);
  ///@}

  ///@{
  /**
   * Simplification: the share of triangles removed. Default 0.5.
   */
  vtkSetClampMacro(TargetReduction, double, 0.0, 0.999);
  vtkGetMacro(TargetReduction, double);
  ///@}

  ///@{
  /**
   * Subdivision: LINEAR, LOOP (default) or BUTTERFLY, one step.
   */
  vtkSetClampMacro(SubdivisionScheme, int, LINEAR, BUTTERFLY);
  vtkGetMacro(SubdivisionScheme, int);
  ///@}

  ///@{
  /**
   * Crop: the share of the surface area removed. Default 0.3.
   */
  vtkSetClampMacro(CropFraction, double, 0.0, 0.99);
  vtkGetMacro(CropFraction, double);
  ///@}

protected:
  vtkMeshAttack();
  ~vtkMeshAttack() override = default;

  /**
   * The attacks that move points (noise, smoothing, quantization, similarity) keep the
   * input's points and polygons; the others make new cells.
   */
  int GetInputPortKeptByOutput(int outputPort) override;

  /**
   * Applies AttackType (see the class description).
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

#ifndef __VTK_WRAP__
  /// Noise, smoothing, quantization and similarity: new points, the input's cells and arrays.
  int MovePoints(vtkPolyData* input, const swm::SurfaceMesh& mesh, vtkPolyData* output);
  /// Implicit remeshing: the zero level set of the mesh's sampled signed distance.
  int Remesh(const swm::SurfaceMesh& mesh, vtkPolyData* output);
#endif
  /// Simplification, subdivision, windowed-sinc smoothing and crop, through VTK's filters.
  int MakeNewCells(vtkPolyData* input, vtkPolyData* output);

  ///@{
  /**
   * The parameters; see their Set and Get methods.
   */
  int AttackType = NOISE;
  int Seed = 1;
  double Amplitude = 0.001;
  int NoiseDistribution = UNIFORM;
  double Lambda = 0.03;
  int Iterations = 10;
  int QuantizationBits = 10;
  double MinimumScale = 0.5;
  double MaximumScale = 2.0;
  double TranslationFraction = 0.5;
  double TargetReduction = 0.5;
  int SubdivisionScheme = LOOP;
  double CropFraction = 0.3;
  double PassBand = 0.1;
  int SincIterations = 20;
  double RemeshVertexRatio = 1.0;
  ///@}

private:
  vtkMeshAttack(const vtkMeshAttack&) = delete;
  void operator=(const vtkMeshAttack&) = delete;
};

#endif
