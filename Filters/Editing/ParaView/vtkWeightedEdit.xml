<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimWeightedEdit" class="vtkWeightedEdit" label="SelfSim Weighted Edit">
      <Documentation short_help="Smooths, roughens or extrudes a mesh as much as a weight says.">
        The semantic-aware edits of Leon et al. 2016, scaled at every vertex by a weight in
        [0, 1] (e.g. Semantic Weight's SemanticWeight): Smooth runs umbrella smoothing steps,
        Noise moves points along their normals by Perlin noise, Extrude moves them along their
        normals by ExtrusionDistance. Lengths are fractions of the square root of the mesh's
        area. Output: the input with the moved points and point array SimilarityDisplacement
        (3, the points' displacement, mesh units).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="weight" attribute_type="point" number_of_components="1"/>
        <Documentation>A triangle mesh with a weight point array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SimilarityArrayName" command="SetSimilarityArrayName"
        number_of_elements="1" default_values="SemanticWeight">
        <ArrayListDomain name="array_list" input_domain_name="weight">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array holding the weight in [0, 1].</Documentation>
        <!-- keep the filter's default, not ParaView's first array -->
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <IntVectorProperty name="Operation" command="SetOperation" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Smooth"/>
          <Entry value="1" text="Noise"/>
          <Entry value="2" text="Extrude"/>
        </EnumerationDomain>
        <Documentation>The edit: smooth, add Perlin noise or extrude.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Iterations" command="SetIterations" number_of_elements="1"
        default_values="20">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Smoothing steps.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Operation" value="0"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="Relaxation" command="SetRelaxation" number_of_elements="1"
        default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          How far one smoothing step moves towards the neighbours' mean.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Operation" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseAmplitude" command="SetNoiseAmplitude"
        number_of_elements="1" default_values="0.005">
        <DoubleRangeDomain name="range" min="-1" max="1"/>
        <Documentation>
          The noise's largest displacement, a fraction of the square root of the area
          (negative: inverted noise).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Operation" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseFrequency" command="SetNoiseFrequency"
        number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="1e-3" max="1e6"/>
        <Documentation>Noise periods per square root of the area.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Operation" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoisePhase" command="SetNoisePhase" number_of_elements="3"
        default_values="0 0 0">
        <Documentation>
          Shift of the noise pattern, in periods (another phase gives another pattern).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Operation" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ExtrusionDistance" command="SetExtrusionDistance"
        number_of_elements="1" default_values="0.02">
        <DoubleRangeDomain name="range" min="-1" max="1"/>
        <Documentation>
          The extrusion length where the weight is 1, a fraction of the square root of the
          area (negative: inwards).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Operation" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
