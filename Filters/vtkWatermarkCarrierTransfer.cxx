// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkWatermarkCarrierTransfer.h"

#include "swmReference.h"
#include "swmVTKBridge.h"
#include "vtkConnectivityResample.h"

#include "swm/multiresolution/Carrier.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkWatermarkCarrierTransfer);

//------------------------------------------------------------------------------
vtkWatermarkCarrierTransfer::vtkWatermarkCarrierTransfer()
  : vtkSpectralWatermarkAlgorithm("carry the watermark over", "Carrying the watermark over")
{
  this->SetNumberOfInputPorts(3);
}

//------------------------------------------------------------------------------
int vtkWatermarkCarrierTransfer::GetInputPortKeptByOutput(int outputPort)
{
  return outputPort == 0 ? 0 : -1;
}

//------------------------------------------------------------------------------
int vtkWatermarkCarrierTransfer::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* carrier = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* watermarked = vtkPolyData::GetData(inputVector[2], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!mesh || !carrier || !watermarked)
  {
    return this->Fail("it needs the mesh on port 0, its carrier on port 1 and the watermarked "
                      "carrier on port 2");
  }
  swm::SurfaceMesh fine;
  swm::SurfaceMesh before;
  swm::SurfaceMesh after;
  // Only the mesh's points move: its polygons are checked, not copied.
  if (!this->ReadSurface(mesh, "mesh", fine, false) ||
    !this->ReadSurface(carrier, "carrier", before) ||
    !this->ReadSurface(watermarked, "watermarked carrier", after))
  {
    return 0;
  }
  if (!vtkConnectivityResample::HasSameCells(carrier, watermarked))
  {
    return this->Fail("the watermarked carrier is not the carrier moved: their points or "
                      "polygons differ");
  }
  if (vtkConnectivityResample::HasSameCells(mesh, carrier))
  {
    output->ShallowCopy(watermarked);
    return 1;
  }
  const std::vector<swm::Point3> moved = swm::transferDisplacement(fine.points, before.points,
    before.polygons, after.points, swm::bridge::execution(this, 0.0, 0.95));
  swm::bridge::writePublished(mesh, moved, output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkWatermarkCarrierTransfer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
