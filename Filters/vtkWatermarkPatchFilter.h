// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkWatermarkPatchFilter
 * @brief   Partitions a surface into disjoint patches for spectral watermarking.
 *
 * vtkWatermarkPatchFilter implements the patch generation of Ohbuchi, Mukaiyama and
 * Takahashi (2002), section 2.2. Patch centres are laid on an approximate triangular lattice
 * over the surface whose first edge runs from the first seed vertex towards the second, and
 * centres whose geodesic Voronoi cells (by Dijkstra's algorithm over the surface graph, edge
 * lengths as weights) hold fewer than PatchSize vertices are dropped. Under the default method
 * each patch is its centre's whole cell, so the patches partition every component they cover
 * (unless MaximumNumberOfPatches leaves cells out); under METHOD_OHBUCHI2002 each patch is the
 * disc of the PatchSize vertices nearest its centre inside its cell, as in the paper, and the
 * rest carries nothing.
 *
 * The output is the input mesh, with points, cells, point order and arrays unchanged, plus:
 * - point data `PatchId` (vtkIdType; -1 outside every patch), set as the active scalars;
 * - field data `PatchCenterIds` (the patch key: the centre vertex of each patch, in patch
 *   order) and `PatchSizes` (vertices per patch).
 *
 * Running the filter again with the same seeds and PatchSize on the same mesh rebuilds the
 * same patches. Polygons of any size are accepted; edges come from polygon sides. Several
 * connected components, holes and boundaries are handled; a component smaller than PatchSize
 * gets no patch unless the whole mesh is smaller, in which case each component becomes one
 * patch and a warning is issued.
 *
 * The lattice spacings the layout tries run at once on NumberOfThreads threads; the patches do
 * not depend on it. Progress is reported while the lattice is laid, and an abort stops it.
 *
 * @sa vtkSpectralWatermarkEmbed
 */

#ifndef vtkWatermarkPatchFilter_h
#define vtkWatermarkPatchFilter_h

#include "SpectralWatermarkFiltersModule.h" // For export macro
#include "vtkSpectralWatermarkAlgorithm.h"

class SPECTRALWATERMARKFILTERS_EXPORT vtkWatermarkPatchFilter : public vtkSpectralWatermarkAlgorithm
{
public:
  ///@{
  /**
   * Standard methods for instantiation, type information, and printing.
   */
  static vtkWatermarkPatchFilter* New();
  vtkTypeMacro(vtkWatermarkPatchFilter, vtkSpectralWatermarkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  ///@{
  /**
   * Lower bound on the number of vertices of each patch. The default, 0, chooses it from the
   * mesh (swm::automaticPatchSize()): each connected component of up to 10,000 vertices is one
   * patch, and larger ones are cut into patches of at least 10,000. Values 1 and 2
   * are errors.
   */
  vtkSetClampMacro(PatchSize, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(PatchSize, vtkIdType);
  ///@}

  ///@{
  /**
   * Upper bound on the number of patches; 0 (the default) keeps all that fit. The patches kept
   * are those laid first, nearest the seeds. Under the default method each is the cell it has
   * among all the centres laid, as large as without a maximum, and the rest of the surface
   * carries nothing.
   */
  vtkSetClampMacro(MaximumNumberOfPatches, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfPatches, vtkIdType);
  ///@}

  ///@{
  /**
   * The two seed vertices of the centre lattice. The first is the first patch centre; the
   * lattice's first edge, one spacing long, runs from it along the shortest surface path
   * towards the second.
   * The default, -1 -1, picks for each connected component the vertex nearest its mean vertex
   * position, with the first edge pointing at the vertex farthest from it.
   */
  vtkSetVector2Macro(SeedIds, vtkIdType);
  vtkGetVector2Macro(SeedIds, vtkIdType);
  ///@}

  ///@{
  /**
   * METHOD_SPECTRAL_WATERMARK (the default) or METHOD_OHBUCHI2002. With the paper's method and
   * SeedIds set, both seeds are the centres of the first two patches and their surface distance
   * is the lattice spacing, as in the paper; it fails when either seed's cell is too small.
   */
  vtkSetClampMacro(Method, int, METHOD_SPECTRAL_WATERMARK, METHOD_OHBUCHI2002);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /**
   * Choices in which to follow the paper rather than the Method: swm::departureName()s
   * separated by commas, e.g. "chip-interleaving,synthesis-window" (see swm::Departure and the
   * README's table). Empty (the default) for none. Patch-partition (discs of PatchSize vertices
   * instead of a partition) and seed-direction (both seeds as the first two centres) are this
   * filter's. The benchmark's ablation turns each departure off this way.
   */
  vtkSetStringMacro(PaperChoices);
  vtkGetStringMacro(PaperChoices);
  ///@}

protected:
  vtkWatermarkPatchFilter();
  ~vtkWatermarkPatchFilter() override;

  /**
   * The output is the input with the patch arrays added.
   */
  int GetInputPortKeptByOutput(int outputPort) override;

  /**
   * Lays out and grows the patches (see the class description).
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  ///@{
  /**
   * The parameters; see their Set and Get methods.
   */
  vtkIdType PatchSize = 0;
  vtkIdType MaximumNumberOfPatches = 0;
  vtkIdType SeedIds[2] = { -1, -1 };
  char* PaperChoices = nullptr;
  int Method = METHOD_SPECTRAL_WATERMARK;
  ///@}

private:
  vtkWatermarkPatchFilter(const vtkWatermarkPatchFilter&) = delete;
  void operator=(const vtkWatermarkPatchFilter&) = delete;
};

#endif
