// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swmPieceMerge_h
#define swmPieceMerge_h

#include <string>
#include <vector>

class vtkPolyData;

namespace swm
{
namespace bridge
{

/**
 * Puts the pieces of one polygon mesh, spread over MPI ranks (by RedistributeDataSet, for one),
 * back together in the order of their global ids: the points sorted by global point id, each
 * once, and the polygons sorted by global cell id, each once, ghost cells left out. Point and
 * cell arrays the pieces share come along, and the first piece's field data. When the ids are
 * the serial mesh's indices (ParaView's Generate Global Ids on the whole mesh gives that), the
 * result is the serial mesh.
 *
 * Returns "" on success, and otherwise why the pieces cannot be merged (no global ids, cells
 * other than polygons, one global point id on two points of a piece, or two pieces that disagree
 * on a point). Coincident vertices that an id generator gave one id are welded when their copies
 * lie in different pieces: that cannot be told from a point shared by two pieces.
 */
std::string mergePiecesByGlobalIds(const std::vector<vtkPolyData*>& pieces, vtkPolyData* merged);

/**
 * Whether `a` and `b` are one mesh: the same points, bit for bit, and the same cells. Pieces
 * that all are one mesh are copies of it, not parts: VTK's vtkCleanPolyData (ParaView's
 * *Clean*), with its default PieceInvariant, gives every rank the whole of a mesh read on one.
 */
bool sameMesh(vtkPolyData* a, vtkPolyData* b);

/**
 * What outputForPiece() needs of `piece`, into `structure`: its polygons, its point and cell
 * global ids and its ghost flags, shared with it; no coordinates and no other arrays.
 */
void keepStructure(vtkPolyData* piece, vtkPolyData* structure);

/**
 * The share of `output` that belongs to `piece` (the piece, or its keepStructure()), one of the
 * pieces mergePiecesByGlobalIds() put together into `merged`, for an output that keeps merged's
 * points and polygons one for one (a filter that moves points or adds arrays): the piece's
 * points in its own order, with the output's coordinates and point arrays at their global ids;
 * the piece's polygons, ghost cells included, with the output's cell arrays; the piece's global
 * ids and ghost flags; and the output's field data. So a filter's result goes back to the ranks
 * the input came from.
 *
 * Returns "" on success, and otherwise why the output cannot be shared out: it does not have
 * merged's points and polygons, or `piece` names a global id that merged lacks.
 */
std::string outputForPiece(
  vtkPolyData* piece, vtkPolyData* merged, vtkPolyData* output, vtkPolyData* share);

} // namespace bridge
} // namespace swm

#endif
