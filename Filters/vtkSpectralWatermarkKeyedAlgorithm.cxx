// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpectralWatermarkKeyedAlgorithm.h"

#include "swm/watermark/KeyFile.h"

#include <exception>

#include "vtkMultiProcessController.h"

//------------------------------------------------------------------------------
vtkSpectralWatermarkKeyedAlgorithm::vtkSpectralWatermarkKeyedAlgorithm(
  const char* action, const char* abortedWork)
  : vtkSpectralWatermarkAlgorithm(action, abortedWork)
{
}

//------------------------------------------------------------------------------
vtkSpectralWatermarkKeyedAlgorithm::~vtkSpectralWatermarkKeyedAlgorithm()
{
  swm::wipe(this->Key);
  this->SetKeyFile(nullptr);
}

//------------------------------------------------------------------------------
void vtkSpectralWatermarkKeyedAlgorithm::SetKey(const char* key)
{
  swm::SecretKey wanted; // wiped when it goes, like every copy of the key made here
  wanted.value = key ? key : "";
  if (wanted.value == this->Key)
  {
    return;
  }
  // Overwrite the old key before its memory can be reused.
  swm::wipe(this->Key);
  this->Key = wanted.value;
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkSpectralWatermarkKeyedAlgorithm::ResolveKey(std::string& key)
{
  const bool fromFile = this->KeyFile && *this->KeyFile;
  if (fromFile && !this->Key.empty())
  {
    this->Fail("give the key once, as Key or as KeyFile, not both");
    return false;
  }
  if (!fromFile)
  {
    if (this->Key.empty())
    {
      this->Fail("no Key or KeyFile was set");
      return false;
    }
    key = this->Key;
    return true;
  }
  if (!this->GetWorkDistribution())
  {
    // An unreadable file throws swm::Error, which fails the request with its reason.
    key = swm::readKeyFile(this->KeyFile);
    return true;
  }
  // The ranks share the work, so they must all go on or all stop: rank 0 reads the file, which
  // the other ranks' nodes may not have, and sends the key or why there is none.
  std::string why;
  if (this->Controller->GetLocalProcessId() == 0)
  {
    try
    {
      key = swm::readKeyFile(this->KeyFile);
    }
    catch (const std::exception& e)
    {
      why = e.what();
    }
  }
  this->BroadcastFromRankZero(why);
  this->BroadcastFromRankZero(key);
  if (!why.empty())
  {
    this->Fail(why);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkSpectralWatermarkKeyedAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Key: " << (this->Key.empty() ? "(none)" : "(set, not shown)") << "\n";
  os << indent << "KeyFile: " << (this->KeyFile ? this->KeyFile : "(none)") << "\n";
}
