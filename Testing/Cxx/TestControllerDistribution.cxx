// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// swm::bridge::ControllerDistribution on real MPI ranks (run under mpiexec -n 2): the bytes it
// exchanges, swm::distributedFor() over it, and the embed and extract filters sharing their
// patches over the ranks with the serial result.
#include "swmControllerDistribution.h"
#include "swmPieceTestSupport.h"
#include "vtkSpectralWatermarkAlgorithm.h"

#include "vtkSpectralWatermarkEmbed.h"
#include "vtkSpectralWatermarkExtract.h"
#include "vtkWatermarkPatchFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMPIController.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <string>

namespace
{
vtkMultiProcessController* ranks()
{
  return vtkMultiProcessController::GetGlobalController();
}

std::vector<double> coordinates(vtkPolyData* mesh)
{
  std::vector<double> values;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    values.insert(values.end(), p, p + 3);
  }
  return values;
}

/// Patches on this process alone, then embedding and extraction with `controller`, from
/// `mesh` (empty on the ranks that do not hold it).
struct Pipeline
{
  vtkNew<vtkSpectralWatermarkEmbed> embed;
  vtkNew<vtkSpectralWatermarkExtract> extract;

  Pipeline(vtkPolyData* mesh, vtkMultiProcessController* controller)
  {
    this->embed->SetController(controller);
    this->embed->SetInputData(mesh);
    this->embed->SetKey("ranks key");
    this->embed->SetMessage("0xc0ffee");
    this->embed->SetNumberOfThreads(1);
    this->embed->Update();
    this->extract->SetController(controller);
    this->extract->SetReferenceConnection(this->embed->GetOutputPort(1));
    this->extract->SetSuspectConnection(this->embed->GetOutputPort(0));
    this->extract->SetKey("ranks key");
    this->extract->SetExpectedMessage("0xc0ffee");
    this->extract->SetNumberOfThreads(1);
    this->extract->Update();
  }
};

/// A sphere with patches of `patchSize` vertices, made on this process alone; `numbered` gives it
/// global ids 0..n-1 first.
vtkSmartPointer<vtkPolyData> patchedSphere(int theta, int phi, int patchSize, bool numbered = false)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  sphere->Update();
  vtkNew<vtkWatermarkPatchFilter> patches;
  patches->SetController(nullptr);
  patches->SetInputData(
    numbered ? swmtest::numbered(sphere->GetOutput()).Get() : sphere->GetOutput());
  patches->SetPatchSize(patchSize);
  patches->Update();
  return patches->GetOutput();
}

/// Each point's coordinates, or its tuple of the point array `name`, under its global id.
std::map<vtkIdType, std::vector<double>> byGlobalId(vtkPolyData* mesh, const char* name = nullptr)
{
  std::map<vtkIdType, std::vector<double>> byId;
  vtkDataArray* ids = mesh->GetPointData()->GetGlobalIds();
  vtkDataArray* values = name ? mesh->GetPointData()->GetArray(name) : mesh->GetPoints()->GetData();
  for (vtkIdType i = 0; ids && values && i < mesh->GetNumberOfPoints(); ++i)
  {
    std::vector<double> tuple(static_cast<size_t>(values->GetNumberOfComponents()));
    values->GetTuple(i, tuple.data());
    byId[static_cast<vtkIdType>(ids->GetTuple1(i))] = tuple;
  }
  return byId;
}

/// `whole`'s entries at the ids `part` has (none for an id `whole` lacks).
std::map<vtkIdType, std::vector<double>> at(const std::map<vtkIdType, std::vector<double>>& whole,
  const std::map<vtkIdType, std::vector<double>>& part)
{
  std::map<vtkIdType, std::vector<double>> entries;
  for (const auto& entry : part)
  {
    const auto found = whole.find(entry.first);
    if (found != whole.end())
    {
      entries.insert(*found);
    }
  }
  return entries;
}

/// This rank's piece of `whole`: rank 0 the first half of the cells, with ghost copies of two
/// of rank 1's, and rank 1 the second half.
vtkSmartPointer<vtkPolyData> pieceOfThisRank(vtkPolyData* whole)
{
  return swmtest::halves(whole)[static_cast<size_t>(ranks()->GetLocalProcessId())];
}

/// A filter that passes its input on and remembers, on each rank, what RequestData() was given.
class vtkInputRecorder : public vtkSpectralWatermarkAlgorithm
{
public:
  static vtkInputRecorder* New();
  vtkTypeMacro(vtkInputRecorder, vtkSpectralWatermarkAlgorithm);
  const vtkPolyData* LastInput = nullptr;
  vtkMTimeType LastInputTime = 0;
  vtkIdType LastSecondInputPoints = -1; // the optional second input's points

protected:
  vtkInputRecorder()
    : vtkSpectralWatermarkAlgorithm("record", "Recording")
  {
    this->SetNumberOfInputPorts(2);
  }
  int GetInputPortKeptByOutput(int outputPort) override { return outputPort == 0 ? 0 : -1; }
  int RequestData(vtkInformation*, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override
  {
    vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
    this->LastInput = input;
    this->LastInputTime = input->GetMTime();
    vtkPolyData* second = vtkPolyData::GetData(inputVector[1], 0);
    this->LastSecondInputPoints = second ? second->GetNumberOfPoints() : -1;
    vtkPolyData::GetData(outputVector, 0)->ShallowCopy(input);
    return 1;
  }
};
vtkStandardNewMacro(vtkInputRecorder);
} // namespace

TEST(ControllerDistribution, EveryRankGetsEveryRanksBytesInRankOrder)
{
  const swm::bridge::ControllerDistribution distribution(ranks());
  ASSERT_EQ(distribution.processes(), 2);
  const int self = distribution.process();
  // Rank r sends r + 1 bytes of value 'a' + r; rank 1 sends more than rank 0.
  const std::vector<std::vector<char>> all =
    distribution.allGather(std::vector<char>(static_cast<size_t>(self + 1), 'a' + self));
  EXPECT_EQ(all, (std::vector<std::vector<char>>{ { 'a' }, { 'b', 'b' } }));
  EXPECT_EQ(distribution.allGather({}), (std::vector<std::vector<char>>{ {}, {} }));
}

TEST(ControllerDistribution, DistributedForRunsEachIndexOnOneRankAndGivesEveryRankEveryResult)
{
  swm::Execution execution;
  execution.threads = 2;
  execution.distribution = std::make_shared<swm::bridge::ControllerDistribution>(ranks());
  const std::vector<double> costs{ 5, 3, 8, 1, 1, 9, 2, 4, 7 };
  std::vector<double> results(costs.size(), -1.0);
  std::set<swm::Index> ran;
  std::mutex mutex;
  swm::distributedFor(
    costs, execution,
    [&](swm::Index i)
    {
      results[i] = 1.0 / (1.0 + static_cast<double>(i));
      std::lock_guard<std::mutex> lock(mutex);
      ran.insert(i);
    },
    [&](swm::Index i) { return std::vector<double>{ results[i] }; },
    [&](swm::Index i, const std::vector<double>& values) { results[i] = values.at(0); });
  const std::vector<int> owner = swm::assignToProcesses(costs, 2);
  for (size_t i = 0; i < costs.size(); ++i)
  {
    EXPECT_EQ(results[i], 1.0 / (1.0 + static_cast<double>(i))) << "index " << i;
    EXPECT_EQ(ran.count(static_cast<swm::Index>(i)), owner[i] == ranks()->GetLocalProcessId())
      << "index " << i;
  }
  // A failure on the rank of index 0 alone is thrown on both ranks.
  const auto failing = [&](swm::Index i)
  {
    if (i == 0 && ranks()->GetLocalProcessId() == owner[0])
    {
      throw swm::Error("index 0 failed on its rank");
    }
  };
  EXPECT_THROW(
    {
      try
      {
        swm::distributedFor(
          costs, execution, failing, [](swm::Index) { return std::vector<double>{}; },
          [](swm::Index, const std::vector<double>&) {});
      }
      catch (const swm::Error& e)
      {
        EXPECT_STREQ(e.what(), "index 0 failed on its rank");
        throw;
      }
    },
    swm::Error);
}

TEST(ControllerDistribution, EmbedAndExtractShareTheirPatchesAndGiveTheSerialResult)
{
  const auto mesh = patchedSphere(80, 60, 600);
  ASSERT_GT(mesh->GetNumberOfPoints(), 4000);
  const Pipeline serial(mesh, nullptr);
  ASSERT_EQ(serial.extract->GetOutput()->GetFieldData()->GetArray("BitErrors")->GetTuple1(0), 0);

  // The mesh on rank 0 alone, as a reader leaves it; both ranks share the patches.
  vtkNew<vtkPolyData> nothing;
  const bool root = ranks()->GetLocalProcessId() == 0;
  const Pipeline shared(root ? mesh.Get() : nothing.Get(), ranks());
  vtkPolyData* published = shared.embed->GetOutput(0);
  vtkPolyData* reference = shared.embed->GetOutput(1);
  vtkFieldData* read = shared.extract->GetOutput()->GetFieldData();
  if (!root)
  {
    EXPECT_EQ(published->GetNumberOfPoints(), 0);
    EXPECT_EQ(read->GetNumberOfArrays(), 0);
    return;
  }
  EXPECT_EQ(coordinates(published), coordinates(serial.embed->GetOutput(0)));
  EXPECT_EQ(coordinates(reference), coordinates(serial.embed->GetOutput(1)));
  vtkFieldData* expected = serial.extract->GetOutput()->GetFieldData();
  for (const char* name : { "BitErrors", "DetectionScore", "Log10FalseAlarmProbability" })
  {
    ASSERT_NE(read->GetArray(name), nullptr) << name;
    EXPECT_EQ(read->GetArray(name)->GetTuple1(0), expected->GetArray(name)->GetTuple1(0)) << name;
  }
}

TEST(ControllerDistribution, ASpreadInputsOutputsGoBackInItsPiecesWithTheSerialResult)
{
  const auto whole = patchedSphere(80, 60, 600, true);
  const Pipeline serial(whole, nullptr);
  const auto piece = pieceOfThisRank(whole);
  const Pipeline shared(piece, ranks());

  // Each rank holds its own piece of each output, points and cells as its input piece has them,
  // with the serial result's coordinates, residuals and field data at their global ids.
  const std::pair<vtkPolyData*, vtkPolyData*> outputs[] = {
    { shared.embed->GetOutput(0), serial.embed->GetOutput(0) },
    { shared.embed->GetOutput(1), serial.embed->GetOutput(1) },
    { shared.extract->GetOutput(0), serial.extract->GetOutput(0) },
  };
  for (const auto& [mine, expected] : outputs)
  {
    EXPECT_EQ(mine->GetNumberOfPoints(), piece->GetNumberOfPoints());
    EXPECT_EQ(mine->GetNumberOfCells(), piece->GetNumberOfCells());
    const auto coordinates = byGlobalId(mine);
    EXPECT_EQ(coordinates.size(), byGlobalId(piece).size());
    EXPECT_TRUE(coordinates == at(byGlobalId(expected), coordinates));
  }
  vtkPolyData* residual = shared.extract->GetOutput(0);
  const auto residuals = byGlobalId(residual, "WatermarkResidual");
  EXPECT_EQ(residuals.size(), byGlobalId(piece).size());
  EXPECT_TRUE(
    residuals == at(byGlobalId(serial.extract->GetOutput(0), "WatermarkResidual"), residuals));
  vtkFieldData* read = residual->GetFieldData();
  vtkFieldData* expected = serial.extract->GetOutput(0)->GetFieldData();
  for (const char* name : { "BitErrors", "DetectionScore" })
  {
    ASSERT_NE(read->GetArray(name), nullptr) << name;
    EXPECT_EQ(read->GetArray(name)->GetTuple1(0), expected->GetArray(name)->GetTuple1(0)) << name;
  }
}

TEST(ControllerDistribution, ACopyOfOneMeshOnEveryRankIsThatMesh)
{
  const auto patched = patchedSphere(40, 30, 300);
  // Every rank holds the whole mesh, without global ids, as ParaView's Clean leaves it.
  const Pipeline serial(patched, nullptr);
  const Pipeline copies(patched, ranks());
  if (ranks()->GetLocalProcessId() == 0)
  {
    EXPECT_EQ(coordinates(copies.embed->GetOutput(0)), coordinates(serial.embed->GetOutput(0)));
    vtkDataArray* errors = copies.extract->GetOutput()->GetFieldData()->GetArray("BitErrors");
    ASSERT_NE(errors, nullptr);
    EXPECT_EQ(errors->GetTuple1(0), 0);
  }
  else
  {
    EXPECT_EQ(copies.embed->GetOutput(0)->GetNumberOfPoints(), 0);
  }
}

TEST(ControllerDistribution, ASpreadInputIsNotGatheredAgainWhileNoPieceChanges)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(13);
  sphere->Update();
  const auto piece = pieceOfThisRank(swmtest::numbered(sphere->GetOutput()));
  vtkNew<vtkInputRecorder> recorder;
  recorder->SetController(ranks());
  recorder->SetInputData(piece);
  recorder->Update();
  const vtkPolyData* first = recorder->LastInput;
  const vtkMTimeType firstTime = recorder->LastInputTime;
  // The filter runs again, its input unchanged: rank 0 is given the same merged mesh.
  recorder->Modified();
  recorder->Update();
  const vtkPolyData* again = recorder->LastInput;
  const vtkMTimeType againTime = recorder->LastInputTime;
  // Rank 1's piece changes: the pieces are gathered and merged again.
  if (ranks()->GetLocalProcessId() == 1)
  {
    piece->Modified();
  }
  recorder->Modified();
  recorder->Update();
  EXPECT_EQ(recorder->GetOutput()->GetNumberOfPoints(), piece->GetNumberOfPoints());
  EXPECT_EQ(byGlobalId(recorder->GetOutput()), byGlobalId(piece));
  if (ranks()->GetLocalProcessId() == 0)
  {
    EXPECT_NE(first, piece.Get()); // merged from both ranks' pieces
    EXPECT_EQ(again, first);
    EXPECT_EQ(againTime, firstTime);
    EXPECT_NE(recorder->LastInputTime, firstTime);
  }
}

TEST(ControllerDistribution, AFailedGatherLeavesNothingToReuse)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(13);
  sphere->Update();
  const auto whole = swmtest::numbered(sphere->GetOutput());
  const auto piece = pieceOfThisRank(whole);
  // The first input's pieces have no global ids, so the first request fails before the
  // second input, spread with its ids, is put together.
  auto bare = vtkSmartPointer<vtkPolyData>::New();
  bare->DeepCopy(piece);
  bare->GetPointData()->SetGlobalIds(nullptr);
  vtkNew<vtkInputRecorder> recorder;
  recorder->SetController(ranks());
  recorder->SetInputData(0, bare);
  recorder->SetInputData(1, piece);
  EXPECT_EQ(recorder->GetExecutive()->Update(), 0);
  // With the first input mended and the second unchanged on every rank, the second must still
  // be put together: rank 0 gets the whole of it, not its own piece.
  recorder->SetInputData(0, piece);
  EXPECT_EQ(recorder->GetExecutive()->Update(), 1);
  if (ranks()->GetLocalProcessId() == 0)
  {
    EXPECT_EQ(recorder->LastSecondInputPoints, whole->GetNumberOfPoints());
  }
}

TEST(ControllerDistribution, CompositeInputsAreRefusedOnEachRankAloneAndAMeshAfterwardsRuns)
{
  // A different block on each rank: run per block, the ranks would wait on each other.
  const auto mesh = patchedSphere(24, 13, 100);
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(2);
  blocks->SetBlock(static_cast<unsigned int>(ranks()->GetLocalProcessId()), mesh);
  vtkNew<vtkWatermarkPatchFilter> patches;
  patches->SetController(ranks());
  patches->SetPatchSize(100);
  patches->SetInputData(blocks);
  std::string errors;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errors);
  onError->SetCallback([](vtkObject*, unsigned long, void* text, void* message)
    { *static_cast<std::string*>(text) += static_cast<const char*>(message); });
  patches->AddObserver(vtkCommand::ErrorEvent, onError);
  // The composite pipeline reports no failure of a block; the blocks come out empty.
  patches->Update();
  auto* refused = vtkCompositeDataSet::SafeDownCast(patches->GetOutputDataObject(0));
  ASSERT_NE(refused, nullptr);
  EXPECT_EQ(refused->GetNumberOfPoints(), 0);
  if (ranks()->GetLocalProcessId() == 0)
  {
    EXPECT_NE(errors.find("not composite data"), std::string::npos) << errors;
    EXPECT_EQ(errors.find("Cannot"), errors.rfind("Cannot")) << errors; // once, not per block
  }
  else
  {
    EXPECT_EQ(errors, "");
  }
  // Rank 0 holding no block at all still says why.
  vtkNew<vtkMultiBlockDataSet> onlyRankOne;
  onlyRankOne->SetNumberOfBlocks(2);
  if (ranks()->GetLocalProcessId() == 1)
  {
    onlyRankOne->SetBlock(1, mesh);
  }
  errors.clear();
  patches->SetInputData(onlyRankOne);
  patches->Update();
  if (ranks()->GetLocalProcessId() == 0)
  {
    EXPECT_NE(errors.find("not composite data"), std::string::npos) << errors;
  }
  // The same filter given a polygon mesh works again, on every rank together.
  vtkNew<vtkPolyData> nothing;
  patches->SetInputData(ranks()->GetLocalProcessId() == 0 ? mesh.Get() : nothing.Get());
  EXPECT_EQ(patches->GetExecutive()->Update(), 1);
  if (ranks()->GetLocalProcessId() == 0)
  {
    EXPECT_EQ(vtkPolyData::SafeDownCast(patches->GetOutputDataObject(0))->GetNumberOfPoints(),
      mesh->GetNumberOfPoints());
  }
}

TEST(ControllerDistribution, RankZerosKeyFileServesEveryRankAndAFailureOnOneRankEndsAll)
{
  const auto patched = patchedSphere(40, 30, 300);
  const bool root = ranks()->GetLocalProcessId() == 0;
  const std::string keyFile = ::testing::TempDir() + "swm-ranks-key-" +
    std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".txt";
  if (root)
  {
    std::ofstream(keyFile) << "ranks key\n";
  }
  ranks()->Barrier();
  vtkNew<vtkPolyData> nothing;
  std::string errors; // what the filter reported on this rank
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errors);
  onError->SetCallback([](vtkObject*, unsigned long, void* text, void* message)
    { *static_cast<std::string*>(text) += static_cast<const char*>(message) + std::string("\n"); });
  const auto embedded = [&](const char* file, const char* message)
  {
    auto embed = vtkSmartPointer<vtkSpectralWatermarkEmbed>::New();
    embed->AddObserver(vtkCommand::ErrorEvent, onError);
    embed->SetController(ranks());
    embed->SetInputData(root ? patched.Get() : nothing.Get());
    embed->SetKeyFile(file);
    embed->SetMessage(message);
    const int ok = embed->GetExecutive()->Update();
    return std::make_pair(ok, coordinates(embed->GetOutput(0)));
  };
  // The other ranks' KeyFile names a file that is not there: rank 0 reads its own and sends it.
  const auto shared = embedded(root ? keyFile.c_str() : "/no/such/key/file", "0xc0ffee");
  const Pipeline alone(patched, nullptr);
  EXPECT_EQ(shared.first, 1);
  if (root)
  {
    EXPECT_EQ(shared.second, coordinates(alone.embed->GetOutput(0)));
  }
  // A message only rank 1 cannot read fails it before the shared patches; rank 0 must not wait
  // for it there, and fails too.
  errors.clear();
  const auto failed = embedded(keyFile.c_str(), root ? "0xc0ffee" : "not a message");
  EXPECT_EQ(failed.first, 0);
  EXPECT_TRUE(failed.second.empty());
  // Rank 0 reports the reason once, with the rank that gave it; rank 1 reports nothing.
  if (root)
  {
    const std::string why = "Cannot embed: the message 'not a message' must be 0x followed by "
                            "hexadecimal digits or 0b followed by bits (MPI rank 1).";
    EXPECT_NE(errors.find(why), std::string::npos) << errors;
    EXPECT_EQ(errors.find("Cannot"), errors.rfind("Cannot")) << errors; // once
  }
  else
  {
    EXPECT_EQ(errors, "");
  }
  ranks()->Barrier();
  if (root)
  {
    std::remove(keyFile.c_str());
  }
}

int main(int argc, char** argv)
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  ::testing::InitGoogleTest(&argc, argv);
  const int failed = RUN_ALL_TESTS();
  // Both ranks must report: a failure on either fails the test.
  int worst = failed;
  controller->AllReduce(&failed, &worst, 1, vtkCommunicator::MAX_OP);
  vtkMultiProcessController::SetGlobalController(nullptr);
  controller->Finalize();
  return worst;
}
