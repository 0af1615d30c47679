<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimGeodesicFans" class="vtkGeodesicFans" label="SelfSim Geodesic Fans">
      <Documentation short_help="Geodesic fans of every vertex: spokes with sampled signals.">
        Zelinka and Garland's local descriptor: at every vertex, NumberOfSpokes straightest
        geodesics at equal angles, each sampled at SamplesPerSpoke points up to Extent, with the
        Signals read and normalised at the samples. The expensive step: compute it once, then
        compare fans with Fan Similarity Map as often as needed. Output: the input with point
        arrays FanValues (S R d components, unitless: sample j of spoke s at (s R + j) d),
        FanMask (S R components, 1 where the sample lies on the surface), FanPolarBase (3, unit
        direction of spoke 0) and FanNormal (3, unit area-weighted normal), and field arrays
        FanSpokes, FanSamplesPerSpoke, FanDimension (1 each), FanExtent (the spokes' arc
        length, mesh units), FanSignals (strings, each signal with its weight) and
        NonManifoldFanVertices (1, vertices whose fans are all masked).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>A triangle mesh, with the point arrays the Signals name.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfSpokes" command="SetNumberOfSpokes" number_of_elements="1"
        default_values="12">
        <IntRangeDomain name="range" min="3" max="64"/>
        <Documentation>Spokes per fan (the paper used 10 to 25).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SamplesPerSpoke" command="SetSamplesPerSpoke"
        number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>Samples per spoke (the paper used 5 to 15).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Extent" command="SetExtent" number_of_elements="1"
        default_values="0.02">
        <DoubleRangeDomain name="range" min="1e-4" max="0.5"/>
        <Documentation>
          The spokes' arc length as a fraction of the bounding-box diagonal in the mesh's
          principal axes (the paper used 0.01 to 0.04).
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Signals" command="SetSignals" number_of_elements="1"
        default_values="geometry">
        <Documentation>
          Comma-separated signals sampled on the fans: geometry (the samples' offsets), point
          array names, and Name@scale for one scale of a multi-scale signature, each with an
          optional :weight, e.g. geometry,Curvature:0.5,SSDS@0.4:2.
        </Documentation>
      </StringVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
