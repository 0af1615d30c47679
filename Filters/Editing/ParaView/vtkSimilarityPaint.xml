<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimSimilarityPaint" class="vtkSimilarityPaint"
      label="SelfSim Similarity Paint">
      <Documentation short_help="Paints every similar place at once, the similarity as opacity.">
        Every vertex takes its colour blended with PaintColour, with Opacity times its
        similarity (or, inverted, times one minus it) as the paint's opacity, so that painting
        twice with the same colour changes nothing more than the opacity says. The similarity
        is any point array in [0, 1], e.g. Fan Similarity Map's FanSimilarity. Output: the
        input with point array ColourArrayName (unsigned char, 3 components, RGB 0-255),
        started from the input's array of that name or, without one, from BaseColour.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="similarity" attribute_type="point" number_of_components="1"/>
        <Documentation>A mesh with a similarity point array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SimilarityArrayName" command="SetSimilarityArrayName"
        number_of_elements="1" default_values="FanSimilarity">
        <ArrayListDomain name="array_list" input_domain_name="similarity">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array holding the similarity in [0, 1].</Documentation>
        <!-- keep the filter's default, not ParaView's first array -->
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <StringVectorProperty name="ColourArrayName" command="SetColourArrayName"
        number_of_elements="1" default_values="Colour">
        <Documentation>
          The colour point array read and written (created when the input has none).
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="PaintColour" command="SetPaintColour" number_of_elements="3"
        default_values="0.85 0.2 0.1" panel_widget="color_selector">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>The paint, RGB in [0, 1].</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BaseColour" command="SetBaseColour" number_of_elements="3"
        default_values="0.8 0.8 0.8" panel_widget="color_selector">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>
          The colour of points without one (when the input has no colour array).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Opacity" command="SetOpacity" number_of_elements="1"
        default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The paint's opacity at similarity 1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="InvertSimilarity" command="SetInvertSimilarity"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Paint the dissimilar places instead (opacity from one minus the similarity).
        </Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
