// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkWatermarkPatchFilter.h"

#include "swmFigures.h"
#include "swmTestSupport.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

namespace
{

struct PatchResult
{
  vtkSmartPointer<vtkPolyData> output;
  std::vector<vtkIdType> patchIds;
  std::vector<vtkIdType> centers;
  std::vector<vtkIdType> sizes;
  std::string errors;
  std::string warnings;
};

PatchResult runPatches(vtkPolyData* mesh, vtkIdType patchSize, vtkIdType seed0 = -1,
  vtkIdType seed1 = -1, vtkIdType maximum = 0,
  int method = vtkSpectralWatermarkAlgorithm::METHOD_SPECTRAL_WATERMARK)
{
  auto filter = vtkSmartPointer<vtkWatermarkPatchFilter>::New();
  filter->SetInputData(mesh);
  filter->SetMethod(method);
  filter->SetPatchSize(patchSize);
  filter->SetSeedIds(seed0, seed1);
  filter->SetMaximumNumberOfPatches(maximum);
  swmtest::MessageCatcher catcher(filter);
  filter->Update();
  PatchResult result;
  result.errors = catcher.errors();
  result.warnings = catcher.warnings();
  result.output = filter->GetOutput();
  auto* ids = vtkIdTypeArray::SafeDownCast(result.output->GetPointData()->GetArray("PatchId"));
  auto* centers =
    vtkIdTypeArray::SafeDownCast(result.output->GetFieldData()->GetArray("PatchCenterIds"));
  auto* sizes = vtkIdTypeArray::SafeDownCast(result.output->GetFieldData()->GetArray("PatchSizes"));
  if (ids && centers && sizes)
  {
    result.patchIds.assign(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfValues());
    result.centers.assign(
      centers->GetPointer(0), centers->GetPointer(0) + centers->GetNumberOfValues());
    result.sizes.assign(sizes->GetPointer(0), sizes->GetPointer(0) + sizes->GetNumberOfValues());
  }
  return result;
}

/// Sizes match PatchId, every centre is in its own patch, and each patch is connected through
/// polygon edges between its own vertices.
void expectValidPatches(vtkPolyData* mesh, const PatchResult& result)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  ASSERT_EQ(static_cast<vtkIdType>(result.patchIds.size()), n);
  ASSERT_EQ(result.centers.size(), result.sizes.size());
  const vtkIdType count = static_cast<vtkIdType>(result.centers.size());
  std::vector<vtkIdType> counted(count, 0);
  for (const vtkIdType id : result.patchIds)
  {
    ASSERT_GE(id, -1);
    ASSERT_LT(id, count);
    if (id >= 0)
    {
      ++counted[id];
    }
  }
  std::vector<std::vector<vtkIdType>> adjacency(n);
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* cell;
    it->GetCurrentCell(size, cell);
    for (vtkIdType k = 0; k < size; ++k)
    {
      adjacency[cell[k]].push_back(cell[(k + 1) % size]);
      adjacency[cell[(k + 1) % size]].push_back(cell[k]);
    }
  }
  for (vtkIdType p = 0; p < count; ++p)
  {
    EXPECT_EQ(counted[p], result.sizes[p]) << "patch " << p;
    ASSERT_EQ(result.patchIds[result.centers[p]], p) << "centre outside its patch " << p;
    std::set<vtkIdType> reached{ result.centers[p] };
    std::vector<vtkIdType> stack{ result.centers[p] };
    while (!stack.empty())
    {
      const vtkIdType v = stack.back();
      stack.pop_back();
      for (const vtkIdType w : adjacency[v])
      {
        if (result.patchIds[w] == p && reached.insert(w).second)
        {
          stack.push_back(w);
        }
      }
    }
    EXPECT_EQ(static_cast<vtkIdType>(reached.size()), result.sizes[p])
      << "patch " << p << " is not connected";
  }
}

void expectInputUnchanged(vtkPolyData* input, vtkPolyData* output)
{
  ASSERT_EQ(input->GetNumberOfPoints(), output->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    input->GetPoint(i, a);
    output->GetPoint(i, b);
    ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << "point " << i << " moved";
  }
  EXPECT_EQ(input->GetPolys(), output->GetPolys());
  for (int a = 0; a < input->GetPointData()->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = input->GetPointData()->GetArray(a);
    EXPECT_EQ(output->GetPointData()->GetArray(array->GetName()), array) << array->GetName();
  }
  EXPECT_EQ(input->GetPointData()->GetArray("PatchId"), nullptr) << "the input was modified";
}

double relativeSpread(const std::vector<vtkIdType>& sizes)
{
  const auto [smallest, largest] = std::minmax_element(sizes.begin(), sizes.end());
  return static_cast<double>(*largest - *smallest) / static_cast<double>(*smallest);
}

/// Every vertex of a one-component mesh is in a patch, and every patch holds from `size` to
/// `spread` times that many vertices.
void expectPartition(vtkPolyData* mesh, const PatchResult& result, vtkIdType size, double spread)
{
  ASSERT_EQ(result.errors, "");
  expectValidPatches(mesh, result);
  for (const vtkIdType id : result.patchIds)
  {
    ASSERT_GE(id, 0);
  }
  for (const vtkIdType patch : result.sizes)
  {
    EXPECT_GE(patch, size);
    EXPECT_LE(static_cast<double>(patch), spread * static_cast<double>(size));
  }
}

} // namespace

TEST(WatermarkPatchFilter, LargeBunnyHasPatchesOf7000LikeThePapersHorse)
{
  vtkSmartPointer<vtkPolyData> large =
    swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
  ASSERT_EQ(large->GetNumberOfPoints(), 34835);
  const PatchResult result =
    runPatches(large, 7000, -1, -1, 0, vtkSpectralWatermarkAlgorithm::METHOD_OHBUCHI2002);
  ASSERT_EQ(result.errors, "");
  // Ohbuchi et al. made 5 patches of 7011 to 7073 vertices on the 48,485-vertex horse, a spread
  // of 0.9%. On the bunny the lattice fits 3 of them (60% of its vertices; 72% on the horse).
  ASSERT_EQ(result.centers.size(), 3u);
  for (const vtkIdType size : result.sizes)
  {
    EXPECT_GE(size, 7000);
  }
  EXPECT_LT(relativeSpread(result.sizes), 0.01);
  swmtest::recordFigure("large_bunny_7000_patches", static_cast<double>(result.centers.size()));
  expectValidPatches(large, result);
  expectInputUnchanged(large, result.output);
  EXPECT_STREQ(result.output->GetPointData()->GetScalars()->GetName(), "PatchId");

  const PatchResult again =
    runPatches(large, 7000, -1, -1, 0, vtkSpectralWatermarkAlgorithm::METHOD_OHBUCHI2002);
  EXPECT_EQ(again.centers, result.centers);
  EXPECT_EQ(again.patchIds, result.patchIds);

  // The default method keeps the centres and gives each patch its whole cell: every vertex is
  // in a patch, and the cells hold 7000 to 2.6 times that.
  const PatchResult cells = runPatches(large, 7000);
  EXPECT_EQ(cells.centers, result.centers);
  expectPartition(large, cells, 7000, 2.6);
}

TEST(WatermarkPatchFilter, ClosedBunnyIsCoveredBySmallPatches)
{
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
  ASSERT_EQ(bunny->GetNumberOfPoints(), 34835);
  const PatchResult result = runPatches(bunny, 400);
  ASSERT_EQ(result.errors, "");
  // A hexagonal packing of equal discs covers 90.7% of a plane; ask for three quarters.
  ASSERT_GE(static_cast<double>(result.centers.size()) * 400.0, 0.75 * 34835.0);
  // The cells around those discs cover every vertex, with 400 to 1.8 times that each.
  expectPartition(bunny, result, 400, 1.8);
  expectInputUnchanged(bunny, result.output);
  const PatchResult again = runPatches(bunny, 400);
  EXPECT_EQ(again.centers, result.centers);
  EXPECT_EQ(again.patchIds, result.patchIds);
}

TEST(WatermarkPatchFilter, SeedsAndMaximumAreHonoured)
{
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::dataFile("bunny_libigl_3485v.off"));
  const PatchResult seeded = runPatches(bunny, 200, 17, 1000, 4);
  ASSERT_EQ(seeded.errors, "");
  ASSERT_EQ(seeded.centers.size(), 4u);
  EXPECT_EQ(seeded.centers[0], 17);
  const PatchResult all = runPatches(bunny, 200, 17, 1000);
  ASSERT_GT(all.centers.size(), 4u);
  for (size_t p = 0; p < 4; ++p)
  {
    EXPECT_EQ(all.centers[p], seeded.centers[p]);
  }
  expectValidPatches(bunny, seeded);
  const PatchResult badSeed = runPatches(bunny, 200, 17, 3485);
  EXPECT_NE(badSeed.errors.find("seed vertex 3485"), std::string::npos) << badSeed.errors;
}

TEST(WatermarkPatchFilter, OpenNonManifoldMeshWithComponentsWorks)
{
  // The res2 Stanford bunny has holes, non-manifold edges and duplicate faces; a second,
  // shifted copy makes two components.
  vtkSmartPointer<vtkPolyData> bunny =
    swmtest::readMesh(swmtest::testDataFile("bun_zipper_res2.ply"));
  vtkSmartPointer<vtkPolyData> moved = vtkSmartPointer<vtkPolyData>::New();
  moved->DeepCopy(bunny);
  for (vtkIdType i = 0; i < moved->GetNumberOfPoints(); ++i)
  {
    double p[3];
    moved->GetPoint(i, p);
    p[0] += 1.0;
    moved->GetPoints()->SetPoint(i, p);
  }
  auto append = vtkSmartPointer<vtkAppendPolyData>::New();
  append->AddInputData(bunny);
  append->AddInputData(moved);
  append->Update();
  vtkPolyData* both = append->GetOutput();
  const PatchResult result = runPatches(both, 500);
  ASSERT_EQ(result.errors, "");
  expectValidPatches(both, result);
  bool first = false;
  bool second = false;
  for (const vtkIdType c : result.centers)
  {
    (c < bunny->GetNumberOfPoints() ? first : second) = true;
  }
  EXPECT_TRUE(first && second);
}

TEST(WatermarkPatchFilter, QuadsAndLargePolygonsWork)
{
  // A wavy quad grid with one hexagon.
  auto quads = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  const int nx = 60;
  const int ny = 50;
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      points->InsertNextPoint(i, j, 0.1 * std::sin(i * 0.3) * std::cos(j * 0.2));
    }
  }
  for (int j = 0; j + 1 < ny; ++j)
  {
    for (int i = 0; i + 1 < nx; ++i)
    {
      const vtkIdType a = j * nx + i;
      const vtkIdType quad[4] = { a, a + 1, a + nx + 1, a + nx };
      cells->InsertNextCell(4, quad);
    }
  }
  // One large polygon closes part of the border.
  const vtkIdType hexagon[6] = { 0, 1, 2, 2 + nx, 1 + nx, nx };
  cells->InsertNextCell(6, hexagon);
  quads->SetPoints(points);
  quads->SetPolys(cells);
  const PatchResult result = runPatches(quads, 300);
  ASSERT_EQ(result.errors, "");
  EXPECT_GE(result.centers.size(), 7u);
  expectValidPatches(quads, result);
}

TEST(WatermarkPatchFilter, MeshSmallerThanPatchSizeWarns)
{
  vtkSmartPointer<vtkPolyData> bunny = swmtest::readMesh(swmtest::dataFile("bun_zipper_res4.ply"));
  ASSERT_EQ(bunny->GetNumberOfPoints(), 453);
  const PatchResult result = runPatches(bunny, 1000);
  ASSERT_EQ(result.errors, "");
  EXPECT_NE(result.warnings.find("fewer than the patch size"), std::string::npos);
  ASSERT_GE(result.centers.size(), 1u);
  expectValidPatches(bunny, result);
}

TEST(WatermarkPatchFilter, TheDefaultPatchSizeFollowsTheMesh)
{
  // 453 vertices: one patch, the whole mesh, and no warning.
  vtkSmartPointer<vtkPolyData> bunny = swmtest::readMesh(swmtest::dataFile("bun_zipper_res4.ply"));
  const PatchResult whole = runPatches(bunny, 0);
  ASSERT_EQ(whole.errors, "");
  EXPECT_EQ(whole.warnings, "");
  ASSERT_EQ(whole.sizes.size(), 1u);
  EXPECT_EQ(whole.sizes[0], 453);
  // 34,835 vertices: cells of at least 10,000 that cover it.
  vtkSmartPointer<vtkPolyData> large =
    swmtest::readMesh(swmtest::dataFile("bunny_closed_34835v.off"));
  const PatchResult cells = runPatches(large, 0);
  ASSERT_GE(cells.sizes.size(), 2u);
  expectPartition(large, cells, 10000, 2.6);
  for (const vtkIdType bad : { 1, 2 })
  {
    EXPECT_NE(runPatches(bunny, bad).errors.find("too small"), std::string::npos) << bad;
  }
}

namespace
{

vtkSmartPointer<vtkPolyData> pointsOnly(bool withVerts)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  for (int i = 0; i < 10; ++i)
  {
    points->InsertNextPoint(i, i * i, 0);
    const vtkIdType id = i;
    verts->InsertNextCell(1, &id);
  }
  mesh->SetPoints(points);
  if (withVerts)
  {
    mesh->SetVerts(verts);
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> triangleGrid(double poison = 0.0)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (int j = 0; j < 10; ++j)
  {
    for (int i = 0; i < 10; ++i)
    {
      points->InsertNextPoint(i, j, 0);
    }
  }
  for (int j = 0; j < 9; ++j)
  {
    for (int i = 0; i < 9; ++i)
    {
      const vtkIdType a = j * 10 + i;
      const vtkIdType t0[3] = { a, a + 1, a + 11 };
      const vtkIdType t1[3] = { a, a + 11, a + 10 };
      cells->InsertNextCell(3, t0);
      cells->InsertNextCell(3, t1);
    }
  }
  if (poison != 0.0)
  {
    points->SetPoint(42, 4, poison, 0);
  }
  mesh->SetPoints(points);
  mesh->SetPolys(cells);
  return mesh;
}

} // namespace

TEST(WatermarkPatchFilter, BadInputsFailWithAClearError)
{
  EXPECT_NE(runPatches(vtkSmartPointer<vtkPolyData>::New(), 10).errors.find("no polygons"),
    std::string::npos);
  EXPECT_NE(runPatches(pointsOnly(false), 10).errors.find("no polygons"), std::string::npos);
  EXPECT_NE(runPatches(pointsOnly(true), 10).errors.find("10 vertex cells"), std::string::npos);

  vtkSmartPointer<vtkPolyData> lines = pointsOnly(false);
  auto lineCells = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType line[4] = { 0, 1, 2, 3 };
  lineCells->InsertNextCell(4, line);
  lines->SetLines(lineCells);
  EXPECT_NE(runPatches(lines, 10).errors.find("1 lines"), std::string::npos);

  vtkSmartPointer<vtkPolyData> strips = pointsOnly(false);
  auto stripCells = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType strip[6] = { 0, 1, 2, 3, 4, 5 };
  stripCells->InsertNextCell(6, strip);
  strips->SetStrips(stripCells);
  EXPECT_NE(runPatches(strips, 10).errors.find("vtkTriangleFilter"), std::string::npos);

  const PatchResult nan = runPatches(triangleGrid(std::numeric_limits<double>::quiet_NaN()), 10);
  EXPECT_NE(nan.errors.find("point 42"), std::string::npos) << nan.errors;
  const PatchResult inf = runPatches(triangleGrid(std::numeric_limits<double>::infinity()), 10);
  EXPECT_NE(inf.errors.find("not a finite number"), std::string::npos) << inf.errors;
  EXPECT_EQ(runPatches(triangleGrid(), 10).errors, "");
}
