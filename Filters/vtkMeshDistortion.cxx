#include "vtkMeshDistortion.h"

#include "swmReference.h"
#include "swmVTKBridge.h"
#include "vtkConnectivityResample.h"

#include "swm/MSDM2.h"
#include "swm/SurfaceDistance.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cmath>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkMeshDistortion);

namespace
{

vtkSmartPointer<vtkDoubleArray> pointArray(const char* name, const std::vector<double>& values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (size_t i = 0; i < values.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  return array;
}

} // namespace

//------------------------------------------------------------------------------
vtkMeshDistortion::vtkMeshDistortion()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkTable* vtkMeshDistortion::GetMetricsTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
int vtkMeshDistortion::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    // Optional to the pipeline, so that a GUI can connect the ports one at a time;
    // RequestData reports a missing mesh.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMeshDistortion::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

//------------------------------------------------------------------------------
int vtkMeshDistortion::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* distorted = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  if (!reference || !distorted)
  {
    vtkErrorMacro("Cannot measure: it needs a reference on port 0 and a distorted mesh on port 1.");
    return 0;
  }
  swm::SurfaceMesh first;
  swm::SurfaceMesh second;
  std::string error;
  const std::pair<vtkPolyData*, swm::SurfaceMesh*> meshes[] = { { reference, &first },
    { distorted, &second } };
  for (const auto& mesh : meshes)
  {
    const char* role = mesh.first == reference ? "reference" : "distorted mesh";
    const std::string noPolygons = swm::bridge::describeMissingPolygons(mesh.first);
    if (!noPolygons.empty())
    {
      vtkErrorMacro("Cannot measure: the " << role << " " << noPolygons << ".");
      return 0;
    }
    if (!swm::bridge::getFinitePoints(mesh.first, mesh.second->points, error))
    {
      vtkErrorMacro("Cannot measure: the " << role << " " << error << ".");
      return 0;
    }
    mesh.second->polygons = swm::bridge::getPolygons(mesh.first);
  }

  swm::Execution execution;
  execution.threads = this->NumberOfThreads;
  std::vector<std::pair<std::string, double>> metrics;
  std::vector<double> distance;
  swm::MSDM2Result perceptual;
  try
  {
    swm::SurfaceDistanceOptions options;
    options.samplesPerTriangle = this->SamplesPerTriangle;
    options.execution = execution;
    const swm::SurfaceDistance surface = swm::surfaceDistance(first, second, options);
    metrics.emplace_back("MRMS", surface.relativeMRMS());
    metrics.emplace_back("Hausdorff", surface.relativeHausdorff());
    metrics.emplace_back("MRMSAbsolute", surface.mrms());
    metrics.emplace_back("HausdorffAbsolute", surface.hausdorff());
    metrics.emplace_back("Diagonal", surface.diagonal);
    this->UpdateProgress(0.3);
    if (vtkConnectivityResample::HasSameCells(reference, distorted))
    {
      metrics.emplace_back("VertexSNR", swm::vertexSNR(first.points, second.points));
    }
    distance = swm::distancesToSurface(second.points, first, execution);
    if (this->ComputeMSDM2)
    {
      swm::MSDM2Options msdm;
      msdm.execution = execution;
      msdm.execution.progress = [this](double fraction)
      { return swm::bridge::reportProgress(this, 0.3 + 0.7 * fraction); };
      perceptual = swm::msdm2(first, second, msdm);
      metrics.emplace_back("MSDM2", perceptual.distance);
    }
  }
  catch (const swm::Aborted&)
  {
    return swm::bridge::finishAborted(this, outputVector, "The measurement");
  }
  catch (const swm::Error& e)
  {
    vtkErrorMacro("Cannot measure: " << e.what() << ".");
    return 0;
  }

  output->ShallowCopy(distorted);
  auto points = vtkSmartPointer<vtkPointData>::New();
  points->ShallowCopy(distorted->GetPointData());
  points->AddArray(pointArray("DistanceToReference", distance));
  if (this->ComputeMSDM2)
  {
    points->SetScalars(pointArray("MSDM2", perceptual.local));
  }
  output->GetPointData()->ShallowCopy(points);
  auto fields = vtkSmartPointer<vtkFieldData>::New();
  fields->ShallowCopy(distorted->GetFieldData());
  auto names = vtkSmartPointer<vtkStringArray>::New();
  names->SetName("Metric");
  auto values = vtkSmartPointer<vtkDoubleArray>::New();
  values->SetName("Value");
  for (const auto& metric : metrics)
  {
    fields->AddArray(pointArray(metric.first.c_str(), { metric.second }));
    names->InsertNextValue(metric.first);
    values->InsertNextValue(metric.second);
  }
  output->SetFieldData(fields);
  table->Initialize();
  table->AddColumn(names);
  table->AddColumn(values);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshDistortion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeMSDM2: " << (this->ComputeMSDM2 ? "On" : "Off") << "\n";
  os << indent << "SamplesPerTriangle: " << this->SamplesPerTriangle << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
