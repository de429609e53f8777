// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshFileReader.h"

#include "swmMeshFormats.h"
#include "swmPLYCheck.h"
#include "swmVTKBridge.h"

#include "vtkCellArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <filesystem>
#include <string>
#include <utility>

vtkStandardNewMacro(vtkMeshFileReader);

//------------------------------------------------------------------------------
vtkMeshFileReader::vtkMeshFileReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetProgressText("read");
}

//------------------------------------------------------------------------------
vtkMeshFileReader::~vtkMeshFileReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
bool vtkMeshFileReader::IsSupportedFileName(const char* fileName)
{
  return fileName && swm::bridge::meshFormatOf(fileName) != nullptr;
}

//------------------------------------------------------------------------------
std::string vtkMeshFileReader::GetSupportedExtensions()
{
  return swm::bridge::meshExtensions();
}

//------------------------------------------------------------------------------
int vtkMeshFileReader::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName was set.");
    return 0;
  }
  std::error_code status;
  const auto type = std::filesystem::status(this->FileName, status).type();
  if (type == std::filesystem::file_type::not_found)
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": no such file.");
    return 0;
  }
  if (type == std::filesystem::file_type::directory)
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": it is a directory.");
    return 0;
  }
  if (type != std::filesystem::file_type::regular)
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": it is not a regular file.");
    return 0;
  }
  const std::string extension = swm::bridge::lowercaseExtension(this->FileName);
  const swm::bridge::MeshFormat* format = swm::bridge::meshFormatOf(this->FileName);
  if (!format)
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": the extension '" << extension
                                 << "' is none of " << swm::bridge::meshExtensions() << ".");
    return 0;
  }
  vtkSmartPointer<vtkAlgorithm> reader = format->reader(this->FileName);

  if (extension == ".ply")
  {
    std::string problem;
    if (!swm::bridge::checkPLYFile(this->FileName, problem))
    {
      vtkErrorMacro("Cannot read " << this->FileName << ": " << problem << ".");
      return 0;
    }
  }

  std::string errors;
  if (!swm::bridge::runInside(this, reader, errors))
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": " << errors);
    return 0;
  }
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!mesh)
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": it holds no polygonal data set.");
    return 0;
  }
  if (mesh->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": the file holds no points.");
    return 0;
  }
  const std::string badIndex = swm::bridge::describeBadCellIndex(mesh);
  if (!badIndex.empty())
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": " << badIndex << ".");
    return 0;
  }
  output->ShallowCopy(mesh);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
