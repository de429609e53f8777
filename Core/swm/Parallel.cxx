// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/Parallel.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <mutex>
#include <new>
#include <numeric>
#include <thread>
#include <vector>

namespace swm
{

int resolvedThreadCount(const Execution& execution)
{
  if (execution.threads > 0)
  {
    return execution.threads;
  }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

namespace
{

using Clock = std::chrono::steady_clock;
/// How often progress is sampled while indices that report their shares run.
constexpr auto ReportInterval = std::chrono::milliseconds(100);

/// runIndices() on one thread, the calling one: progress between indices and, when an index
/// reports its share, at most every ReportInterval within it.
void runOnCallingThread(Index count, const Execution& execution,
  const std::function<void(Index, const ShareReport&)>& work)
{
  bool aborted = false;
  auto lastReport = Clock::now();
  double reported = 0.0;
  for (Index i = 0; i < count && !aborted; ++i)
  {
    const ShareReport report = [&](double share)
    {
      if (!aborted && execution.progress && Clock::now() - lastReport >= ReportInterval)
      {
        lastReport = Clock::now();
        reported = std::max(reported, (i + std::clamp(share, 0.0, 1.0)) / count);
        aborted = !execution.progress(reported);
      }
      return !aborted;
    };
    work(i, report);
    if (!aborted && execution.progress && !execution.progress(static_cast<double>(i + 1) / count))
    {
      aborted = true;
    }
  }
  if (aborted)
  {
    throw Aborted();
  }
}

/// What runIndices()'s workers and the calling thread share.
struct IndexRun
{
  IndexRun(Index count, bool polled)
    : Count(count)
    , Polled(polled)
    , Shares(polled ? count : 0)
  {
    for (std::atomic<double>& share : this->Shares)
    {
      share = 0.0;
    }
  }

  /// A worker: takes the next index until none is left or the run stops.
  void work(const std::function<void(Index, const ShareReport&)>& body)
  {
    while (!this->Stop.load())
    {
      const Index i = this->Next.fetch_add(1);
      if (i >= this->Count)
      {
        break;
      }
      const ShareReport report = [this, i](double share)
      {
        if (this->Polled)
        {
          this->Shares[i] = std::clamp(share, 0.0, 1.0);
        }
        return !this->Stop.load();
      };
      try
      {
        body(i, report);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(this->Mutex);
        if (!this->Failure)
        {
          this->Failure = std::current_exception();
        }
        this->Stop = true;
      }
      {
        std::lock_guard<std::mutex> lock(this->Mutex);
        if (this->Polled)
        {
          this->Shares[i] = 1.0;
        }
        ++this->Completed;
      }
      this->Changed.notify_one();
    }
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      ++this->Finished;
    }
    this->Changed.notify_one();
  }

  /// The indices done: those completed, and with `Polled` the shares of those running.
  double done() const
  {
    if (!this->Polled)
    {
      return static_cast<double>(this->Completed);
    }
    double sum = 0.0;
    for (const std::atomic<double>& share : this->Shares)
    {
      sum += share.load();
    }
    return sum;
  }

  const Index Count;
  const bool Polled;
  std::atomic<Index> Next{ 0 };
  std::atomic<bool> Stop{ false };
  std::vector<std::atomic<double>> Shares;
  std::mutex Mutex;
  std::condition_variable Changed;
  Index Completed = 0;
  int Finished = 0;
  std::exception_ptr Failure;
};

/**
 * The calling thread's part of runIndices() while the workers run: reports progress as indices
 * complete and, with `Polled`, every ReportInterval (also unchanged, so that an abort is seen
 * while nothing completes). Returns false when the progress function asked to stop.
 */
bool superviseProgress(IndexRun& run, const Execution& execution, int threads)
{
  Index reported = 0;
  double reportedDone = 0.0;
  std::unique_lock<std::mutex> lock(run.Mutex);
  for (;;)
  {
    const auto ready = [&] { return run.Completed > reported || run.Finished == threads; };
    const bool woken = run.Polled ? run.Changed.wait_for(lock, ReportInterval, ready)
                                  : (run.Changed.wait(lock, ready), true);
    if (woken && run.Completed == reported && run.Finished == threads)
    {
      return true;
    }
    const bool completedMore = run.Completed > reported;
    reported = run.Completed;
    const double done = std::max(reportedDone, run.done());
    if (execution.progress && !run.Failure && !run.Stop && (completedMore || run.Polled))
    {
      reportedDone = done;
      lock.unlock();
      const bool goOn = execution.progress(done / run.Count);
      lock.lock();
      if (!goOn)
      {
        run.Stop = true;
        return false;
      }
    }
  }
}

/// The loop of parallelFor() and parallelForWithShares(); with `polled`, progress also counts
/// the shares that running indices report, and is sampled every ReportInterval.
void runIndices(Index count, const Execution& execution,
  const std::function<void(Index, const ShareReport&)>& work, bool polled)
{
  if (count <= 0)
  {
    return;
  }
  const int threads = static_cast<int>(std::min<Index>(resolvedThreadCount(execution), count));
  if (threads == 1)
  {
    runOnCallingThread(count, execution, work);
    return;
  }
  IndexRun run(count, polled);
  bool aborted = false;
  std::vector<std::thread> pool;
  try
  {
    for (int t = 0; t < threads; ++t)
    {
      pool.emplace_back([&run, &work] { run.work(work); });
    }
    aborted = !superviseProgress(run, execution, threads);
  }
  catch (...)
  {
    // A thread that did not start, or a progress function that threw: no worker may outlive
    // the run.
    run.Stop = true;
    for (std::thread& t : pool)
    {
      t.join();
    }
    throw;
  }
  for (std::thread& t : pool)
  {
    t.join();
  }
  if (run.Failure)
  {
    std::rethrow_exception(run.Failure);
  }
  if (aborted)
  {
    throw Aborted();
  }
}

} // namespace

void parallelFor(Index count, const Execution& execution, const std::function<void(Index)>& work)
{
  runIndices(
    count, execution, [&](Index i, const ShareReport&) { work(i); }, false);
}

void parallelForInChunks(
  Index count, Index chunkSize, const Execution& execution, const std::function<void(Index)>& work)
{
  chunkSize = std::max<Index>(1, chunkSize);
  parallelFor((count + chunkSize - 1) / chunkSize, execution,
    [&](Index chunk)
    {
      const Index end = std::min(count, (chunk + 1) * chunkSize);
      for (Index i = chunk * chunkSize; i < end; ++i)
      {
        work(i);
      }
    });
}

void parallelForWithShares(Index count, const Execution& execution,
  const std::function<void(Index, const ShareReport&)>& work)
{
  runIndices(count, execution, work, true);
}

std::vector<int> assignToProcesses(const std::vector<double>& costs, int processes)
{
  if (processes < 1)
  {
    throw Error("there must be at least one process");
  }
  std::vector<size_t> order(costs.size());
  std::iota(order.begin(), order.end(), size_t{ 0 });
  std::stable_sort(
    order.begin(), order.end(), [&](size_t a, size_t b) { return costs[a] > costs[b]; });
  std::vector<double> load(static_cast<size_t>(processes), 0.0);
  std::vector<int> owner(costs.size(), 0);
  for (const size_t i : order)
  {
    const auto least = std::min_element(load.begin(), load.end());
    owner[i] = static_cast<int>(least - load.begin());
    *least += costs[i];
  }
  return owner;
}

namespace
{
/// What a process's message in a collective call says; its first byte.
enum class Outcome : char
{
  Done = 0,
  Aborted = 1,
  Failed = 2,
  /// The process has left the collective run (finishCollectiveRun()).
  Ended = 3
};

void append(std::vector<char>& bytes, const void* data, size_t size)
{
  if (size > 0)
  {
    const char* begin = static_cast<const char*>(data);
    bytes.insert(bytes.end(), begin, begin + size);
  }
}

/// Reads the bytes another process wrote with append(); throws on a message cut short.
class Reader
{
public:
  explicit Reader(const std::vector<char>& bytes)
    : Bytes(bytes)
  {
  }
  void read(void* data, size_t size)
  {
    if (size > this->Bytes.size() - this->Offset)
    {
      throw Error("a process sent fewer results than its share of the work");
    }
    if (size > 0)
    {
      std::memcpy(data, this->Bytes.data() + this->Offset, size);
    }
    this->Offset += size;
  }

private:
  const std::vector<char>& Bytes;
  size_t Offset = 0;
};

Outcome outcomeOf(const std::vector<char>& message)
{
  return message.empty() ? Outcome::Failed : static_cast<Outcome>(message[0]);
}

/// Every process's message; throws, so that this process ends too, when another has ended.
std::vector<std::vector<char>> exchange(
  const Distribution& distribution, const std::vector<char>& message)
{
  std::vector<std::vector<char>> all = distribution.allGather(message);
  if (static_cast<int>(all.size()) != distribution.processes())
  {
    throw Error("the processes could not exchange their results");
  }
  for (const std::vector<char>& theirs : all)
  {
    if (outcomeOf(theirs) == Outcome::Ended)
    {
      throw OtherProcessStopped();
    }
  }
  return all;
}

std::string describe(const std::exception_ptr& failure)
{
  try
  {
    std::rethrow_exception(failure);
  }
  catch (const std::bad_alloc&)
  {
    return "there is not enough memory";
  }
  catch (const std::exception& e)
  {
    return e.what();
  }
  catch (...)
  {
    return "an unknown failure";
  }
}
} // namespace

bool onEveryProcess(const Execution& execution, bool mine)
{
  const Distribution* distribution = execution.distribution.get();
  if (!distribution || distribution->processes() <= 1)
  {
    return mine;
  }
  const std::vector<char> message{ static_cast<char>(Outcome::Done), static_cast<char>(mine) };
  bool all = true;
  for (const std::vector<char>& theirs : exchange(*distribution, message))
  {
    all = all && theirs.size() == 2 && theirs[1] != 0;
  }
  return all;
}

std::string fromProcessZero(const Execution& execution, const std::string& text)
{
  const Distribution* distribution = execution.distribution.get();
  if (!distribution || distribution->processes() <= 1)
  {
    return text;
  }
  std::vector<char> message(1, static_cast<char>(Outcome::Done));
  if (distribution->process() == 0)
  {
    append(message, text.data(), text.size());
  }
  const std::vector<std::vector<char>> all = exchange(*distribution, message);
  return std::string(all[0].begin() + 1, all[0].end());
}

void finishCollectiveRun(const Distribution& distribution)
{
  if (distribution.processes() <= 1)
  {
    return;
  }
  const std::vector<char> ended(1, static_cast<char>(Outcome::Ended));
  for (;;)
  {
    const std::vector<std::vector<char>> all = distribution.allGather(ended);
    bool everyOne = static_cast<int>(all.size()) == distribution.processes();
    for (const std::vector<char>& theirs : all)
    {
      everyOne = everyOne && outcomeOf(theirs) == Outcome::Ended;
    }
    if (everyOne)
    {
      return;
    }
  }
}

void distributedFor(const std::vector<double>& costs, const Execution& execution,
  const std::function<void(Index)>& work, const std::function<std::vector<double>(Index)>& pack,
  const std::function<void(Index, const std::vector<double>&)>& unpack)
{
  const Distribution* distribution = execution.distribution.get();
  const Index count = static_cast<Index>(costs.size());
  if (!distribution || distribution->processes() <= 1)
  {
    parallelFor(count, execution, work);
    return;
  }
  const int self = distribution->process();
  std::vector<int> owner;

  // Run this process's share, and write its results or why there are none.
  std::vector<char> message(1, static_cast<char>(Outcome::Done));
  std::exception_ptr failure;
  try
  {
    owner = assignToProcesses(costs, distribution->processes());
    std::vector<Index> mine;
    for (Index i = 0; i < count; ++i)
    {
      if (owner[i] == self)
      {
        mine.push_back(i);
      }
    }
    parallelFor(static_cast<Index>(mine.size()), execution, [&](Index k) { work(mine[k]); });
    for (const Index i : mine)
    {
      const std::vector<double> values = pack(i);
      const std::uint64_t size = values.size();
      append(message, &size, sizeof size);
      append(message, values.data(), values.size() * sizeof(double));
    }
  }
  catch (const Aborted&)
  {
    message.assign(1, static_cast<char>(Outcome::Aborted));
  }
  catch (...)
  {
    failure = std::current_exception();
    const std::string why = describe(failure);
    message.assign(1, static_cast<char>(Outcome::Failed));
    append(message, why.data(), why.size());
  }

  const std::vector<std::vector<char>> all = exchange(*distribution, message);
  message.clear();
  bool aborted = false;
  for (int process = 0; process < static_cast<int>(all.size()); ++process)
  {
    const std::vector<char>& theirs = all[process];
    if (outcomeOf(theirs) == Outcome::Failed)
    {
      if (process == self)
      {
        std::rethrow_exception(failure);
      }
      throw Error(theirs.size() > 1 ? std::string(theirs.begin() + 1, theirs.end())
                                    : std::string("another process failed"));
    }
    aborted = aborted || outcomeOf(theirs) == Outcome::Aborted;
  }
  if (aborted)
  {
    throw Aborted();
  }
  // A failure from here on is this process's alone: the caller's finishCollectiveRun() keeps
  // the others from waiting for it.
  for (int process = 0; process < static_cast<int>(all.size()); ++process)
  {
    if (process == self)
    {
      continue;
    }
    Reader reader(all[process]);
    char outcome = 0;
    reader.read(&outcome, 1);
    for (Index i = 0; i < count; ++i)
    {
      if (owner[i] != process)
      {
        continue;
      }
      std::uint64_t size = 0;
      reader.read(&size, sizeof size);
      if (size > all[process].size() / sizeof(double))
      {
        throw Error("a process sent fewer results than its share of the work");
      }
      std::vector<double> values(size);
      reader.read(values.data(), size * sizeof(double));
      unpack(i, values);
    }
  }
}

} // namespace swm
