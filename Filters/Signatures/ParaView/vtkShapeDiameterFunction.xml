<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimShapeDiameterFunction" class="vtkShapeDiameterFunction"
      label="SelfSim Shape Diameter Function">
      <Documentation short_help="The shape diameter function of a triangle mesh.">
        Casts a cone of rays inward from every point and averages the distances to the
        opposite side. Output: point arrays ShapeDiameter (mesh units) and ShapeDiameterValid.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="NumberOfRays" command="SetNumberOfRays" number_of_elements="1"
        default_values="64">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>Rays per sample.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConeAngle" command="SetConeAngle" number_of_elements="1"
        default_values="120">
        <DoubleRangeDomain name="range" min="1" max="180"/>
        <Documentation>Full opening angle of the ray cone, in degrees.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
