// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef swm_PatchLayout_h
#define swm_PatchLayout_h

#include "swm/Parallel.h"
#include "swm/mesh/MeshGraph.h"

#include <string>
#include <vector>

namespace swm
{

/// What buildPatches() is asked for.
struct PatchOptions
{
  /// Lower bound on the vertices of each patch. Without `partition`, every patch gets exactly
  /// this many, except on meshes smaller than it (see buildPatches()).
  Index patchSize = 1000;
  /// 0 keeps every patch that fits; otherwise the first ones laid. With `partition` they are
  /// the cells they have among all the centres laid, so the rest of the surface carries nothing.
  Index maximumNumberOfPatches = 0;
  /// The first lattice edge, from seeds[0] towards seeds[1]. Both -1 selects the default.
  Index seeds[2] = { -1, -1 };
  /// Make both seeds the centres of the first two patches, their surface distance the lattice
  /// spacing, as the paper does (without Departure::SeedDirection); otherwise seeds[1] only sets
  /// the direction of the first edge, and the spacing follows from the patch size.
  bool seedsAreCenters = false;
  /// Make each patch its centre's whole geodesic Voronoi cell, so that the patches partition
  /// every component that holds a centre (Departure::PatchPartition; under a maximum, the cells
  /// of the centres left out carry nothing). Otherwise each patch is
  /// the disc of the patchSize vertices nearest its centre, as in the paper, and the rest of the
  /// surface carries nothing.
  bool partition = false;
};

/// Vertices up to which automaticPatchSize() keeps a connected component whole: one domain.
constexpr Index WholeDomainVertices = 10000;

/**
 * The patch size the layout gets when the user gives none: the vertices of the largest
 * connected component that has a polygon, capped at `wholeDomain`. With `partition`, a
 * component of up to that many vertices is then one patch, and larger ones are cut into cells
 * of at least `wholeDomain`; components smaller than the size carry nothing. Whole domains put the
 * message in the lowest frequencies of the whole shape, which smoothing, simplification and
 * remeshing keep best.
 */
Index automaticPatchSize(const MeshGraph& graph, Index wholeDomain = WholeDomainVertices);

/// Disjoint, connected patches and their centres.
struct PatchLayout
{
  /// Centre vertex of each patch, in patch order: the patch key.
  std::vector<Index> centers;
  /// Vertices of each patch, centre first, in order of distance from the centre.
  std::vector<std::vector<Index>> vertices;
  /// Spacing of the centre lattice (surface distance); 0 when no lattice was laid.
  double latticeSpacing = 0.0;
  /// Things the user should know, such as a mesh smaller than the patch size.
  std::vector<std::string> warnings;

  /// The number of patches.
  Index size() const { return static_cast<Index>(this->centers.size()); }
  /// Patch of every vertex, -1 outside all patches.
  std::vector<Index> patchIds(Index numberOfVertices) const;
};

/**
 * Patch generation of Ohbuchi et al. (2002), section 2.2.
 *
 * Centres are laid on an approximate triangular lattice over each connected component. Its
 * first edge runs from seeds[0] along the shortest surface path towards seeds[1], one lattice
 * spacing long; further centres complete equilateral triangles over existing pairs, as measured
 * by surface (Dijkstra) distance. The spacing is about twice the radius of a disc of `patchSize`
 * vertices grown at seeds[0], so that neighbouring discs just touch. Graph distances overstate
 * surface distances by a mesh-dependent amount, so a few spacings from 1.7 to 2 radii are
 * tried, and the one that fits most patches is kept.
 *
 * Each patch is the `patchSize` vertices nearest to its centre inside the centre's geodesic
 * Voronoi cell, or with `partition` the whole cell, so patches are disjoint and connected. Cells
 * too small for a patch give up their centre, smallest first, until every remaining cell is large
 * enough. Components smaller than `patchSize` get no patch, unless the whole mesh is: then each
 * component is one patch, with a warning.
 *
 * With seedsAreCenters and user seeds, the first edge is seeds[0] to seeds[1] and its length is
 * the spacing, tried once; it throws swm::Error when either seed's cell is too small for a patch.
 *
 * Default seeds, per component: seeds[0] is the vertex nearest the component's mean vertex
 * position, and the first edge points towards the vertex farthest from it. The component that
 * holds user seeds comes first; the others follow by decreasing vertex count.
 *
 * The spacings are tried in parallel, on `execution`'s threads (fewer where their workspaces,
 * about 100 bytes a vertex each, would pass 4 GiB), with progress and abort; the layout does not
 * depend on the number of threads.
 *
 * Throws swm::Error for a patch size below 3 or for invalid seeds, and swm::Aborted when the
 * progress function asks to stop.
 */
PatchLayout buildPatches(const std::vector<Point3>& points, const MeshGraph& graph,
  const PatchOptions& options, const Execution& execution = Execution());

/**
 * Grows the patches of the given centres as buildPatches() does, without laying a lattice or
 * dropping centres: patch i holds the `patchSize` vertices nearest centres[i] in its Voronoi
 * cell, or fewer when the cell is smaller (a patch size of at least the vertex count gives the
 * whole cells). Under a maximum number of patches, buildPatches()'s whole cells are those among
 * every centre laid, so growing the centres it kept gives larger ones.
 */
PatchLayout growPatches(const MeshGraph& graph, const std::vector<Index>& centers, Index patchSize);

} // namespace swm

#endif
