<!-- SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SpectralWatermarkExtract" class="vtkSpectralWatermarkExtract" label="Spectral Watermark Extract">
      <Documentation
        short_help="Reads the watermark of a suspect mesh and tells whether it carries one."
        long_help="Correlates the suspect's spectral coefficient changes with the key's chip sequences, decodes the message and states a false-alarm probability.">
        The extraction of Ohbuchi, Mukaiyama and Takahashi (2002), with a detection test. The
        Reference input is the Reference port of Spectral Watermark Embed, or a reference file;
        the Suspect input must have the reference's points and cells (resample it onto the
        reference first otherwise).

        For each patch the coefficient changes, suspect minus reference, are correlated with
        the key's chips over each channel bit's chips, the three axes and the patches
        (weighted by how much of each patch was sampled), and the reference's channel code
        decodes the message from those sums: the sign of each under repetition, a soft Viterbi
        search under the convolutional code.

        Detection: without this key's watermark the summed squared normalised correlations are
        bounded by a chi-square law, and the decoded checksum matches by chance once in 65,536
        times; together they give the stated false-alarm probability. The mesh is declared
        watermarked when it is at most False Alarm Threshold.

        Output Suspect is the suspect coloured by WatermarkResidual (the displacement from the
        reference); output Bits is one row per bit, to open in a spreadsheet view. Both carry
        Message, Detected, DetectionScore, FalseAlarmProbability and per-patch correlation and
        coverage as field data.
      </Documentation>
      <OutputPort name="Suspect" index="0" id="port0"/>
      <OutputPort name="Bits" index="1" id="port1"/>
      <InputProperty name="Reference" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The reference: the original mesh with its patches and watermark parameters.</Documentation>
      </InputProperty>
      <InputProperty name="Suspect" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to examine, with the reference's points and cells.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Key" command="SetKey" number_of_elements="1" default_values="">
        <Documentation>
          The secret key the watermark was embedded with. ParaView records this field in Python
          traces and saved states: to keep the key out of them, leave it empty and give a Key
          File instead.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="KeyFile"
                            command="SetKeyFile"
                            number_of_elements="1"
                            default_values="">
        <FileListDomain name="files"/>
        <Documentation>
          A file that holds the key, instead of Key: its bytes, less one trailing newline.
          Traces and states then record only the file's name. Give Key or Key File, not both.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ExpectedMessage"
                            command="SetExpectedMessage"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          Optional: the message you expect (0x... or 0b...). The outputs then carry BitErrors.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="FalseAlarmThreshold"
                            command="SetFalseAlarmThreshold"
                            number_of_elements="1"
                            default_values="1e-6">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          The largest false-alarm probability at which the mesh counts as watermarked.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ListSize"
                         command="SetListSize"
                         number_of_elements="1"
                         default_values="16"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>
          How many of the most likely payloads the decoder lists for the checksum to choose from.
          A longer list reads weaker watermarks but lets a wrong message pass its checksum more
          often; 1 reads the most likely payload alone.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemoveShapeResponse"
                         command="SetRemoveShapeResponse"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Remove what a smooth filter of the reference's own shape explains (smoothing, residual
          rotation or scale) before correlating. Off gives the paper's detector.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="From Reference"/>
          <Entry value="0" text="SpectralWatermark"/>
          <Entry value="1" text="Ohbuchi2002"/>
        </EnumerationDomain>
        <Documentation>The method the reference records (the default), or one named: naming the other method than the reference's fails, so that a reference is never read with the wrong one.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="PaperChoices" command="SetPaperChoices" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>Choices in which to follow the paper rather than the Method, separated by commas (see the README's table of departures), e.g. chip-interleaving,synthesis-window. This filter's are shape-response and patch-weights; the layout's come from the reference. Empty for none.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfThreads"
                         command="SetNumberOfThreads"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Threads for the per-patch work; 0 uses all cores.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Watermarking"/>
        <!-- The bit table opens in a spreadsheet beside the coloured suspect. -->
        <View type="SpreadSheetView" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
