// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swmControllerDistribution.h"

#include "vtkMultiProcessController.h"

namespace swm
{
namespace bridge
{

ControllerDistribution::ControllerDistribution(vtkMultiProcessController* controller)
  : Controller(controller)
{
}

int ControllerDistribution::process() const
{
  return this->Controller->GetLocalProcessId();
}

int ControllerDistribution::processes() const
{
  return this->Controller->GetNumberOfProcesses();
}

std::vector<std::vector<char>> ControllerDistribution::allGather(
  const std::vector<char>& mine) const
{
  const int count = this->processes();
  const vtkIdType length = static_cast<vtkIdType>(mine.size());
  std::vector<vtkIdType> lengths(static_cast<size_t>(count), 0);
  std::vector<vtkIdType> offsets(static_cast<size_t>(count), 0);
  if (!this->Controller->AllGather(&length, lengths.data(), 1))
  {
    throw Error("the MPI ranks could not exchange their results");
  }
  vtkIdType total = 0;
  for (int p = 0; p < count; ++p)
  {
    offsets[p] = total;
    total += lengths[p];
  }
  std::vector<char> all(static_cast<size_t>(total));
  if (!this->Controller->AllGatherV(
        mine.data(), all.data(), length, lengths.data(), offsets.data()))
  {
    throw Error("the MPI ranks could not exchange their results");
  }
  std::vector<std::vector<char>> result(static_cast<size_t>(count));
  for (int p = 0; p < count; ++p)
  {
    result[p].assign(all.begin() + offsets[p], all.begin() + offsets[p] + lengths[p]);
  }
  return result;
}

} // namespace bridge
} // namespace swm
