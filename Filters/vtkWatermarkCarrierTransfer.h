// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkWatermarkCarrierTransfer
 * @brief   Moves a large mesh by the watermark its carrier received.
 *
 * The last step of watermarking through a carrier (see vtkWatermarkCarrier). Input port 0 is
 * the mesh to watermark; port 1 the carrier before embedding (vtkSpectralWatermarkEmbed's
 * Reference output, or vtkWatermarkCarrier's); port 2 the watermarked carrier (the embedding's
 * Watermarked output). Every vertex of the mesh moves by the carrier's displacement,
 * interpolated linearly over the carrier triangle nearest to it
 * (swm::transferDisplacement()).
 *
 * The output is the mesh to publish: port 0's points (moved) in the same order, its cells and
 * its arrays, with `Normals` recomputed where it had them. Where port 0 is its own carrier (the
 * same number of points and the same polygons as port 1), the output is port 2 itself.
 * Vertices run on NumberOfThreads threads; the result does not depend on their number.
 *
 * @sa vtkWatermarkCarrier vtkSpectralWatermarkEmbed
 */

#ifndef vtkWatermarkCarrierTransfer_h
#define vtkWatermarkCarrierTransfer_h

#include "SpectralWatermarkFiltersModule.h" // For export macro
#include "vtkSpectralWatermarkAlgorithm.h"

class SPECTRALWATERMARKFILTERS_EXPORT vtkWatermarkCarrierTransfer
  : public vtkSpectralWatermarkAlgorithm
{
public:
  ///@{
  /**
   * Standard methods for instantiation, type information, and printing.
   */
  static vtkWatermarkCarrierTransfer* New();
  vtkTypeMacro(vtkWatermarkCarrierTransfer, vtkSpectralWatermarkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  ///@{
  /**
   * The mesh to watermark (port 0), its carrier (port 1) and the watermarked carrier (port 2).
   */
  void SetMeshConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetMeshData(vtkDataObject* mesh) { this->SetInputData(0, mesh); }
  void SetCarrierConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetCarrierData(vtkDataObject* carrier) { this->SetInputData(1, carrier); }
  void SetWatermarkedCarrierConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(2, output);
  }
  void SetWatermarkedCarrierData(vtkDataObject* carrier) { this->SetInputData(2, carrier); }
  ///@}

protected:
  vtkWatermarkCarrierTransfer();
  ~vtkWatermarkCarrierTransfer() override = default;

  /**
   * The output keeps the mesh's points and polygons (input port 0).
   */
  int GetInputPortKeptByOutput(int outputPort) override;

  /**
   * Moves the mesh (see the class description).
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkWatermarkCarrierTransfer(const vtkWatermarkCarrierTransfer&) = delete;
  void operator=(const vtkWatermarkCarrierTransfer&) = delete;
};

#endif
