<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimCurveImprint" class="vtkCurveImprint" label="SelfSim Curve Imprint">
      <Documentation short_help="Imprints curves into a surface: a band, embossed or engraved.">
        Input: the mesh, and on the Curves port polylines on its surface (e.g. accepted
        suggestions of Curve Propagation). The band of a curve holds the vertices reached
        through mesh edges within BandWidth of it, with the smooth profile
        w = (1 - (d/BandWidth)^2)^2; Emboss (Engrave) moves every point by w Depth out of (into)
        the surface along its vertex normal. Output: the mesh, input arrays passed, with point
        arrays CurveBand (1, w in [0, 1], 0 outside every band), CurveDistance (1, distance to
        the nearest curve in world units, -1 outside) and CurveIndex (1, the polyline whose
        band it is in, from 0, -1 outside), and field array CurveBandPoints (1, the number of
        points in some band).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The mesh to imprint.</Documentation>
      </InputProperty>
      <InputProperty name="Curves" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The curves, polylines on the surface.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Attribute"/>
          <Entry value="1" text="Emboss"/>
          <Entry value="2" text="Engrave"/>
        </EnumerationDomain>
        <Documentation>
          Only add the point arrays, raise the band along the normals, or sink it.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BandWidth" command="SetBandWidth" number_of_elements="1"
        default_values="-1">
        <Documentation>
          Half-width of the band in world units; 0 or less: twice the mean edge length.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Depth" command="SetDepth" number_of_elements="1"
        default_values="-1">
        <Documentation>
          Height of the emboss or depth of the engraving at the curve in world units; 0 or
          less: half the band width.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode"
            value="0" inverse="1"/>
        </Hints>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
