// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swmControllerDistribution.h"

#include "vtkMultiProcessController.h"

#include <algorithm>
#include <limits>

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
  if (!this->Controller->AllGather(&length, lengths.data(), 1))
  {
    throw Error("the MPI ranks could not exchange their results");
  }
  std::vector<std::vector<char>> result(static_cast<size_t>(count));
  vtkIdType longest = 0;
  for (int p = 0; p < count; ++p)
  {
    result[p].resize(static_cast<size_t>(lengths[p]));
    longest = std::max(longest, lengths[p]);
  }
  // MPI counts bytes in an int: the bytes go in rounds of which every rank's share is at most
  // INT_MAX / (2 x ranks), so that no round's total reaches INT_MAX.
  const vtkIdType round = std::max<vtkIdType>(1, std::numeric_limits<int>::max() / (2 * count));
  std::vector<vtkIdType> sizes(static_cast<size_t>(count));
  std::vector<vtkIdType> offsets(static_cast<size_t>(count));
  std::vector<char> received;
  for (vtkIdType start = 0; start < longest; start += round)
  {
    vtkIdType total = 0;
    for (int p = 0; p < count; ++p)
    {
      sizes[p] = std::clamp<vtkIdType>(lengths[p] - start, 0, round);
      offsets[p] = total;
      total += sizes[p];
    }
    received.resize(static_cast<size_t>(total));
    const vtkIdType sending = sizes[this->process()];
    if (!this->Controller->AllGatherV(mine.data() + (sending > 0 ? start : 0), received.data(),
          sending, sizes.data(), offsets.data()))
    {
      throw Error("the MPI ranks could not exchange their results");
    }
    for (int p = 0; p < count; ++p)
    {
      if (sizes[p] > 0)
      {
        std::copy(received.begin() + offsets[p], received.begin() + offsets[p] + sizes[p],
          result[p].begin() + start);
      }
    }
  }
  return result;
}

} // namespace bridge
} // namespace swm
