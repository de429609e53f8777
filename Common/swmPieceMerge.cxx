// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swmPieceMerge.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDataSetAttributesFieldList.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <string>
#include <utility>

namespace swm
{
namespace bridge
{

namespace
{

/// A point or cell of one piece, under its global id.
struct Entry
{
  vtkIdType id;
  int piece;
  vtkIdType local;
};

bool before(const Entry& a, const Entry& b)
{
  return a.id < b.id ||
    (a.id == b.id && (a.piece < b.piece || (a.piece == b.piece && a.local < b.local)));
}

/// The arrays every piece has, for the points or the cells.
template <typename Attributes>
void sharedFields(const std::vector<vtkPolyData*>& pieces, Attributes attributes,
  vtkDataSetAttributes::FieldList& fields)
{
  for (size_t p = 0; p < pieces.size(); ++p)
  {
    if (p == 0)
    {
      fields.InitializeFieldList(attributes(pieces[p]));
    }
    else
    {
      fields.IntersectFieldList(attributes(pieces[p]));
    }
  }
}

/// Whether two cell arrays hold the same cells, point for point.
bool sameCells(vtkCellArray* x, vtkCellArray* y)
{
  if (x == y)
  {
    return true;
  }
  vtkDataArray* arrays[2][2] = { { x->GetOffsetsArray(), y->GetOffsetsArray() },
    { x->GetConnectivityArray(), y->GetConnectivityArray() } };
  for (const auto& pair : arrays)
  {
    if (pair[0]->GetNumberOfTuples() != pair[1]->GetNumberOfTuples())
    {
      return false;
    }
    for (vtkIdType k = 0; k < pair[0]->GetNumberOfTuples(); ++k)
    {
      if (pair[0]->GetTuple1(k) != pair[1]->GetTuple1(k))
      {
        return false;
      }
    }
  }
  return true;
}

/**
 * The positions in `merged` of the ids that `piece` has, for the points or the cells; false
 * when one is missing. mergePiecesByGlobalIds() leaves merged's ids sorted, each once.
 */
bool positionsOf(vtkDataArray* pieceIds, vtkDataArray* mergedIds, vtkIdList* positions)
{
  std::vector<vtkIdType> sorted(static_cast<size_t>(mergedIds->GetNumberOfTuples()));
  for (vtkIdType k = 0; k < mergedIds->GetNumberOfTuples(); ++k)
  {
    sorted[static_cast<size_t>(k)] = static_cast<vtkIdType>(mergedIds->GetTuple1(k));
  }
  if (!std::is_sorted(sorted.begin(), sorted.end()))
  {
    return false;
  }
  positions->SetNumberOfIds(pieceIds->GetNumberOfTuples());
  for (vtkIdType i = 0; i < pieceIds->GetNumberOfTuples(); ++i)
  {
    const auto id = static_cast<vtkIdType>(pieceIds->GetTuple1(i));
    const auto found = std::lower_bound(sorted.begin(), sorted.end(), id);
    if (found == sorted.end() || *found != id)
    {
      return false;
    }
    positions->SetId(i, static_cast<vtkIdType>(found - sorted.begin()));
  }
  return true;
}

/**
 * `from`'s arrays at `positions`, active attributes kept, with the piece's own global ids and
 * ghost flags in place of the output's. Every array is copied whatever `from`'s copy flags say:
 * they are the producing filter's, for its own output.
 */
void copyForPiece(vtkDataSetAttributes* from, vtkIdList* positions, vtkDataSetAttributes* piece,
  vtkDataSetAttributes* to)
{
  for (int k = 0; k < from->GetNumberOfArrays(); ++k)
  {
    vtkAbstractArray* source = from->GetAbstractArray(k);
    const int attribute = from->IsArrayAnAttribute(k);
    if (attribute == vtkDataSetAttributes::GLOBALIDS ||
      (source->GetName() &&
        std::string(source->GetName()) == vtkDataSetAttributes::GhostArrayName()))
    {
      continue;
    }
    auto copy = vtk::TakeSmartPointer(source->NewInstance());
    copy->SetName(source->GetName());
    copy->SetNumberOfComponents(source->GetNumberOfComponents());
    copy->CopyComponentNames(source);
    if (source->HasInformation())
    {
      copy->CopyInformation(source->GetInformation(), 1);
    }
    copy->SetNumberOfTuples(positions->GetNumberOfIds());
    source->GetTuples(positions, copy);
    const int index = to->AddArray(copy);
    if (attribute >= 0)
    {
      to->SetActiveAttribute(index, attribute);
    }
  }
  to->SetGlobalIds(piece->GetGlobalIds());
  if (vtkAbstractArray* ghosts = piece->GetAbstractArray(vtkDataSetAttributes::GhostArrayName()))
  {
    to->AddArray(ghosts);
  }
}

} // namespace

bool sameMesh(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfVerts() != b->GetNumberOfVerts() ||
    a->GetNumberOfLines() != b->GetNumberOfLines() ||
    a->GetNumberOfPolys() != b->GetNumberOfPolys() ||
    a->GetNumberOfStrips() != b->GetNumberOfStrips())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3];
    double q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
    {
      return false;
    }
  }
  return sameCells(a->GetVerts(), b->GetVerts()) && sameCells(a->GetLines(), b->GetLines()) &&
    sameCells(a->GetPolys(), b->GetPolys()) && sameCells(a->GetStrips(), b->GetStrips());
}

void keepStructure(vtkPolyData* piece, vtkPolyData* structure)
{
  structure->Initialize();
  structure->SetPolys(piece->GetPolys());
  const std::pair<vtkDataSetAttributes*, vtkDataSetAttributes*> parts[] = {
    { piece->GetPointData(), structure->GetPointData() },
    { piece->GetCellData(), structure->GetCellData() },
  };
  for (const auto& [from, to] : parts)
  {
    to->SetGlobalIds(from->GetGlobalIds());
    if (vtkAbstractArray* ghosts = from->GetAbstractArray(vtkDataSetAttributes::GhostArrayName()))
    {
      to->AddArray(ghosts);
    }
  }
}

std::string outputForPiece(
  vtkPolyData* piece, vtkPolyData* merged, vtkPolyData* output, vtkPolyData* share)
{
  share->Initialize();
  // The polygons themselves, not only their number: a filter that reordered them would
  // otherwise get the piece's old connectivity.
  if (output->GetNumberOfPoints() != merged->GetNumberOfPoints() ||
    output->GetNumberOfCells() != output->GetNumberOfPolys() ||
    !sameCells(output->GetPolys(), merged->GetPolys()))
  {
    return "the output does not keep the input's points and polygons";
  }
  vtkDataArray* mergedPointIds = merged->GetPointData()->GetGlobalIds();
  vtkDataArray* mergedCellIds = merged->GetCellData()->GetGlobalIds();
  vtkDataArray* pointIds = piece->GetPointData()->GetGlobalIds();
  vtkDataArray* cellIds = piece->GetCellData()->GetGlobalIds();
  vtkNew<vtkIdList> pointPositions;
  vtkNew<vtkIdList> cellPositions;
  if (!mergedPointIds || !mergedCellIds || !pointIds || !cellIds ||
    !positionsOf(pointIds, mergedPointIds, pointPositions) ||
    !positionsOf(cellIds, mergedCellIds, cellPositions))
  {
    return "a piece has a global id that the merged input lacks";
  }
  if (pointPositions->GetNumberOfIds() > 0)
  {
    vtkDataArray* coordinates = output->GetPoints()->GetData();
    auto copy = vtk::TakeSmartPointer(coordinates->NewInstance());
    copy->SetName(coordinates->GetName());
    copy->SetNumberOfComponents(3);
    copy->SetNumberOfTuples(pointPositions->GetNumberOfIds());
    coordinates->GetTuples(pointPositions, copy);
    vtkNew<vtkPoints> points;
    points->SetData(copy);
    share->SetPoints(points);
  }
  vtkNew<vtkCellArray> polygons;
  polygons->DeepCopy(piece->GetPolys());
  share->SetPolys(polygons);
  copyForPiece(
    output->GetPointData(), pointPositions, piece->GetPointData(), share->GetPointData());
  copyForPiece(output->GetCellData(), cellPositions, piece->GetCellData(), share->GetCellData());
  share->GetFieldData()->ShallowCopy(output->GetFieldData());
  return "";
}

std::string mergePiecesByGlobalIds(const std::vector<vtkPolyData*>& pieces, vtkPolyData* merged)
{
  std::vector<Entry> points;
  std::vector<Entry> cells;
  for (size_t p = 0; p < pieces.size(); ++p)
  {
    vtkPolyData* piece = pieces[p];
    vtkDataArray* pointIds = piece->GetPointData()->GetGlobalIds();
    vtkDataArray* cellIds = piece->GetCellData()->GetGlobalIds();
    if (!pointIds || !cellIds)
    {
      return "its pieces carry no global point and cell ids (ParaView's Generate Global Ids "
             "filter gives them, before RedistributeDataSet)";
    }
    if (piece->GetNumberOfVerts() + piece->GetNumberOfLines() + piece->GetNumberOfStrips() > 0)
    {
      return "a piece has cells other than polygons";
    }
    for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
    {
      points.push_back({ static_cast<vtkIdType>(pointIds->GetTuple1(i)), static_cast<int>(p), i });
    }
    vtkUnsignedCharArray* ghosts = piece->GetCellGhostArray();
    for (vtkIdType c = 0; c < piece->GetNumberOfCells(); ++c)
    {
      if (!ghosts || !(ghosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL))
      {
        cells.push_back({ static_cast<vtkIdType>(cellIds->GetTuple1(c)), static_cast<int>(p), c });
      }
    }
  }
  std::sort(points.begin(), points.end(), before);
  std::sort(cells.begin(), cells.end(), before);

  // Points: the first copy of each global id; every other copy must agree with it.
  std::vector<std::vector<vtkIdType>> toMerged(pieces.size());
  for (size_t p = 0; p < pieces.size(); ++p)
  {
    toMerged[p].assign(static_cast<size_t>(pieces[p]->GetNumberOfPoints()), -1);
  }
  vtkDataSetAttributes::FieldList pointFields(static_cast<int>(pieces.size()));
  sharedFields(
    pieces, [](vtkPolyData* piece) { return piece->GetPointData(); }, pointFields);
  vtkNew<vtkPoints> mergedPoints;
  mergedPoints->SetDataType(pieces[0]->GetPoints()->GetDataType());
  merged->Initialize();
  merged->GetPointData()->CopyGlobalIdsOn();
  merged->GetCellData()->CopyGlobalIdsOn();
  // The merged mesh is whole: the pieces' ghost flags do not apply to it.
  merged->GetPointData()->CopyFieldOff(vtkDataSetAttributes::GhostArrayName());
  merged->GetCellData()->CopyFieldOff(vtkDataSetAttributes::GhostArrayName());
  merged->GetPointData()->CopyAllocate(pointFields, static_cast<vtkIdType>(points.size()));
  vtkIdType count = 0;
  for (size_t k = 0; k < points.size(); ++k)
  {
    const Entry& entry = points[k];
    double xyz[3];
    pieces[entry.piece]->GetPoint(entry.local, xyz);
    if (k > 0 && entry.id == points[k - 1].id && entry.piece == points[k - 1].piece)
    {
      // Generate Global Ids gives exactly coincident vertices one id; welding them would change
      // the mesh, and with it the watermark.
      return "global point id " + std::to_string(entry.id) +
        " names two points of one piece (coincident vertices?)";
    }
    if (k > 0 && entry.id == points[k - 1].id)
    {
      double first[3];
      mergedPoints->GetPoint(count - 1, first);
      if (xyz[0] != first[0] || xyz[1] != first[1] || xyz[2] != first[2])
      {
        return "two pieces give global point id " + std::to_string(entry.id) +
          " different coordinates";
      }
      toMerged[entry.piece][entry.local] = count - 1;
      continue;
    }
    mergedPoints->InsertNextPoint(xyz);
    merged->GetPointData()->CopyData(
      pointFields, pieces[entry.piece]->GetPointData(), entry.piece, entry.local, count);
    toMerged[entry.piece][entry.local] = count++;
  }
  merged->SetPoints(mergedPoints);

  // Polygons: each global cell id once, in its order.
  vtkDataSetAttributes::FieldList cellFields(static_cast<int>(pieces.size()));
  sharedFields(
    pieces, [](vtkPolyData* piece) { return piece->GetCellData(); }, cellFields);
  merged->GetCellData()->CopyAllocate(cellFields, static_cast<vtkIdType>(cells.size()));
  vtkNew<vtkCellArray> polygons;
  vtkNew<vtkIdList> cellPoints;
  vtkIdType cellCount = 0;
  for (size_t k = 0; k < cells.size(); ++k)
  {
    const Entry& entry = cells[k];
    if (k > 0 && entry.id == cells[k - 1].id)
    {
      continue;
    }
    pieces[entry.piece]->GetCellPoints(entry.local, cellPoints);
    const std::vector<vtkIdType>& map = toMerged[entry.piece];
    for (vtkIdType i = 0; i < cellPoints->GetNumberOfIds(); ++i)
    {
      const vtkIdType id = cellPoints->GetId(i);
      if (id < 0 || id >= static_cast<vtkIdType>(map.size()))
      {
        return "a piece has a polygon with a point it does not have";
      }
      cellPoints->SetId(i, map[id]);
    }
    polygons->InsertNextCell(cellPoints);
    merged->GetCellData()->CopyData(
      cellFields, pieces[entry.piece]->GetCellData(), entry.piece, entry.local, cellCount++);
  }
  merged->SetPolys(polygons);
  merged->GetFieldData()->ShallowCopy(pieces[0]->GetFieldData());
  return "";
}

} // namespace bridge
} // namespace swm
