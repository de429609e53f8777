// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// The paper's experiments (Ohbuchi et al. 2002, section 3) and more: align, resample and extract
// after simplification, cropping, similarity transforms and subdivision.

#include "vtkConnectivityResample.h"
#include "vtkMeshAlignPowell.h"
#include "vtkMeshAttack.h"
#include "vtkMeshDistortion.h"
#include "vtkSpectralWatermarkEmbed.h"
#include "vtkSpectralWatermarkExtract.h"
#include "vtkWatermarkCarrier.h"
#include "vtkWatermarkCarrierTransfer.h"
#include "vtkWatermarkPatchFilter.h"

#include "swmFigures.h"
#include "swmTestSupport.h"

#include "swm/alignment/Alignment.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>

using swmtest::bitErrors;

namespace
{

struct Attack
{
  int type;
  double parameter; // reduction, crop fraction or scheme
  int seed;
};

vtkSmartPointer<vtkPolyData> attack(vtkPolyData* mesh, const std::vector<Attack>& chain)
{
  vtkSmartPointer<vtkPolyData> current = mesh;
  for (const Attack& a : chain)
  {
    auto filter = vtkSmartPointer<vtkMeshAttack>::New();
    filter->SetInputData(current);
    filter->SetAttackType(a.type);
    filter->SetSeed(a.seed);
    filter->SetTargetReduction(a.type == vtkMeshAttack::SIMPLIFICATION ? a.parameter : 0.5);
    filter->SetCropFraction(a.type == vtkMeshAttack::CROP ? a.parameter : 0.3);
    filter->SetSubdivisionScheme(
      a.type == vtkMeshAttack::SUBDIVISION ? static_cast<int>(a.parameter) : 1);
    swmtest::MessageCatcher catcher(filter);
    filter->Update();
    EXPECT_EQ(catcher.errors(), "");
    current = filter->GetOutput();
  }
  return current;
}

Attack simplifyTo(vtkIdType vertices, vtkIdType from)
{
  return { vtkMeshAttack::SIMPLIFICATION, 1.0 - static_cast<double>(vertices) / from, 0 };
}

/// Extraction with one filter per reference, so its eigen-solves are done once.
class Pipeline
{
public:
  Pipeline(vtkPolyData* reference, const char* key, const char* message)
    : Reference(reference)
    , Message(message)
  {
    this->Extract = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
    this->Extract->SetReferenceData(reference);
    this->Extract->SetKey(key);
    this->Extract->SetExpectedMessage(message);
  }

  struct Outcome
  {
    int bitErrors = -1;
    bool detected = false;
    swmtest::Extracted withWrongKey;
    double alignmentError = 0.0;
    double equation9Error = 0.0;
    double equation9HitFraction = 0.0;
    bool alignmentTrusted = false;
    double seconds[3] = { 0, 0, 0 };
  };

  Outcome run(vtkPolyData* suspect, bool perPatch = false, const double* initial = nullptr)
  {
    Outcome outcome;
    auto align = vtkSmartPointer<vtkMeshAlignPowell>::New();
    align->SetSuspectData(suspect);
    align->SetReferenceData(this->Reference);
    align->SetAlignPerPatch(perPatch);
    if (initial)
    {
      align->SetCoarseMode(vtkMeshAlignPowell::INITIAL);
      align->SetInitialTransform(initial);
    }
    swmtest::MessageCatcher alignMessages(align);
    auto start = std::chrono::steady_clock::now();
    align->Update();
    outcome.seconds[0] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(alignMessages.errors(), "");
    vtkFieldData* fields = align->GetOutput()->GetFieldData();
    outcome.alignmentError = fields->GetArray("AlignmentError")->GetTuple1(0);
    outcome.alignmentTrusted = fields->GetArray("AlignmentTrusted")->GetTuple1(0) == 1.0;
    outcome.equation9Error = fields->GetArray("AlignmentEquation9Error")->GetTuple1(0);
    outcome.equation9HitFraction = fields->GetArray("AlignmentEquation9HitFraction")->GetTuple1(0);

    auto resample = vtkSmartPointer<vtkConnectivityResample>::New();
    resample->SetReferenceData(this->Reference);
    resample->SetSuspectConnection(align->GetOutputPort());
    start = std::chrono::steady_clock::now();
    resample->Update();
    outcome.seconds[1] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    this->Extract->SetSuspectConnection(resample->GetOutputPort());
    swmtest::MessageCatcher catcher(this->Extract);
    start = std::chrono::steady_clock::now();
    this->Extract->Update();
    outcome.seconds[2] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const swmtest::Extracted found = swmtest::readExtraction(this->Extract, catcher);
    EXPECT_EQ(found.errors, "");
    outcome.bitErrors = bitErrors(this->Message, found.bits);
    outcome.detected = found.detected;
    const std::string key = this->Extract->GetKey();
    this->Extract->SetKey("a wrong key");
    this->Extract->Update();
    outcome.withWrongKey = swmtest::readExtraction(this->Extract, catcher);
    this->Extract->SetKey(key.c_str());
    return outcome;
  }

private:
  vtkPolyData* Reference;
  std::string Message;
  vtkSmartPointer<vtkSpectralWatermarkExtract> Extract;
};

/// Checks the outcome; with `figure`, records its alignment error for the README's table.
void expectRecovered(
  const Pipeline::Outcome& o, const std::string& name, const std::string& figure = "")
{
  std::cout << name << ": " << o.bitErrors << " bit errors, detected " << o.detected
            << ", alignment error " << o.alignmentError << ", eq. 9 error " << o.equation9Error
            << " (" << o.equation9HitFraction << " of the rays hit), align " << o.seconds[0]
            << " s, resample " << o.seconds[1] << " s, extract " << o.seconds[2] << " s\n";
  EXPECT_EQ(o.bitErrors, 0) << name;
  EXPECT_TRUE(o.detected) << name;
  EXPECT_TRUE(o.alignmentTrusted) << name;
  // The paper's measure of the fit agrees: within 0.1% of the diagonal, over at least half of
  // the reference (these cases keep at least 60% of its area).
  EXPECT_LT(o.equation9Error, 1e-3) << name;
  EXPECT_GT(o.equation9HitFraction, 0.5) << name;
  swmtest::expectNoDetection(o.withWrongKey, name + ", with a wrong key");
  if (!figure.empty())
  {
    swmtest::recordFigure(figure + "_alignment_error", o.alignmentError);
  }
}

} // namespace

TEST(AlignmentPipeline, HorseCaseOnTheLargeBunny)
{
  // The paper's horse case (patches of 7000 vertices, 32 bits, chip rate 10, beta 0.001) and
  // its attacks, on the bundled bunny of 34,835 vertices: the horse is not bundled, since its
  // terms of use are unknown (`spectral-watermark bench --horse` runs it on the horse itself).
  vtkSmartPointer<vtkPolyData> large =
    swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
  const swmtest::Embedded embedded =
    swmtest::embed(large, 7000, "bunny key", "0xdeadbeef", 10, 0.001);
  ASSERT_EQ(embedded.errors, "");
  Pipeline pipeline(embedded.reference, "bunny key", "0xdeadbeef");
  vtkPolyData* w = embedded.watermarked;
  const vtkIdType n = large->GetNumberOfPoints();
  expectRecovered(pipeline.run(attack(w, { simplifyTo(8000, n) })),
    "large bunny simplified to 8000", "large_bunny_8000");
  expectRecovered(pipeline.run(attack(w, { simplifyTo(2000, n) })),
    "large bunny simplified to 2000", "large_bunny_2000");
  expectRecovered(
    pipeline.run(attack(w, { simplifyTo(8000, n), { vtkMeshAttack::SIMILARITY, 0, 21 } })),
    "large bunny simplified to 8000, similarity", "large_bunny_8000_similarity");
  expectRecovered(pipeline.run(attack(w,
                    { simplifyTo(30000, n), { vtkMeshAttack::CROP, 0.3, 2 },
                      { vtkMeshAttack::SIMILARITY, 0, 22 } })),
    "large bunny simplified to 30000, cropped by 30%, similarity",
    "large_bunny_30000_crop_similarity");
  expectRecovered(
    pipeline.run(attack(w, { { vtkMeshAttack::SUBDIVISION, vtkMeshAttack::LOOP, 0 } })),
    "large bunny after one Loop subdivision", "large_bunny_loop");
}

TEST(AlignmentPipeline, ACarriedWatermarkSurvivesSimplificationFarBelowTheCarrier)
{
  // The large bunny after one Loop step (139,310 vertices), watermarked through a carrier of
  // 10,000 at the geometric protocol's MRMS, then simplified to 1% of its vertices (1,393: a
  // seventh of the carrier), noised and moved. Without the carrier, the mesh's own patches of
  // 10,000 vertices are 7% of its surface each, and their low frequencies are fine detail.
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
  vtkNew<vtkLoopSubdivisionFilter> loop;
  loop->SetInputData(bunny);
  loop->SetNumberOfSubdivisions(1);
  loop->Update();
  vtkPolyData* mesh = loop->GetOutput();
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkNew<vtkWatermarkCarrier> carrier;
  carrier->SetInputData(mesh);
  carrier->SetTargetNumberOfPoints(10000);
  vtkNew<vtkWatermarkPatchFilter> patches;
  patches->SetInputConnection(carrier->GetOutputPort());
  vtkNew<vtkSpectralWatermarkEmbed> embed;
  embed->SetInputConnection(patches->GetOutputPort());
  embed->SetKey("carrier key");
  embed->SetMessage("0x0123456789abcdef");
  embed->SetTargetMRMS(0.00019);
  vtkNew<vtkWatermarkCarrierTransfer> transfer;
  transfer->SetMeshData(mesh);
  transfer->SetCarrierConnection(embed->GetOutputPort(1));
  transfer->SetWatermarkedCarrierConnection(embed->GetOutputPort(0));
  swmtest::MessageCatcher catcher(transfer);
  transfer->Update();
  ASSERT_EQ(catcher.errors(), "");
  vtkPolyData* reference = embed->GetOutput(1);
  EXPECT_LT(reference->GetNumberOfPoints(), 10500);
  vtkPolyData* published = transfer->GetOutput();
  ASSERT_EQ(published->GetNumberOfPoints(), n);

  // The target is met on the carrier; the interpolated displacement keeps it on the mesh.
  vtkNew<vtkMeshDistortion> distortion;
  distortion->SetReferenceData(mesh);
  distortion->SetDistortedData(published);
  distortion->SetComputeMSDM2(false);
  distortion->Update();
  const double mrms = distortion->GetOutput()->GetFieldData()->GetArray("MRMS")->GetTuple1(0);
  std::cout << "MRMS of the mesh watermarked through its carrier: " << mrms << "\n";
  EXPECT_NEAR(mrms, 0.00019, 0.05 * 0.00019);

  Pipeline pipeline(reference, "carrier key", "0x0123456789abcdef");
  expectRecovered(pipeline.run(attack(published,
                    { simplifyTo(1393, n), { vtkMeshAttack::NOISE, 0, 5 },
                      { vtkMeshAttack::SIMILARITY, 0, 23 } })),
    "Loop bunny through a 10,000-vertex carrier, simplified to 1%, noise, similarity");
}

TEST(AlignmentPipeline, HorseCaseWithThePapersMethod)
{
  // Method::Ohbuchi2002 end to end, with the paper's Fig. 6 settings (patches of 7000 vertices,
  // 32 bits, chip rate 10, beta 0.001) on the large bunny; the alignment follows the reference
  // (eq. 9, per patch).
  vtkSmartPointer<vtkPolyData> large =
    swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
  const int paper = vtkSpectralWatermarkAlgorithm::METHOD_OHBUCHI2002;
  const swmtest::Embedded embedded =
    swmtest::embed(large, 7000, "bunny key", "0xdeadbeef", 10, 0.001, 0, paper);
  ASSERT_EQ(embedded.errors, "");
  vtkFieldData* fields = embedded.reference->GetFieldData();
  EXPECT_EQ(fields->GetArray("WatermarkFormatVersion")->GetTuple1(0), 2.0);
  EXPECT_EQ(fields->GetArray("WatermarkMethod")->GetTuple1(0), 1.0);
  EXPECT_EQ(fields->GetArray("WatermarkBandStart")->GetTuple1(0), 0.0);
  Pipeline pipeline(embedded.reference, "bunny key", "0xdeadbeef");
  const vtkIdType n = large->GetNumberOfPoints();
  vtkSmartPointer<vtkPolyData> suspect =
    attack(embedded.watermarked, { simplifyTo(8000, n), { vtkMeshAttack::SIMILARITY, 0, 21 } });
  expectRecovered(pipeline.run(suspect), "paper's method: large simplified to 8000, similarity");

  // A reference is never read with the other method.
  auto align = vtkSmartPointer<vtkMeshAlignPowell>::New();
  align->SetSuspectData(suspect);
  align->SetReferenceData(embedded.reference);
  align->SetMethod(vtkSpectralWatermarkAlgorithm::METHOD_SPECTRAL_WATERMARK);
  swmtest::MessageCatcher alignMessages(align);
  align->Update();
  EXPECT_NE(alignMessages.errors().find("the reference was made with the method ohbuchi2002, "
                                        "and Method asks for spectralwatermark"),
    std::string::npos)
    << alignMessages.errors();
  const swmtest::Extracted refused = swmtest::extract(embedded.reference, embedded.watermarked,
    "bunny key", 0, vtkSpectralWatermarkAlgorithm::METHOD_SPECTRAL_WATERMARK);
  EXPECT_FALSE(refused.ran);
  EXPECT_NE(
    refused.errors.find("a reference is read with the method that made it"), std::string::npos)
    << refused.errors;
  const swmtest::Extracted read =
    swmtest::extract(embedded.reference, embedded.watermarked, "bunny key", 0, paper);
  EXPECT_TRUE(read.ran) << read.errors;
  EXPECT_EQ(bitErrors("0xdeadbeef", read.bits), 0);
}

TEST(AlignmentPipeline, BunnyAsInThePaper)
{
  // The paper's bunny had 13,990 vertices and 34 patches; 32 bits, beta 0.002, chip rate 2.
  vtkSmartPointer<vtkPolyData> full =
    swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
  vtkSmartPointer<vtkPolyData> bunny =
    attack(full, { simplifyTo(13990, full->GetNumberOfPoints()) });
  ASSERT_NEAR(bunny->GetNumberOfPoints(), 13990, 2);
  auto patches = vtkSmartPointer<vtkWatermarkPatchFilter>::New();
  patches->SetInputData(bunny);
  patches->SetPatchSize(310);
  patches->SetMaximumNumberOfPatches(34);
  patches->Update();
  ASSERT_EQ(
    patches->GetOutput()->GetFieldData()->GetArray("PatchCenterIds")->GetNumberOfTuples(), 34);
  auto embed = vtkSmartPointer<vtkSpectralWatermarkEmbed>::New();
  embed->SetInputConnection(patches->GetOutputPort());
  embed->SetKey("bunny key");
  embed->SetMessage("0x5ca1ab1e");
  embed->SetChipRate(2);
  embed->SetStrength(0.002);
  embed->Update();
  vtkPolyData* reference = embed->GetOutput(1);
  vtkPolyData* w = embed->GetOutput(0);
  Pipeline pipeline(reference, "bunny key", "0x5ca1ab1e");
  const vtkIdType n = bunny->GetNumberOfPoints();
  expectRecovered(
    pipeline.run(attack(w, { simplifyTo(4990, n) })), "bunny simplified to 4990", "bunny_4990");
  vtkSmartPointer<vtkPolyData> cropped = attack(w,
    { simplifyTo(5990, n), { vtkMeshAttack::SIMILARITY, 0, 31 },
      { vtkMeshAttack::CROP, 0.25, 5 } });
  std::cout << "bunny simplified to 5990, similarity, cropped: " << cropped->GetNumberOfPoints()
            << " vertices\n";
  EXPECT_NEAR(cropped->GetNumberOfPoints(), 4730, 300);
  swmtest::recordFigure("bunny_5990_similarity_crop_vertices", cropped->GetNumberOfPoints());
  expectRecovered(pipeline.run(cropped), "bunny simplified to 5990, similarity, cropped",
    "bunny_5990_similarity_crop");
  expectRecovered(pipeline.run(cropped, true), "the same, aligned per patch");
}

TEST(AlignmentPipeline, HalfOfTheLargeBunnyCutAwayThenAnySimilarity)
{
  // With the library's defaults (two cells, 64 bits and the CRC). Before the alignment scored
  // the suspect's side too, these seeds' crops slid over the missing half (at another key and
  // strength: Documentation/history/crop-alignment-732a00b.txt).
  vtkSmartPointer<vtkPolyData> large =
    swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
  const swmtest::Embedded embedded =
    swmtest::embed(large, 0, "half key", "0x5357a7e3c0ffee42", 0, 0.001);
  ASSERT_EQ(embedded.errors, "");
  Pipeline pipeline(embedded.reference, "half key", "0x5357a7e3c0ffee42");
  for (const int seed : { 2, 5 })
  {
    vtkSmartPointer<vtkPolyData> suspect = attack(embedded.watermarked,
      { { vtkMeshAttack::CROP, 0.5, seed }, { vtkMeshAttack::SIMILARITY, 0, seed + 100 } });
    const Pipeline::Outcome outcome = pipeline.run(suspect);
    expectRecovered(outcome, "bunny cropped by half, similarity " + std::to_string(seed));
    EXPECT_LT(outcome.alignmentError, 1e-3);
  }
}

TEST(AlignmentPipeline, BeyondThePaperCropTo60PercentThenAnySimilarity)
{
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
  const swmtest::Embedded embedded = swmtest::embed(bunny, 400, "k", "0xdeadbeef", 2, 0.002);
  Pipeline pipeline(embedded.reference, "k", "0xdeadbeef");
  double errors[2] = { std::numeric_limits<double>::infinity(), 0.0 };
  for (int seed = 1; seed <= 4; ++seed)
  {
    // Any rotation angle, scale 0.5 to 2, translation up to half the diagonal; no manual help.
    vtkSmartPointer<vtkPolyData> suspect = attack(embedded.watermarked,
      { { vtkMeshAttack::CROP, 0.4, seed + 10 }, { vtkMeshAttack::SIMILARITY, 0, seed } });
    const Pipeline::Outcome outcome = pipeline.run(suspect);
    expectRecovered(outcome, "bunny cropped to 60%, random similarity " + std::to_string(seed));
    errors[0] = std::min(errors[0], outcome.alignmentError);
    errors[1] = std::max(errors[1], outcome.alignmentError);
  }
  swmtest::recordFigure("bunny_crop60_similarity_least_alignment_error", errors[0]);
  swmtest::recordFigure("bunny_crop60_similarity_most_alignment_error", errors[1]);
  // The manual mode of the paper: a start given by hand.
  vtkSmartPointer<vtkPolyData> moved =
    attack(embedded.watermarked, { { vtkMeshAttack::SIMILARITY, 0, 77 } });
  vtkDataArray* m = moved->GetFieldData()->GetArray("AttackMatrix");
  ASSERT_NE(m, nullptr);
  double forward[16];
  for (int k = 0; k < 16; ++k)
  {
    forward[k] = m->GetComponent(k / m->GetNumberOfComponents(), k % m->GetNumberOfComponents());
  }
  double inverse[16];
  vtkMatrix4x4::Invert(forward, inverse);
  expectRecovered(pipeline.run(moved, false, inverse), "bunny, similarity, manual start");
}

TEST(AlignmentPipeline, HopelessSuspectsGiveErrorsOrNoDetection)
{
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  const swmtest::Embedded embedded = swmtest::embed(bunny, 500, "k", "0xfeed", 3, 0.002);
  Pipeline pipeline(embedded.reference, "k", "0xfeed");
  // Another model altogether: it aligns as well as it can, and nothing is detected.
  vtkSmartPointer<vtkPolyData> spot = swmtest::readMesh(swmtest::dataFile("spot_triangulated.obj"));
  const Pipeline::Outcome other = pipeline.run(spot);
  EXPECT_FALSE(other.detected);
  // Empty and point-only suspects are errors.
  for (const bool withPoints : { false, true })
  {
    auto suspect = vtkSmartPointer<vtkPolyData>::New();
    if (withPoints)
    {
      suspect->SetPoints(bunny->GetPoints());
    }
    auto align = vtkSmartPointer<vtkMeshAlignPowell>::New();
    align->SetSuspectData(suspect);
    align->SetReferenceData(embedded.reference);
    swmtest::MessageCatcher catcher(align);
    align->Update();
    EXPECT_NE(catcher.errors().find(withPoints ? "no polygons" : "empty"), std::string::npos)
      << catcher.errors();
    auto resample = vtkSmartPointer<vtkConnectivityResample>::New();
    resample->SetReferenceData(embedded.reference);
    resample->SetSuspectData(suspect);
    swmtest::MessageCatcher resampleCatcher(resample);
    resample->Update();
    EXPECT_NE(resampleCatcher.errors().find("no polygons"), std::string::npos);
  }
}

TEST(AlignmentPipeline, ResultsDoNotDependOnThreads)
{
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  vtkSmartPointer<vtkPolyData> moved = attack(
    bunny, { simplifyTo(2000, bunny->GetNumberOfPoints()), { vtkMeshAttack::SIMILARITY, 0, 3 } });
  std::vector<double> matrices[2];
  std::vector<double> resampled[2];
  for (const int threads : { 1, 2 })
  {
    auto align = vtkSmartPointer<vtkMeshAlignPowell>::New();
    align->SetSuspectData(moved);
    align->SetReferenceData(bunny);
    align->SetNumberOfThreads(threads);
    align->Update();
    vtkDataArray* m = align->GetOutput()->GetFieldData()->GetArray("AlignmentMatrix");
    for (vtkIdType k = 0; k < 16; ++k)
    {
      matrices[threads - 1].push_back(m->GetTuple1(k));
    }
    auto resample = vtkSmartPointer<vtkConnectivityResample>::New();
    resample->SetReferenceData(bunny);
    resample->SetSuspectConnection(align->GetOutputPort());
    resample->SetNumberOfThreads(threads);
    resample->Update();
    for (vtkIdType i = 0; i < bunny->GetNumberOfPoints(); ++i)
    {
      resampled[threads - 1].push_back(resample->GetOutput()->GetPoint(i)[1]);
    }
  }
  EXPECT_EQ(matrices[0], matrices[1]);
  EXPECT_EQ(resampled[0], resampled[1]);
}

TEST(AlignmentPipeline, TheFiltersDefaultsAreTheCores)
{
  // vtkMeshAlignPowell's constructor takes its defaults from swm::AlignmentOptions (its header
  // must not include the core's); its documentation and ParaView XML repeat them.
  vtkNew<vtkMeshAlignPowell> filter;
  const swm::AlignmentOptions core;
  EXPECT_EQ(filter->GetCoarseMode(), vtkMeshAlignPowell::MOMENTS);
  EXPECT_EQ(core.coarse, swm::AlignmentOptions::Coarse::Moments);
  for (int k = 0; k < 16; ++k)
  {
    EXPECT_EQ(filter->GetInitialTransform()[k], core.initialTransform[k]);
  }
  EXPECT_EQ(filter->GetAllowScaling(), core.allowScaling);
  EXPECT_EQ(filter->GetMaximumIterations(), core.maximumIterations);
  EXPECT_EQ(filter->GetTolerance(), core.tolerance);
  EXPECT_EQ(filter->GetNumberOfSamples(), core.numberOfSamples);
  EXPECT_EQ(filter->GetTrimFraction(), core.trimFraction);
  EXPECT_EQ(filter->GetSearchRadius(), core.searchRadius);
  EXPECT_EQ(filter->GetAlignPerPatch(), core.alignPerPatch);
}
