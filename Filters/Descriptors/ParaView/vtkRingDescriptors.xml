<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimRingDescriptors" class="vtkRingDescriptors"
      label="SelfSim Ring Descriptors">
      <Documentation
        short_help="The survey's ring-based and expanding local shape descriptors, in one pass.">
        Heider, Pierre-Pierre, Li and Grimm 2011: around every vertex, R concentric rings at
        radii r, 2r, ..., Rr, resampled evenly, and a metric sampled on them summarised per
        ring. Descriptors are named Metric-Sampling (metrics DP, ND, Mean, Gauss, SI, CI, SDF;
        samplings VERT, SAL, MIN, MAX, AVG, MMA, DIST, HIST, AS) or LEN, AREA, FIT, ANCE, MOV;
        selfsim rings --list prints the catalogue. Output (the input's arrays passed through):
        one point array per descriptor, named Metric_Sampling (e.g. ND_HIST) or LEN, AREA,
        FIT, ANCE, MOV (double, R x S components named R1_P0 ... R5_P100, R2_Min, R3_StdDev,
        ND1_R1_P10, R1_Mean, R1_Saliency, ...; VERT one component Value). Units: DP mesh
        length, ND radians, Mean 1/length, Gauss 1/length^2, SI and CI dimensionless, SDF as its
        array, FIT and ANCE 1/length and 1/length^2, SAL as its field, LEN, AREA and MOV
        dimensionless. Field arrays RingSpacing (double, 1 value: the r used), PartialRings and
        EmptyRings (vtkIdType, 1 value each: (vertex, ring) pairs cut by a boundary, or holding
        the whole component).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="shape_diameter" attribute_type="point" number_of_components="1"
          optional="1"/>
      </InputProperty>
      <StringVectorProperty name="Descriptors" command="SetDescriptors" number_of_elements="1"
        default_values="ND-HIST">
        <Documentation>
          Comma-separated descriptor names from the catalogue, e.g. ND-HIST,Mean-DIST,LEN.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfRings" command="SetNumberOfRings" number_of_elements="1"
        default_values="5">
        <IntRangeDomain name="range" min="1" max="50"/>
        <Documentation>R, the number of rings.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RingSpacing" command="SetRingSpacing" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e300"/>
        <Documentation>
          r, the ring spacing in mesh units; 0 uses the survey's 0.0375 B/R (B the bounding-box
          diagonal in the principal axes). Set it for shapes without preferred axes (a cube).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SamplesPerRing" command="SetSamplesPerRing" number_of_elements="1"
        default_values="20">
        <IntRangeDomain name="range" min="3" max="1000"/>
        <Documentation>
          Samples per ring length 2 pi r (ring k gets about k times this many; the survey: 20).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RingSampler" command="SetRingSampler" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Spheres"/>
          <Entry value="1" text="Geodesic disks"/>
          <Entry value="2" text="Exponential maps"/>
        </EnumerationDomain>
        <Documentation>
          How rings are found: spheres around the vertex (Euclidean), isolines of the geodesic
          distance, or isolines of the discrete exponential map's radius.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CurvatureRings" command="SetCurvatureRings" number_of_elements="1"
        default_values="2">
        <IntRangeDomain name="range" min="1" max="5"/>
        <Documentation>Edge rings of neighbours in each vertex's curvature fit.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ShapeDiameterArrayName" command="SetShapeDiameterArrayName"
        number_of_elements="1" default_values="ShapeDiameter">
        <ArrayListDomain name="array_list" input_domain_name="shape_diameter">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point array used as the SDF metric (e.g. from SelfSim Shape Diameter Function);
          only SDF descriptors read it.
        </Documentation>
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
