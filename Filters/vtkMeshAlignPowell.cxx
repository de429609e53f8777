// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshAlignPowell.h"

#include "swmReference.h"
#include "swmVTKBridge.h"

#include "swm/alignment/Alignment.h"
#include "swm/mesh/TriangleBVH.h"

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

// CoarseMode is the core's coarse step as a number, both ways.
static_assert(
  static_cast<int>(swm::AlignmentOptions::Coarse::Moments) == vtkMeshAlignPowell::MOMENTS &&
    static_cast<int>(swm::AlignmentOptions::Coarse::Initial) == vtkMeshAlignPowell::INITIAL &&
    static_cast<int>(swm::AlignmentOptions::Coarse::None) == vtkMeshAlignPowell::NONE,
  "CoarseModes follows swm::AlignmentOptions::Coarse");

namespace
{

/// Turns the normals of `data` (point or cell data) with the mesh, keeping them unit vectors.
void turnNormals(vtkDataSetAttributes* data, const swm::Matrix4& matrix)
{
  vtkDataArray* normals = data->GetNormals();
  if (!normals || normals->GetNumberOfComponents() != 3)
  {
    return;
  }
  auto turned = vtkSmartPointer<vtkDataArray>::Take(normals->NewInstance());
  turned->DeepCopy(normals);
  for (vtkIdType i = 0; i < turned->GetNumberOfTuples(); ++i)
  {
    double n[3];
    turned->GetTuple(i, n);
    const swm::Point3 v = swm::transformVector(matrix, { n[0], n[1], n[2] });
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (length > 0.0)
    {
      turned->SetTuple3(i, v[0] / length, v[1] / length, v[2] / length);
    }
  }
  data->SetNormals(turned);
}

/// The suspect moved into the reference's frame, with the fit's matrices and errors as field
/// data.
void writeAligned(vtkPolyData* suspect, const std::vector<swm::Point3>& points,
  const swm::AlignmentResult& result, bool perPatch, vtkPolyData* output)
{
  vtkFieldData* fields = swm::bridge::copyWithOwnFieldData(output, suspect);
  std::vector<swm::Point3> moved(points.size());
  for (size_t i = 0; i < points.size(); ++i)
  {
    moved[i] = swm::transformPoint(result.matrix, points[i]);
  }
  swm::bridge::setPoints(output, moved);
  turnNormals(output->GetPointData(), result.matrix);
  turnNormals(output->GetCellData(), result.matrix);
  using swm::bridge::newDoubleArray;
  fields->AddArray(swm::bridge::newMatrixArray("AlignmentMatrix", { result.matrix }));
  fields->AddArray(newDoubleArray("AlignmentError", { result.error }));
  fields->AddArray(newDoubleArray("AlignmentHitFraction", { result.hitFraction }));
  fields->AddArray(newDoubleArray("AlignmentInlierFraction", { result.suspectInlierFraction }));
  fields->AddArray(newDoubleArray("AlignmentOverlap", { result.overlap }));
  fields->AddArray(newDoubleArray("AlignmentEquation9Error", { result.equation9Error }));
  fields->AddArray(
    newDoubleArray("AlignmentEquation9HitFraction", { result.equation9HitFraction }));
  fields->AddArray(
    newDoubleArray("AlignmentTrusted", { swm::alignmentTrusted(result) ? 1.0 : 0.0 }));
  if (perPatch)
  {
    fields->AddArray(swm::bridge::newMatrixArray("PatchAlignmentMatrices", result.patchMatrices));
    fields->AddArray(newDoubleArray("PatchAlignmentErrors", result.patchErrors));
  }
}

} // namespace

//------------------------------------------------------------------------------
vtkMeshAlignPowell::vtkMeshAlignPowell()
  : vtkSpectralWatermarkAlgorithm("align", "Alignment")
{
  this->SetNumberOfInputPorts(2);
  // The defaults are stated once, by the core.
  const swm::AlignmentOptions defaults;
  this->CoarseMode = static_cast<int>(defaults.coarse);
  std::copy(
    defaults.initialTransform.begin(), defaults.initialTransform.end(), this->InitialTransform);
  this->AllowScaling = defaults.allowScaling;
  this->MaximumIterations = defaults.maximumIterations;
  this->Tolerance = defaults.tolerance;
  this->NumberOfSamples = static_cast<int>(defaults.numberOfSamples);
  this->TrimFraction = defaults.trimFraction;
  this->SearchRadius = defaults.searchRadius;
  this->AlignPerPatch = defaults.alignPerPatch;
}

//------------------------------------------------------------------------------
int vtkMeshAlignPowell::GetInputPortKeptByOutput(int outputPort)
{
  return outputPort == 0 ? 0 : -1;
}

//------------------------------------------------------------------------------
int vtkMeshAlignPowell::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* suspect = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[1], 0);
  if (!suspect || !reference)
  {
    return this->Fail("it needs a suspect on port 0 and a reference on port 1");
  }
  swm::SurfaceMesh suspectMesh;
  swm::SurfaceMesh referenceMesh;
  if (!this->ReadSurface(suspect, "suspect", suspectMesh) ||
    !this->ReadSurface(reference, "reference", referenceMesh))
  {
    return 0;
  }
  swm::Departures departures = swm::Departures::all();
  std::string error;
  if (!swm::bridge::resolveDepartures(
        this->Method, this->PaperChoices, reference, departures, error))
  {
    return this->Fail(error);
  }
  const bool perPatch = this->AlignPerPatch || !departures.has(swm::Departure::GlobalAlignment);
  swm::bridge::ReferenceInfo patches;
  if (perPatch && !swm::bridge::readPatches(reference, patches, error))
  {
    return this->Fail("per patch: the reference " + error);
  }

  swm::AlignmentOptions options;
  options.coarse = static_cast<swm::AlignmentOptions::Coarse>(this->CoarseMode);
  std::copy(this->InitialTransform, this->InitialTransform + 16, options.initialTransform.begin());
  options.allowScaling = this->AllowScaling;
  options.maximumIterations = this->MaximumIterations;
  options.tolerance = this->Tolerance;
  options.numberOfSamples = this->NumberOfSamples;
  options.trimFraction = this->TrimFraction;
  options.searchRadius = this->SearchRadius;
  options.alignPerPatch = perPatch;
  options.objective = departures.has(swm::Departure::TrimmedSquares)
    ? swm::AlignmentOptions::Objective::TrimmedSquares
    : swm::AlignmentOptions::Objective::Equation9;
  const swm::TriangleBVH suspectSurface(suspectMesh.points, suspectMesh.polygons);
  const swm::TriangleBVH referenceSurface(referenceMesh.points, referenceMesh.polygons);
  const swm::AlignmentResult result = swm::alignSurfaces(suspectMesh, suspectSurface, referenceMesh,
    referenceSurface, patches.patchIds, static_cast<swm::Index>(patches.centers.size()), options,
    swm::bridge::execution(this));

  writeAligned(
    suspect, suspectMesh.points, result, perPatch, vtkPolyData::GetData(outputVector, 0));
  return 1;
}

//------------------------------------------------------------------------------
vtkMeshAlignPowell::~vtkMeshAlignPowell()
{
  this->SetPaperChoices(nullptr);
}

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
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "PaperChoices: " << (this->PaperChoices ? this->PaperChoices : "(none)") << "\n";
}
