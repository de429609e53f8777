<!-- SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MeshAlignPowell" class="vtkMeshAlignPowell" label="Mesh Align Powell">
      <Documentation
        short_help="Aligns a suspect mesh to the reference (moments of inertia, then Powell's method)."
        long_help="Moves the Suspect into the Reference's frame: a coarse step from moments of inertia, then a derivative-free minimisation of the ray-cast surface distance.">
        The alignment step of Ohbuchi, Mukaiyama and Takahashi (2002). The coarse step matches the
        principal axes, scale and centre of the surfaces' moments of inertia (Sobol points spread
        over the triangles by area), trying every sign and order of the axes, and the moments of
        partial reference shapes, so that a cropped suspect aligns without help. Coarse Mode
        Initial starts from a hand-made Initial Transform instead.

        The fine step minimises the squared distance from points spread over the reference by
        area (Sobol points), along their triangles' normals, to the suspect surface, over rotation, translation and (Allow Scaling)
        uniform scale, with NLopt's BOBYQA (a method of Powell's). The largest Trim Fraction of
        the distances are left out, and the distances from points of the suspect to the
        reference are added, so that a cropped suspect cannot slide over what the crop removed.
        With Align Per Patch, each reference patch is then fitted on
        its own, and Connectivity Resample uses each patch's matrix.

        The output is the suspect in the reference's frame, with AlignmentMatrix (16 values,
        row-major, suspect to reference), AlignmentError (RMS distance over the bounding-box
        diagonal), AlignmentHitFraction, AlignmentInlierFraction (the share of the suspect within
        0.01 of the diagonal of the reference), AlignmentOverlap and AlignmentTrusted (1 when at
        least 90% of the suspect lies on the reference, else 0: the alignment failed) as field
        data.
      </Documentation>
      <InputProperty name="Suspect" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to move.</Documentation>
      </InputProperty>
      <InputProperty name="Reference" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The fixed mesh: the watermark reference.</Documentation>
      </InputProperty>
      <IntVectorProperty name="CoarseMode" command="SetCoarseMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Moments"/>
          <Entry value="1" text="Initial"/>
          <Entry value="2" text="None"/>
        </EnumerationDomain>
        <Documentation>How the search starts: from moments of inertia, from Initial Transform, or from the identity.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="InitialTransform" command="SetInitialTransform" number_of_elements="16"
                            argument_is_array="1"
                            default_values="1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1">
        <Documentation>Suspect-to-reference start for Coarse Mode Initial, row-major.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CoarseMode" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="From Reference"/>
          <Entry value="0" text="SpectralWatermark"/>
          <Entry value="1" text="Ohbuchi2002"/>
        </EnumerationDomain>
        <Documentation>Whose fine step: the one the reference records (the default); this library's (trimmed squared distances from Sobol points, BOBYQA); or the paper's eq. 9 from triangle barycentres, by PRAXIS, per patch. Naming the other method than the reference's fails.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="PaperChoices" command="SetPaperChoices" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>Choices in which to follow the paper rather than the Method, separated by commas (see the README's table of departures), e.g. chip-interleaving,synthesis-window. This filter's are trimmed-squares (eq. 9 by PRAXIS instead) and global-alignment (a fit per patch). Empty for none.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="AllowScaling" command="SetAllowScaling" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Fit a uniform scale as well as a rotation and translation.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AlignPerPatch" command="SetAlignPerPatch" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>After the global fit, align each patch of the reference on its own.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TrimFraction" command="SetTrimFraction" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="0.95"/>
        <Documentation>Share of the largest distances left out of the error.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSamples" command="SetNumberOfSamples" number_of_elements="1"
                         default_values="1500" panel_visibility="advanced">
        <IntRangeDomain name="range" min="10"/>
        <Documentation>Reference triangles sampled for the error.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations" number_of_elements="1"
                         default_values="600" panel_visibility="advanced">
        <IntRangeDomain name="range" min="10"/>
        <Documentation>Objective evaluations of the fine step.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1"
                            default_values="1e-6" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Stop when the parameters change by less than this.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SearchRadius" command="SetSearchRadius" number_of_elements="1"
                            default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.000001" max="1"/>
        <Documentation>Longest ray, as a fraction of the reference's bounding-box diagonal.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Threads; 0 uses all cores.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Watermarking"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
