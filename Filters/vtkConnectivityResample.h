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
#include "vtkPolyDataAlgorithm.h"

class vtkPolyData;

class SPECTRALWATERMARKFILTERS_EXPORT vtkConnectivityResample : public vtkPolyDataAlgorithm
{
public:
  ///@{
  /**
   * Standard methods for instantiation, type information, and printing.
   */
  static vtkConnectivityResample* New();
  vtkTypeMacro(vtkConnectivityResample, vtkPolyDataAlgorithm);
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

  ///@{
  /**
   * Threads; 0 (the default) uses all cores.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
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
   * Both ports take vtkPolyData. Port 1 is optional to the pipeline, so that a GUI can connect
   * the ports one at a time; RequestData reports a missing input.
   */
  int FillInputPortInformation(int port, vtkInformation* info) override;
  /**
   * Casts the reference's normal rays onto the suspect (see the class description).
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  ///@{
  /**
   * The parameters; see their Set and Get methods.
   */
  double SearchRadius = 0.02;
  int NumberOfThreads = 0;
  ///@}

private:
  vtkConnectivityResample(const vtkConnectivityResample&) = delete;
  void operator=(const vtkConnectivityResample&) = delete;
};

#endif
