// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshFileReader.h"
#include "vtkMeshFileWriter.h"
#include "vtkOBJMeshReader.h"

#include "swmTestSupport.h"

#include "vtkCellArray.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridWriter.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace
{

/// A fresh, empty folder for one test.
fs::path scratchFolder(const std::string& name)
{
  const fs::path folder = fs::path(testing::TempDir()) / ("swm-" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string readErrors(const std::string& path)
{
  auto reader = vtkSmartPointer<vtkMeshFileReader>::New();
  reader->SetFileName(path.c_str());
  swmtest::MessageCatcher catcher(reader);
  reader->Update();
  return catcher.errors();
}

std::string write(vtkPolyData* mesh, const std::string& path, bool overwrite = true)
{
  auto writer = vtkSmartPointer<vtkMeshFileWriter>::New();
  writer->SetFileName(path.c_str());
  writer->SetOverwrite(overwrite);
  writer->SetInputData(mesh);
  swmtest::MessageCatcher catcher(writer);
  writer->Write();
  return catcher.errors();
}

/// Largest distance between corresponding points, in order or, for formats that renumber
/// (STL merges its triangle corners), to the nearest point.
double maximumPointDistance(vtkPolyData* a, vtkPolyData* b, bool sameOrder)
{
  auto locator = vtkSmartPointer<vtkStaticPointLocator>::New();
  locator->SetDataSet(b);
  locator->BuildLocator();
  double largest = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(sameOrder ? i : locator->FindClosestPoint(p), q);
    largest = std::max(largest, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
  }
  return largest;
}

std::string fileParameterName(const std::string& file)
{
  std::string name;
  for (const char c : file)
  {
    name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  }
  return name;
}

} // namespace

struct BundledMesh
{
  const char* file;
  vtkIdType points;
  vtkIdType polygons;
};

class ReadsBundledMesh : public testing::TestWithParam<BundledMesh>
{
};

TEST_P(ReadsBundledMesh, WithItsVertexAndFaceCounts)
{
  const BundledMesh& expected = GetParam();
  vtkSmartPointer<vtkPolyData> mesh = swmtest::readMesh(swmtest::dataFile(expected.file));
  EXPECT_EQ(mesh->GetNumberOfPoints(), expected.points);
  EXPECT_EQ(mesh->GetNumberOfPolys(), expected.polygons);
}

// The counts of Data/SOURCES.md. res3 and res4 say `vertex_index`, not `vertex_indices`; the
// elephant starts with a UTF-8 byte-order mark; the human writes faces as v/vt/vn.
INSTANTIATE_TEST_SUITE_P(MeshFileReader, ReadsBundledMesh,
  testing::Values(BundledMesh{ "bun_zipper_res4.ply", 453, 948 },
    BundledMesh{ "bunny_libigl_3485v.off", 3485, 6966 },
    BundledMesh{ "bunny_closed_34835v.off", 34835, 69666 },
    BundledMesh{ "elephant_cgal_2775v.off", 2775, 5558 },
    BundledMesh{ "spot_triangulated.obj", 2930, 5856 }, BundledMesh{ "boot.obj", 19931, 39906 },
    BundledMesh{ "human_neutral.obj", 10475, 20908 }, BundledMesh{ "Wuson.off", 3205, 3732 }),
  [](const testing::TestParamInfo<BundledMesh>& info)
  { return fileParameterName(info.param.file); });

TEST(MeshFileReader, ReadsTheResThreeBunnyWithVertexIndex)
{
  vtkSmartPointer<vtkPolyData> mesh =
    swmtest::readMesh(swmtest::testDataFile("bun_zipper_res3.ply"));
  EXPECT_EQ(mesh->GetNumberOfPoints(), 1889);
  EXPECT_EQ(mesh->GetNumberOfPolys(), 3851);
}

struct WrittenFormat
{
  const char* extension;
  double tolerance; // relative to the bounding-box diagonal
  bool sameOrder;
};

class RoundTrips : public testing::TestWithParam<WrittenFormat>
{
};

TEST_P(RoundTrips, PointsAndPolygons)
{
  const WrittenFormat& format = GetParam();
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  const fs::path folder = scratchFolder(std::string("roundtrip") + (format.extension + 1));
  const std::string path = (folder / (std::string("bunny") + format.extension)).string();
  ASSERT_EQ(write(bunny, path), "");
  vtkSmartPointer<vtkPolyData> back = swmtest::readMesh(path);
  ASSERT_EQ(back->GetNumberOfPoints(), bunny->GetNumberOfPoints());
  ASSERT_EQ(back->GetNumberOfPolys(), bunny->GetNumberOfPolys());
  EXPECT_LE(
    maximumPointDistance(bunny, back, format.sameOrder), format.tolerance * bunny->GetLength());
  // Nothing but the file itself is left in the folder.
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
}

// .off, .vtp and .vtk keep doubles exactly; .ply, .stl and .obj hold floats or rounded text.
INSTANTIATE_TEST_SUITE_P(MeshFileWriter, RoundTrips,
  testing::Values(WrittenFormat{ ".off", 0.0, true }, WrittenFormat{ ".vtp", 0.0, true },
    WrittenFormat{ ".vtk", 0.0, true }, WrittenFormat{ ".ply", 1e-7, true },
    WrittenFormat{ ".stl", 1e-7, false }, WrittenFormat{ ".obj", 1e-6, true }),
  [](const testing::TestParamInfo<WrittenFormat>& info)
  { return std::string(info.param.extension + 1); });

TEST(MeshFileWriter, RefusesToOverwriteWhenAskedTo)
{
  vtkSmartPointer<vtkPolyData> bunny = swmtest::readMesh(swmtest::dataFile("bun_zipper_res4.ply"));
  const fs::path folder = scratchFolder("overwrite");
  const std::string path = (folder / "kept.off").string();
  {
    std::ofstream original(path);
    original << "precious";
  }
  EXPECT_NE(write(bunny, path, false).find("exists"), std::string::npos);
  std::ifstream kept(path);
  std::string text;
  kept >> text;
  EXPECT_EQ(text, "precious");
  EXPECT_EQ(write(bunny, path, true), "");
  EXPECT_EQ(swmtest::readMesh(path)->GetNumberOfPoints(), 453);
}

TEST(MeshFileWriter, BadDestinationsFailCleanly)
{
  vtkSmartPointer<vtkPolyData> bunny = swmtest::readMesh(swmtest::dataFile("bun_zipper_res4.ply"));
  const fs::path folder = scratchFolder("baddest");
  EXPECT_NE(
    write(bunny, (folder / "missing" / "x.ply").string()).find("Cannot write"), std::string::npos);
  EXPECT_NE(write(bunny, (folder / "x.xyz").string()).find("extension"), std::string::npos);
  EXPECT_NE(write(bunny, folder.string() + "/").find("Cannot write"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST(MeshFileReader, BadFilesFailWithTheirName)
{
  const fs::path folder = scratchFolder("badfiles");
  EXPECT_NE(readErrors((folder / "absent.ply").string()).find("no such file"), std::string::npos);
  EXPECT_NE(readErrors(folder.string()).find("directory"), std::string::npos);
  const std::string unknown = (folder / "mesh.xyz").string();
  std::ofstream(unknown) << "1 2 3\n";
  EXPECT_NE(readErrors(unknown).find("extension"), std::string::npos);
  const std::string empty = (folder / "empty.ply").string();
  std::ofstream(empty).flush();
  EXPECT_NE(readErrors(empty).find("empty.ply"), std::string::npos);
  const std::string text = (folder / "text.vtp").string();
  std::ofstream(text) << "this is not XML";
  EXPECT_NE(readErrors(text).find("text.vtp"), std::string::npos);

  // A legacy file with another data set type.
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->InsertNextPoint(0, 0, 0);
  grid->SetPoints(points);
  const std::string other = (folder / "grid.vtk").string();
  auto gridWriter = vtkSmartPointer<vtkUnstructuredGridWriter>::New();
  gridWriter->SetFileName(other.c_str());
  gridWriter->SetInputData(grid);
  gridWriter->Write();
  EXPECT_NE(readErrors(other), "");
}

TEST(MeshFileReader, PLYFacesMustNameTheirVertices)
{
  // vtkPLYReader reads outside its points for a face index past them (found by FuzzPLYCheck).
  const fs::path folder = scratchFolder("plyindices");
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\n"
                             "property list uchar int vertex_indices\nend_header\n"
                             "0 0 0\n1 0 0\n0 1 0\n";
  const std::string good = (folder / "good.ply").string();
  std::ofstream(good) << header << "3 0 1 2\n";
  EXPECT_EQ(readErrors(good), "");
  for (const char* face : { "3 0 1 3\n", "3 0 -1 2\n" })
  {
    const std::string bad = (folder / "bad.ply").string();
    std::ofstream(bad) << header << face;
    EXPECT_NE(
      readErrors(bad).find("face 0 of 1 names a vertex outside the 3 vertices"), std::string::npos)
      << readErrors(bad);
  }

  // "end_headerce" does not end the header (for vtkPLYReader either), so what follows is header.
  const std::string prefixed = (folder / "prefixed.ply").string();
  std::string prefixedHeader = header;
  prefixedHeader.insert(prefixedHeader.find("element face"), "end_headerce 4\nproperty liwt\n");
  std::ofstream(prefixed) << prefixedHeader << "3 0 1 2\n";
  EXPECT_NE(
    readErrors(prefixed).find("'end_headerce 4' is not a PLY header line"), std::string::npos)
    << readErrors(prefixed);

  // Two x and no y (found by FuzzPLYCheck).
  const std::string twoX = (folder / "twox.ply").string();
  std::string twoXHeader = header;
  twoXHeader.replace(twoXHeader.find("property float y"), 16, "property float x");
  std::ofstream(twoX) << twoXHeader << "3 0 1 2\n";
  EXPECT_NE(readErrors(twoX).find("element vertex has two properties named x"), std::string::npos)
    << readErrors(twoX);

  // An ASCII item over two lines: vtkPLYReader reads past the first line's words.
  const std::string split = (folder / "split.ply").string();
  std::string splitBody = header;
  splitBody.replace(splitBody.find("1 0 0\n"), 6, "1 0\n0\n");
  std::ofstream(split) << splitBody << "3 0 1 2\n";
  EXPECT_NE(readErrors(split).find("the line of element vertex 1 of 3 ends before its values do"),
    std::string::npos)
    << readErrors(split);

  // A face element without its index list: vtkPLYReader frees memory it does not own.
  const std::string unlisted = (folder / "unlisted.ply").string();
  std::string withoutList = header;
  withoutList.replace(withoutList.find("property list uchar int vertex_indices"),
    std::string("property list uchar int vertex_indices").size(), "property int vertex2");
  std::ofstream(unlisted) << withoutList << "5\n";
  EXPECT_NE(readErrors(unlisted).find("no vertex_indices"), std::string::npos)
    << readErrors(unlisted);

  // A header line of no known keyword (found by FuzzPLYCheck).
  const std::string unknown = (folder / "unknown.ply").string();
  std::string withUnknown = header;
  withUnknown.insert(withUnknown.find("property float y"), "prxxoperty float w\n");
  std::ofstream(unknown) << withUnknown << "3 0 1 2\n";
  EXPECT_NE(readErrors(unknown).find("is not a PLY header line"), std::string::npos)
    << readErrors(unknown);
  std::string withEmpty = header;
  withEmpty.insert(withEmpty.find("element vertex"), "element nothing 1.0\n");
  std::ofstream(unknown) << withEmpty << "3 0 1 2\n";
  EXPECT_NE(
    readErrors(unknown).find("'element nothing 1.0' is not a PLY header line"), std::string::npos)
    << readErrors(unknown);
  withEmpty = header;
  withEmpty.insert(withEmpty.find("element vertex"), "element nothing 1\n");
  std::ofstream(unknown) << withEmpty << "3 0 1 2\n";
  EXPECT_NE(readErrors(unknown).find("element nothing has no properties"), std::string::npos)
    << readErrors(unknown);

  // The same in big-endian binary, with a 32-bit index past the vertices.
  std::string binary = "ply\nformat binary_big_endian 1.0\nelement vertex 3\n"
                       "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                       "property list uchar int vertex_indices\nend_header\n";
  binary.append(36, '\0');
  const unsigned char face[] = { 3, 0, 0, 0, 0, 0, 0, 0, 1, 0, 6, 0, 2 };
  binary.append(reinterpret_cast<const char*>(face), sizeof face);
  const std::string bad = (folder / "bad_binary.ply").string();
  std::ofstream(bad, std::ios::binary) << binary;
  EXPECT_NE(readErrors(bad).find("names a vertex outside"), std::string::npos) << readErrors(bad);
}

TEST(MeshFileReader, PLYTextIsSplitAsVTKSplitsIt)
{
  // vtkPLYReader splits a line only at spaces and tabs: "3\f0 1 2" is three
  // words to it, and it read past them (found by FuzzPLYCheck in CI).
  const fs::path folder = scratchFolder("plywords");
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\n"
                             "property list uchar int vertex_indices\nend_header\n"
                             "0 0 0\n1 0 0\n0 1 0\n";
  const std::string path = (folder / "words.ply").string();
  std::ofstream(path) << header << "3\t0 1 2\r\n";
  EXPECT_EQ(readErrors(path), "");
  std::ofstream(path) << header << "3 0 1\r2\n";
  EXPECT_NE(
    readErrors(path).find("its ASCII body holds the control character 13"), std::string::npos)
    << readErrors(path);
  std::ofstream(path) << header << "3\f0 1 2\n";
  EXPECT_NE(
    readErrors(path).find("its ASCII body holds the control character 12"), std::string::npos)
    << readErrors(path);
  std::ofstream(path) << header << "3 0 1+2\n";
  EXPECT_NE(readErrors(path).find("ends inside a list"), std::string::npos) << readErrors(path);
  std::string badHeader = header;
  badHeader.replace(badHeader.find("element face"), 12, "element\vface");
  std::ofstream(path) << badHeader << "3 0 1 2\n";
  EXPECT_NE(readErrors(path).find("its header holds the control character 11"), std::string::npos)
    << readErrors(path);
  std::ofstream(path) << header << "3 0 1 " << std::string(4000, ' ') << "2\n";
  EXPECT_NE(readErrors(path).find("has a line longer than 4000 bytes"), std::string::npos)
    << readErrors(path);
  // A list vtkPLYReader does not read, in the face or vertex element of an ASCII file, made it
  // write outside its buffers (found by FuzzPLYCheck); texture coordinates it reads.
  std::string lists = header;
  lists.replace(
    lists.find("property list uchar int vertex_indices"), 0, "property list uchar int other\n");
  std::ofstream(path) << lists << "1 7 3 0 1 2\n";
  EXPECT_NE(readErrors(path).find("its face element has the list property other, which VTK's "
                                  "PLY reader cannot skip in an ASCII file"),
    std::string::npos)
    << readErrors(path);
  std::string texture = header;
  texture.replace(texture.find("end_header"), 0, "property list uchar float texcoord\n");
  std::ofstream(path) << texture << "3 0 1 2 6 0 0 1 0 0 1\n";
  EXPECT_EQ(readErrors(path), "");
}

TEST(MeshFileReader, PLYElementsFormatAndLastLineAsVTKReadsThem)
{
  // Found by FuzzPLYCheck: vtkPLYReader asserts on a last line without its line feed, leaks on
  // an unknown format, and reads the wrong bytes when an element it skips comes first.
  const fs::path folder = scratchFolder("plyorder");
  const std::string vertices = "element vertex 3\nproperty float x\nproperty float y\n"
                               "property float z\n";
  const std::string faces = "element face 1\nproperty list uchar int vertex_indices\n";
  const std::string path = (folder / "order.ply").string();
  const auto errors = [&](const std::string& text)
  {
    std::ofstream(path) << text;
    return readErrors(path);
  };
  const std::string ascii = "ply\nformat ascii 1.0\n";
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(errors(ascii + vertices + faces + "end_header\n" + body + "3 0 1 2\n"), "");
  EXPECT_NE(errors(ascii + vertices + faces + "end_header\n" + body + "3 0 1 2")
              .find("face 0, does not end with a line feed"),
    std::string::npos);
  EXPECT_NE(errors("ply\ncomment c\nformat bogus 1.0\nformat ascii 1.0\n" + vertices +
              "end_header\n" + body)
              .find("'format bogus 1.0' is not a PLY header line"),
    std::string::npos);
  EXPECT_NE(errors(ascii + "format ascii 1.0\n" + vertices + "end_header\n" + body)
              .find("two format lines"),
    std::string::npos);
  const std::string extra = "element extra 1\nproperty uchar v\n";
  EXPECT_NE(errors(ascii + vertices + extra + faces + "end_header\n" + body + "200\n3 0 1 2\n")
              .find("its element face comes out of order"),
    std::string::npos);
  EXPECT_NE(errors(ascii + faces + vertices + "end_header\n3 0 1 2\n" + body)
              .find("its element face comes out of order"),
    std::string::npos);
  // Elements after the faces, or empty ones anywhere, are read past as VTK does.
  EXPECT_EQ(errors(ascii + "element empty 0\nproperty uchar v\n" + vertices + faces + extra +
              "end_header\n" + body + "3 0 1 2\n200\n"),
    "");
}

TEST(OBJMeshReader, KeepsTheVertexListAcrossTextureSeams)
{
  // Spot's faces are `v/vt` with texture seams: vtkOBJReader would give each corner its own
  // point; here the surface stays connected.
  auto reader = vtkSmartPointer<vtkOBJMeshReader>::New();
  reader->SetFileName(swmtest::dataFile("spot_triangulated.obj").c_str());
  swmtest::MessageCatcher catcher(reader);
  reader->Update();
  EXPECT_EQ(catcher.errors(), "");
  EXPECT_NE(catcher.warnings().find("texture seams"), std::string::npos);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 2930);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), 5856);
  std::ifstream file(swmtest::dataFile("spot_triangulated.obj"));
  std::string keyword;
  double first[3];
  while (file >> keyword && keyword != "v")
  {
    std::getline(file, keyword);
  }
  file >> first[0] >> first[1] >> first[2];
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_EQ(reader->GetOutput()->GetPoint(0)[a], first[a]);
  }
}

TEST(OBJMeshReader, ConsistentTexturesAndRelativeIndicesAndErrors)
{
  const fs::path folder = scratchFolder("obj");
  const std::string good = (folder / "quad.obj").string();
  std::ofstream(good) << "# a quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                         "f 1/1/1 2/2/1 3/3/1\nf -4/-4/-1 -2/-2/-1 -1/-1/-1\n";
  vtkSmartPointer<vtkPolyData> quad = swmtest::readMesh(good);
  ASSERT_EQ(quad->GetNumberOfPolys(), 2);
  ASSERT_NE(quad->GetPointData()->GetTCoords(), nullptr);
  EXPECT_DOUBLE_EQ(quad->GetPointData()->GetTCoords()->GetComponent(2, 1), 1.0);
  ASSERT_NE(quad->GetPointData()->GetNormals(), nullptr);
  const std::string bad = (folder / "bad.obj").string();
  std::ofstream(bad) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\n";
  EXPECT_NE(readErrors(bad).find("bad.obj:4: vertex index 4 is outside the 3"), std::string::npos)
    << readErrors(bad);
  std::ofstream(bad) << "v 0 0 zero\n";
  EXPECT_NE(readErrors(bad).find("'zero' is not a number"), std::string::npos);
  // A corner with no vertex index (found by FuzzOBJReader: it was read as vertex -1).
  std::ofstream(bad) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nf 1/1 2/1 /1\n";
  EXPECT_NE(
    readErrors(bad).find("bad.obj:5: the face corner '/1' has no vertex index"), std::string::npos)
    << readErrors(bad);
}
