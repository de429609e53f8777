// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpectralWatermarkAlgorithm.h"

#include "swmVTKBridge.h"

#include "swm/Types.h"

#include "vtkDataObject.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPolyData.h"
#include "vtkVersionMacros.h"

#include <new>

namespace
{
void emptyOutputs(vtkAlgorithm* algorithm, vtkInformationVector* outputVector)
{
  for (int port = 0; port < algorithm->GetNumberOfOutputPorts(); ++port)
  {
    if (vtkDataObject* output = vtkDataObject::GetData(outputVector, port))
    {
      output->Initialize();
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkSpectralWatermarkAlgorithm::vtkSpectralWatermarkAlgorithm(
  const char* action, const char* abortedWork)
  : Action(action)
  , AbortedWork(abortedWork)
{
  // The stage a progress display names while it runs (the command line's, for one).
  this->SetProgressText(action);
}

//------------------------------------------------------------------------------
vtkSpectralWatermarkAlgorithm::~vtkSpectralWatermarkAlgorithm() = default;

//------------------------------------------------------------------------------
int vtkSpectralWatermarkAlgorithm::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port > 0)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkSpectralWatermarkAlgorithm::ReportProgress(double fraction)
{
  this->UpdateProgress(fraction);
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 20220823)
  return !this->CheckAbort();
#else
  return !this->GetAbortExecute();
#endif
}

//------------------------------------------------------------------------------
vtkTypeBool vtkSpectralWatermarkAlgorithm::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The core throws on what it cannot do; nothing above RequestData() holds state to unwind.
  // A failed request leaves no partial output behind.
  try
  {
    return this->Superclass::ProcessRequest(request, inputVector, outputVector);
  }
  catch (const swm::Aborted&)
  {
    return this->FinishAborted(outputVector);
  }
  catch (const std::bad_alloc&)
  {
    emptyOutputs(this, outputVector);
    return this->Fail("there is not enough memory");
  }
  catch (const std::exception& e)
  {
    emptyOutputs(this, outputVector);
    return this->Fail(e.what());
  }
}

//------------------------------------------------------------------------------
int vtkSpectralWatermarkAlgorithm::Fail(const std::string& why)
{
  vtkErrorMacro("Cannot " << this->Action << ": " << why << ".");
  return 0;
}

//------------------------------------------------------------------------------
bool vtkSpectralWatermarkAlgorithm::ReadSurface(
  vtkPolyData* mesh, const char* role, swm::SurfaceMesh& surface)
{
  if (!mesh)
  {
    this->Fail(std::string("there is no ") + role);
    return false;
  }
  if (mesh->GetNumberOfPoints() == 0)
  {
    this->Fail(std::string("the ") + role + " is empty: it has no points" +
      (mesh->GetNumberOfPolys() == 0 ? " and no polygons" : ""));
    return false;
  }
  std::string why = swm::bridge::describeMissingPolygons(mesh);
  if (why.empty() && swm::bridge::getFinitePoints(mesh, surface.points, why))
  {
    surface.polygons = swm::bridge::getPolygons(mesh);
    why = swm::bridge::describeZeroArea(surface.points, surface.polygons);
  }
  if (!why.empty())
  {
    this->Fail(std::string("the ") + role + " is not a usable surface: " + why);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkSpectralWatermarkAlgorithm::FinishAborted(vtkInformationVector* outputVector)
{
  vtkWarningMacro(<< this->AbortedWork << " was aborted.");
  emptyOutputs(this, outputVector);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSpectralWatermarkAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
