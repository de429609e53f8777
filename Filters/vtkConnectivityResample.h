// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkConnectivityResample
 * @brief   Resamples an aligned suspect mesh onto the reference's connectivity.
 *
 * vtkConnectivityResample implements the resampling step of Ohbuchi, Mukaiyama and Takahashi
 * (2002), section 2.3. Input port 0 is the reference, whose points and cells the output keeps;
 * input port 1 is the suspect, aligned to the reference (vtkMeshAlignPowell's output). From each
 * reference vertex a ray is cast along its normal (the area-weighted mean of the adjacent face
 * normals), both ways, up to SearchRadius times the reference's bounding-box diagonal, through a
 * bounding-volume hierarchy (swm::TriangleBVH, which says why it is not a VTK locator); the
 * nearest hit on the suspect becomes the vertex's position. With no
 * hit the vertex keeps its reference position.
 *
 * When the suspect carries `PatchAlignmentMatrices` (vtkMeshAlignPowell with AlignPerPatch) and
 * the reference `PatchId`, each patch's rays are cast through its own matrix.
 *
 * The output has the reference's cells, the resampled points, and the point arrays
 * `ResampleHit` (unsigned char: 1 for a hit, 0 for a fallback) and `ResampleDistance` (the
 * signed distance along the normal; 0 for a fallback). The suspect's field data is passed on.
 * Vertices are processed by NumberOfThreads threads of the module's own (ParaView's VTK defaults
 * vtkSMPTools to its sequential backend); the result does not depend on their number.
 *
 * @sa vtkMeshAlignPowell vtkSpectralWatermarkExtract
 */

#ifndef vtkConnectivityResample_h
#define vtkConnectivityResample_h

#include "SpectralWatermarkFiltersModule.h" // For export macro
#include "vtkSpectralWatermarkAlgorithm.h"

class vtkPolyData;

class SPECTRALWATERMARKFILTERS_EXPORT vtkConnectivityResample : public vtkSpectralWatermarkAlgorithm
{
public:
  ///@{
  /**
   * Standard methods for instantiation, type information, and printing.
   */
  static vtkConnectivityResample* New();
  vtkTypeMacro(vtkConnectivityResample, vtkSpectralWatermarkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  ///@{
  /**
   * The reference (input port 0) and the aligned suspect (input port 1).
   */
  void SetReferenceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetReferenceData(vtkDataObject* reference) { this->SetInputData(0, reference); }
  void SetSuspectConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSuspectData(vtkDataObject* suspect) { this->SetInputData(1, suspect); }
  ///@}

  ///@{
  /**
   * Longest ray each way, as a fraction of the reference's bounding-box diagonal. Default 0.02.
   */
  vtkSetClampMacro(SearchRadius, double, 1e-9, 1.0);
  vtkGetMacro(SearchRadius, double);
  ///@}

  /**
   * Whether two meshes have the same number of points and the same polygons, vertex for
   * vertex: then their vertices correspond and no resampling is needed.
   */
  static bool HasSameCells(vtkPolyData* a, vtkPolyData* b);

protected:
  vtkConnectivityResample();
  ~vtkConnectivityResample() override = default;

  /**
   * The output keeps the reference's points and polygons (input port 0).
   */
  int GetInputPortKeptByOutput(int outputPort) override;

  /**
   * Casts the reference's normal rays onto the suspect (see the class description).
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /// Longest ray; see SetSearchRadius().
  double SearchRadius = 0.02;

private:
  vtkConnectivityResample(const vtkConnectivityResample&) = delete;
  void operator=(const vtkConnectivityResample&) = delete;
};

#endif
