// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshFileWriter.h"

#include "swmMeshFormats.h"
#include "swmVTKBridge.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

vtkStandardNewMacro(vtkMeshFileWriter);

namespace
{
namespace fs = std::filesystem;

// Test-only: with SWM_TEST_PAUSE_WRITE=<step>:<file name>, the write of that file stops at
// `step` ("created": the temporary file is empty; "written": it is complete but not yet renamed),
// says so on stderr and waits, so that a test can kill the process at a known moment.
void pauseForTest(const char* step, const fs::path& target, const fs::path& temporary)
{
  const char* request = std::getenv("SWM_TEST_PAUSE_WRITE");
  if (!request || std::string(request) != std::string(step) + ":" + target.filename().string())
  {
    return;
  }
  std::cerr << "swm-test: paused " << step << " " << temporary.string() << std::endl;
  std::this_thread::sleep_for(std::chrono::seconds(60));
}
} // namespace

//------------------------------------------------------------------------------
vtkMeshFileWriter::vtkMeshFileWriter()
{
  this->SetProgressText("write");
}

//------------------------------------------------------------------------------
vtkMeshFileWriter::~vtkMeshFileWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
bool vtkMeshFileWriter::IsSupportedFileName(const char* fileName)
{
  return fileName && swm::bridge::meshFormatOf(fileName) != nullptr;
}

//------------------------------------------------------------------------------
std::string vtkMeshFileWriter::GetSupportedExtensions()
{
  return swm::bridge::meshExtensions();
}

//------------------------------------------------------------------------------
vtkPolyData* vtkMeshFileWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

//------------------------------------------------------------------------------
int vtkMeshFileWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshFileWriter::WriteData()
{
  const swm::bridge::MeshFormat* format = this->CheckTarget();
  if (!format)
  {
    return;
  }
  const fs::path target(this->FileName);
  const fs::path temporary = this->CreateTemporary(target);
  if (temporary.empty())
  {
    return;
  }
  pauseForTest("created", target, temporary);
  if (this->WriteTemporary(*format, temporary))
  {
    pauseForTest("written", target, temporary);
    this->MoveIntoPlace(temporary, target);
  }
}

//------------------------------------------------------------------------------
const swm::bridge::MeshFormat* vtkMeshFileWriter::CheckTarget()
{
  if (!this->GetInput())
  {
    vtkErrorMacro("No polygonal input to write.");
    return nullptr;
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName was set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return nullptr;
  }
  const swm::bridge::MeshFormat* format = swm::bridge::meshFormatOf(this->FileName);
  if (!format)
  {
    vtkErrorMacro("Cannot write " << this->FileName << ": the extension '"
                                  << swm::bridge::lowercaseExtension(this->FileName)
                                  << "' is none of " << swm::bridge::meshExtensions() << ".");
    this->SetErrorCode(vtkErrorCode::UnrecognizedFileTypeError);
    return nullptr;
  }
  const fs::path target(this->FileName);
  std::error_code status;
  if (fs::is_directory(target, status))
  {
    vtkErrorMacro("Cannot write " << this->FileName << ": it is a directory.");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return nullptr;
  }
  if (!this->Overwrite && fs::exists(target, status))
  {
    vtkErrorMacro("Not writing " << this->FileName << ": the file exists.");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return nullptr;
  }
  return format;
}

//------------------------------------------------------------------------------
fs::path vtkMeshFileWriter::CreateTemporary(const fs::path& target)
{
  // A unique temporary name in the destination folder, so that the rename is atomic. It keeps
  // the extension, since some writers (PLY) append theirs to names that lack it.
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string pattern =
    (folder / ("." + target.stem().string() + ".XXXXXX" + target.extension().string())).string();
  const int descriptor =
    mkstemps(pattern.data(), static_cast<int>(target.extension().string().size()));
  if (descriptor < 0)
  {
    vtkErrorMacro(
      "Cannot write " << this->FileName << ": cannot create a file in " << folder.string() << ".");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return {};
  }
  close(descriptor);
  return fs::path(pattern);
}

//------------------------------------------------------------------------------
bool vtkMeshFileWriter::WriteTemporary(
  const swm::bridge::MeshFormat& format, const fs::path& temporary)
{
  std::string errors;
  vtkSmartPointer<vtkAlgorithm> writer = format.writer(this->GetInput(), temporary.c_str());
  const bool written = swm::bridge::runInside(this, writer, errors);
  if (written && writer->GetErrorCode() == vtkErrorCode::NoError)
  {
    return true;
  }
  std::error_code status;
  fs::remove(temporary, status);
  vtkErrorMacro(
    "Cannot write " << this->FileName << ": " << (written ? "the writer failed." : errors));
  this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  return false;
}

//------------------------------------------------------------------------------
void vtkMeshFileWriter::MoveIntoPlace(const fs::path& temporary, const fs::path& target)
{
  // Keep the permissions a new file would get, not mkstemp's owner-only ones.
  const mode_t mask = umask(0);
  umask(mask);
  std::error_code status;
  fs::permissions(temporary, static_cast<fs::perms>(0666 & ~mask), status);
  fs::rename(temporary, target, status);
  if (status)
  {
    const std::string reason = status.message();
    fs::remove(temporary, status);
    vtkErrorMacro("Cannot write " << this->FileName << ": " << reason << ".");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

//------------------------------------------------------------------------------
void vtkMeshFileWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Overwrite: " << (this->Overwrite ? "On" : "Off") << "\n";
}
