// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
// swm::bridge::mergePiecesByGlobalIds, which puts a mesh spread over MPI ranks back in its serial
// order for the filters (vtkSpectralWatermarkAlgorithm).
#include "swmPieceMerge.h"
#include "swmPieceTestSupport.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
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

#include <cmath>
#include <map>
#include <string>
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
  auto mesh = swmtest::numbered(sphere->GetOutput());
  vtkNew<vtkDoubleArray> values;
  values->SetName("Value");
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    values->InsertNextValue(0.5 * static_cast<double>(i));
  }
  mesh->GetPointData()->AddArray(values);
  return mesh;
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
  // The first piece also holds ghost copies of two of the second piece's cells; they sort
  // first, so only the ghost flag keeps the owner's copy (its "Owner" value) in the result.
  const auto pieces = swmtest::halves(whole);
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
  auto first = swmtest::piece(whole, [](vtkIdType c) { return c % 2 == 0; });
  auto second = swmtest::piece(whole, [](vtkIdType c) { return c % 2 == 1; });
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

TEST(PieceMerge, AnOutputOfTheMergedMeshGoesBackInTheInputsPieces)
{
  const auto whole = wholeMesh();
  const auto pieces = swmtest::halves(whole);
  vtkNew<vtkPolyData> merged;
  ASSERT_EQ(swm::bridge::mergePiecesByGlobalIds(raw(pieces), merged), "");

  // What a filter makes of the merged mesh: its points moved, a point array (the active
  // scalars), a cell array and field data added, its global ids dropped.
  vtkNew<vtkPolyData> output;
  output->DeepCopy(merged);
  output->GetPointData()->SetGlobalIds(nullptr);
  vtkNew<vtkDoubleArray> moved;
  moved->SetName("Moved");
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    double xyz[3];
    output->GetPoint(i, xyz);
    xyz[2] += 0.25 * static_cast<double>(i);
    output->GetPoints()->SetPoint(i, xyz);
    moved->InsertNextValue(static_cast<double>(i));
  }
  output->GetPointData()->SetScalars(moved);
  vtkNew<vtkDoubleArray> cellValue;
  cellValue->SetName("CellValue");
  for (vtkIdType c = 0; c < output->GetNumberOfCells(); ++c)
  {
    cellValue->InsertNextValue(3.0 * static_cast<double>(c));
  }
  output->GetCellData()->AddArray(cellValue);
  vtkNew<vtkDoubleArray> field;
  field->SetName("Verdict");
  field->InsertNextValue(1.0);
  output->GetFieldData()->AddArray(field);

  vtkNew<vtkIdList> pieceCell;
  vtkNew<vtkIdList> shareCell;
  for (const auto& p : pieces)
  {
    vtkNew<vtkPolyData> share;
    ASSERT_EQ(swm::bridge::outputForPiece(p, merged, output, share), "");
    ASSERT_EQ(share->GetNumberOfPoints(), p->GetNumberOfPoints());
    ASSERT_EQ(share->GetNumberOfCells(), p->GetNumberOfCells());
    vtkDataArray* pointIds = share->GetPointData()->GetGlobalIds();
    ASSERT_NE(pointIds, nullptr);
    for (vtkIdType i = 0; i < p->GetNumberOfPoints(); ++i)
    {
      const auto global = static_cast<vtkIdType>(pointIds->GetTuple1(i));
      ASSERT_EQ(global, static_cast<vtkIdType>(p->GetPointData()->GetGlobalIds()->GetTuple1(i)));
      double expected[3];
      double got[3];
      output->GetPoint(global, expected); // the merged order is the global ids' order
      share->GetPoint(i, got);
      for (int axis = 0; axis < 3; ++axis)
      {
        ASSERT_EQ(got[axis], expected[axis]) << "point " << i;
      }
      ASSERT_EQ(share->GetPointData()->GetScalars()->GetTuple1(i), static_cast<double>(global));
      ASSERT_EQ(share->GetPointData()->GetArray("Value")->GetTuple1(i), 0.5 * global);
    }
    for (vtkIdType c = 0; c < p->GetNumberOfCells(); ++c)
    {
      p->GetCellPoints(c, pieceCell);
      share->GetCellPoints(c, shareCell);
      ASSERT_EQ(shareCell->GetNumberOfIds(), pieceCell->GetNumberOfIds());
      for (vtkIdType i = 0; i < shareCell->GetNumberOfIds(); ++i)
      {
        ASSERT_EQ(shareCell->GetId(i), pieceCell->GetId(i));
      }
      const double global = p->GetCellData()->GetGlobalIds()->GetTuple1(c);
      ASSERT_EQ(share->GetCellData()->GetGlobalIds()->GetTuple1(c), global);
      ASSERT_EQ(share->GetCellData()->GetArray("CellValue")->GetTuple1(c), 3.0 * global);
    }
    // The piece's ghost flags, not the output's (which has none).
    EXPECT_EQ(share->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()),
      p->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
    ASSERT_NE(share->GetFieldData()->GetArray("Verdict"), nullptr);
  }
  EXPECT_NE(pieces[0]->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()), nullptr);

  // An output with other points than the merged input's, and a piece that names an id the
  // merged input lacks, are refused.
  vtkNew<vtkPolyData> share;
  vtkNew<vtkPolyData> fewer;
  fewer->DeepCopy(output);
  fewer->GetPoints()->SetNumberOfPoints(output->GetNumberOfPoints() - 1);
  EXPECT_NE(swm::bridge::outputForPiece(pieces[1], merged, fewer, share)
              .find("does not keep the input's points"),
    std::string::npos);
  auto stranger = vtkSmartPointer<vtkPolyData>::New();
  stranger->DeepCopy(pieces[1]);
  stranger->GetPointData()->GetGlobalIds()->SetTuple1(0, 1e6);
  EXPECT_NE(
    swm::bridge::outputForPiece(stranger, merged, output, share).find("lacks"), std::string::npos);
}

TEST(PieceMerge, CopiesOfOneMeshAreTold)
{
  const auto whole = wholeMesh();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(whole);
  EXPECT_TRUE(swm::bridge::sameMesh(whole, copy));
  // A point moved, or a polygon's points in another order, make another mesh.
  double xyz[3];
  copy->GetPoint(5, xyz);
  xyz[1] = std::nextafter(static_cast<float>(xyz[1]), 2.0F); // the sphere's points are floats
  copy->GetPoints()->SetPoint(5, xyz);
  EXPECT_FALSE(swm::bridge::sameMesh(whole, copy));
  copy->DeepCopy(whole);
  vtkNew<vtkIdList> cell;
  copy->GetCellPoints(2, cell);
  copy->ReplaceCell(
    2, 3, std::vector<vtkIdType>{ cell->GetId(1), cell->GetId(0), cell->GetId(2) }.data());
  EXPECT_FALSE(swm::bridge::sameMesh(whole, copy));
  // Half of the mesh is not the mesh.
  EXPECT_FALSE(swm::bridge::sameMesh(whole, swmtest::halves(whole)[1]));
}
