// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkConnectivityResample.h"

#include "swmReference.h"
#include "swmVTKBridge.h"

#include "swm/alignment/Resampling.h"
#include "swm/mesh/Geometry.h"
#include "swm/mesh/TriangleBVH.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

vtkStandardNewMacro(vtkConnectivityResample);

namespace
{

/**
 * The per-patch corrections of a suspect aligned patch by patch (vtkMeshAlignPowell with
 * AlignPerPatch): for each reference patch, from the globally aligned suspect into the patch's
 * own best frame, with the reference's PatchId in `patchIds`. Both stay empty for a suspect
 * aligned as a whole. Returns why they cannot be used, or an empty string.
 */
std::string readPatchCorrections(vtkPolyData* reference, vtkPolyData* suspect,
  std::vector<swm::Index>& patchIds, std::vector<swm::Matrix4>& corrections)
{
  vtkDataArray* patchMatrices = suspect->GetFieldData()->GetArray("PatchAlignmentMatrices");
  vtkDataArray* globalMatrix = suspect->GetFieldData()->GetArray("AlignmentMatrix");
  if (!patchMatrices || !globalMatrix || globalMatrix->GetNumberOfValues() != 16)
  {
    return {};
  }
  swm::bridge::ReferenceInfo info;
  std::string error;
  if (!swm::bridge::readPatches(reference, info, error) ||
    patchMatrices->GetNumberOfValues() != 16 * static_cast<vtkIdType>(info.centers.size()))
  {
    return "the suspect has per-patch alignment matrices, but they do not match the "
           "reference's patches";
  }
  const swm::Matrix4 undoGlobal = swm::inverse(swm::bridge::getMatrix(globalMatrix));
  for (size_t p = 0; p < info.centers.size(); ++p)
  {
    corrections.push_back(
      swm::multiply(swm::bridge::getMatrix(patchMatrices, static_cast<swm::Index>(p)), undoGlobal));
  }
  patchIds = std::move(info.patchIds);
  return {};
}

/// The output: the reference's structure with the resampled points, and the hit and distance
/// of every vertex.
void writeResampled(vtkPolyData* reference, vtkPolyData* suspect, const swm::ResampleResult& result,
  vtkPolyData* output)
{
  output->CopyStructure(reference);
  swm::bridge::setPoints(output, result.points);
  auto hit = vtkSmartPointer<vtkUnsignedCharArray>::New();
  hit->SetName("ResampleHit");
  hit->SetNumberOfValues(reference->GetNumberOfPoints());
  for (vtkIdType i = 0; i < reference->GetNumberOfPoints(); ++i)
  {
    hit->SetValue(i, result.hit[i]);
  }
  output->GetPointData()->AddArray(hit);
  output->GetPointData()->AddArray(
    swm::bridge::newDoubleArray("ResampleDistance", result.distance));
  output->GetPointData()->SetActiveScalars("ResampleDistance");
  auto fields = vtkSmartPointer<vtkFieldData>::New();
  fields->ShallowCopy(suspect->GetFieldData());
  output->SetFieldData(fields);
}

} // namespace

//------------------------------------------------------------------------------
vtkConnectivityResample::vtkConnectivityResample()
  : vtkSpectralWatermarkAlgorithm("resample", "Resampling")
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
int vtkConnectivityResample::GetInputPortKeptByOutput(int outputPort)
{
  return outputPort == 0 ? 0 : -1;
}

//------------------------------------------------------------------------------
int vtkConnectivityResample::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* suspect = vtkPolyData::GetData(inputVector[1], 0);
  if (!reference || !suspect)
  {
    return this->Fail("it needs a reference on port 0 and a suspect on port 1");
  }
  // Without area there are no normals to cast along, and nothing to hit.
  swm::SurfaceMesh referenceMesh;
  swm::SurfaceMesh suspectMesh;
  if (!this->ReadSurface(reference, "reference", referenceMesh) ||
    !this->ReadSurface(suspect, "suspect", suspectMesh))
  {
    return 0;
  }
  std::vector<swm::Index> patchIds;
  std::vector<swm::Matrix4> corrections;
  const std::string error = readPatchCorrections(reference, suspect, patchIds, corrections);
  if (!error.empty())
  {
    return this->Fail(error);
  }

  const swm::TriangleBVH surface(suspectMesh.points, suspectMesh.polygons);
  const swm::ResampleResult result = swm::resampleAlongNormals(referenceMesh.points,
    referenceMesh.polygons, surface, this->SearchRadius * reference->GetLength(), patchIds,
    corrections, swm::bridge::execution(this));
  writeResampled(reference, suspect, result, vtkPolyData::GetData(outputVector, 0));
  return 1;
}

//------------------------------------------------------------------------------
bool vtkConnectivityResample::HasSameCells(vtkPolyData* a, vtkPolyData* b)
{
  if (!a || !b || a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    return false;
  }
  const swm::PolygonList x = swm::bridge::getPolygons(a);
  const swm::PolygonList y = swm::bridge::getPolygons(b);
  return x.offsets == y.offsets && x.connectivity == y.connectivity;
}

//------------------------------------------------------------------------------
void vtkConnectivityResample::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SearchRadius: " << this->SearchRadius << "\n";
}
