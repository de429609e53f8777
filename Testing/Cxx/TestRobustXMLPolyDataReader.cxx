// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRobustXMLPolyDataReader.h"

#include "swmTestSupport.h"

#include "vtkBase64Utilities.h"
#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fs = std::filesystem;

namespace
{

/// A sphere of about 50,000 vertices with a point array, so the data section is large.
vtkSmartPointer<vtkPolyData> largeMesh()
{
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetThetaResolution(250);
  sphere->SetPhiResolution(202);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> mesh = sphere->GetOutput();
  auto values = vtkSmartPointer<vtkDoubleArray>::New();
  values->SetName("Height");
  values->SetNumberOfValues(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    values->SetValue(i, mesh->GetPoint(i)[2]);
  }
  mesh->GetPointData()->AddArray(values);
  return mesh;
}

enum class Layout
{
  DefaultAppendedCompressed,
  AppendedRaw,
  InlineBinaryCompressed,
  InlineBinaryRaw,
  Ascii
};

std::string writeAs(vtkPolyData* mesh, Layout layout)
{
  // Named after the test too (a parameterised one's name holds a '/'): ctest -j runs this
  // file's tests at once, in one folder.
  std::string test = testing::UnitTest::GetInstance()->current_test_info()->name();
  std::replace(test.begin(), test.end(), '/', '-');
  const fs::path path = fs::path(testing::TempDir()) /
    ("swm-xml-" + test + "-" + std::to_string(static_cast<int>(layout)) + ".vtp");
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetFileName(path.c_str());
  writer->SetInputData(mesh);
  switch (layout)
  {
    case Layout::DefaultAppendedCompressed:
      break; // VTK's defaults: appended, raw-encoded, zlib-compressed
    case Layout::AppendedRaw:
      writer->SetCompressorTypeToNone();
      break;
    case Layout::InlineBinaryCompressed:
      writer->SetDataModeToBinary();
      break;
    case Layout::InlineBinaryRaw:
      writer->SetDataModeToBinary();
      writer->SetCompressorTypeToNone();
      break;
    case Layout::Ascii:
      writer->SetDataModeToAscii();
      break;
  }
  EXPECT_EQ(writer->Write(), 1);
  return path.string();
}

std::string layoutName(const testing::TestParamInfo<Layout>& info)
{
  const char* names[] = { "DefaultAppendedCompressed", "AppendedRaw", "InlineBinaryCompressed",
    "InlineBinaryRaw", "Ascii" };
  return names[static_cast<int>(info.param)];
}

} // namespace

class RobustXMLReader : public testing::TestWithParam<Layout>
{
};

TEST_P(RobustXMLReader, ReadsBackWhatVTKWrote)
{
  vtkSmartPointer<vtkPolyData> mesh = largeMesh();
  ASSERT_GE(mesh->GetNumberOfPoints(), 50000);
  const std::string path = writeAs(mesh, GetParam());
  auto reader = vtkSmartPointer<vtkRobustXMLPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  swmtest::MessageCatcher catcher(reader);
  reader->Update();
  ASSERT_EQ(catcher.errors(), "");
  vtkPolyData* back = reader->GetOutput();
  ASSERT_EQ(back->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  ASSERT_EQ(back->GetNumberOfPolys(), mesh->GetNumberOfPolys());
  vtkDataArray* height = back->GetPointData()->GetArray("Height");
  ASSERT_NE(height, nullptr);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); i += 97)
  {
    EXPECT_EQ(back->GetPoint(i)[0], mesh->GetPoint(i)[0]);
    EXPECT_EQ(height->GetTuple1(i), mesh->GetPoint(i)[2]);
  }
}

INSTANTIATE_TEST_SUITE_P(Layouts, RobustXMLReader,
  testing::Values(Layout::DefaultAppendedCompressed, Layout::AppendedRaw,
    Layout::InlineBinaryCompressed, Layout::InlineBinaryRaw, Layout::Ascii),
  layoutName);

TEST(RobustXMLReader, PlainReaderStillFailsHere)
{
  // Documents the platform bug the robust reader exists for. Where VTK's own reader copes
  // (a VTK with the upstream fix, or an Expat without deferral), there is nothing to show.
  vtkSmartPointer<vtkPolyData> mesh = largeMesh();
  const std::string path = writeAs(mesh, Layout::DefaultAppendedCompressed);
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  swmtest::MessageCatcher catcher(reader);
  reader->Update();
  if (catcher.errors().empty())
  {
    GTEST_SKIP() << "this VTK and Expat read appended data without help";
  }
  EXPECT_LT(reader->GetOutput()->GetNumberOfPoints(), mesh->GetNumberOfPoints());
}

namespace
{

/// Reads `bytes` as a .vtp; returns the reader's errors.
std::string readErrors(const std::string& bytes, vtkIdType* points = nullptr)
{
  auto reader = vtkSmartPointer<vtkRobustXMLPolyDataReader>::New();
  reader->ReadFromInputStringOn();
  reader->SetInputString(bytes);
  swmtest::MessageCatcher catcher(reader);
  reader->Update();
  if (points)
  {
    *points = reader->GetOutput()->GetNumberOfPoints();
  }
  return catcher.errors();
}

std::string readFile(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

} // namespace

TEST(RobustXMLReader, RefusesHeadersThatClaimMoreThanTheFileHolds)
{
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->Update();
  const std::string original =
    readFile(writeAs(sphere->GetOutput(), Layout::DefaultAppendedCompressed));
  vtkIdType points = 0;
  ASSERT_EQ(readErrors(original, &points), "");
  EXPECT_EQ(points, sphere->GetOutput()->GetNumberOfPoints());

  // A point count no file of this size could hold.
  std::string bytes = original;
  const std::string count = "NumberOfPoints=\"" + std::to_string(points) + "\"";
  ASSERT_NE(bytes.find(count), std::string::npos);
  bytes.replace(bytes.find(count), count.size(), "NumberOfPoints=\"900000000000\"");
  EXPECT_NE(readErrors(bytes).find("corrupt"), std::string::npos);

  // The first compressed array's block count (VTK's writer encodes appended data in base64,
  // with 32-bit headers), set to four billion: VTK would allocate 16 GB for its block sizes.
  bytes = original;
  ASSERT_NE(bytes.find("<AppendedData encoding=\"base64\">"), std::string::npos);
  const size_t data = bytes.find('_', bytes.find("<AppendedData")) + 1;
  unsigned char header[9];
  ASSERT_EQ(vtkBase64Utilities::DecodeSafely(
              reinterpret_cast<const unsigned char*>(bytes.data() + data), 12, header, 9),
    9u);
  for (int b = 0; b < 4; ++b)
  {
    header[b] = 0xF0;
  }
  unsigned char encoded[13];
  ASSERT_EQ(vtkBase64Utilities::Encode(header, 9, encoded), 12u);
  bytes.replace(data, 12, reinterpret_cast<const char*>(encoded), 12);
  const std::string errors = readErrors(bytes);
  EXPECT_NE(errors.find("blocks"), std::string::npos) << errors;
}

TEST(RobustXMLReader, RefusesCellOffsetsThatClaimMoreThanTheFileHolds)
{
  // VTK sizes the connectivity array by the last cell offset, before reading the connectivity:
  // nine hundred billion would be a 7 TB allocation.
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->Update();
  const std::string original = readFile(writeAs(sphere->GetOutput(), Layout::Ascii));
  ASSERT_EQ(readErrors(original), "");
  std::string bytes = original;
  const size_t offsets = bytes.find("Name=\"offsets\"", bytes.find("<Polys>"));
  ASSERT_NE(offsets, std::string::npos);
  const size_t end = bytes.find("</DataArray>", offsets);
  const size_t lastValue = bytes.find_last_of("0123456789", end);
  const size_t firstDigit = bytes.find_last_not_of("0123456789", lastValue) + 1;
  const std::string last = bytes.substr(firstDigit, lastValue + 1 - firstDigit);
  EXPECT_EQ(std::stol(last), 3 * sphere->GetOutput()->GetNumberOfPolys());
  bytes.replace(firstDigit, last.size(), "900000000000");
  const std::string errors = readErrors(bytes);
  EXPECT_NE(errors.find("900000000000 connectivity entries"), std::string::npos) << errors;
}

TEST(RobustXMLReader, RefusesArraysTooSmallForWhatTheyAreAskedToHold)
{
  // Points with one component where the piece needs three: VTK's own check of this leaks the
  // iterator it made (found by FuzzVTPReader); the reader refuses the file first.
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->Update();
  std::string bytes = readFile(writeAs(sphere->GetOutput(), Layout::Ascii));
  const size_t points = bytes.find("Name=\"Points\"", bytes.find("<Points>"));
  ASSERT_NE(points, std::string::npos);
  const std::string three = "NumberOfComponents=\"3\"";
  const size_t components = bytes.find(three, points);
  ASSERT_NE(components, std::string::npos);
  bytes.replace(components, three.size(), "NumberOfComponents=\"1\"");
  const std::string errors = readErrors(bytes);
  EXPECT_NE(errors.find("is asked for"), std::string::npos) << errors;
}

TEST(RobustXMLReader, RefusesCellsThatNameMissingPoints)
{
  // VTK's reader passes such cells on (found by FuzzVTPReader); every filter would then read
  // outside the points.
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->Update();
  std::string bytes = readFile(writeAs(sphere->GetOutput(), Layout::Ascii));
  const size_t connectivity = bytes.find("Name=\"connectivity\"", bytes.find("<Polys>"));
  ASSERT_NE(connectivity, std::string::npos);
  const size_t first = bytes.find_first_of("0123456789", bytes.find('>', connectivity));
  const size_t end = bytes.find_first_not_of("0123456789", first);
  bytes.replace(first, end - first, "99999");
  const std::string errors = readErrors(bytes);
  EXPECT_NE(errors.find("refers to point 99999, but there are"), std::string::npos) << errors;
}

TEST(RobustXMLReader, RefusesCompressedBlocksLargerThanTheFile)
{
  // A block's compressed size of 3.7 GB in a 3 kB file: VTK allocates it before reading (found
  // by FuzzVTPReader; the input is in its corpus).
  const std::string errors = readErrors(
    readFile(swmtest::testDataFile("../Fuzz/corpus/vtp/compressed_block_too_large.vtp")));
  EXPECT_NE(errors.find("compressed bytes in the"), std::string::npos) << errors;
}

TEST(RobustXMLReader, RefusesCompressedHeadersThatDisagreeWithThemselves)
{
  // VTK divides by a block size of 0, and copies a last block larger than a block whole into
  // the array (found by FuzzVTPReader); no blocks with a last block dereferences none.
  const auto file = [](const std::string& header)
  {
    return "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
           "byte_order=\"LittleEndian\" header_type=\"UInt32\" "
           "compressor=\"vtkZLibDataCompressor\">\n<PolyData><Piece NumberOfPoints=\"1\" "
           "NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
           "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"binary\">" +
      header + "</DataArray></Points>\n</Piece></PolyData></VTKFile>\n";
  };
  vtkIdType points = 0;
  EXPECT_EQ(readErrors(file("AQAAAAwAAAAMAAAACwAAAA==eJxjYEAAAAAMAAE="), &points), "");
  EXPECT_EQ(points, 1);
  for (const char* header : { "AQAAAAAAAAAMAAAACwAAAA==eJxjYEAAAAAMAAE=",
         "AQAAAAQAAABAAAAADAAAAA==eJxjYKAMAAAAQAAB", "AAAAAACAAAAQAAAAeJxjYEAFAAAQAAE=" })
  {
    const std::string errors = readErrors(file(header));
    EXPECT_NE(errors.find("the last of"), std::string::npos) << header << ": " << errors;
  }
}
