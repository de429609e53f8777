// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_Parallel_h
#define swm_Parallel_h

#include "swm/Types.h"

#include <memory>
#include <vector>

namespace swm
{

/// Thrown on a process that meets, in a collective step, the end of a run that another process
/// left first: the reason is the other process's, which reports it.
class OtherProcessStopped : public Error
{
public:
  OtherProcessStopped()
    : Error("another process stopped before this step (it says why)")
  {
  }
};

/**
 * The processes that share a loop's indices (MPI ranks, for one), as one of them sees them.
 * The core knows no MPI; the VTK layer implements this with vtkMultiProcessController.
 */
class Distribution
{
public:
  virtual ~Distribution() = default;
  /// This process: 0 to processes() - 1.
  virtual int process() const = 0;
  /// How many processes there are.
  virtual int processes() const = 0;
  /// Collective: every process passes its bytes and gets every process's, in process order.
  virtual std::vector<std::vector<char>> allGather(const std::vector<char>& mine) const = 0;
};

/// How a long core routine runs.
struct Execution
{
  /// Worker threads; 0 uses every hardware thread. Results never depend on it.
  int threads = 0;
  /// Called from the calling thread as work completes; may ask to stop.
  ProgressFunction progress;
  /// The processes that distributedFor() spreads its indices over; none for this one alone.
  /// Results never depend on it.
  std::shared_ptr<const Distribution> distribution;
};

/**
 * Runs work(i) for i in [0, count) on a pool of threads, each index exactly once. Progress is
 * reported from the calling thread after each completed index; when it returns false, no new
 * index starts and swm::Aborted is thrown once running ones finish. The first exception thrown
 * by work is rethrown here. Each index must write only its own results, so that the outcome is
 * the same for any number of threads.
 */
void parallelFor(Index count, const Execution& execution, const std::function<void(Index)>& work);

/**
 * parallelFor() over [0, count) in chunks of `chunkSize` consecutive indices, one chunk per task:
 * for loops of many cheap indices (a point each), where a task per index would cost more in
 * scheduling and progress reports than the work. The same contract as parallelFor().
 */
void parallelForInChunks(
  Index count, Index chunkSize, const Execution& execution, const std::function<void(Index)>& work);

/// How work(i) of parallelForWithShares() tells how far it has got: the share of index i done
/// (0 to 1). It returns false once the run is to stop; the work should then throw swm::Aborted.
/// Only the thread that runs work(i) may call it.
using ShareReport = std::function<bool(double share)>;

/**
 * parallelFor() for a few long indices: work(i, report) tells through `report` how far index i
 * has got, and the calling thread passes the indices' summed shares on to execution.progress
 * about ten times a second, so that progress moves and an abort is seen while indices run.
 */
void parallelForWithShares(Index count, const Execution& execution,
  const std::function<void(Index, const ShareReport&)>& work);

/**
 * The process that runs each of `costs.size()` indices: the costliest first, each onto the
 * process with the least cost so far (the lower process on a tie, the lower index on equal
 * costs). Every process computes the same assignment.
 */
std::vector<int> assignToProcesses(const std::vector<double>& costs, int processes);

/**
 * parallelFor() over the processes of execution.distribution as well as over threads. Each
 * process runs work(i) for the indices assignToProcesses(costs) gives it; then pack(i) turns
 * each of its results into values, and every other process gets them in unpack(i, values). So
 * every process ends with every index's result, as if it had run them all, and the outcome is
 * the same for any number of processes as long as pack() and unpack() carry the results
 * exactly. Without a distribution, or with one process, it is parallelFor() alone.
 *
 * Collective: every process calls it with the same costs. A failure on any process while
 * working is thrown on all of them (swm::Error with the first failing process's message, or
 * swm::Aborted when they only aborted), so that they stay in step. One that meets a process
 * that has ended (finishCollectiveRun()) throws swm::Error. A failure while taking the others'
 * results in is this process's alone.
 */
void distributedFor(const std::vector<double>& costs, const Execution& execution,
  const std::function<void(Index)>& work, const std::function<std::vector<double>(Index)>& pack,
  const std::function<void(Index, const std::vector<double>&)>& unpack);

/// Collective over execution.distribution: whether `mine` is true on every process (`mine`
/// itself without a distribution). Throws swm::Error where distributedFor() does.
bool onEveryProcess(const Execution& execution, bool mine);

/// Collective over execution.distribution: process 0's `text`, on every process (`text` itself
/// without a distribution). Throws swm::Error where distributedFor() does.
std::string fromProcessZero(const Execution& execution, const std::string& text);

/**
 * Ends this process's part of a collective run over `distribution` (an MPI filter request): it
 * sends "ended" until every process has. Every process calls it once the run is over, failed or
 * not; so a process that fails before a collective call of distributedFor(), onEveryProcess()
 * or fromProcessZero() leaves no other waiting there: they meet its "ended", throw, and end too.
 */
void finishCollectiveRun(const Distribution& distribution);

/// The number of threads parallelFor() uses for `execution`.
int resolvedThreadCount(const Execution& execution);

} // namespace swm

#endif
