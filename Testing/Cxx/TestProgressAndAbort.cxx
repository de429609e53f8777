// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// The long filters report progress as they go and stop early, cleanly, when aborted from a
// progress observer, as ParaView's Cancel button does.

#include "vtkConnectivityResample.h"
#include "vtkMeshAlignPowell.h"
#include "vtkSpectralWatermarkEmbed.h"
#include "vtkSpectralWatermarkExtract.h"
#include "vtkWatermarkPatchFilter.h"

#include "swmTestSupport.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <functional>
#include <vector>

namespace
{

/// Progress values seen; aborts the algorithm once progress reaches `abortAt` (never if > 1).
struct ProgressLog
{
  std::vector<double> values;
  double abortAt = 2.0;
};

void onProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* log = static_cast<ProgressLog*>(clientData);
  const double progress = *static_cast<double*>(callData);
  log->values.push_back(progress);
  if (progress >= log->abortAt)
  {
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  }
}

struct FilterRun
{
  ProgressLog log;
  std::string errors;
  std::string warnings;
  vtkIdType outputPoints = 0;
};

FilterRun runWithProgress(vtkAlgorithm* filter, double abortAt)
{
  FilterRun run;
  run.log.abortAt = abortAt;
  auto observer = vtkSmartPointer<vtkCallbackCommand>::New();
  observer->SetCallback(onProgress);
  observer->SetClientData(&run.log);
  const unsigned long tag = filter->AddObserver(vtkCommand::ProgressEvent, observer);
  swmtest::MessageCatcher catcher(filter);
  filter->Modified();
  filter->Update();
  filter->RemoveObserver(tag);
  filter->SetAbortExecute(0);
  run.errors = catcher.errors();
  run.warnings = catcher.warnings();
  run.outputPoints = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0))->GetNumberOfPoints();
  return run;
}

/// Progress rises to 1 in many steps; an abort at 30% ends the run early with a warning, empty
/// outputs and no error (the executive still reports 1 at the end), and the next run is whole.
void expectProgressAndAbort(vtkAlgorithm* filter, const char* name, size_t minimumSteps)
{
  const FilterRun whole = runWithProgress(filter, 2.0);
  ASSERT_EQ(whole.errors, "") << name;
  ASSERT_GE(whole.log.values.size(), minimumSteps) << name;
  for (size_t i = 1; i < whole.log.values.size(); ++i)
  {
    EXPECT_GE(whole.log.values[i], whole.log.values[i - 1]) << name << " step " << i;
  }
  EXPECT_EQ(whole.log.values.back(), 1.0) << name;
  EXPECT_GT(whole.outputPoints, 0) << name;

  const FilterRun aborted = runWithProgress(filter, 0.3);
  EXPECT_EQ(aborted.errors, "") << name;
  EXPECT_NE(aborted.warnings.find("abort"), std::string::npos) << name << ": " << aborted.warnings;
  EXPECT_EQ(aborted.outputPoints, 0) << name;
  EXPECT_LT(aborted.log.values.size(), whole.log.values.size()) << name;
  // It stops soon after the abort, by the work done rather than by a clock: the progress it
  // reported before the executive's final 1 stays well short of the end.
  double reached = 0.0;
  for (double value : aborted.log.values)
  {
    reached = value < 1.0 ? std::max(reached, value) : reached;
  }
  EXPECT_LT(reached, 0.7) << name;

  const FilterRun again = runWithProgress(filter, 2.0);
  EXPECT_EQ(again.errors, "") << name;
  EXPECT_EQ(again.outputPoints, whole.outputPoints) << name;
}

} // namespace

TEST(ProgressAndAbort, EmbedExtractAlignAndResample)
{
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
  auto patches = vtkSmartPointer<vtkWatermarkPatchFilter>::New();
  patches->SetInputData(bunny);
  patches->SetPatchSize(1000);
  patches->SetNumberOfThreads(1);
  expectProgressAndAbort(patches, "vtkWatermarkPatchFilter", 5);
  patches->Update();
  auto embed = vtkSmartPointer<vtkSpectralWatermarkEmbed>::New();
  embed->SetInputConnection(patches->GetOutputPort());
  embed->SetKey("progress");
  embed->SetMessage("0xfeed");
  embed->SetNumberOfThreads(1);
  expectProgressAndAbort(embed, "vtkSpectralWatermarkEmbed", 10);
  embed->Update();
  vtkSmartPointer<vtkPolyData> reference = embed->GetOutput(1);
  vtkSmartPointer<vtkPolyData> watermarked = embed->GetOutput(0);

  auto align = vtkSmartPointer<vtkMeshAlignPowell>::New();
  align->SetSuspectData(watermarked);
  align->SetReferenceData(reference);
  align->SetNumberOfThreads(1);
  expectProgressAndAbort(align, "vtkMeshAlignPowell", 10);

  auto resample = vtkSmartPointer<vtkConnectivityResample>::New();
  resample->SetReferenceData(reference);
  resample->SetSuspectData(watermarked);
  resample->SetNumberOfThreads(1);
  expectProgressAndAbort(resample, "vtkConnectivityResample", 5);

  // Extraction computes the reference's spectra once; a fresh filter each time, so that every
  // run pays for them.
  const auto extractRun = [&](double abortAt)
  {
    auto extract = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
    extract->SetReferenceData(reference);
    extract->SetSuspectData(watermarked);
    extract->SetKey("progress");
    extract->SetNumberOfThreads(1);
    return runWithProgress(extract, abortAt);
  };
  const FilterRun whole = extractRun(2.0);
  EXPECT_EQ(whole.errors, "");
  EXPECT_GE(whole.log.values.size(), 10u);
  EXPECT_EQ(whole.log.values.back(), 1.0);
  const FilterRun aborted = extractRun(0.3);
  EXPECT_EQ(aborted.errors, "");
  EXPECT_NE(aborted.warnings.find("abort"), std::string::npos) << aborted.warnings;
  EXPECT_EQ(aborted.outputPoints, 0);
  EXPECT_LT(aborted.log.values.size(), whole.log.values.size());
}
