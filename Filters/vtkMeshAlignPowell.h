// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshAlignPowell
 * @brief   Aligns a suspect mesh to the reference: moments of inertia, then Powell's method.
 *
 * vtkMeshAlignPowell implements the alignment step of Ohbuchi, Mukaiyama and Takahashi (2002),
 * section 2.3. Input port 0 is the suspect (moving), input port 1 the reference (fixed). The
 * output is the suspect transformed into the reference's frame, with field data
 * `AlignmentMatrix` (16 doubles, row-major, suspect to reference), `AlignmentError` (the RMS
 * of the kept distances, both sides, over the reference's bounding-box diagonal),
 * `AlignmentHitFraction` (the share of sample rays that hit the suspect),
 * `AlignmentInlierFraction` (the share of the suspect within swm::AlignmentTrustRadius of the
 * reference), `AlignmentOverlap` (the suspect's area over the reference's, at the fitted scale),
 * `AlignmentTrusted` (1 when the fit can be trusted, see swm::alignmentTrusted(); else 0), and
 * the fit as the paper measures it, with either method: `AlignmentEquation9Error` (eq. 9's
 * point-to-plane distance from each reference triangle's barycentre, averaged over the rays
 * that hit, over the diagonal) and `AlignmentEquation9HitFraction` (see
 * swm::AlignmentResult::equation9Error).
 *
 * Coarse step (CoarseMode): MOMENTS matches the principal axes, scale and centre of mass of the
 * surfaces' moments of inertia, computed from Sobol points spread over the triangles by area
 * (the paper's eq. 8), trying all 24 proper rotations between the axes; it also tries the
 * moments of partial reference shapes, so that a cropped suspect aligns without help. INITIAL
 * starts from InitialTransform instead (a hand-made rough alignment, as the paper used for
 * cropped meshes), NONE from the identity.
 *
 * Fine step, after the paper's eq. 9: the squared distance from Sobol points spread over the
 * reference by area (the paper uses triangle barycentres), along their triangle's normal, to
 * the suspect surface, cast through a bounding-volume hierarchy (swm::TriangleBVH), is minimised
 * over rotation, translation and (AllowScaling) uniform scale by NLopt's BOBYQA, a Powell-type
 * derivative-free method. The largest TrimFraction of the distances are left out, so that
 * cropped-away parts and outliers do not pull the fit, and the distances from Sobol points of
 * the suspect to the reference are added, so that a cropped suspect cannot slide or grow over
 * what the crop removed. With Method METHOD_OHBUCHI2002 (or a
 * reference made with it) the fine step is the paper's eq. 9 as written, per patch, by PRAXIS
 * (see swm::alignSurfaces()); `AlignmentError` is then the eq. 9 sum over the rays and the
 * diagonal.
 *
 * With AlignPerPatch, each patch of the reference (its `PatchId`) is then aligned on its own;
 * the output carries `PatchAlignmentMatrices` (16 doubles per patch, suspect to reference) and
 * `PatchAlignmentErrors`, which vtkConnectivityResample uses for each patch's vertices.
 *
 * @sa vtkConnectivityResample vtkSpectralWatermarkExtract
 */

#ifndef vtkMeshAlignPowell_h
#define vtkMeshAlignPowell_h

#include "SpectralWatermarkFiltersModule.h" // For export macro
#include "vtkSpectralWatermarkAlgorithm.h"

class SPECTRALWATERMARKFILTERS_EXPORT vtkMeshAlignPowell : public vtkSpectralWatermarkAlgorithm
{
public:
  ///@{
  /**
   * Standard methods for instantiation, type information, and printing.
   */
  static vtkMeshAlignPowell* New();
  vtkTypeMacro(vtkMeshAlignPowell, vtkSpectralWatermarkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  /**
   * Where the fine search starts (see CoarseMode): MOMENTS, from the moments of inertia of the
   * surfaces and of partial reference shapes; INITIAL, from InitialTransform; NONE, from the
   * identity.
   */
  enum CoarseModes
  {
    MOMENTS = 0,
    INITIAL = 1,
    NONE = 2
  };

  ///@{
  /**
   * The suspect (input port 0, moved) and the reference (input port 1, fixed).
   */
  void SetSuspectConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetSuspectData(vtkDataObject* suspect) { this->SetInputData(0, suspect); }
  void SetReferenceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetReferenceData(vtkDataObject* reference) { this->SetInputData(1, reference); }
  ///@}

  ///@{
  /**
   * How the search starts. Default MOMENTS.
   */
  vtkSetClampMacro(CoarseMode, int, MOMENTS, NONE);
  vtkGetMacro(CoarseMode, int);
  ///@}

  ///@{
  /**
   * The suspect-to-reference start of CoarseMode INITIAL, row-major. Default identity.
   */
  vtkSetVectorMacro(InitialTransform, double, 16);
  vtkGetVectorMacro(InitialTransform, double, 16);
  ///@}

  ///@{
  /**
   * Whether to fit a uniform scale. Default on.
   */
  vtkSetMacro(AllowScaling, bool);
  vtkGetMacro(AllowScaling, bool);
  vtkBooleanMacro(AllowScaling, bool);
  ///@}

  ///@{
  /**
   * Objective evaluations of the fine step. Default 600.
   */
  vtkSetClampMacro(MaximumIterations, int, 10, VTK_INT_MAX);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /**
   * Stop when the parameters (radians; translations in bounding-box diagonals; log-scale)
   * change by less than this. Default 1e-6.
   */
  vtkSetClampMacro(Tolerance, double, 0.0, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * Reference triangles sampled for the error. Default 1500.
   */
  vtkSetClampMacro(NumberOfSamples, int, 10, VTK_INT_MAX);
  vtkGetMacro(NumberOfSamples, int);
  ///@}

  ///@{
  /**
   * Share of the largest distances left out. Default 0.1.
   */
  vtkSetClampMacro(TrimFraction, double, 0.0, 0.95);
  vtkGetMacro(TrimFraction, double);
  ///@}

  ///@{
  /**
   * Longest ray, as a fraction of the reference's bounding-box diagonal. Default 0.05.
   */
  vtkSetClampMacro(SearchRadius, double, 1e-6, 1.0);
  vtkGetMacro(SearchRadius, double);
  ///@}

  ///@{
  /**
   * Align each reference patch on its own after the global fit. Default off.
   */
  vtkSetMacro(AlignPerPatch, bool);
  vtkGetMacro(AlignPerPatch, bool);
  vtkBooleanMacro(AlignPerPatch, bool);
  ///@}

  ///@{
  /**
   * Whose fine step: METHOD_FROM_REFERENCE (the default) follows what the reference records,
   * METHOD_SPECTRAL_WATERMARK the trimmed squared along-ray distances from Sobol points by
   * BOBYQA, METHOD_OHBUCHI2002 the paper's eq. 9 from the barycentres of the reference's
   * triangles by PRAXIS, per patch (AlignPerPatch and TrimFraction are then not used). It fails
   * for a reference made with the other method.
   */
  vtkSetClampMacro(Method, int, METHOD_FROM_REFERENCE, METHOD_OHBUCHI2002);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /**
   * Choices in which to follow the paper rather than the Method: swm::departureName()s
   * separated by commas, e.g. "chip-interleaving,synthesis-window" (see swm::Departure and the
   * README's table). Empty (the default) for none. Trimmed-squares (the paper's eq. 9 by PRAXIS
   * instead) and global-alignment (a fit per patch) are this filter's. The benchmark's ablation
   * turns each departure off this way.
   */
  vtkSetStringMacro(PaperChoices);
  vtkGetStringMacro(PaperChoices);
  ///@}

protected:
  vtkMeshAlignPowell();
  ~vtkMeshAlignPowell() override;

  /**
   * The output is the suspect (input port 0), moved.
   */
  int GetInputPortKeptByOutput(int outputPort) override;

  /**
   * Aligns the suspect to the reference (see the class description).
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  ///@{
  /**
   * The parameters; see their Set and Get methods. The constructor sets all but Method from
   * swm::AlignmentOptions, where the defaults are stated once (this header cannot include the
   * core's).
   */
  int CoarseMode;
  double InitialTransform[16];
  bool AllowScaling;
  int MaximumIterations;
  double Tolerance;
  int NumberOfSamples;
  double TrimFraction;
  double SearchRadius;
  bool AlignPerPatch;
  char* PaperChoices = nullptr;
  int Method = METHOD_FROM_REFERENCE;
  ///@}

private:
  vtkMeshAlignPowell(const vtkMeshAlignPowell&) = delete;
  void operator=(const vtkMeshAlignPowell&) = delete;
};

#endif
