// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshAttack.h"
#include "vtkSpectralWatermarkEmbed.h"
#include "vtkSpectralWatermarkExtract.h"
#include "vtkWatermarkPatchFilter.h"

#include "swmFigures.h"
#include "swmTestSupport.h"

#include "swm/Departures.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <cmath>
#include <iostream>
#include <limits>

using swmtest::bitErrors;
using swmtest::Embedded;
using swmtest::Extracted;

namespace
{

const char* const BunnyMessage = "0xdeadbeefcafef00d";

/// bunny_closed_34835v with patches of about 400 vertices and 64 bits, embedded once.
const Embedded& bunny()
{
  static const Embedded embedded = []
  {
    vtkSmartPointer<vtkPolyData> mesh =
      swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
    return swmtest::embed(mesh, 400, "bunny key", BunnyMessage, 4, 0.002);
  }();
  return embedded;
}

vtkSmartPointer<vtkPolyData> attack(
  vtkPolyData* mesh, int type, double amplitude = 0.0, int iterations = 0, int bits = 10)
{
  auto filter = vtkSmartPointer<vtkMeshAttack>::New();
  filter->SetInputData(mesh);
  filter->SetAttackType(type);
  filter->SetAmplitude(amplitude);
  filter->SetIterations(iterations);
  filter->SetLambda(0.03);
  filter->SetQuantizationBits(bits);
  filter->SetSeed(42);
  filter->Update();
  vtkSmartPointer<vtkPolyData> attacked = filter->GetOutput();
  return attacked;
}

} // namespace

TEST(SpectralWatermarkExtract, LargeBunnyRoundTripWithThePapersHorseParameters)
{
  vtkSmartPointer<vtkPolyData> large =
    swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
  const Embedded embedded = swmtest::embed(large, 7000, "bunny key", "0xdeadbeef", 10, 0.001);
  ASSERT_EQ(embedded.errors, "");
  const Extracted found = swmtest::extract(embedded.reference, embedded.watermarked, "bunny key");
  std::cout << "bunny: embed " << embedded.seconds << " s, extract " << found.seconds << " s, "
            << "score " << found.score << ", log10 false alarm " << found.log10FalseAlarm << "\n";
  ASSERT_EQ(found.errors, "");
  EXPECT_EQ(found.message, "0xdeadbeef");
  EXPECT_EQ(bitErrors("0xdeadbeef", found.bits), 0);
  EXPECT_TRUE(found.detected);
  // The original, with noise so that it differs from the reference: no watermark to find.
  const vtkSmartPointer<vtkPolyData> unmarked = attack(large, vtkMeshAttack::NOISE, 0.002);
  ASSERT_GT(swmtest::rmsPointDistance(unmarked, embedded.reference), 0.0);
  swmtest::expectNoDetection(
    swmtest::extract(embedded.reference, unmarked, "bunny key"), "the unwatermarked bunny");
}

TEST(SpectralWatermarkExtract, BunnyRoundTripTableAndResidual)
{
  const Embedded& b = bunny();
  ASSERT_EQ(b.errors, "");
  const Extracted found = swmtest::extract(b.reference, b.watermarked, "bunny key");
  ASSERT_EQ(found.errors, "");
  EXPECT_EQ(found.message, BunnyMessage);
  EXPECT_TRUE(found.detected);
  EXPECT_TRUE(found.verified);
  // A row per payload bit: the 64 of the message, then the 16 of its checksum.
  ASSERT_EQ(found.table->GetNumberOfRows(), 64 + 16);
  for (const char* column : { "Bit", "Value", "Checksum", "Correlation", "Confidence" })
  {
    ASSERT_NE(found.table->GetColumnByName(column), nullptr) << column;
  }
  for (vtkIdType row = 0; row < 64; ++row)
  {
    EXPECT_EQ(found.table->GetValueByName(row, "Value").ToInt(), found.bits[row] == '1');
    EXPECT_GT(found.table->GetValueByName(row, "Confidence").ToDouble(), 0.5);
  }
  EXPECT_NE(found.table->GetFieldData()->GetArray("Detected"), nullptr);
  vtkDataArray* residual = found.output->GetPointData()->GetArray("WatermarkResidual");
  ASSERT_NE(residual, nullptr);
  vtkDataArray* ids = b.reference->GetPointData()->GetArray("PatchId");
  double largest = 0.0;
  for (vtkIdType i = 0; i < residual->GetNumberOfTuples(); ++i)
  {
    double p[3], q[3];
    b.reference->GetPoint(i, p);
    b.watermarked->GetPoint(i, q);
    const double expected = std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
    EXPECT_NEAR(residual->GetTuple1(i), ids->GetTuple1(i) >= 0 ? expected : 0.0, 1e-12);
    largest = std::max(largest, residual->GetTuple1(i));
  }
  EXPECT_GT(largest, 0.0);
  vtkDataArray* coverage = found.output->GetFieldData()->GetArray("PatchCoverage");
  vtkDataArray* correlation = found.output->GetFieldData()->GetArray("PatchCorrelation");
  ASSERT_NE(coverage, nullptr);
  ASSERT_NE(correlation, nullptr);
  EXPECT_EQ(coverage->GetNumberOfTuples(),
    b.reference->GetFieldData()->GetArray("PatchCenterIds")->GetNumberOfTuples());
  EXPECT_EQ(coverage->GetRange()[0], 1.0);
  EXPECT_GT(correlation->GetRange()[0], 0.5);
}

namespace
{

/// Extraction of `suspect` against the bunny's reference with a list of `listSize`, by one
/// filter, so that the reference's eigen-solves are made once.
vtkSpectralWatermarkExtract* extractWithList(vtkPolyData* suspect, const char* key, int listSize)
{
  static const vtkNew<vtkSpectralWatermarkExtract> filter;
  filter->SetReferenceData(bunny().reference);
  filter->SetSuspectData(suspect);
  filter->SetKey(key);
  filter->SetExpectedMessage(BunnyMessage);
  filter->SetListSize(listSize);
  filter->Update();
  return filter;
}

double fieldOf(vtkSpectralWatermarkExtract* filter, const char* name)
{
  vtkDataArray* array = filter->GetOutput(0)->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : std::numeric_limits<double>::quiet_NaN();
}

} // namespace

TEST(SpectralWatermarkExtract, TheChecksumChoosesFromAListOfTheMostLikelyPayloads)
{
  const Embedded& b = bunny();
  ASSERT_EQ(b.errors, "");
  // Intact, the most likely payload is the message: rank 0 with any list, and the bound pays
  // H_16 = 1 + 1/2 + ... + 1/16 for the list it could have looked down.
  const double aloneLog10 =
    fieldOf(extractWithList(b.watermarked, "bunny key", 1), "Log10FalseAlarmProbability");
  EXPECT_EQ(fieldOf(extractWithList(b.watermarked, "bunny key", 1), "ListRank"), 0.0);
  vtkSpectralWatermarkExtract* listed = extractWithList(b.watermarked, "bunny key", 16);
  EXPECT_EQ(fieldOf(listed, "ListRank"), 0.0);
  EXPECT_EQ(fieldOf(listed, "Verified"), 1.0);
  double harmonic = 0.0;
  for (int r = 1; r <= 16; ++r)
  {
    harmonic += 1.0 / r;
  }
  EXPECT_NEAR(
    fieldOf(listed, "Log10FalseAlarmProbability") - aloneLog10, std::log10(harmonic), 1e-9);
  // Another key matches no checksum in the list.
  EXPECT_EQ(fieldOf(extractWithList(b.watermarked, "another key", 16), "ListRank"), -1.0);
  // Noise at the edge of what the code reads: the list never loses more, and reads some of what
  // the most likely payload loses (measured: at 15.3% and 15.6% of the mean distance to the
  // centroid, 5 bits lost alone, read at list ranks 5 and 12; from 15.9% both lose bits).
  int aloneLost = 0;
  int listedLost = 0;
  const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> cases = {
    { "noise 15.3%", attack(b.watermarked, vtkMeshAttack::NOISE, 0.153) },
    { "noise 15.6%", attack(b.watermarked, vtkMeshAttack::NOISE, 0.156) },
    { "noise 15.9%", attack(b.watermarked, vtkMeshAttack::NOISE, 0.159) },
    { "noise 16.2%", attack(b.watermarked, vtkMeshAttack::NOISE, 0.162) },
    { "noise 16.5%", attack(b.watermarked, vtkMeshAttack::NOISE, 0.165) },
    { "noise 16.8%", attack(b.watermarked, vtkMeshAttack::NOISE, 0.168) }
  };
  for (const auto& [name, suspect] : cases)
  {
    vtkSpectralWatermarkExtract* filter = extractWithList(suspect, "bunny key", 1);
    const double lostAlone = fieldOf(filter, "BitErrors");
    filter = extractWithList(suspect, "bunny key", 16);
    const double lost = fieldOf(filter, "BitErrors");
    std::cout << name << ": " << lostAlone << " bits lost alone, " << lost
              << " with the list (rank " << fieldOf(filter, "ListRank") << ", verified "
              << fieldOf(filter, "Verified") << ")\n";
    EXPECT_LE(lost, lostAlone) << name;
    // A verified message is right (BitErrors counts the message's bits, not the checksum's).
    if (fieldOf(filter, "Verified") == 1.0)
    {
      EXPECT_EQ(lost, 0.0) << name;
    }
    aloneLost += lostAlone > 0.0 ? 1 : 0;
    listedLost += lost > 0.0 ? 1 : 0;
  }
  EXPECT_LT(listedLost, aloneLost);
}

TEST(SpectralWatermarkExtract, SurvivesNoiseSmoothingAndQuantisation)
{
  const Embedded& b = bunny();
  struct Case
  {
    const char* name;
    vtkSmartPointer<vtkPolyData> mesh;
  };
  const Case cases[] = {
    { "uniform noise 0.1%", attack(b.watermarked, vtkMeshAttack::NOISE, 0.001) },
    { "uniform noise 0.3%", attack(b.watermarked, vtkMeshAttack::NOISE, 0.003) },
    { "smoothing, 10 steps", attack(b.watermarked, vtkMeshAttack::SMOOTHING, 0, 10) },
    { "smoothing, 30 steps", attack(b.watermarked, vtkMeshAttack::SMOOTHING, 0, 30) },
    { "10-bit quantisation", attack(b.watermarked, vtkMeshAttack::QUANTIZATION, 0, 0, 10) },
  };
  for (const Case& c : cases)
  {
    const Extracted found = swmtest::extract(b.reference, c.mesh, "bunny key");
    std::cout << c.name << ": " << bitErrors(BunnyMessage, found.bits) << " bit errors, score "
              << found.score << ", log10 false alarm " << found.log10FalseAlarm << "\n";
    EXPECT_EQ(found.errors, "") << c.name;
    EXPECT_EQ(bitErrors(BunnyMessage, found.bits), 0) << c.name;
    EXPECT_TRUE(found.detected) << c.name;
  }
}

TEST(SpectralWatermarkExtract, WrongKeysAndTheOriginalAreNotDetected)
{
  const Embedded& b = bunny();
  swmtest::expectNoDetection(swmtest::extract(b.reference, b.watermarked, "not the key"),
    "the watermarked bunny, wrong key");

  // 1,000 random wrong keys on the watermarked mesh, and 1,000 keys on an unwatermarked one (the
  // original with noise, so that it differs from the reference), through one filter each (the
  // eigen-solves are reused). Under the null hypothesis the score has mean exactly 1, and the
  // stated false-alarm probability P bounds the rate: at most a share alpha of the trials may
  // have P <= alpha, up to three binomial standard deviations.
  const int keys = 1000;
  const vtkSmartPointer<vtkPolyData> unwatermarked = attack(b.patched, vtkMeshAttack::NOISE, 0.002);
  ASSERT_GT(swmtest::rmsPointDistance(unwatermarked, b.reference), 0.0);
  swmtest::expectNoDetection(swmtest::extract(b.reference, unwatermarked, "bunny key"),
    "the unwatermarked bunny, the right key");
  for (vtkPolyData* suspect : { b.watermarked.Get(), unwatermarked.Get() })
  {
    auto filter = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
    filter->SetReferenceData(b.reference);
    filter->SetSuspectData(suspect);
    swmtest::MessageCatcher catcher(filter);
    int detections = 0;
    int belowPercent = 0;
    int belowTenth = 0;
    int verifications = 0;
    double meanScore = 0.0;
    for (int k = 0; k < keys; ++k)
    {
      filter->SetKey(("random wrong key #" + std::to_string(k * 7919)).c_str());
      filter->Update();
      const Extracted found = swmtest::readExtraction(filter, catcher);
      ASSERT_EQ(found.errors, "");
      detections += found.detected ? 1 : 0;
      verifications += found.verified ? 1 : 0;
      belowPercent += found.log10FalseAlarm <= -2.0 ? 1 : 0;
      belowTenth += found.log10FalseAlarm <= -1.0 ? 1 : 0;
      meanScore += found.score / keys;
    }
    const char* what = suspect == b.watermarked.Get() ? "watermarked" : "unwatermarked";
    std::cout << keys << " wrong keys on the " << what << " mesh: " << detections
              << " detections at 1e-6, " << belowPercent << " with P <= 0.01, " << belowTenth
              << " with P <= 0.1, mean score " << meanScore << "\n";
    EXPECT_EQ(detections, 0) << what;
    EXPECT_EQ(verifications, 0) << what;
    EXPECT_LE(belowPercent, 0.01 * keys + 3.0 * std::sqrt(0.01 * 0.99 * keys)) << what;
    EXPECT_LE(belowTenth, 0.1 * keys + 3.0 * std::sqrt(0.1 * 0.9 * keys)) << what;
    // Var(score) <= 2 / 64 per key; four standard errors of the mean.
    EXPECT_NEAR(meanScore, 1.0, 4.0 * std::sqrt(2.0 / 64.0 / keys)) << what;
    const std::string figure = std::string("null_") + what + "_";
    swmtest::recordFigure(figure + "trials", keys);
    swmtest::recordFigure(figure + "detections", detections);
    swmtest::recordFigure(figure + "share_below_percent", belowPercent / double(keys));
    swmtest::recordFigure(figure + "share_below_tenth", belowTenth / double(keys));
    swmtest::recordFigure(figure + "mean_score", meanScore);
  }
}

TEST(SpectralWatermarkExtract, TheChannelIsMeasuredWhenTheMessageIsKnown)
{
  const Embedded& b = bunny();
  struct Channel
  {
    bool present = false;
    double gain = 0.0, ebN0dB = 0.0, capacity = 0.0;
    vtkIdType parts = 0;
  };
  const auto channelOf = [&](vtkPolyData* suspect, const char* expected)
  {
    auto filter = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
    filter->SetReferenceData(b.reference);
    filter->SetSuspectData(suspect);
    filter->SetKey("bunny key");
    filter->SetExpectedMessage(expected);
    swmtest::MessageCatcher catcher(filter);
    filter->Update();
    EXPECT_EQ(catcher.errors(), "");
    vtkFieldData* fields = filter->GetOutput()->GetFieldData();
    Channel c;
    c.present = fields->GetArray("ChannelGain") != nullptr;
    if (c.present)
    {
      c.gain = fields->GetArray("ChannelGain")->GetTuple1(0);
      c.ebN0dB = fields->GetArray("ChannelEbN0dB")->GetTuple1(0);
      c.capacity = fields->GetArray("ChannelCapacityBits")->GetTuple1(0);
      c.parts = fields->GetArray("ChannelPartGain")->GetNumberOfTuples();
      EXPECT_NE(filter->GetBitTable()->GetFieldData()->GetArray("ChannelGain"), nullptr);
    }
    return c;
  };
  const Channel intact = channelOf(b.watermarked, BunnyMessage);
  ASSERT_TRUE(intact.present);
  std::cout << "intact: gain " << intact.gain << ", Eb/N0 " << intact.ebN0dB << " dB, capacity "
            << intact.capacity << " bits\n";
  EXPECT_GT(intact.gain, 0.7);
  EXPECT_LT(intact.gain, 1.0);
  EXPECT_GT(intact.capacity, 64.0);
  EXPECT_EQ(intact.parts, 4);
  // Noise leaves the amplitude and adds noise: the gain stays, Eb/N0 falls (2.6 dB here; the
  // intact channel has noise too, what the synthesis window leaks between coefficients).
  const Channel noisy = channelOf(attack(b.watermarked, vtkMeshAttack::NOISE, 0.003), BunnyMessage);
  std::cout << "0.3% noise: gain " << noisy.gain << ", Eb/N0 " << noisy.ebN0dB << " dB, capacity "
            << noisy.capacity << " bits\n";
  EXPECT_NEAR(noisy.gain, intact.gain, 0.1);
  EXPECT_LT(noisy.ebN0dB, intact.ebN0dB - 1.0);
  // No watermark to measure: no gain, and no capacity for the message.
  const Channel unmarked = channelOf(attack(b.patched, vtkMeshAttack::NOISE, 0.002), BunnyMessage);
  EXPECT_LT(std::abs(unmarked.gain), 0.1);
  EXPECT_LT(unmarked.capacity, 64.0);
  // Without the message there is nothing to measure it with.
  EXPECT_FALSE(channelOf(b.watermarked, "").present);
}

TEST(SpectralWatermarkExtract, AThousandUnmarkedMeshesAreNotDetected)
{
  // 1,000 different unmarked meshes, all read with the right key: the original under uniform or
  // Gaussian noise of 0.05% to 0.5% of the diagonal, alone, after 1 to 50 smoothing steps, or
  // before 7- to 11-bit quantisation, each drawn from its own seed. These keep the connectivity,
  // so the suspect is read as an aligned and resampled one is (the benchmark's null part runs
  // the whole pipeline on every attack of its grid). Each has its own residual, unlike 1,000
  // keys on one mesh, and smoothing and quantisation make it structured, as real edits do.
  const Embedded& b = bunny();
  const int meshes = 1000;
  auto filter = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
  filter->SetReferenceData(b.reference);
  filter->SetKey("bunny key");
  swmtest::MessageCatcher catcher(filter);
  int detections = 0;
  int verifications = 0;
  int belowPercent = 0;
  int belowTenth = 0;
  double smallest = 0.0;
  for (int k = 0; k < meshes; ++k)
  {
    auto noise = vtkSmartPointer<vtkMeshAttack>::New();
    noise->SetAttackType(vtkMeshAttack::NOISE);
    noise->SetNoiseDistribution(k % 2 ? vtkMeshAttack::GAUSSIAN : vtkMeshAttack::UNIFORM);
    noise->SetAmplitude(0.0005 + 0.0045 * ((k * 37) % 100) / 99.0);
    noise->SetSeed(k);
    auto edit = vtkSmartPointer<vtkMeshAttack>::New();
    const int kind = (k / 2) % 3; // noise alone, smoothing then noise, noise then quantisation
    edit->SetAttackType(kind == 2 ? vtkMeshAttack::QUANTIZATION : vtkMeshAttack::SMOOTHING);
    edit->SetIterations(kind == 0 ? 0 : 1 + (k * 7) % 50);
    edit->SetLambda(0.03);
    edit->SetQuantizationBits(7 + k % 5);
    if (kind == 1)
    {
      edit->SetInputData(b.patched);
      noise->SetInputConnection(edit->GetOutputPort());
      filter->SetSuspectConnection(noise->GetOutputPort());
    }
    else
    {
      noise->SetInputData(b.patched);
      edit->SetInputConnection(noise->GetOutputPort());
      filter->SetSuspectConnection(edit->GetOutputPort());
    }
    filter->Update();
    const Extracted found = swmtest::readExtraction(filter, catcher);
    ASSERT_EQ(found.errors, "") << k;
    ASSERT_TRUE(found.ran) << k;
    detections += found.detected ? 1 : 0;
    verifications += found.verified ? 1 : 0;
    belowPercent += found.log10FalseAlarm <= -2.0 ? 1 : 0;
    belowTenth += found.log10FalseAlarm <= -1.0 ? 1 : 0;
    smallest = std::min(smallest, found.log10FalseAlarm);
  }
  std::cout << meshes << " unmarked meshes, the right key: " << detections
            << " detections at 1e-6, " << verifications << " verified, " << belowPercent
            << " with P <= 0.01, " << belowTenth << " with P <= 0.1, smallest P 10^" << smallest
            << "\n";
  EXPECT_EQ(detections, 0);
  EXPECT_EQ(verifications, 0);
  EXPECT_LE(belowPercent, 0.01 * meshes + 3.0 * std::sqrt(0.01 * 0.99 * meshes));
  EXPECT_LE(belowTenth, 0.1 * meshes + 3.0 * std::sqrt(0.1 * 0.9 * meshes));
  swmtest::recordFigure("null_unmarked_meshes_trials", meshes);
  swmtest::recordFigure("null_unmarked_meshes_detections", detections);
  swmtest::recordFigure("null_unmarked_meshes_verified", verifications);
  swmtest::recordFigure("null_unmarked_meshes_share_below_percent", belowPercent / double(meshes));
  swmtest::recordFigure("null_unmarked_meshes_share_below_tenth", belowTenth / double(meshes));
  swmtest::recordFigure("null_unmarked_meshes_smallest_log10_p", smallest);
}

TEST(SpectralWatermarkExtract, RemovingTheShapeResponseHelpsAfterSmoothing)
{
  // The README's case: the small bunny, patches of 500, 64 bits, chip rate 3, strength 0.002,
  // then 30 and 50 Laplacian smoothing steps, read with and without the shape response removed.
  const char* message = "0x5357a7e4c0ffee42";
  vtkSmartPointer<vtkPolyData> mesh =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  const swmtest::Embedded b = swmtest::embed(mesh, 500, "shape key", message, 3, 0.002);
  ASSERT_EQ(b.errors, "");
  for (int steps : { 30, 50 })
  {
    const vtkSmartPointer<vtkPolyData> smoothed =
      attack(b.watermarked, vtkMeshAttack::SMOOTHING, 0, steps);
    Extracted read[2];
    for (int removed = 0; removed < 2; ++removed)
    {
      auto filter = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
      filter->SetReferenceData(b.reference);
      filter->SetSuspectData(smoothed);
      filter->SetKey("shape key");
      filter->SetRemoveShapeResponse(removed == 1);
      swmtest::MessageCatcher catcher(filter);
      filter->Update();
      read[removed] = swmtest::readExtraction(filter, catcher);
      ASSERT_TRUE(read[removed].ran) << read[removed].errors;
    }
    const int errorsWithout = bitErrors(message, read[0].bits);
    const int errorsWith = bitErrors(message, read[1].bits);
    std::cout << steps << " smoothing steps: log10 P " << read[0].log10FalseAlarm << " -> "
              << read[1].log10FalseAlarm << ", bit errors " << errorsWithout << " -> " << errorsWith
              << "\n";
    // The statistic, and the bits it is made of, only gain from the removal.
    EXPECT_LT(read[1].log10FalseAlarm, read[0].log10FalseAlarm - 3.0) << steps;
    EXPECT_LE(errorsWith, errorsWithout) << steps;
    EXPECT_TRUE(read[1].detected) << steps;
    const std::string figure = "shape_response_" + std::to_string(steps) + "_steps_";
    swmtest::recordFigure(figure + "log10_p_kept", read[0].log10FalseAlarm);
    swmtest::recordFigure(figure + "log10_p_removed", read[1].log10FalseAlarm);
    swmtest::recordFigure(figure + "bit_errors_kept", errorsWithout);
    swmtest::recordFigure(figure + "bit_errors_removed", errorsWith);
  }
}

TEST(SpectralWatermarkExtract, BadInputsAreClearErrors)
{
  const Embedded& b = bunny();
  // Different point count.
  vtkSmartPointer<vtkPolyData> small =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  EXPECT_NE(
    swmtest::extract(b.reference, small, "bunny key").errors.find("34835"), std::string::npos);
  // Same points, different cells.
  auto rewired = vtkSmartPointer<vtkPolyData>::New();
  rewired->DeepCopy(b.watermarked);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->DeepCopy(rewired->GetPolys());
  const vtkIdType triangle[3] = { 2, 1, 0 }; // cell 0 is 0 1 2: flip it
  cells->ReplaceCellAtId(0, 3, triangle);
  rewired->SetPolys(cells);
  EXPECT_NE(swmtest::extract(b.reference, rewired, "bunny key").errors.find("cells differ"),
    std::string::npos);
  // A reference with its watermark fields removed, or a future version.
  auto stripped = vtkSmartPointer<vtkPolyData>::New();
  stripped->DeepCopy(b.reference);
  stripped->GetFieldData()->RemoveArray("WatermarkChipRate");
  EXPECT_NE(swmtest::extract(stripped, b.watermarked, "bunny key").errors.find("WatermarkChipRate"),
    std::string::npos);
  // A future version; a reference of ours is version 4, with a method, a checksum and the
  // convolutional code. The older versions' checks start from it with the code removed.
  const auto edited =
    [&](double version, const char* remove, const char* name = nullptr, int value = 0)
  {
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(b.reference);
    copy->GetFieldData()->GetArray("WatermarkFormatVersion")->SetTuple1(0, version);
    if (version < 4)
    {
      copy->GetFieldData()->RemoveArray("WatermarkChannelCode");
    }
    if (remove)
    {
      copy->GetFieldData()->RemoveArray(remove);
    }
    if (name)
    {
      copy->GetFieldData()->GetArray(name)->SetTuple1(0, value);
    }
    return swmtest::extract(copy, b.watermarked, "bunny key").errors;
  };
  ASSERT_EQ(
    vtkIntArray::SafeDownCast(b.reference->GetFieldData()->GetArray("WatermarkFormatVersion"))
      ->GetValue(0),
    4);
  EXPECT_NE(edited(6, nullptr).find("format version 6"), std::string::npos) << edited(6, nullptr);
  // Version 5 adds the departures of a layout that mixes the presets.
  EXPECT_NE(edited(5, nullptr).find("no field WatermarkDepartures"), std::string::npos)
    << edited(5, nullptr);
  EXPECT_NE(
    edited(4, "WatermarkChannelCode").find("no field WatermarkChannelCode"), std::string::npos);
  EXPECT_NE(
    edited(3, "WatermarkChecksumBits").find("no field WatermarkChecksumBits"), std::string::npos);
  EXPECT_NE(edited(3, "WatermarkMethod").find("no field WatermarkMethod"), std::string::npos);
  EXPECT_NE(
    edited(3, nullptr, "WatermarkChecksumBits", 8).find("checksum of 8 bits"), std::string::npos);
  EXPECT_NE(
    edited(3, nullptr, "WatermarkMethod", 7).find("records the method 7"), std::string::npos);
  // Version 2 records the paper's method only; version 1 neither a method nor a checksum.
  EXPECT_NE(edited(2, nullptr).find("records the method 0"), std::string::npos);
  EXPECT_NE(edited(1, nullptr).find("it is damaged"), std::string::npos);
  EXPECT_NE(edited(1, "WatermarkMethod").find("it is damaged"), std::string::npos);
  // A reference of our method is not read with the paper's.
  const swmtest::Extracted refused = swmtest::extract(
    b.reference, b.watermarked, "bunny key", 0, vtkSpectralWatermarkAlgorithm::METHOD_OHBUCHI2002);
  EXPECT_FALSE(refused.ran);
  EXPECT_NE(refused.errors.find("made with the method spectralwatermark, and Method asks for "
                                "ohbuchi2002"),
    std::string::npos)
    << refused.errors;
  auto noPatches = vtkSmartPointer<vtkPolyData>::New();
  noPatches->DeepCopy(b.reference);
  noPatches->GetPointData()->RemoveArray("PatchId");
  EXPECT_NE(swmtest::extract(noPatches, b.watermarked, "bunny key").errors.find("PatchId"),
    std::string::npos);
  // The published mesh is not a reference.
  EXPECT_NE(swmtest::extract(b.watermarked, b.watermarked, "bunny key")
              .errors.find("not a "
                           "SpectralWatermark reference"),
    std::string::npos);
  // NaN coordinates in the suspect.
  auto poisoned = vtkSmartPointer<vtkPolyData>::New();
  poisoned->DeepCopy(b.watermarked);
  poisoned->GetPoints()->SetPoint(17, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_NE(swmtest::extract(b.reference, poisoned, "bunny key").errors.find("point 17"),
    std::string::npos);
  EXPECT_NE(
    swmtest::extract(b.reference, b.watermarked, "").errors.find("no Key"), std::string::npos);
}

TEST(SpectralWatermarkExtract, TheConvolutionalCodeRoundTripsAndItsReferenceSaysSo)
{
  vtkSmartPointer<vtkPolyData> mesh =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  // The whole mesh as one patch, and the chip rate chosen from it.
  const Embedded coded = swmtest::embed(mesh, 0, "code key", BunnyMessage, 0, 0.001, 0,
    vtkSpectralWatermarkAlgorithm::METHOD_SPECTRAL_WATERMARK,
    vtkSpectralWatermarkEmbed::CHANNEL_CODE_CONVOLUTIONAL);
  ASSERT_EQ(coded.errors, "");
  vtkFieldData* fields = coded.reference->GetFieldData();
  EXPECT_EQ(fields->GetArray("WatermarkFormatVersion")->GetTuple1(0), 4);
  EXPECT_EQ(fields->GetArray("WatermarkChannelCode")->GetTuple1(0),
    vtkSpectralWatermarkEmbed::CHANNEL_CODE_CONVOLUTIONAL);
  const Extracted found = swmtest::extract(coded.reference, coded.watermarked, "code key");
  ASSERT_EQ(found.errors, "");
  EXPECT_EQ(found.message, BunnyMessage);
  EXPECT_TRUE(found.detected);
  EXPECT_TRUE(found.verified);
  ASSERT_EQ(found.table->GetNumberOfRows(), 64 + 16);
  const Extracted noisy = swmtest::extract(
    coded.reference, attack(coded.watermarked, vtkMeshAttack::NOISE, 0.002), "code key");
  EXPECT_EQ(noisy.message, BunnyMessage);
  EXPECT_TRUE(noisy.verified);
  swmtest::expectNoDetection(
    swmtest::extract(coded.reference, coded.watermarked, "not the key"), "another key");

  // A damaged reference: the code's field without version 4, or version 4 with repetition.
  const auto edited = [&](double version, double code)
  {
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(coded.reference);
    copy->GetFieldData()->GetArray("WatermarkFormatVersion")->SetTuple1(0, version);
    copy->GetFieldData()->GetArray("WatermarkChannelCode")->SetTuple1(0, code);
    return swmtest::extract(copy, coded.watermarked, "code key").errors;
  };
  EXPECT_NE(
    edited(3, 1).find("records a channel code but not format version 4"), std::string::npos);
  EXPECT_NE(edited(4, 0).find("records the channel code 0"), std::string::npos);
  EXPECT_NE(edited(4, 5).find("records the channel code 5"), std::string::npos);

  // Repetition, asked for, writes version 3 as before, which reads.
  const Embedded repeated = swmtest::embed(mesh, 0, "code key", BunnyMessage, 0, 0.001, 0,
    vtkSpectralWatermarkAlgorithm::METHOD_SPECTRAL_WATERMARK,
    vtkSpectralWatermarkEmbed::CHANNEL_CODE_REPETITION);
  ASSERT_EQ(repeated.errors, "");
  EXPECT_EQ(
    repeated.reference->GetFieldData()->GetArray("WatermarkFormatVersion")->GetTuple1(0), 3);
  EXPECT_TRUE(swmtest::extract(repeated.reference, repeated.watermarked, "code key").verified);
  // Automatic, the default, takes the code when the band holds it and repeats when it does not.
  const Embedded automatic = swmtest::embed(mesh, 0, "code key", BunnyMessage, 2, 0.001);
  ASSERT_EQ(automatic.errors, "");
  EXPECT_EQ(automatic.reference->GetFieldData()->GetArray("WatermarkChannelCode"), nullptr);
  EXPECT_EQ(
    swmtest::extract(automatic.reference, automatic.watermarked, "code key").message, BunnyMessage);

  // The code needs 172 chips for 80 payload bits: a chip rate of 2 gives 160, and says so.
  const Embedded tooFew = swmtest::embed(mesh, 0, "code key", BunnyMessage, 2, 0.001, 0,
    vtkSpectralWatermarkAlgorithm::METHOD_SPECTRAL_WATERMARK,
    vtkSpectralWatermarkEmbed::CHANNEL_CODE_CONVOLUTIONAL);
  EXPECT_NE(tooFew.errors.find("needs chip rate 3 or more"), std::string::npos) << tooFew.errors;
  // The paper's method repeats, whatever ChannelCode says.
  const Embedded paper = swmtest::embed(mesh, 0, "code key", "0xdeadbeef", 10, 0.001, 0,
    vtkSpectralWatermarkAlgorithm::METHOD_OHBUCHI2002,
    vtkSpectralWatermarkEmbed::CHANNEL_CODE_CONVOLUTIONAL);
  ASSERT_EQ(paper.errors, "");
  EXPECT_EQ(paper.reference->GetFieldData()->GetArray("WatermarkChannelCode"), nullptr);
  EXPECT_EQ(swmtest::extract(paper.reference, paper.watermarked, "code key").message, "0xdeadbeef");
}

TEST(SpectralWatermarkExtract, PaperChoicesAreRecordedAndReadBack)
{
  vtkSmartPointer<vtkPolyData> mesh =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  const int ours = vtkSpectralWatermarkAlgorithm::METHOD_SPECTRAL_WATERMARK;
  // Two of the layout's choices follow the paper, the rest ours: format version 5 records them.
  const Embedded mixed = swmtest::embed(mesh, 0, "mixed key", BunnyMessage, 4, 0.001, 0, ours, -1,
    "chip-interleaving, synthesis-window, patch-partition");
  ASSERT_EQ(mixed.errors, "");
  vtkFieldData* fields = mixed.reference->GetFieldData();
  EXPECT_EQ(fields->GetArray("WatermarkFormatVersion")->GetTuple1(0), 5);
  const swm::Departures recorded = swm::Departures::all()
                                     .layoutPart()
                                     .with(swm::Departure::ChipInterleaving, false)
                                     .with(swm::Departure::SynthesisWindow, false);
  EXPECT_EQ(fields->GetArray("WatermarkDepartures")->GetTuple1(0), recorded.mask());
  EXPECT_EQ(fields->GetArray("WatermarkMethod")->GetTuple1(0), ours);
  const Extracted found = swmtest::extract(mixed.reference, mixed.watermarked, "mixed key");
  ASSERT_EQ(found.errors, "");
  EXPECT_EQ(found.message, BunnyMessage);
  EXPECT_TRUE(found.verified);
  // Extraction's own choices may follow the paper too; noise keeps it from being trivial.
  vtkSmartPointer<vtkPolyData> noisy = attack(mixed.watermarked, vtkMeshAttack::NOISE, 0.001);
  const Extracted plain = swmtest::extract(mixed.reference, noisy, "mixed key", 0,
    vtkSpectralWatermarkAlgorithm::METHOD_FROM_REFERENCE, "shape-response,patch-weights");
  ASSERT_EQ(plain.errors, "");
  EXPECT_EQ(plain.message, BunnyMessage);
  swmtest::expectNoDetection(
    swmtest::extract(mixed.reference, mixed.watermarked, "not the key"), "another key");

  // The layout is chosen at embedding: naming one of its departures at extraction is refused.
  const Embedded standard = swmtest::embed(mesh, 0, "mixed key", BunnyMessage, 4, 0.001);
  ASSERT_EQ(standard.errors, "");
  EXPECT_EQ(
    standard.reference->GetFieldData()->GetArray("WatermarkFormatVersion")->GetTuple1(0), 4);
  const Extracted refused = swmtest::extract(standard.reference, standard.watermarked, "mixed key",
    0, vtkSpectralWatermarkAlgorithm::METHOD_FROM_REFERENCE, "chip-interleaving");
  EXPECT_FALSE(refused.ran);
  EXPECT_NE(refused.errors.find("chosen at embedding"), std::string::npos) << refused.errors;
  // The reference read with the other layout would lose the message: the refusal is needed.
  auto relabelled = vtkSmartPointer<vtkPolyData>::New();
  relabelled->DeepCopy(mixed.reference);
  relabelled->GetFieldData()
    ->GetArray("WatermarkDepartures")
    ->SetTuple1(0, swm::Departures::all().layoutPart().mask());
  EXPECT_GT(
    bitErrors(swmtest::extract(relabelled, mixed.watermarked, "mixed key").bits, found.bits), 8);
  // An unknown name, an unknown departure, and a departure field without version 5.
  EXPECT_NE(swmtest::extract(standard.reference, standard.watermarked, "mixed key", 0,
              vtkSpectralWatermarkAlgorithm::METHOD_FROM_REFERENCE, "windowing")
              .errors.find("unknown paper choice 'windowing'"),
    std::string::npos);
  for (const bool patches : { true, false })
  {
    vtkSmartPointer<vtkPolyDataAlgorithm> filter;
    if (patches)
    {
      filter = vtkSmartPointer<vtkWatermarkPatchFilter>::New();
      vtkWatermarkPatchFilter::SafeDownCast(filter)->SetPaperChoices("windowing");
      filter->SetInputDataObject(mesh);
    }
    else
    {
      auto embed = vtkSmartPointer<vtkSpectralWatermarkEmbed>::New();
      embed->SetKey("k");
      embed->SetMessage(BunnyMessage);
      embed->SetPaperChoices("windowing");
      embed->SetInputDataObject(mixed.patched);
      filter = embed;
    }
    swmtest::MessageCatcher catcher(filter);
    filter->Update();
    EXPECT_NE(catcher.errors().find("unknown paper choice 'windowing'"), std::string::npos)
      << catcher.errors();
  }
  relabelled->GetFieldData()->GetArray("WatermarkDepartures")->SetTuple1(0, 1 << 13);
  EXPECT_NE(swmtest::extract(relabelled, mixed.watermarked, "mixed key")
              .errors.find("choices this build does not know"),
    std::string::npos);
  relabelled->GetFieldData()->GetArray("WatermarkFormatVersion")->SetTuple1(0, 4);
  EXPECT_NE(swmtest::extract(relabelled, mixed.watermarked, "mixed key")
              .errors.find("records departures but not format version 5"),
    std::string::npos);
}
