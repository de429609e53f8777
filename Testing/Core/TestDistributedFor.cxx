// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swm/Parallel.h"

#include "swm/patches/PatchLayout.h"
#include "swm/watermark/Embedding.h"
#include "swm/watermark/Extraction.h"
#include "swmTestMeshes.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <set>
#include <thread>

using swm::Index;

namespace
{

/// Processes simulated by threads of this test: allGather() waits until every one has called it.
class SharedRounds
{
public:
  explicit SharedRounds(int processes)
    : Processes(processes)
  {
  }

  std::vector<std::vector<char>> allGather(int process, int round, const std::vector<char>& mine)
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    auto& slots = this->Rounds[round];
    slots.resize(static_cast<size_t>(this->Processes));
    slots[static_cast<size_t>(process)] = mine;
    ++this->Arrived[round];
    this->Changed.notify_all();
    this->Changed.wait(lock, [&] { return this->Arrived[round] == this->Processes; });
    return slots;
  }

  const int Processes;

private:
  std::mutex Mutex;
  std::condition_variable Changed;
  std::map<int, std::vector<std::vector<char>>> Rounds;
  std::map<int, int> Arrived;
};

class ThreadProcess : public swm::Distribution
{
public:
  ThreadProcess(SharedRounds& rounds, int process)
    : Rounds(rounds)
    , Process(process)
  {
  }
  int process() const override { return this->Process; }
  int processes() const override { return this->Rounds.Processes; }
  std::vector<std::vector<char>> allGather(const std::vector<char>& mine) const override
  {
    return this->Rounds.allGather(this->Process, this->Round++, mine);
  }

private:
  SharedRounds& Rounds;
  int Process;
  mutable int Round = 0;
};

/// Runs body(execution, process) on `processes` simulated processes at once, each ending with
/// swm::finishCollectiveRun() as a filter's request does, and returns what each threw ("" for
/// nothing, "aborted" for swm::Aborted).
std::vector<std::string> onProcesses(
  int processes, const std::function<void(const swm::Execution&, int)>& body)
{
  SharedRounds rounds(processes);
  std::vector<std::string> thrown(static_cast<size_t>(processes));
  std::vector<std::thread> running;
  for (int process = 0; process < processes; ++process)
  {
    running.emplace_back(
      [&, process]
      {
        swm::Execution execution;
        execution.threads = 1 + process % 2;
        execution.distribution = std::make_shared<ThreadProcess>(rounds, process);
        try
        {
          body(execution, process);
        }
        catch (const swm::Aborted&)
        {
          thrown[process] = "aborted";
        }
        catch (const std::exception& e)
        {
          thrown[process] = e.what();
        }
        swm::finishCollectiveRun(*execution.distribution);
      });
  }
  for (std::thread& t : running)
  {
    t.join();
  }
  return thrown;
}

struct Scene
{
  swm::SurfaceMesh mesh;
  swm::MeshGraph graph;
  std::vector<std::vector<Index>> patches;
};

Scene torusScene()
{
  Scene scene;
  scene.mesh = swm::testing::irregularTorus(120, 40);
  scene.graph = swm::MeshGraph::fromPolygons(scene.mesh.points, scene.mesh.polygons);
  swm::PatchOptions options;
  options.patchSize = 400;
  const swm::PatchLayout layout = swm::buildPatches(scene.mesh.points, scene.graph, options);
  scene.patches =
    swm::patchVertexLists(layout.patchIds(scene.mesh.numberOfPoints()), layout.size());
  return scene;
}

swm::WatermarkLayout watermarkLayout()
{
  swm::WatermarkLayout layout;
  layout.messageLength = 16;
  layout.chipRate = 5;
  layout.alpha = 1e-3;
  return layout;
}

} // namespace

TEST(DistributedFor, TheCostliestGoFirstOntoTheLeastLoadedProcess)
{
  // 5 -> 0, 4 -> 1, 3 -> 1 (4 < 5), 2 -> 0 (5 < 7), 1 -> 0 (7 = 7: the lower process).
  EXPECT_EQ(swm::assignToProcesses({ 5, 1, 4, 2, 3 }, 2), (std::vector<int>{ 0, 0, 1, 0, 1 }));
  // Equal costs go round the processes in index order.
  EXPECT_EQ(swm::assignToProcesses({ 1, 1, 1, 1 }, 3), (std::vector<int>{ 0, 1, 2, 0 }));
  EXPECT_EQ(swm::assignToProcesses({ 2, 7 }, 1), (std::vector<int>{ 0, 0 }));
  EXPECT_THROW(swm::assignToProcesses({ 1 }, 0), swm::Error);
}

TEST(DistributedFor, EachIndexRunsOnOneProcessAndEveryProcessGetsEveryResult)
{
  const std::vector<double> costs{ 3, 9, 1, 4, 4, 8, 2, 7, 5, 6, 0 };
  const int processes = 3;
  std::vector<std::set<Index>> ran(processes);
  std::vector<std::vector<double>> results(processes);
  const auto thrown = onProcesses(processes,
    [&](const swm::Execution& execution, int process)
    {
      std::vector<double>& mine = results[process];
      mine.assign(costs.size(), -1.0);
      std::mutex mutex;
      swm::distributedFor(
        costs, execution,
        [&](Index i)
        {
          mine[i] = 0.1 * static_cast<double>(i * i) + 1.0 / 3.0;
          std::lock_guard<std::mutex> lock(mutex);
          ran[process].insert(i);
        },
        [&](Index i) {
          return std::vector<double>{ mine[i], -mine[i] };
        },
        [&](Index i, const std::vector<double>& values)
        {
          ASSERT_EQ(values.size(), 2u);
          EXPECT_EQ(values[1], -values[0]);
          mine[i] = values[0];
        });
    });
  EXPECT_EQ(thrown, std::vector<std::string>(processes, ""));
  const std::vector<int> owner = swm::assignToProcesses(costs, processes);
  double load[3] = { 0, 0, 0 };
  for (Index i = 0; i < static_cast<Index>(costs.size()); ++i)
  {
    for (int process = 0; process < processes; ++process)
    {
      EXPECT_EQ(ran[process].count(i), owner[i] == process ? 1u : 0u) << "index " << i;
      EXPECT_EQ(results[process][i], 0.1 * static_cast<double>(i * i) + 1.0 / 3.0);
    }
    load[owner[i]] += costs[i];
  }
  // 49 of cost in all: every process gets a third of it, give or take the smallest cost.
  for (const double l : load)
  {
    EXPECT_NEAR(l, 49.0 / 3.0, 1.0);
  }
}

TEST(DistributedFor, AFailureOnOneProcessIsThrownOnEveryProcess)
{
  const std::vector<double> costs(8, 1.0);
  const auto failed = onProcesses(3,
    [&](const swm::Execution& execution, int)
    {
      swm::distributedFor(
        costs, execution,
        [&](Index i)
        {
          if (i == 4)
          {
            throw swm::Error("patch 4 is broken");
          }
        },
        [](Index) { return std::vector<double>{}; }, [](Index, const std::vector<double>&) {});
    });
  EXPECT_EQ(failed, std::vector<std::string>(3, "patch 4 is broken"));

  // An abort on one process stops them all, as an abort.
  const auto aborted = onProcesses(3,
    [&](swm::Execution execution, int process)
    {
      execution.progress = [process](double) { return process != 2; };
      swm::distributedFor(
        costs, execution, [](Index) {}, [](Index) { return std::vector<double>{}; },
        [](Index, const std::vector<double>&) {});
    });
  EXPECT_EQ(aborted, std::vector<std::string>(3, "aborted"));
}

TEST(DistributedFor, EmbeddingAndExtractionOnThreeProcessesGiveTheSerialResultBitForBit)
{
  const Scene scene = torusScene();
  ASSERT_GE(scene.patches.size(), 4u);
  const swm::Bits message = swm::parseMessage("0xc3a5");
  const swm::ChipSequence chips("torus key");
  const swm::WatermarkLayout layout = watermarkLayout();
  const swm::EmbeddingResult serial =
    swm::embedWatermark(scene.mesh.points, scene.graph, scene.patches, message, chips, layout);
  // Half of the first patch sampled, none of the second: uneven costs, and a patch with none.
  std::vector<double> sampled(scene.mesh.points.size(), 1.0);
  for (size_t i = 0; i < scene.patches[0].size(); i += 2)
  {
    sampled[scene.patches[0][i]] = 0.0;
  }
  for (const Index v : scene.patches[1])
  {
    sampled[v] = 0.0;
  }
  const swm::SpectralResidual serialResidual = swm::measureSpectralResidual(
    scene.mesh.points, serial.points, scene.graph, scene.patches, sampled, layout);
  ASSERT_EQ(serialResidual.coefficients[1].size(), 0);

  const int processes = 3;
  std::vector<swm::EmbeddingResult> spread(processes);
  std::vector<swm::SpectralResidual> residuals(processes);
  const auto thrown = onProcesses(processes,
    [&](const swm::Execution& execution, int process)
    {
      spread[process] = swm::embedWatermark(
        scene.mesh.points, scene.graph, scene.patches, message, chips, layout, execution);
      residuals[process] = swm::measureSpectralResidual(scene.mesh.points, serial.points,
        scene.graph, scene.patches, sampled, layout, {}, execution);
    });
  EXPECT_EQ(thrown, std::vector<std::string>(processes, ""));
  for (int process = 0; process < processes; ++process)
  {
    EXPECT_EQ(spread[process].points, serial.points) << "process " << process;
    ASSERT_EQ(spread[process].patches.size(), serial.patches.size());
    ASSERT_EQ(residuals[process].coefficients.size(), serialResidual.coefficients.size());
    for (size_t p = 0; p < serial.patches.size(); ++p)
    {
      EXPECT_EQ(spread[process].patches[p].vertices, serial.patches[p].vertices);
      EXPECT_EQ(spread[process].patches[p].highestEigenvalue, serial.patches[p].highestEigenvalue);
      EXPECT_EQ(residuals[process].coverage[p], serialResidual.coverage[p]);
      EXPECT_EQ(residuals[process].coefficients[p], serialResidual.coefficients[p])
        << "process " << process << ", patch " << p;
    }
  }
}

TEST(DistributedFor, AProcessThatFailsBeforeTheLoopLeavesNoOtherWaiting)
{
  const std::vector<double> costs(6, 1.0);
  const auto thrown = onProcesses(3,
    [&](const swm::Execution& execution, int process)
    {
      if (process == 1)
      {
        throw swm::Error("process 1 cannot read its input");
      }
      // Processes 0 and 2 meet process 1's end in the loop's exchange, and throw there.
      swm::distributedFor(
        costs, execution, [](Index) {}, [](Index) { return std::vector<double>{}; },
        [](Index, const std::vector<double>&) {});
    });
  const std::string ended = "another process stopped before this step (it says why)";
  EXPECT_EQ(thrown, (std::vector<std::string>{ ended, "process 1 cannot read its input", ended }));
}

TEST(DistributedFor, TheProcessesAgreeAndTakeProcessZerosText)
{
  std::vector<std::string> texts(3);
  std::vector<int> agreed(3, -1);
  const auto thrown = onProcesses(3,
    [&](const swm::Execution& execution, int process)
    {
      texts[process] = swm::fromProcessZero(execution, "text of " + std::to_string(process));
      const bool both = swm::onEveryProcess(execution, true);
      agreed[process] = both && !swm::onEveryProcess(execution, process != 2);
    });
  EXPECT_EQ(thrown, std::vector<std::string>(3, ""));
  EXPECT_EQ(texts, std::vector<std::string>(3, "text of 0"));
  EXPECT_EQ(agreed, std::vector<int>(3, 1));
  // Without a distribution, each process has its own.
  EXPECT_EQ(swm::fromProcessZero({}, "alone"), "alone");
  EXPECT_FALSE(swm::onEveryProcess({}, false));
}

TEST(ParallelForWithShares, ProgressMovesWhileIndicesRunAndAnAbortReachesThem)
{
  // Two indices that each take about 0.6 s, in steps that say how far they have got: the
  // calling thread, waking about every 0.1 s, reports their shares before either ends.
  for (const int threads : { 1, 2 })
  {
    swm::Execution execution;
    execution.threads = threads;
    std::atomic<int> ended{ 0 };
    std::vector<double> beforeAnyEnded;
    execution.progress = [&](double fraction)
    {
      if (ended.load() == 0)
      {
        beforeAnyEnded.push_back(fraction);
      }
      return true;
    };
    const auto steps = [&](Index, const swm::ShareReport& report)
    {
      for (int step = 1; step <= 6; ++step)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        if (!report(step / 7.0)) // short of 1 until the index ends
        {
          throw swm::Aborted();
        }
      }
      ++ended;
    };
    swm::parallelForWithShares(2, execution, steps);
    EXPECT_EQ(ended.load(), 2);
    ASSERT_FALSE(beforeAnyEnded.empty()) << threads << " threads";
    // Progress moved before either index ended (a sample taken before the first share is 0).
    EXPECT_GT(beforeAnyEnded.back(), 0.0) << threads << " threads";
    EXPECT_LT(beforeAnyEnded.back(), 1.0) << threads << " threads";

    // A stop asked for while they run reaches them through report().
    ended = 0;
    std::atomic<int> refused{ 0 };
    execution.progress = [&](double) { return false; };
    const auto stopping = [&](Index i, const swm::ShareReport& report)
    { steps(i, [&](double share) { return report(share) || (++refused, false); }); };
    EXPECT_THROW(swm::parallelForWithShares(2, execution, stopping), swm::Aborted);
    EXPECT_EQ(ended.load(), 0) << "an index ran to its end after the stop";
    EXPECT_GE(refused.load(), 1);
  }
}

TEST(ParallelFor, EveryIndexOnceTheFirstFailureAndAnAbortBetweenIndices)
{
  for (const int threads : { 1, 2, 8 })
  {
    swm::Execution execution;
    execution.threads = threads;
    // More threads than indices, and none at all.
    std::vector<std::atomic<int>> runs(3);
    swm::parallelFor(3, execution, [&](Index i) { ++runs[i]; });
    for (const std::atomic<int>& r : runs)
    {
      EXPECT_EQ(r.load(), 1) << threads << " threads";
    }
    swm::parallelFor(0, execution, [&](Index) { FAIL() << "no index to run"; });

    // A failure is rethrown as thrown, not as an abort.
    EXPECT_THROW(swm::parallelFor(20, execution,
                   [&](Index i)
                   {
                     if (i == 5)
                     {
                       throw swm::Error("index 5 failed");
                     }
                   }),
      swm::Error);

    // A progress function that asks to stop: no index starts after it, and swm::Aborted.
    std::atomic<int> started{ 0 };
    execution.progress = [](double) { return false; };
    EXPECT_THROW(swm::parallelFor(100, execution,
                   [&](Index)
                   {
                     ++started;
                     std::this_thread::sleep_for(std::chrono::milliseconds(5));
                   }),
      swm::Aborted);
    EXPECT_LE(started.load(), 2 * threads) << threads << " threads";
  }
}
