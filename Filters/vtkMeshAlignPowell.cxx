#include "vtkMeshAlignPowell.h"

#include "swmReference.h"
#include "swmVTKBridge.h"

#include "swm/Alignment.h"
#include "swm/TriangleBVH.h"

#include "vtkCellData.h"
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

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkMeshAlignPowell);

namespace
{

vtkSmartPointer<vtkDoubleArray> matrixArray(
  const char* name, const std::vector<swm::Matrix4>& matrices)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  for (const swm::Matrix4& m : matrices)
  {
    for (const double v : m)
    {
      array->InsertNextValue(v);
    }
  }
  return array;
}

bool readMesh(vtkPolyData* mesh, const char* which, swm::SurfaceMesh& out, std::string& error)
{
  if (!mesh || mesh->GetNumberOfPoints() == 0)
  {
    error = std::string("the ") + which + " is empty";
    return false;
  }
  const std::string noPolygons = swm::bridge::describeMissingPolygons(mesh);
  if (!noPolygons.empty())
  {
    error = std::string("the ") + which + ": " + noPolygons;
    return false;
  }
  if (!swm::bridge::getFinitePoints(mesh, out.points, error))
  {
    error = std::string("in the ") + which + ", " + error;
    return false;
  }
  out.polygons = swm::bridge::getPolygons(mesh);
  return true;
}

} // namespace

//------------------------------------------------------------------------------
vtkMeshAlignPowell::vtkMeshAlignPowell()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
int vtkMeshAlignPowell::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    // Optional to the pipeline so that a GUI can connect the ports one at a time.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMeshAlignPowell::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* suspect = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!suspect || !reference)
  {
    vtkErrorMacro("Cannot align: it needs a suspect on port 0 and a reference on port 1.");
    return 0;
  }
  swm::SurfaceMesh suspectMesh;
  swm::SurfaceMesh referenceMesh;
  std::string error;
  if (!readMesh(suspect, "suspect", suspectMesh, error) ||
    !readMesh(reference, "reference", referenceMesh, error))
  {
    vtkErrorMacro("Cannot align: " << error << ".");
    return 0;
  }
  swm::bridge::ReferenceInfo patches;
  if (this->AlignPerPatch && !swm::bridge::readPatches(reference, patches, error))
  {
    vtkErrorMacro("Cannot align per patch: the reference " << error << ".");
    return 0;
  }

  swm::AlignmentOptions options;
  options.coarse = this->CoarseMode == INITIAL
    ? swm::AlignmentOptions::Coarse::Initial
    : (this->CoarseMode == NONE ? swm::AlignmentOptions::Coarse::None
                                : swm::AlignmentOptions::Coarse::Moments);
  std::copy(this->InitialTransform, this->InitialTransform + 16, options.initialTransform.begin());
  options.allowScaling = this->AllowScaling;
  options.maximumIterations = this->MaximumIterations;
  options.tolerance = this->Tolerance;
  options.numberOfSamples = this->NumberOfSamples;
  options.trimFraction = this->TrimFraction;
  options.searchRadius = this->SearchRadius;
  options.alignPerPatch = this->AlignPerPatch;
  swm::Execution execution;
  execution.threads = this->NumberOfThreads;
  execution.progress = [this](double fraction)
  { return swm::bridge::reportProgress(this, fraction); };

  swm::AlignmentResult result;
  try
  {
    const swm::TriangleBVH suspectSurface(suspectMesh.points, suspectMesh.polygons);
    const swm::TriangleBVH referenceSurface(referenceMesh.points, referenceMesh.polygons);
    result = swm::alignSurfaces(suspectMesh, suspectSurface, referenceMesh, referenceSurface,
      patches.patchIds, static_cast<swm::Index>(patches.centers.size()), options, execution);
  }
  catch (const swm::Aborted&)
  {
    return swm::bridge::finishAborted(this, outputVector, "Alignment");
  }
  catch (const swm::Error& e)
  {
    vtkErrorMacro("Cannot align: " << e.what() << ".");
    return 0;
  }

  output->ShallowCopy(suspect);
  auto moved = vtkSmartPointer<vtkPoints>::New();
  moved->SetDataTypeToDouble();
  moved->SetNumberOfPoints(suspect->GetNumberOfPoints());
  for (vtkIdType i = 0; i < suspect->GetNumberOfPoints(); ++i)
  {
    moved->SetPoint(i, swm::transformPoint(result.matrix, suspectMesh.points[i]).data());
  }
  output->SetPoints(moved);
  // Normals turn with the mesh.
  for (vtkDataSetAttributes* data : { static_cast<vtkDataSetAttributes*>(output->GetPointData()),
         static_cast<vtkDataSetAttributes*>(output->GetCellData()) })
  {
    vtkDataArray* normals = data->GetNormals();
    if (!normals || normals->GetNumberOfComponents() != 3)
    {
      continue;
    }
    auto turned = vtkSmartPointer<vtkDataArray>::Take(normals->NewInstance());
    turned->DeepCopy(normals);
    for (vtkIdType i = 0; i < turned->GetNumberOfTuples(); ++i)
    {
      double n[3];
      turned->GetTuple(i, n);
      const swm::Point3 v = swm::transformVector(result.matrix, { n[0], n[1], n[2] });
      const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (length > 0.0)
      {
        turned->SetTuple3(i, v[0] / length, v[1] / length, v[2] / length);
      }
    }
    data->SetNormals(turned);
  }
  auto fields = vtkSmartPointer<vtkFieldData>::New();
  fields->ShallowCopy(suspect->GetFieldData());
  fields->AddArray(matrixArray("AlignmentMatrix", { result.matrix }));
  auto errorArray = vtkSmartPointer<vtkDoubleArray>::New();
  errorArray->SetName("AlignmentError");
  errorArray->InsertNextValue(result.error);
  fields->AddArray(errorArray);
  auto hits = vtkSmartPointer<vtkDoubleArray>::New();
  hits->SetName("AlignmentHitFraction");
  hits->InsertNextValue(result.hitFraction);
  fields->AddArray(hits);
  if (this->AlignPerPatch)
  {
    fields->AddArray(matrixArray("PatchAlignmentMatrices", result.patchMatrices));
    auto patchErrors = vtkSmartPointer<vtkDoubleArray>::New();
    patchErrors->SetName("PatchAlignmentErrors");
    for (const double e : result.patchErrors)
    {
      patchErrors->InsertNextValue(e);
    }
    fields->AddArray(patchErrors);
  }
  output->SetFieldData(fields);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshAlignPowell::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* modes[] = { "Moments", "Initial", "None" };
  os << indent << "CoarseMode: " << modes[this->CoarseMode] << "\n";
  os << indent << "InitialTransform:";
  for (const double v : this->InitialTransform)
  {
    os << " " << v;
  }
  os << "\n";
  os << indent << "AllowScaling: " << (this->AllowScaling ? "On" : "Off") << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
  os << indent << "TrimFraction: " << this->TrimFraction << "\n";
  os << indent << "SearchRadius: " << this->SearchRadius << "\n";
  os << indent << "AlignPerPatch: " << (this->AlignPerPatch ? "On" : "Off") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
