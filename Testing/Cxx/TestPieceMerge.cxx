// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// swm::bridge::mergePiecesByGlobalIds, which puts a mesh spread over MPI ranks back in its serial
// order for the filters (vtkSpectralWatermarkAlgorithm).
#include "swmPieceMerge.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <map>
#include <vector>

namespace
{

/// A triangulated sphere with global ids 0..n-1 on its points and cells, and a point array.
vtkSmartPointer<vtkPolyData> wholeMesh()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(13);
  sphere->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(sphere->GetOutput());
  mesh->GetPointData()->Initialize();
  vtkNew<vtkIdTypeArray> pointIds;
  pointIds->SetName("GlobalPointIds");
  vtkNew<vtkDoubleArray> values;
  values->SetName("Value");
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    pointIds->InsertNextValue(i);
    values->InsertNextValue(0.5 * static_cast<double>(i));
  }
  mesh->GetPointData()->SetGlobalIds(pointIds);
  mesh->GetPointData()->AddArray(values);
  vtkNew<vtkIdTypeArray> cellIds;
  cellIds->SetName("GlobalCellIds");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    cellIds->InsertNextValue(c);
  }
  mesh->GetCellData()->SetGlobalIds(cellIds);
  return mesh;
}

/**
 * The cells of `whole` for which `mine` holds, as a piece with its own point numbering: the
 * points in reverse order of first use, so the piece's order is not the serial one. A cell
 * listed in `ghosts` is added again at the end, marked as a duplicate cell.
 */
template <typename Mine>
vtkSmartPointer<vtkPolyData> piece(
  vtkPolyData* whole, Mine mine, const std::vector<vtkIdType>& ghosts = {})
{
  std::vector<vtkIdType> cells;
  for (vtkIdType c = whole->GetNumberOfCells() - 1; c >= 0; --c)
  {
    if (mine(c))
    {
      cells.push_back(c);
    }
  }
  cells.insert(cells.end(), ghosts.begin(), ghosts.end());
  std::map<vtkIdType, vtkIdType> local;
  auto result = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  result->GetPointData()->CopyGlobalIdsOn();
  result->GetCellData()->CopyGlobalIdsOn();
  result->GetPointData()->CopyAllocate(whole->GetPointData());
  result->GetCellData()->CopyAllocate(whole->GetCellData());
  vtkNew<vtkUnsignedCharArray> ghostType;
  ghostType->SetName(vtkDataSetAttributes::GhostArrayName());
  vtkNew<vtkIdList> ids;
  for (size_t k = 0; k < cells.size(); ++k)
  {
    whole->GetCellPoints(cells[k], ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      const vtkIdType global = ids->GetId(i);
      if (!local.count(global))
      {
        local[global] = points->InsertNextPoint(whole->GetPoint(global));
        result->GetPointData()->CopyData(whole->GetPointData(), global, local[global]);
      }
      ids->SetId(i, local[global]);
    }
    polys->InsertNextCell(ids);
    result->GetCellData()->CopyData(whole->GetCellData(), cells[k], static_cast<vtkIdType>(k));
    const bool ghost = k >= cells.size() - ghosts.size();
    ghostType->InsertNextValue(ghost ? vtkDataSetAttributes::DUPLICATECELL : 0);
  }
  result->SetPoints(points);
  result->SetPolys(polys);
  result->GetCellData()->AddArray(ghostType);
  return result;
}

std::vector<vtkPolyData*> raw(const std::vector<vtkSmartPointer<vtkPolyData>>& pieces)
{
  std::vector<vtkPolyData*> pointers;
  for (const auto& p : pieces)
  {
    pointers.push_back(p);
  }
  return pointers;
}

} // namespace

TEST(PieceMerge, PiecesWithGlobalIdsGiveTheSerialMeshBack)
{
  const auto whole = wholeMesh();
  const vtkIdType last = whole->GetNumberOfCells() - 1;
  // The first piece also holds ghost copies of two of the second piece's cells; they sort
  // first, so only the ghost flag keeps the owner's copy (its "Owner" value) in the result.
  const std::vector<vtkSmartPointer<vtkPolyData>> pieces{
    piece(whole, [&](vtkIdType c) { return 2 * c < whole->GetNumberOfCells(); }, { last, 3 }),
    piece(whole, [&](vtkIdType c) { return 2 * c >= whole->GetNumberOfCells(); }),
  };
  for (int p = 0; p < 2; ++p)
  {
    vtkNew<vtkDoubleArray> owner;
    owner->SetName("Owner");
    owner->SetNumberOfTuples(pieces[p]->GetNumberOfCells());
    owner->Fill(p);
    pieces[p]->GetCellData()->AddArray(owner);
  }
  ASSERT_LT(pieces[0]->GetNumberOfPoints(), whole->GetNumberOfPoints());
  vtkNew<vtkPolyData> merged;
  ASSERT_EQ(swm::bridge::mergePiecesByGlobalIds(raw(pieces), merged), "");

  ASSERT_EQ(merged->GetNumberOfPoints(), whole->GetNumberOfPoints());
  ASSERT_EQ(merged->GetNumberOfPolys(), whole->GetNumberOfPolys()); // the ghosts left out
  for (vtkIdType i = 0; i < whole->GetNumberOfPoints(); ++i)
  {
    double expected[3];
    double got[3];
    whole->GetPoint(i, expected);
    merged->GetPoint(i, got);
    for (int axis = 0; axis < 3; ++axis)
    {
      ASSERT_EQ(got[axis], expected[axis]) << "point " << i;
    }
    ASSERT_EQ(
      merged->GetPointData()->GetArray("Value")->GetTuple1(i), 0.5 * static_cast<double>(i));
  }
  vtkNew<vtkIdList> expectedCell;
  vtkNew<vtkIdList> gotCell;
  for (vtkIdType c = 0; c < whole->GetNumberOfCells(); ++c)
  {
    whole->GetCellPoints(c, expectedCell);
    merged->GetCellPoints(c, gotCell);
    ASSERT_EQ(gotCell->GetNumberOfIds(), expectedCell->GetNumberOfIds());
    for (vtkIdType i = 0; i < gotCell->GetNumberOfIds(); ++i)
    {
      ASSERT_EQ(gotCell->GetId(i), expectedCell->GetId(i)) << "cell " << c;
    }
    ASSERT_EQ(merged->GetCellData()->GetGlobalIds()->GetTuple1(c), static_cast<double>(c));
    ASSERT_EQ(merged->GetCellData()->GetArray("Owner")->GetTuple1(c),
      2 * c < whole->GetNumberOfCells() ? 0.0 : 1.0)
      << "cell " << c;
  }
  EXPECT_EQ(merged->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()), nullptr);
}

TEST(PieceMerge, PiecesThatCannotBeMergedSayWhy)
{
  const auto whole = wholeMesh();
  auto first = piece(whole, [](vtkIdType c) { return c % 2 == 0; });
  auto second = piece(whole, [](vtkIdType c) { return c % 2 == 1; });
  vtkNew<vtkPolyData> merged;

  // Two copies of a point that disagree (interleaved cells share every point).
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->DeepCopy(second);
  double xyz[3];
  moved->GetPoint(0, xyz);
  xyz[0] += 1e-3; // the sphere's points are floats
  moved->GetPoints()->SetPoint(0, xyz);
  const std::string disagree = swm::bridge::mergePiecesByGlobalIds({ first, moved }, merged);
  EXPECT_NE(disagree.find("different coordinates"), std::string::npos) << disagree;

  // No global point ids.
  auto bare = vtkSmartPointer<vtkPolyData>::New();
  bare->DeepCopy(second);
  bare->GetPointData()->SetGlobalIds(nullptr);
  EXPECT_NE(swm::bridge::mergePiecesByGlobalIds({ first, bare }, merged)
              .find("no global point and cell ids"),
    std::string::npos);

  // One global id on two points of one piece, as coincident vertices get from an id generator.
  auto welded = vtkSmartPointer<vtkPolyData>::New();
  welded->DeepCopy(second);
  welded->GetPointData()->GetGlobalIds()->SetTuple1(
    1, welded->GetPointData()->GetGlobalIds()->GetTuple1(0));
  const std::string twice = swm::bridge::mergePiecesByGlobalIds({ first, welded }, merged);
  EXPECT_NE(twice.find("names two points of one piece"), std::string::npos) << twice;

  // Lines among the cells.
  auto lined = vtkSmartPointer<vtkPolyData>::New();
  lined->DeepCopy(second);
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 0, 1 };
  lines->InsertNextCell(2, line);
  lined->SetLines(lines);
  const std::string notPolygons = swm::bridge::mergePiecesByGlobalIds({ first, lined }, merged);
  EXPECT_NE(notPolygons.find("other than polygons"), std::string::npos) << notPolygons;
}
