// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshDistortion.h"

#include "swmVTKBridge.h"
#include "vtkConnectivityResample.h"

#include "swm/metrics/MSDM2.h"
#include "swm/metrics/SurfaceDistance.h"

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

/// The distorted mesh with its per-vertex distance (and MSDM2) and the metrics as field data;
/// the table of port 1 lists the metrics again, one per row.
void writeMetrics(vtkPolyData* distorted,
  const std::vector<std::pair<std::string, double>>& metrics, const std::vector<double>& distance,
  const std::vector<double>* localMSDM2, vtkPolyData* output, vtkTable* table)
{
  using swm::bridge::newDoubleArray;
  output->ShallowCopy(distorted);
  auto points = vtkSmartPointer<vtkPointData>::New();
  points->ShallowCopy(distorted->GetPointData());
  points->AddArray(newDoubleArray("DistanceToReference", distance));
  if (localMSDM2)
  {
    points->SetScalars(newDoubleArray("MSDM2", *localMSDM2));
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
    fields->AddArray(newDoubleArray(metric.first.c_str(), { metric.second }));
    names->InsertNextValue(metric.first);
    values->InsertNextValue(metric.second);
  }
  output->SetFieldData(fields);
  table->Initialize();
  table->AddColumn(names);
  table->AddColumn(values);
}

} // namespace

//------------------------------------------------------------------------------
vtkMeshDistortion::vtkMeshDistortion()
  : vtkSpectralWatermarkAlgorithm("measure", "The measurement")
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
int vtkMeshDistortion::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

//------------------------------------------------------------------------------
int vtkMeshDistortion::GetInputPortKeptByOutput(int outputPort)
{
  return outputPort == 0 ? 1 : -1;
}

//------------------------------------------------------------------------------
int vtkMeshDistortion::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* distorted = vtkPolyData::GetData(inputVector[1], 0);
  if (!reference || !distorted)
  {
    return this->Fail("it needs a reference on port 0 and a distorted mesh on port 1");
  }
  swm::SurfaceMesh first;
  swm::SurfaceMesh second;
  if (!this->ReadSurface(reference, "reference", first) ||
    !this->ReadSurface(distorted, "distorted mesh", second))
  {
    return 0;
  }

  // Threads only: the distances are quick, and MSDM2 reports the progress.
  swm::Execution threads = swm::bridge::execution(this);
  threads.progress = nullptr;
  std::vector<std::pair<std::string, double>> metrics;
  swm::SurfaceDistanceOptions options;
  options.samplesPerTriangle = this->SamplesPerTriangle;
  options.execution = threads;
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
  const std::vector<double> distance = swm::distancesToSurface(second.points, first, threads);
  swm::MSDM2Result perceptual;
  if (this->ComputeMSDM2)
  {
    swm::MSDM2Options msdm;
    msdm.execution = swm::bridge::execution(this, 0.3, 1.0);
    perceptual = swm::msdm2(first, second, msdm);
    metrics.emplace_back("MSDM2", perceptual.distance);
  }

  writeMetrics(distorted, metrics, distance, this->ComputeMSDM2 ? &perceptual.local : nullptr,
    vtkPolyData::GetData(outputVector, 0), vtkTable::GetData(outputVector, 1));
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshDistortion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeMSDM2: " << (this->ComputeMSDM2 ? "On" : "Off") << "\n";
  os << indent << "SamplesPerTriangle: " << this->SamplesPerTriangle << "\n";
}
