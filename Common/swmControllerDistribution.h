// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmControllerDistribution_h
#define swmControllerDistribution_h

#include "swm/Parallel.h"

#include "vtkSmartPointer.h"

class vtkMultiProcessController;

namespace swm
{
namespace bridge
{

/**
 * The core's swm::Distribution over the processes of a vtkMultiProcessController (pvbatch's
 * and pvserver's MPI ranks), so that swm::distributedFor() spreads a filter's patches over
 * them. allGather() is two of the controller's collective calls: the lengths, then the bytes.
 */
class ControllerDistribution : public Distribution
{
public:
  explicit ControllerDistribution(vtkMultiProcessController* controller);
  int process() const override;
  int processes() const override;
  std::vector<std::vector<char>> allGather(const std::vector<char>& mine) const override;

private:
  vtkSmartPointer<vtkMultiProcessController> Controller;
};

} // namespace bridge
} // namespace swm

#endif
