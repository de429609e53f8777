// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkWatermarkCarrier.h"

#include "swmVTKBridge.h"

#include "swm/mesh/Geometry.h"
#include "swm/multiresolution/Carrier.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkQuadricClustering.h"
#include "vtkQuadricDecimation.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkWatermarkCarrier);

namespace
{

/// Bins of the clustering grid at most (VTK keeps a quadric of 88 bytes for every bin, occupied
/// or not: about 1.4 GB at this count).
constexpr double MaximumClusteringBins = 16.0e6;

/**
 * Grid divisions under which about `occupiedBins` bins hold a piece of the surface: bins of
 * side sqrt(area / occupiedBins), coarser where the whole grid would pass
 * MaximumClusteringBins.
 */
std::array<int, 3> clusteringDivisions(const swm::SurfaceMesh& mesh, double occupiedBins)
{
  const double area = swm::surfaceArea(mesh.points, mesh.polygons);
  const swm::BoundingBox box = swm::boundingBox(mesh.points);
  double side = std::sqrt(area / occupiedBins);
  std::array<int, 3> divisions{};
  for (int pass = 0; pass < 8; ++pass)
  {
    double bins = 1.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      divisions[axis] =
        std::max(1, static_cast<int>(std::ceil((box.high[axis] - box.low[axis]) / side)));
      bins *= divisions[axis];
    }
    if (bins <= MaximumClusteringBins)
    {
      break;
    }
    side *= std::cbrt(bins / MaximumClusteringBins) * 1.01;
  }
  return divisions;
}

} // namespace

//------------------------------------------------------------------------------
vtkWatermarkCarrier::vtkWatermarkCarrier()
  : vtkSpectralWatermarkAlgorithm("make a carrier", "Making the carrier")
{
}

//------------------------------------------------------------------------------
bool vtkWatermarkCarrier::Simplifies(vtkIdType numberOfPoints, vtkIdType targetNumberOfPoints)
{
  return targetNumberOfPoints > 0 && numberOfPoints > 2 * targetNumberOfPoints;
}

//------------------------------------------------------------------------------
int vtkWatermarkCarrier::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  swm::SurfaceMesh mesh;
  if (!this->ReadSurface(input, "input", mesh))
  {
    return 0;
  }
  if (!Simplifies(input->GetNumberOfPoints(), this->TargetNumberOfPoints))
  {
    output->ShallowCopy(input);
    return 1;
  }

  // Only the surface is simplified: the input's arrays would not survive it. The decimation
  // takes triangles alone, and a scan's triangles are not copied to make them so.
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(input->GetPoints());
  surface->SetPolys(input->GetPolys());
  vtkSmartPointer<vtkPolyData> current = surface;
  std::string error;
  if (input->GetPolys()->IsHomogeneous() != 3)
  {
    auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
    triangles->SetInputData(surface);
    triangles->PassVertsOff();
    triangles->PassLinesOff();
    if (!swm::bridge::runInside(this, triangles, error))
    {
      return this->Fail(error);
    }
    current = triangles->GetOutput();
  }
  const double target = static_cast<double>(this->TargetNumberOfPoints);
  if (input->GetNumberOfPoints() > 4 * this->TargetNumberOfPoints)
  {
    auto clustering = vtkSmartPointer<vtkQuadricClustering>::New();
    clustering->SetInputData(current);
    clustering->AutoAdjustNumberOfDivisionsOff();
    const std::array<int, 3> divisions = clusteringDivisions(mesh, 2.0 * target);
    clustering->SetNumberOfDivisions(divisions[0], divisions[1], divisions[2]);
    clustering->CopyCellDataOff();
    if (!swm::bridge::runInside(this, clustering, error))
    {
      return this->Fail(error);
    }
    current = clustering->GetOutput();
  }
  if (!this->ReportProgress(0.4))
  {
    return this->FinishAborted(outputVector);
  }
  if (current->GetNumberOfPoints() > this->TargetNumberOfPoints)
  {
    auto decimation = vtkSmartPointer<vtkQuadricDecimation>::New();
    decimation->SetInputData(current);
    decimation->SetTargetReduction(
      1.0 - target / static_cast<double>(current->GetNumberOfPoints()));
    if (!swm::bridge::runInside(this, decimation, error))
    {
      return this->Fail(error);
    }
    current = decimation->GetOutput();
  }
  if (!this->ReportProgress(0.8))
  {
    return this->FinishAborted(outputVector);
  }

  std::vector<swm::Point3> points;
  if (!swm::bridge::getFinitePoints(current, points, error) || current->GetNumberOfPolys() == 0)
  {
    return this->Fail(
      "the simplification left no usable surface" + (error.empty() ? std::string() : ": " + error));
  }
  points = swm::projectOntoSurface(
    points, mesh.points, mesh.polygons, swm::bridge::execution(this, 0.8, 1.0));
  output->SetPolys(current->GetPolys());
  swm::bridge::setPoints(output, points, input->GetPoints()->GetDataType());
  auto fields = vtkSmartPointer<vtkFieldData>::New();
  fields->DeepCopy(input->GetFieldData());
  fields->AddArray(
    swm::bridge::newIdTypeArray("WatermarkCarrierOf", { input->GetNumberOfPoints() }));
  output->SetFieldData(fields);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkWatermarkCarrier::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetNumberOfPoints: " << this->TargetNumberOfPoints << "\n";
}
