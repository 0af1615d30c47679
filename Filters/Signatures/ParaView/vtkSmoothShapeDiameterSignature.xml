<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimSmoothShapeDiameterSignature" class="vtkSmoothShapeDiameterSignature"
      label="SelfSim SSDS">
      <Documentation short_help="Smoothed Shape Diameter Signature: the shape diameter smoothed at many scales.">
        Output: point array SSDS (one component per scale, mesh units), ShapeDiameter and
        ShapeDiameterValid, field arrays SSDSScales and SSDSScaleKind.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="NumberOfScales" command="SetNumberOfScales" number_of_elements="1"
        default_values="100">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>Number of scales of the grid.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScaleGrid" command="SetScaleGrid" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper (t = i/N)"/>
          <Entry value="1" text="Uniform in log smoothing length"/>
        </EnumerationDomain>
        <Documentation>How the scales are spaced.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
