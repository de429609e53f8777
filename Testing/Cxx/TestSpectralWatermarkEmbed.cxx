// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSpectralWatermarkEmbed.h"
#include "vtkWatermarkPatchFilter.h"

#include "swmTestSupport.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkMeshFileWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTriangleMeshPointNormals.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace
{

using swmtest::embed;
using swmtest::Embedded;

std::set<std::string> arrayNames(vtkFieldData* data)
{
  std::set<std::string> names;
  for (int i = 0; data && i < data->GetNumberOfArrays(); ++i)
  {
    names.insert(data->GetArrayName(i));
  }
  return names;
}

/// The triangle mesh with point normals computed afresh as the published mesh gets them, by
/// vtkTriangleMeshPointNormals (area-weighted, unit length), from a copy without the normals it
/// may carry.
vtkSmartPointer<vtkPolyData> withComputedNormals(vtkPolyData* mesh)
{
  auto bare = vtkSmartPointer<vtkPolyData>::New();
  bare->ShallowCopy(mesh);
  bare->GetPointData()->SetNormals(nullptr);
  auto normals = vtkSmartPointer<vtkTriangleMeshPointNormals>::New();
  normals->SetInputData(bare);
  normals->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(normals->GetOutput());
  return result;
}

/// The mesh with point normals that are not of unit length, as some files store them (the
/// Cyberware horse's MeshLab re-save, for one).
vtkSmartPointer<vtkPolyData> withStoredNormals(vtkPolyData* mesh)
{
  vtkSmartPointer<vtkPolyData> stored = withComputedNormals(mesh);
  vtkDataArray* n = stored->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      n->SetComponent(i, a, 3.0 * n->GetComponent(i, a));
    }
  }
  return stored;
}

/// RMS displacement over all vertices, relative to the bounding-box diagonal.
double relativeRmsDisplacement(vtkPolyData* a, vtkPolyData* b)
{
  double sum = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    sum += vtkMath::Distance2BetweenPoints(p, q);
  }
  return std::sqrt(sum / a->GetNumberOfPoints()) / a->GetLength();
}

} // namespace

TEST(SpectralWatermarkEmbed, LargeBunnyWithThePapersHorseParameters)
{
  // Ohbuchi et al.'s horse: patches of 7000 vertices, 32 bits, chip rate 10, beta 0.001.
  vtkSmartPointer<vtkPolyData> large =
    withStoredNormals(swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off")));
  const Embedded two = embed(large, 7000, "bunny key", "0xdeadbeef", 10, 0.001, 2);
  ASSERT_EQ(two.errors, "");
  const double rms = relativeRmsDisplacement(large, two.watermarked);
  std::cout << "bunny: RMS displacement " << 100.0 * rms << "% of the diagonal, embedded in "
            << two.seconds << " s with 2 threads\n";
  RecordProperty("rms_percent_of_diagonal", std::to_string(100.0 * rms));
  RecordProperty("seconds_2_threads", std::to_string(two.seconds));
  // alpha over sqrt(3 * 320 / 7000) of the patch vertices, less the window's fade at patch
  // borders: about 2e-4 of the diagonal.
  EXPECT_GT(rms, 1.5e-4);
  EXPECT_LT(rms, 3.0e-4);

  // Only patch vertices move.
  auto* ids = two.reference->GetPointData()->GetArray("PatchId");
  vtkIdType moved = 0;
  for (vtkIdType i = 0; i < large->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    large->GetPoint(i, a);
    two.watermarked->GetPoint(i, b);
    const bool same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
    if (ids->GetTuple1(i) < 0)
    {
      ASSERT_TRUE(same) << "vertex " << i << " is outside every patch but moved";
    }
    moved += same ? 0 : 1;
  }
  vtkIdType inPatches = 0;
  for (vtkIdType i = 0; i < large->GetNumberOfPoints(); ++i)
  {
    inPatches += ids->GetTuple1(i) >= 0 ? 1 : 0;
  }
  EXPECT_EQ(moved, inPatches);
  EXPECT_GE(inPatches, 3 * 7000);

  // Bit-identical with one thread.
  const Embedded one = embed(large, 7000, "bunny key", "0xdeadbeef", 10, 0.001, 1);
  std::cout << "bunny: embedded in " << one.seconds << " s with 1 thread\n";
  for (vtkIdType i = 0; i < large->GetNumberOfPoints(); ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      ASSERT_EQ(one.watermarked->GetPoint(i)[a], two.watermarked->GetPoint(i)[a]);
    }
  }

  // The input's normals are not unit vectors; the published ones are recomputed on the moved
  // points.
  vtkDataArray* normals = two.watermarked->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  EXPECT_NE(normals, large->GetPointData()->GetNormals());
  vtkSmartPointer<vtkPolyData> fresh = withComputedNormals(two.watermarked);
  vtkDataArray* expected = fresh->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < large->GetNumberOfPoints(); i += 101)
  {
    double normal[3];
    normals->GetTuple(i, normal);
    EXPECT_NEAR(vtkMath::Norm(normal), 1.0, 1e-6) << "vertex " << i;
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_NEAR(normal[a], expected->GetComponent(i, a), 1e-6);
    }
  }
}

TEST(SpectralWatermarkEmbed, PublishedMeshLeaksNothing)
{
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  const char* key = "a very secret key 123";
  const Embedded result = embed(bunny, 500, key, "0xfeedface", 3, 0.002);
  ASSERT_EQ(result.errors, "");
  EXPECT_EQ(arrayNames(result.watermarked->GetPointData()), arrayNames(bunny->GetPointData()));
  EXPECT_EQ(arrayNames(result.watermarked->GetCellData()), arrayNames(bunny->GetCellData()));
  EXPECT_EQ(arrayNames(result.watermarked->GetFieldData()), arrayNames(bunny->GetFieldData()));
  EXPECT_EQ(result.watermarked->GetNumberOfPoints(), bunny->GetNumberOfPoints());
  EXPECT_EQ(result.watermarked->GetPolys(), bunny->GetPolys());

  // The reference has what extraction needs, and not the key.
  const std::set<std::string> fields = arrayNames(result.reference->GetFieldData());
  for (const char* name :
    { "PatchCenterIds", "WatermarkFormatVersion", "WatermarkMessageLength", "WatermarkChipRate",
      "WatermarkBandStart", "WatermarkBandLength", "WatermarkStrength", "WatermarkAlpha" })
  {
    EXPECT_EQ(fields.count(name), 1u) << name;
  }
  EXPECT_EQ(result.reference->GetFieldData()->GetArray("WatermarkMessageLength")->GetTuple1(0), 32);
  EXPECT_NE(result.reference->GetPointData()->GetArray("PatchId"), nullptr);
  for (vtkIdType i = 0; i < bunny->GetNumberOfPoints(); ++i)
  {
    ASSERT_EQ(result.reference->GetPoint(i)[0], bunny->GetPoint(i)[0]);
  }

  // No file holds the key or the message; the published mesh, in every format we write, holds
  // no patch, centre or parameter either.
  const std::filesystem::path folder = std::filesystem::path(testing::TempDir()) / "swm-leak";
  std::filesystem::create_directories(folder);
  const auto bytesOf = [&](vtkPolyData* mesh, const std::string& name)
  {
    auto writer = vtkSmartPointer<vtkMeshFileWriter>::New();
    writer->SetFileName((folder / name).c_str());
    writer->SetOverwrite(true);
    writer->SetInputData(mesh);
    writer->Write();
    std::ifstream file(folder / name, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  };
  // The message in every form a file could carry it: hexadecimal text in either case, its four
  // bytes in either order, and its 32 bits as text and as one byte each.
  const std::uint32_t message = 0xfeedface;
  std::vector<std::pair<std::string, std::string>> secrets = { { "the key", key },
    { "the message as hexadecimal", "feedface" }, { "the message in capitals", "FEEDFACE" } };
  std::string bigEndian, littleEndian, bitText, bitBytes;
  for (int b = 3; b >= 0; --b)
  {
    bigEndian += static_cast<char>((message >> (8 * b)) & 0xff);
    littleEndian += static_cast<char>((message >> (8 * (3 - b))) & 0xff);
  }
  for (int b = 31; b >= 0; --b)
  {
    bitText += ((message >> b) & 1) ? '1' : '0';
    bitBytes += static_cast<char>((message >> b) & 1);
  }
  secrets.insert(secrets.end(),
    { { "the message's bytes, big-endian", bigEndian },
      { "the message's bytes, little-endian", littleEndian },
      { "the message's bits as text", bitText }, { "the message's bits, a byte each", bitBytes } });
  const std::string reference = bytesOf(result.reference, "r.vtp");
  for (const auto& [what, secret] : secrets)
  {
    EXPECT_EQ(reference.find(secret), std::string::npos) << "the reference holds " << what;
  }
  for (const char* name :
    { "PatchId", "PatchCenter", "PatchSizes", "Watermark", "Strength", "ChipRate" })
  {
    secrets.emplace_back(name, name);
  }
  for (const char* extension : { "vtp", "vtk", "ply", "obj", "stl", "off" })
  {
    const std::string name = std::string("w.") + extension;
    const std::string bytes = bytesOf(result.watermarked, name);
    ASSERT_GT(bytes.size(), 1000u) << name;
    for (const auto& [what, secret] : secrets)
    {
      EXPECT_EQ(bytes.find(secret), std::string::npos) << name << " holds " << what;
    }
  }
}

TEST(SpectralWatermarkEmbed, SameInputSameOutput)
{
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  const Embedded a = embed(bunny, 500, "k", "0x1234", 4, 0.001, 1);
  const Embedded b = embed(bunny, 500, "k", "0x1234", 4, 0.001, 2);
  const Embedded c = embed(bunny, 500, "k2", "0x1234", 4, 0.001, 2);
  ASSERT_EQ(a.errors + b.errors + c.errors, "");
  bool differs = false;
  for (vtkIdType i = 0; i < bunny->GetNumberOfPoints(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_EQ(a.watermarked->GetPoint(i)[k], b.watermarked->GetPoint(i)[k]);
      differs = differs || a.watermarked->GetPoint(i)[k] != c.watermarked->GetPoint(i)[k];
    }
  }
  EXPECT_TRUE(differs) << "another key must give another watermark";
}

TEST(SpectralWatermarkEmbed, BadParametersAreClearErrors)
{
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  const std::string capacity = embed(bunny, 300, "k", "0xffffffffffffffff", 10, 0.001).errors;
  // 318 coefficients: 31 payload bits at chip rate 10, of which 16 are the checksum's.
  EXPECT_NE(capacity.find("(and 16 of its checksum) at chip rate 10 needs 800"), std::string::npos)
    << capacity;
  EXPECT_NE(capacity.find("at most 15 bits fit at this chip rate"), std::string::npos) << capacity;
  EXPECT_NE(capacity.find("64 bits at chip rate 3 or less"), std::string::npos) << capacity;
  EXPECT_NE(embed(bunny, 500, "", "0xff", 2, 0.001).errors.find("no Key"), std::string::npos);
  EXPECT_NE(embed(bunny, 500, "k", "", 2, 0.001).errors.find("no Message"), std::string::npos);
  EXPECT_NE(
    embed(bunny, 500, "k", "0xfg", 2, 0.001).errors.find("'g' at position 3"), std::string::npos);
  EXPECT_NE(embed(bunny, 500, "k", "12", 2, 0.001).errors.find("must be 0x"), std::string::npos);
  EXPECT_NE(embed(bunny, 500, "k", "0b", 2, 0.001).errors.find("must be 0x"), std::string::npos);
  EXPECT_NE(embed(bunny, 500, "k", "0xff", 2, 0.0).errors.find("Strength"), std::string::npos);

  auto filter = vtkSmartPointer<vtkSpectralWatermarkEmbed>::New();
  filter->SetInputData(bunny);
  filter->SetKey("k");
  filter->SetMessage("0xff");
  swmtest::MessageCatcher catcher(filter);
  filter->Update();
  EXPECT_NE(catcher.errors().find("vtkWatermarkPatchFilter"), std::string::npos)
    << catcher.errors();
}

TEST(SpectralWatermarkEmbed, KeyFileGivesTheWatermarkOfItsKey)
{
  namespace fs = std::filesystem;
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  const Embedded withKey = embed(bunny, 500, "file key", "0x1234", 4, 0.001);
  ASSERT_EQ(withKey.errors, "");
  const fs::path folder = fs::temp_directory_path() / "swm-embed-keyfile";
  fs::create_directories(folder);
  const std::string keyFile = (folder / "watermark.key").string();
  std::ofstream(keyFile) << "file key\n";

  const auto embedWithFile = [&](const char* key, const std::string& file)
  {
    auto filter = vtkSmartPointer<vtkSpectralWatermarkEmbed>::New();
    filter->SetInputData(withKey.patched);
    filter->SetKey(key);
    filter->SetKeyFile(file.c_str());
    filter->SetMessage("0x1234");
    filter->SetChipRate(4);
    filter->SetStrength(0.001);
    swmtest::MessageCatcher catcher(filter);
    filter->Update();
    return std::make_pair(catcher.errors(), vtkSmartPointer<vtkPolyData>(filter->GetOutput(0)));
  };
  const auto fromFile = embedWithFile("", keyFile);
  ASSERT_EQ(fromFile.first, "");
  EXPECT_EQ(swmtest::rmsPointDistance(fromFile.second, withKey.watermarked), 0.0);

  auto filter = vtkSmartPointer<vtkSpectralWatermarkExtract>::New();
  filter->SetReferenceData(withKey.reference);
  filter->SetSuspectData(fromFile.second);
  filter->SetKeyFile(keyFile.c_str());
  swmtest::MessageCatcher catcher(filter);
  filter->Update();
  const swmtest::Extracted found = swmtest::readExtraction(filter, catcher);
  EXPECT_EQ(found.errors, "");
  EXPECT_EQ(found.message, "0x1234");
  EXPECT_TRUE(found.detected);

  EXPECT_NE(embedWithFile("file key", keyFile).first.find("not both"), std::string::npos);
  const auto missing = embedWithFile("", (folder / "absent.key").string());
  EXPECT_NE(missing.first.find("cannot read the key file"), std::string::npos) << missing.first;
  EXPECT_EQ(missing.second->GetNumberOfPoints(), 0);
  std::ofstream((folder / "empty.key").string()).close();
  EXPECT_NE(
    embedWithFile("", (folder / "empty.key").string()).first.find("is empty"), std::string::npos);
  fs::remove_all(folder);
}
