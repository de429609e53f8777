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

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMPIController.h"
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

/// Each point's coordinates under its global id, for a piece of a numbered mesh.
std::map<vtkIdType, std::vector<double>> coordinatesByGlobalId(vtkPolyData* mesh)
{
  std::map<vtkIdType, std::vector<double>> byId;
  vtkDataArray* ids = mesh->GetPointData()->GetGlobalIds();
  for (vtkIdType i = 0; ids && i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    byId[static_cast<vtkIdType>(ids->GetTuple1(i))] = { p[0], p[1], p[2] };
  }
  return byId;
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

protected:
  vtkInputRecorder()
    : vtkSpectralWatermarkAlgorithm("record", "Recording")
  {
  }
  int GetInputPortKeptByOutput(int outputPort) override { return outputPort == 0 ? 0 : -1; }
  int RequestData(vtkInformation*, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override
  {
    vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
    this->LastInput = input;
    this->LastInputTime = input->GetMTime();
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
  // with the serial result's coordinates at their global ids.
  const auto expectedPublished = coordinatesByGlobalId(serial.embed->GetOutput(0));
  for (int port = 0; port < 2; ++port)
  {
    vtkPolyData* output = shared.embed->GetOutput(port);
    EXPECT_EQ(output->GetNumberOfPoints(), piece->GetNumberOfPoints()) << port;
    EXPECT_EQ(output->GetNumberOfCells(), piece->GetNumberOfCells()) << port;
    const auto expected = coordinatesByGlobalId(serial.embed->GetOutput(port));
    for (const auto& [id, xyz] : coordinatesByGlobalId(output))
    {
      ASSERT_EQ(xyz, expected.at(id)) << "port " << port << ", global id " << id;
    }
  }
  vtkPolyData* residual = shared.extract->GetOutput(0);
  EXPECT_EQ(residual->GetNumberOfPoints(), piece->GetNumberOfPoints());
  ASSERT_NE(residual->GetPointData()->GetArray("WatermarkResidual"), nullptr);
  if (ranks()->GetLocalProcessId() == 0)
  {
    vtkFieldData* read = shared.extract->GetOutput(0)->GetFieldData();
    ASSERT_NE(read->GetArray("BitErrors"), nullptr);
    EXPECT_EQ(read->GetArray("BitErrors")->GetTuple1(0), 0);
    EXPECT_EQ(read->GetArray("DetectionScore")->GetTuple1(0),
      serial.extract->GetOutput(0)->GetFieldData()->GetArray("DetectionScore")->GetTuple1(0));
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
  EXPECT_EQ(coordinatesByGlobalId(recorder->GetOutput()), coordinatesByGlobalId(piece));
  if (ranks()->GetLocalProcessId() == 0)
  {
    EXPECT_NE(first, piece.Get()); // merged from both ranks' pieces
    EXPECT_EQ(again, first);
    EXPECT_EQ(againTime, firstTime);
    EXPECT_NE(recorder->LastInputTime, firstTime);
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
  const auto embedded = [&](const char* file, const char* message)
  {
    auto embed = vtkSmartPointer<vtkSpectralWatermarkEmbed>::New();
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
  const auto failed = embedded(keyFile.c_str(), root ? "0xc0ffee" : "not a message");
  EXPECT_EQ(failed.first, 0);
  EXPECT_TRUE(failed.second.empty());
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
