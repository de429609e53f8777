// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkWatermarkPatchFilter.h"

#include "swmReference.h"
#include "swmVTKBridge.h"

#include "swm/mesh/MeshGraph.h"
#include "swm/patches/PatchLayout.h"

#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkWatermarkPatchFilter);

//------------------------------------------------------------------------------
vtkWatermarkPatchFilter::vtkWatermarkPatchFilter()
  : vtkSpectralWatermarkAlgorithm("make patches", "Making patches")
{
}

//------------------------------------------------------------------------------
int vtkWatermarkPatchFilter::GetInputPortKeptByOutput(int outputPort)
{
  return outputPort == 0 ? 0 : -1;
}

//------------------------------------------------------------------------------
int vtkWatermarkPatchFilter::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  // Patches of a mesh with no area would be graph patches of a point or a line: its spectrum
  // exists, but there is no shape to watermark.
  swm::SurfaceMesh mesh;
  if (!this->ReadSurface(input, "input", mesh))
  {
    return 0;
  }
  const swm::MeshGraph graph = swm::MeshGraph::fromPolygons(mesh.points, mesh.polygons);
  this->UpdateProgress(0.1);
  if (this->PatchSize == 1 || this->PatchSize == 2)
  {
    return this->Fail("PatchSize " + std::to_string(this->PatchSize) +
      " is too small: a patch needs at least 3 vertices (0 chooses the size from the mesh)");
  }
  swm::PatchOptions options;
  options.patchSize = this->PatchSize > 0 ? this->PatchSize : swm::automaticPatchSize(graph);
  options.maximumNumberOfPatches = this->MaximumNumberOfPatches;
  options.seeds[0] = this->SeedIds[0];
  options.seeds[1] = this->SeedIds[1];
  swm::Departures departures = swm::Departures::all();
  std::string error;
  if (!swm::bridge::presetDepartures(
        static_cast<swm::Method>(this->Method), this->PaperChoices, departures, error))
  {
    return this->Fail(error);
  }
  options.seedsAreCenters = !departures.has(swm::Departure::SeedDirection);
  options.partition = departures.has(swm::Departure::PatchPartition);
  const swm::PatchLayout layout =
    swm::buildPatches(mesh.points, graph, options, swm::bridge::execution(this, 0.1, 0.95));
  for (const std::string& warning : layout.warnings)
  {
    vtkWarningMacro("" << warning << ".");
  }

  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkFieldData* fieldData = swm::bridge::copyWithOwnFieldData(output, input);
  output->GetPointData()->AddArray(
    swm::bridge::newIdTypeArray("PatchId", layout.patchIds(input->GetNumberOfPoints())));
  output->GetPointData()->SetActiveScalars("PatchId");
  std::vector<swm::Index> sizes;
  for (const auto& patch : layout.vertices)
  {
    sizes.push_back(static_cast<swm::Index>(patch.size()));
  }
  fieldData->AddArray(swm::bridge::newIdTypeArray("PatchCenterIds", layout.centers));
  fieldData->AddArray(swm::bridge::newIdTypeArray("PatchSizes", sizes));
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
vtkWatermarkPatchFilter::~vtkWatermarkPatchFilter()
{
  this->SetPaperChoices(nullptr);
}

void vtkWatermarkPatchFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PatchSize: " << this->PatchSize << "\n";
  os << indent << "MaximumNumberOfPatches: " << this->MaximumNumberOfPatches << "\n";
  os << indent << "SeedIds: " << this->SeedIds[0] << " " << this->SeedIds[1] << "\n";
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "PaperChoices: " << (this->PaperChoices ? this->PaperChoices : "(none)") << "\n";
}
