<!-- SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="WatermarkCarrier" class="vtkWatermarkCarrier" label="Watermark Carrier">
      <Documentation
        short_help="A coarse mesh, lying on a large one, that carries its watermark."
        long_help="Simplifies a large mesh to about Target Number Of Points vertices on its surface: patch and embed the carrier, then carry the watermark over with Watermark Carrier Transfer.">
        For meshes of hundreds of thousands of vertices and more: their own patches are a tiny
        share of the surface each, and the first simplification removes their low
        frequencies. The carrier is a quadric decimation of the input (after quadric clustering
        above four times the target) whose vertices are moved onto the input's surface. Watermark
        Patches and Spectral Watermark Embed run on it, its Reference output is the reference to
        keep (a few megabytes), and Watermark Carrier Transfer moves the input by the carrier's
        watermark. A mesh of at most twice the target is its own carrier and passes through
        unchanged. The output has the field array WatermarkCarrierOf, the input's vertex count.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to watermark.</Documentation>
      </InputProperty>
      <IntVectorProperty name="TargetNumberOfPoints" command="SetTargetNumberOfPoints" number_of_elements="1" default_values="50000">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>About how many vertices the carrier has; 0 makes every mesh its own carrier.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Threads; 0 uses all cores.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Watermarking"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="WatermarkCarrierTransfer" class="vtkWatermarkCarrierTransfer" label="Watermark Carrier Transfer">
      <Documentation
        short_help="Moves a large mesh by the watermark its carrier received."
        long_help="Every vertex of the Mesh moves by the displacement of the nearest point of the Carrier, interpolated over its triangle.">
        The last step of watermarking through a carrier (see Watermark Carrier). Mesh is the
        mesh to watermark, Carrier the carrier before embedding (the embedding's Reference
        output) and Watermarked Carrier the embedding's Watermarked output. The output is the
        mesh to publish: the Mesh's points moved, its cells and arrays, normals recomputed.
      </Documentation>
      <InputProperty name="Mesh" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to watermark.</Documentation>
      </InputProperty>
      <InputProperty name="Carrier" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The carrier before embedding: the embedding's Reference output.</Documentation>
      </InputProperty>
      <InputProperty name="WatermarkedCarrier" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The watermarked carrier: the embedding's Watermarked output.</Documentation>
      </InputProperty>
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
