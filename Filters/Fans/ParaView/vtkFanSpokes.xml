<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimFanSpokes" class="vtkFanSpokes" label="SelfSim Fan Spokes">
      <Documentation short_help="One vertex's geodesic fan: its spokes as polylines on the mesh.">
        Input: a Geodesic Fans output (or one that passed its field data on, such as Fan
        Similarity Map's); the spokes are traced again exactly as the fans were. Output, a new
        polydata: one polyline per spoke through every edge it crosses, one vertex cell per
        sample reached; point arrays ArcLength (1, distance along the spoke from the centre,
        mesh units) and FanSample (1, 1 at a sample, 0 at a crossing); cell array SpokeId (1,
        from 0 along the polar base, counter-clockwise seen from outside); field array
        FanSpokeVertex (1, the vertex). Changing Vertex traces only the new fan.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>A Geodesic Fans output.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Vertex" command="SetVertex" number_of_elements="1"
        default_values="0">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>The point id of the fan's centre.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
