#include "vtkConnectivityResample.h"

#include "swmReference.h"
#include "swmVTKBridge.h"

#include "swm/Resampling.h"
#include "swm/TriangleBVH.h"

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

//------------------------------------------------------------------------------
vtkConnectivityResample::vtkConnectivityResample()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
int vtkConnectivityResample::FillInputPortInformation(int port, vtkInformation* info)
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
int vtkConnectivityResample::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* suspect = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!reference || !suspect)
  {
    vtkErrorMacro("Cannot resample: it needs a reference on port 0 and a suspect on port 1.");
    return 0;
  }
  std::string error = swm::bridge::describeMissingPolygons(reference);
  if (!error.empty())
  {
    vtkErrorMacro("Cannot resample: the reference: " << error << ".");
    return 0;
  }
  error = swm::bridge::describeMissingPolygons(suspect);
  if (!error.empty())
  {
    vtkErrorMacro("Cannot resample: the suspect: " << error << ".");
    return 0;
  }
  std::vector<swm::Point3> points;
  std::vector<swm::Point3> suspectPoints;
  if (!swm::bridge::getFinitePoints(reference, points, error) ||
    !swm::bridge::getFinitePoints(suspect, suspectPoints, error))
  {
    vtkErrorMacro("Cannot resample: " << error << ".");
    return 0;
  }
  // Without area there are no normals to cast along, and nothing to hit.
  const std::string referenceArea = swm::bridge::describeZeroArea(reference, points);
  const std::string suspectArea = swm::bridge::describeZeroArea(suspect, suspectPoints);
  if (!referenceArea.empty() || !suspectArea.empty())
  {
    vtkErrorMacro("Cannot resample: the "
      << (referenceArea.empty() ? "suspect: " + suspectArea : "reference: " + referenceArea)
      << ".");
    return 0;
  }

  // Per-patch corrections: from the globally aligned suspect into each patch's best frame.
  std::vector<swm::Index> patchIds;
  std::vector<swm::Matrix4> corrections;
  vtkDataArray* patchMatrices = suspect->GetFieldData()->GetArray("PatchAlignmentMatrices");
  vtkDataArray* globalMatrix = suspect->GetFieldData()->GetArray("AlignmentMatrix");
  if (patchMatrices && globalMatrix && globalMatrix->GetNumberOfValues() == 16)
  {
    swm::bridge::ReferenceInfo info;
    if (!swm::bridge::readPatches(reference, info, error) ||
      patchMatrices->GetNumberOfValues() != 16 * static_cast<vtkIdType>(info.centers.size()))
    {
      vtkErrorMacro("Cannot resample: the suspect has per-patch alignment matrices, but they do "
                    "not match the reference's patches.");
      return 0;
    }
    swm::Matrix4 global;
    for (int k = 0; k < 16; ++k)
    {
      global[k] = globalMatrix->GetComponent(
        k / globalMatrix->GetNumberOfComponents(), k % globalMatrix->GetNumberOfComponents());
    }
    const swm::Matrix4 undoGlobal = swm::inverse(global);
    for (size_t p = 0; p < info.centers.size(); ++p)
    {
      swm::Matrix4 m;
      for (int k = 0; k < 16; ++k)
      {
        const vtkIdType index = static_cast<vtkIdType>(16 * p + k);
        m[k] = patchMatrices->GetComponent(index / patchMatrices->GetNumberOfComponents(),
          static_cast<int>(index % patchMatrices->GetNumberOfComponents()));
      }
      corrections.push_back(swm::multiply(m, undoGlobal));
    }
    patchIds = std::move(info.patchIds);
  }

  swm::ResampleResult result;
  try
  {
    const swm::TriangleBVH surface(suspectPoints, swm::bridge::getPolygons(suspect));
    swm::Execution execution;
    execution.threads = this->NumberOfThreads;
    execution.progress = [this](double fraction)
    { return swm::bridge::reportProgress(this, fraction); };
    result = swm::resampleAlongNormals(points, swm::bridge::getPolygons(reference), surface,
      this->SearchRadius * reference->GetLength(), patchIds, corrections, execution);
  }
  catch (const swm::Aborted&)
  {
    return swm::bridge::finishAborted(this, outputVector, "Resampling");
  }
  catch (const swm::Error& e)
  {
    vtkErrorMacro("Cannot resample: " << e.what() << ".");
    return 0;
  }

  output->CopyStructure(reference);
  auto resampled = vtkSmartPointer<vtkPoints>::New();
  resampled->SetDataTypeToDouble();
  resampled->SetNumberOfPoints(reference->GetNumberOfPoints());
  auto hit = vtkSmartPointer<vtkUnsignedCharArray>::New();
  hit->SetName("ResampleHit");
  hit->SetNumberOfValues(reference->GetNumberOfPoints());
  auto distance = vtkSmartPointer<vtkDoubleArray>::New();
  distance->SetName("ResampleDistance");
  distance->SetNumberOfValues(reference->GetNumberOfPoints());
  for (vtkIdType i = 0; i < reference->GetNumberOfPoints(); ++i)
  {
    resampled->SetPoint(i, result.points[i].data());
    hit->SetValue(i, result.hit[i]);
    distance->SetValue(i, result.distance[i]);
  }
  output->SetPoints(resampled);
  output->GetPointData()->AddArray(hit);
  output->GetPointData()->AddArray(distance);
  output->GetPointData()->SetActiveScalars("ResampleDistance");
  auto fields = vtkSmartPointer<vtkFieldData>::New();
  fields->ShallowCopy(suspect->GetFieldData());
  output->SetFieldData(fields);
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
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
