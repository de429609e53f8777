<!-- SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SpectralWatermarkEmbed" class="vtkSpectralWatermarkEmbed" label="Spectral Watermark Embed">
      <Documentation
        short_help="Embeds a keyed watermark into the mesh spectra of the patches."
        long_help="Adds a keyed spread-spectrum message to the low-frequency spectral coefficients of every patch. Port 0 is the mesh to publish; port 1 is the reference that extraction needs.">
        The embedding of Ohbuchi, Mukaiyama and Takahashi (2002). Its input is the output of
        Watermark Patches. For each patch it computes the lowest eigenvectors of the patch's
        Kirchhoff matrix, repeats each message bit Chip Rate times, multiplies it by a keyed
        pseudo-random +1/-1 sequence and by Strength times the longest edge of the model's
        bounding box, and adds the result to the spectral coefficients of x, y and z. Every patch
        carries the whole message. Only patch vertices move.

        Output port Watermarked is the mesh to publish: same points in the same order, same
        cells and arrays, normals recomputed, and no trace of the key, the message or the patches.
        Output port Reference is the original mesh with the patches and the parameters that
        extraction needs; it never holds the key. Keep it, with the key, to prove ownership.
      </Documentation>
      <OutputPort name="Watermarked" index="0" id="port0"/>
      <OutputPort name="Reference" index="1" id="port1"/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A mesh with PatchId and PatchCenterIds, as Watermark Patches makes.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Key"
                            command="SetKey"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          The secret key, any non-empty text. Extraction needs the same key; without it the
          watermark can be neither read nor forged. ParaView records this field in Python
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
      <StringVectorProperty name="Message"
                            command="SetMessage"
                            number_of_elements="1"
                            default_values="0x0123456789abcdef">
        <Documentation>
          The message: 0x and hexadecimal digits (4 bits each), or 0b and bits.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ChipRate"
                         command="SetChipRate"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Spectral coefficients per bit, per axis and patch. 0 (the default) chooses it from the
          smallest patch: the payload (the message and its 16-bit checksum) in about the lowest
          5% of its spectrum, 3 to 10 a bit. The payload times the chip rate must fit in the
          smallest patch.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Strength"
                            command="SetStrength"
                            number_of_elements="1"
                            default_values="0.001">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          The chip amplitude as a fraction of the longest edge of the bounding box (the paper's
          beta). Higher is more robust and more visible.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetMRMS"
                            command="SetTargetMRMS"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          The visibility to embed at, instead of Strength: the MRMS of the watermarked mesh
          against the input, as a fraction of the bounding-box diagonal (0.00019 is the
          benchmark's geometric protocol). The watermark is scaled until it is met to 0.5%, and
          the reference records the strength that gives. 0 (the default) uses Strength as it is.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BandStart"
                         command="SetBandStart"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>
          The first spectral coefficient used; 0 is the constant one, which only translates.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="SpectralWatermark"/>
          <Entry value="1" text="Ohbuchi2002"/>
        </EnumerationDomain>
        <Documentation>Whose choices: this library's (the default) or the paper's as written (contiguous chips, one sequence for the three axes, plain synthesis, the band from coefficient 0). The reference records it; make the patches with the same method.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="PaperChoices" command="SetPaperChoices" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>Choices in which to follow the paper rather than the Method, separated by commas (see the README's table of departures), e.g. chip-interleaving,synthesis-window. The layout's choices are this filter's (chip-interleaving, chips-per-axis, synthesis-window, band-skips-constant, checksum, channel-code); the reference records them. Empty for none.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ChannelCode" command="SetChannelCode" number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="Automatic"/>
          <Entry value="0" text="Repetition"/>
          <Entry value="1" text="Convolutional"/>
        </EnumerationDomain>
        <Documentation>How the payload becomes the bits the chips carry: repeated as it is, or encoded by the rate-1/2, constraint-length-7 convolutional code and decoded by soft-decision Viterbi, over the same coefficients. The code needs a chip rate of 3 or more; Automatic (the default) takes it when the band holds it, and repetition otherwise. The reference records it. Not used with the Ohbuchi2002 method.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads"
                         command="SetNumberOfThreads"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Threads for the per-patch work; 0 uses all cores. The result is the same for any count.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Watermark">
        <Property name="Key"/>
        <Property name="KeyFile"/>
        <Property name="Message"/>
        <Property name="ChipRate"/>
        <Property name="Strength"/>
        <Property name="TargetMRMS"/>
        <Property name="Method"/>
        <Property name="ChannelCode"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Watermarking"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
