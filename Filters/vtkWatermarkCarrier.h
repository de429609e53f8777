// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkWatermarkCarrier
 * @brief   A coarse mesh, lying on a large one, whose spectrum carries the large mesh's watermark.
 *
 * The patches of a mesh of millions of vertices are a tiny share of its surface each, and their
 * lowest frequencies are fine detail that the first simplification removes. vtkWatermarkCarrier
 * makes the mesh the watermark lives in instead (after Praun, Hoppe and Finkelstein, "Robust
 * mesh watermarking", 1999): a simplification of the input to about TargetNumberOfPoints
 * vertices, whose vertices are then moved to their nearest points on the input's surface
 * (swm::projectOntoSurface()), so that it lies on the original. Patches and embedding run on
 * the carrier (vtkWatermarkPatchFilter, vtkSpectralWatermarkEmbed); the embedding's reference is
 * the watermarked carrier's original, a few megabytes whatever the input's size; and
 * vtkWatermarkCarrierTransfer carries the carrier's displacement to every input vertex.
 * Extraction needs nothing else: a suspect of any resolution is resampled onto the reference.
 *
 * The simplification is VTK's quadric decimation (vtkQuadricDecimation). Above four times
 * TargetNumberOfPoints, vtkQuadricClustering first brings the mesh to about twice the target in
 * linear time, since the decimation's cost per vertex is large (about 23 s for 775,730 vertices
 * on one core, against 9 s for clustering then decimating).
 *
 * A mesh of at most twice TargetNumberOfPoints vertices, or any mesh when TargetNumberOfPoints
 * is 0, is its own carrier: the output is the input, unchanged. Otherwise the output has the
 * carrier's points and triangles, the input's field data, and the field array
 * `WatermarkCarrierOf` (the input's number of points); point and cell arrays are not carried.
 *
 * @sa vtkWatermarkCarrierTransfer vtkWatermarkPatchFilter vtkSpectralWatermarkEmbed
 */

#ifndef vtkWatermarkCarrier_h
#define vtkWatermarkCarrier_h

#include "SpectralWatermarkFiltersModule.h" // For export macro
#include "vtkSpectralWatermarkAlgorithm.h"

class SPECTRALWATERMARKFILTERS_EXPORT vtkWatermarkCarrier : public vtkSpectralWatermarkAlgorithm
{
public:
  ///@{
  /**
   * Standard methods for instantiation, type information, and printing.
   */
  static vtkWatermarkCarrier* New();
  vtkTypeMacro(vtkWatermarkCarrier, vtkSpectralWatermarkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  ///@{
  /**
   * About how many vertices the carrier has. Default 50,000: the size at which the benchmark's
   * models read every message through 95% simplification, so that a large mesh keeps its
   * watermark through simplification to TargetNumberOfPoints / 20 vertices. 0 makes every mesh
   * its own carrier.
   */
  vtkSetClampMacro(TargetNumberOfPoints, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(TargetNumberOfPoints, vtkIdType);
  ///@}

  /**
   * Whether a mesh of `numberOfPoints` vertices gets a carrier smaller than itself under
   * `targetNumberOfPoints`: above twice the target.
   */
  static bool Simplifies(vtkIdType numberOfPoints, vtkIdType targetNumberOfPoints);

protected:
  vtkWatermarkCarrier();
  ~vtkWatermarkCarrier() override = default;

  /**
   * Simplifies and projects the input (see the class description).
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /// See SetTargetNumberOfPoints().
  vtkIdType TargetNumberOfPoints = 50000;

private:
  vtkWatermarkCarrier(const vtkWatermarkCarrier&) = delete;
  void operator=(const vtkWatermarkCarrier&) = delete;
};

#endif
