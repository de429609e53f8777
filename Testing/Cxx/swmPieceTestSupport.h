// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmPieceTestSupport_h
#define swmPieceTestSupport_h

// Meshes cut into pieces as RedistributeDataSet leaves them over MPI ranks, with global ids: for
// the tests of swm::bridge::mergePiecesByGlobalIds() and of the filters on several ranks.

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <map>
#include <vector>

namespace swmtest
{

/// A copy of `mesh` without its point arrays, with global ids 0..n-1 on its points and cells
/// (what ParaView's Generate Global Ids gives a mesh read on one rank).
inline vtkSmartPointer<vtkPolyData> numbered(vtkPolyData* mesh)
{
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(mesh);
  result->GetPointData()->Initialize();
  vtkNew<vtkIdTypeArray> pointIds;
  pointIds->SetName("GlobalPointIds");
  for (vtkIdType i = 0; i < result->GetNumberOfPoints(); ++i)
  {
    pointIds->InsertNextValue(i);
  }
  result->GetPointData()->SetGlobalIds(pointIds);
  vtkNew<vtkIdTypeArray> cellIds;
  cellIds->SetName("GlobalCellIds");
  for (vtkIdType c = 0; c < result->GetNumberOfCells(); ++c)
  {
    cellIds->InsertNextValue(c);
  }
  result->GetCellData()->SetGlobalIds(cellIds);
  return result;
}

/**
 * The cells of `whole` for which `mine` holds, as a piece with its own point numbering: the
 * points in reverse order of first use, so the piece's order is not the serial one. A cell
 * listed in `ghosts` is added again at the end, marked as a duplicate cell.
 */
template <typename Mine>
inline vtkSmartPointer<vtkPolyData> piece(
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
  result->GetFieldData()->ShallowCopy(whole->GetFieldData()); // as RedistributeDataSet does
  return result;
}

/**
 * `whole` in two pieces: the first half of its cells, with ghost copies of the last two cells
 * (the second piece's), and the second half.
 */
inline std::vector<vtkSmartPointer<vtkPolyData>> halves(vtkPolyData* whole)
{
  const vtkIdType cells = whole->GetNumberOfCells();
  return { piece(whole, [&](vtkIdType c) { return 2 * c < cells; }, { cells - 1, cells - 2 }),
    piece(whole, [&](vtkIdType c) { return 2 * c >= cells; }) };
}

} // namespace swmtest

#endif
