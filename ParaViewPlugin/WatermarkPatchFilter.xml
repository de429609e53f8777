<!-- SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="WatermarkPatches" class="vtkWatermarkPatchFilter" label="Watermark Patches">
      <Documentation
        short_help="Partitions a surface into disjoint patches for spectral watermarking."
        long_help="Grows disjoint, connected patches of at least Patch Size vertices around centres laid on a triangular lattice over the surface.">
        Patch generation of Ohbuchi, Mukaiyama and Takahashi (2002). Patch centres are laid on
        an approximate triangular lattice over the surface; the lattice's first edge runs from
        the first seed vertex towards the second. Each centre's share of the surface (its
        geodesic Voronoi cell, by Dijkstra's algorithm over the surface graph with edge lengths
        as weights) must hold Patch Size vertices, or the centre is dropped. Under the default
        method each patch is its centre's whole cell, so the patches cover every connected
        component they are laid on (unless Maximum Number Of Patches leaves cells out); under
        ohbuchi2002 each is the disc of Patch Size vertices
        nearest its centre, as in the paper. Patches never overlap.

        The output is the input mesh unchanged, plus the point array PatchId (-1 outside every
        patch) and the field arrays PatchCenterIds (the patch key) and PatchSizes. Running the
        filter again with the same seeds and patch size rebuilds the same patches. A mesh
        smaller than Patch Size gets one patch per connected component, with a warning.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The polygonal surface to partition.</Documentation>
      </InputProperty>
      <IntVectorProperty name="PatchSize"
                         command="SetPatchSize"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          The fewest vertices of each patch; 0 (the default) chooses it from the mesh: each
          connected component of up to 10,000 vertices is one patch, and larger ones are cut
          into patches of at least 10,000. Larger patches put the message in lower
          frequencies of the shape and carry more bits; smaller ones give more patches. 1 and 2
          are errors.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumNumberOfPatches"
                         command="SetMaximumNumberOfPatches"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Upper bound on the number of patches; 0 keeps all that fit. The patches kept are
          those laid first, nearest the seeds. Under the default method each is the cell it
          has among all the centres laid, and the rest of the surface carries nothing.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SeedIds"
                         command="SetSeedIds"
                         number_of_elements="2"
                         default_values="-1 -1">
        <Documentation>
          Two vertex ids: the first patch centre, and the vertex the lattice's first edge points
          at. -1 -1 picks them automatically for each connected component: the vertex nearest
          the component's mean position, pointing at the vertex farthest from it.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="SpectralWatermark"/>
          <Entry value="1" text="Ohbuchi2002"/>
        </EnumerationDomain>
        <Documentation>With Ohbuchi2002 and Seed Ids set, both seeds are the centres of the first two patches and their distance is the lattice spacing, as in the paper.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="PaperChoices" command="SetPaperChoices" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>Choices in which to follow the paper rather than the Method, separated by commas (see the README's table of departures), e.g. chip-interleaving,synthesis-window. This filter's are patch-partition (discs instead) and seed-direction (both seeds as centres). Empty for none.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Watermarking"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
