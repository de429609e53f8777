// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshDistortion
 * @brief   Measures how far a distorted mesh is from a reference: MRMS, Hausdorff, vertex SNR
 *          and the perceptual MSDM2.
 *
 * These are the distortion metrics of the 3D mesh watermarking benchmark of Wang, Lavoue,
 * Denis and Baskurt (2010), used to set and report a watermark's invisibility:
 *
 * - MRMS: the larger of the two one-sided RMS surface-to-surface distances, sampled as in Metro
 *   (Cignoni, Rocchini and Scopigno 1998), relative to the reference's bounding-box diagonal.
 * - Hausdorff: the larger of the two one-sided maxima, relative to the same diagonal.
 * - VertexSNR: in dB, for a pair with the same cells only; otherwise not reported.
 * - MSDM2: the multiscale perceptual distance of Lavoue (2011); 0 for identical meshes.
 *
 * Input port 0 is the reference; input port 1 the distorted mesh. Output port 0 is the
 * distorted mesh with the point arrays `DistanceToReference` and, when computed, `MSDM2`
 * (the local perceptual distortion, the active scalars), and every metric as a one-value field
 * data array of its name (also `MRMSAbsolute` and `HausdorffAbsolute`, in model units). Output
 * port 1 is a vtkTable with the columns `Metric` and `Value`.
 *
 * @sa vtkSpectralWatermarkEmbed vtkMeshAttack
 */

#ifndef vtkMeshDistortion_h
#define vtkMeshDistortion_h

#include "SpectralWatermarkFiltersModule.h" // For export macro
#include "vtkSpectralWatermarkAlgorithm.h"

class vtkTable;

class SPECTRALWATERMARKFILTERS_EXPORT vtkMeshDistortion : public vtkSpectralWatermarkAlgorithm
{
public:
  ///@{
  /**
   * Standard methods for instantiation, type information, and printing.
   */
  static vtkMeshDistortion* New();
  vtkTypeMacro(vtkMeshDistortion, vtkSpectralWatermarkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  ///@{
  /**
   * The reference (input port 0) and the distorted mesh (input port 1).
   */
  void SetReferenceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetReferenceData(vtkDataObject* reference) { this->SetInputData(0, reference); }
  void SetDistortedConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetDistortedData(vtkDataObject* distorted) { this->SetInputData(1, distorted); }
  ///@}

  /**
   * The metrics table of output port 1.
   */
  vtkTable* GetMetricsTable();

  ///@{
  /**
   * Whether to compute MSDM2, the slowest metric. Default on.
   */
  vtkSetMacro(ComputeMSDM2, bool);
  vtkGetMacro(ComputeMSDM2, bool);
  vtkBooleanMacro(ComputeMSDM2, bool);
  ///@}

  ///@{
  /**
   * Area samples per triangle for the surface distances (at least 100,000 are taken).
   * Default 10.
   */
  vtkSetClampMacro(SamplesPerTriangle, double, 0.1, 1000.0);
  vtkGetMacro(SamplesPerTriangle, double);
  ///@}

protected:
  vtkMeshDistortion();
  ~vtkMeshDistortion() override = default;

  /**
   * Output port 0 is vtkPolyData, output port 1 a vtkTable.
   */
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  /**
   * Output port 0 is the distorted mesh (input port 1) with arrays added.
   */
  int GetInputPortKeptByOutput(int outputPort) override;

  /**
   * Measures the distorted mesh against the reference (see the class description).
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  ///@{
  /**
   * The parameters; see their Set and Get methods.
   */
  bool ComputeMSDM2 = true;
  double SamplesPerTriangle = 10.0;
  ///@}

private:
  vtkMeshDistortion(const vtkMeshDistortion&) = delete;
  void operator=(const vtkMeshDistortion&) = delete;
};

#endif
