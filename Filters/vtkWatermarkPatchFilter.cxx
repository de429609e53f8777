#include "vtkWatermarkPatchFilter.h"

#include "swmVTKBridge.h"

#include "swm/MeshGraph.h"
#include "swm/PatchLayout.h"

#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkWatermarkPatchFilter);

//------------------------------------------------------------------------------
vtkWatermarkPatchFilter::vtkWatermarkPatchFilter() = default;

//------------------------------------------------------------------------------
int vtkWatermarkPatchFilter::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output mesh.");
    return 0;
  }
  const std::string noPolygons = swm::bridge::describeMissingPolygons(input);
  if (!noPolygons.empty())
  {
    vtkErrorMacro("Cannot make patches: " << noPolygons << ".");
    return 0;
  }
  std::vector<swm::Point3> points;
  std::string error;
  if (!swm::bridge::getFinitePoints(input, points, error))
  {
    vtkErrorMacro("Cannot make patches: " << error << ".");
    return 0;
  }
  const swm::PolygonList polygons = swm::bridge::getPolygons(input);
  // Patches of a mesh with no area would be graph patches of a point or a line: its spectrum
  // exists, but there is no shape to watermark.
  error = swm::bridge::describeZeroArea(input, points);
  if (!error.empty())
  {
    vtkErrorMacro("Cannot make patches: the mesh: " << error << ".");
    return 0;
  }

  swm::PatchLayout layout;
  try
  {
    const swm::MeshGraph graph = swm::MeshGraph::fromPolygons(points, polygons);
    this->UpdateProgress(0.1);
    swm::PatchOptions options;
    options.patchSize = this->PatchSize;
    options.maximumNumberOfPatches = this->MaximumNumberOfPatches;
    options.seeds[0] = this->SeedIds[0];
    options.seeds[1] = this->SeedIds[1];
    layout = swm::buildPatches(points, graph, options);
  }
  catch (const swm::Error& e)
  {
    vtkErrorMacro("Cannot make patches: " << e.what() << ".");
    return 0;
  }
  for (const std::string& warning : layout.warnings)
  {
    vtkWarningMacro("" << warning << ".");
  }

  output->ShallowCopy(input);
  auto fieldData = vtkSmartPointer<vtkFieldData>::New();
  fieldData->ShallowCopy(input->GetFieldData());
  output->SetFieldData(fieldData);

  auto patchIds =
    swm::bridge::newIdTypeArray("PatchId", layout.patchIds(input->GetNumberOfPoints()));
  output->GetPointData()->AddArray(patchIds);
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
void vtkWatermarkPatchFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PatchSize: " << this->PatchSize << "\n";
  os << indent << "MaximumNumberOfPatches: " << this->MaximumNumberOfPatches << "\n";
  os << indent << "SeedIds: " << this->SeedIds[0] << " " << this->SeedIds[1] << "\n";
}
