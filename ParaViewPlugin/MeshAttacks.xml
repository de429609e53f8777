<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MeshNoise" class="vtkMeshAttack" label="Mesh Noise">
      <Documentation short_help="Adds seeded random noise to every coordinate." long_help="Adds seeded random noise to every coordinate.">
        Adds independent noise to every coordinate: uniform in [-a, a] or Gaussian with standard deviation a, where a is Amplitude times the mean distance from the vertices to their centroid (0.001 is the benchmark's 0.1%). The attack is seeded and deterministic, for testing how well a watermark survives.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to attack.</Documentation>
      </InputProperty>
      <IntVectorProperty name="AttackType" command="SetAttackType" number_of_elements="1"
                         default_values="0" panel_visibility="never">
        <Documentation>Which attack vtkMeshAttack applies; fixed for this filter.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Amplitude" command="SetAmplitude" number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Noise amplitude relative to the mean distance from the vertices to their centroid.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NoiseDistribution" command="SetNoiseDistribution" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform"/>
          <Entry value="1" text="Gaussian"/>
        </EnumerationDomain>
        <Documentation>The distribution: uniform in [-a, a], or Gaussian with standard deviation a.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of the random numbers; the same seed gives the same output.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Watermarking/Attacks"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MeshSmoothing" class="vtkMeshAttack" label="Mesh Laplacian Smoothing">
      <Documentation short_help="Laplacian smoothing with the umbrella operator." long_help="Laplacian smoothing with the umbrella operator.">
        Moves every vertex by Lambda times (the mean of its neighbours minus itself), all at once, Iterations times. The attack is seeded and deterministic, for testing how well a watermark survives.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to attack.</Documentation>
      </InputProperty>
      <IntVectorProperty name="AttackType" command="SetAttackType" number_of_elements="1"
                         default_values="1" panel_visibility="never">
        <Documentation>Which attack vtkMeshAttack applies; fixed for this filter.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Lambda" command="SetLambda" number_of_elements="1" default_values="0.03">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Relaxation factor of each step.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Iterations" command="SetIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Number of smoothing steps.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Watermarking/Attacks"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MeshQuantization" class="vtkMeshAttack" label="Mesh Quantization">
      <Documentation short_help="Rounds the coordinates to a number of bits." long_help="Rounds the coordinates to a number of bits.">
        Rounds each coordinate to one of 2^bits levels spanning the bounding box along its axis. The attack is seeded and deterministic, for testing how well a watermark survives.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to attack.</Documentation>
      </InputProperty>
      <IntVectorProperty name="AttackType" command="SetAttackType" number_of_elements="1"
                         default_values="2" panel_visibility="never">
        <Documentation>Which attack vtkMeshAttack applies; fixed for this filter.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="QuantizationBits" command="SetQuantizationBits" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="52"/>
        <Documentation>Bits per coordinate.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Watermarking/Attacks"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MeshSimilarity" class="vtkMeshAttack" label="Mesh Similarity Transform">
      <Documentation short_help="Applies a random rotation, uniform scale and translation." long_help="Applies a random rotation, uniform scale and translation.">
        Applies a uniformly random rotation, a uniform scale drawn log-uniformly from [Minimum Scale, Maximum Scale], and a translation of up to Translation Fraction of the bounding-box diagonal along each axis. The matrix is kept as field data AttackMatrix. The attack is seeded and deterministic, for testing how well a watermark survives.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to attack.</Documentation>
      </InputProperty>
      <IntVectorProperty name="AttackType" command="SetAttackType" number_of_elements="1"
                         default_values="3" panel_visibility="never">
        <Documentation>Which attack vtkMeshAttack applies; fixed for this filter.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumScale" command="SetMinimumScale" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.000001"/>
        <Documentation>Smallest scale factor.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumScale" command="SetMaximumScale" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0.000001"/>
        <Documentation>Largest scale factor.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TranslationFraction" command="SetTranslationFraction" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest translation along each axis, as a fraction of the bounding-box diagonal.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of the random numbers; the same seed gives the same output.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Watermarking/Attacks"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MeshSimplification" class="vtkMeshAttack" label="Mesh Simplification">
      <Documentation short_help="Removes triangles with quadric decimation." long_help="Removes triangles with quadric decimation.">
        Runs vtkQuadricDecimation to remove Target Reduction of the triangles (0.5 removes half). The attack is seeded and deterministic, for testing how well a watermark survives.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to attack.</Documentation>
      </InputProperty>
      <IntVectorProperty name="AttackType" command="SetAttackType" number_of_elements="1"
                         default_values="4" panel_visibility="never">
        <Documentation>Which attack vtkMeshAttack applies; fixed for this filter.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TargetReduction" command="SetTargetReduction" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="0.999"/>
        <Documentation>Share of the triangles removed.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Watermarking/Attacks"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MeshSubdivision" class="vtkMeshAttack" label="Mesh Subdivision">
      <Documentation short_help="One step of midpoint, Loop or butterfly subdivision." long_help="One step of midpoint, Loop or butterfly subdivision.">
        Runs one step of vtkLinearSubdivisionFilter (midpoint), vtkLoopSubdivisionFilter or vtkButterflySubdivisionFilter. The attack is seeded and deterministic, for testing how well a watermark survives.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to attack.</Documentation>
      </InputProperty>
      <IntVectorProperty name="AttackType" command="SetAttackType" number_of_elements="1"
                         default_values="5" panel_visibility="never">
        <Documentation>Which attack vtkMeshAttack applies; fixed for this filter.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SubdivisionScheme" command="SetSubdivisionScheme" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Midpoint"/>
          <Entry value="1" text="Loop"/>
          <Entry value="2" text="Butterfly"/>
        </EnumerationDomain>
        <Documentation>The subdivision scheme.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Watermarking/Attacks"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MeshCrop" class="vtkMeshAttack" label="Mesh Crop">
      <Documentation short_help="Cuts away a share of the surface with a plane." long_help="Cuts away a share of the surface with a plane.">
        Removes Crop Fraction of the surface area with a plane cut perpendicular to a random direction drawn from Seed. The attack is seeded and deterministic, for testing how well a watermark survives.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to attack.</Documentation>
      </InputProperty>
      <IntVectorProperty name="AttackType" command="SetAttackType" number_of_elements="1"
                         default_values="6" panel_visibility="never">
        <Documentation>Which attack vtkMeshAttack applies; fixed for this filter.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CropFraction" command="SetCropFraction" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="0.99"/>
        <Documentation>Share of the surface area removed.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of the random numbers; the same seed gives the same output.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Watermarking/Attacks"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MeshWindowedSincSmoothing" class="vtkMeshAttack" label="Mesh Windowed Sinc Smoothing">
      <Documentation short_help="Smooths with VTK's windowed-sinc filter." long_help="Smooths with VTK's windowed-sinc filter.">
        vtkWindowedSincPolyDataFilter on normalised coordinates, with boundaries kept: a low-pass filter that shrinks far less than Laplacian smoothing. Lower Pass Band values smooth more. The attack is deterministic, for testing how well a watermark survives.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to attack.</Documentation>
      </InputProperty>
      <IntVectorProperty name="AttackType" command="SetAttackType" number_of_elements="1"
                         default_values="7" panel_visibility="never">
        <Documentation>Which attack vtkMeshAttack applies; fixed for this filter.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Iterations" command="SetIterations" number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Number of filter steps.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PassBand" command="SetPassBand" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="2"/>
        <Documentation>The pass band, between 0 and 2; lower smooths more.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Watermarking/Attacks"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MeshImplicitRemeshing" class="vtkMeshAttack" label="Mesh Implicit Remeshing">
      <Documentation short_help="Re-extracts the surface from its signed distance on a grid." long_help="Re-extracts the surface from its signed distance on a grid.">
        The function-space attack: the signed distance to the mesh is sampled on a regular grid whose spacing gives about Remesh Vertex Ratio times the input's vertex count, and the zero level set is extracted again with flying edges. Every vertex and triangle is new. On an open mesh the level set's parts farther than half a grid step from the input, which open borders create, are clipped away.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to attack.</Documentation>
      </InputProperty>
      <IntVectorProperty name="AttackType" command="SetAttackType" number_of_elements="1"
                         default_values="8" panel_visibility="never">
        <Documentation>Which attack vtkMeshAttack applies; fixed for this filter.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RemeshVertexRatio" command="SetRemeshVertexRatio" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>The wanted output vertex count relative to the input's.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Watermarking/Attacks"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
