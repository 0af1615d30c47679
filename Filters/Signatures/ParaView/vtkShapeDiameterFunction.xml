<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimShapeDiameterFunction" class="vtkShapeDiameterFunction"
      label="SelfSim Shape Diameter Function">
      <Documentation
        short_help="Shape diameter function: the mean length of rays cast into the mesh.">
        Casts a cone of rays inward from every point (or cell) and averages the distances to the
        opposite side; results do not depend on the thread count, open meshes work. Output
        (point data, cell data with SampleLocation Cells): ShapeDiameter (double, 1 component,
        mesh units) and ShapeDiameterValid (unsigned char, 1 component: 1 where a ray was
        accepted, 0 where the value was filled in from the neighbours); with
        ComputeNormalizedValues also ShapeDiameterNormalized (double, 1 component, the range
        mapped onto [0, 1]) and ShapeDiameterLog (double, 1 component, CGAL's log(5x + 1)/log 6
        of the normalised value), both dimensionless. The published code's choices (Graus et
        al. 2021) are given in each property's documentation.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="SampleLocation" command="SetSampleLocation"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Points"/>
          <Entry value="1" text="Cells"/>
        </EnumerationDomain>
        <Documentation>Sample at points (default, as the paper) or at cells.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfRays" command="SetNumberOfRays" number_of_elements="1"
        default_values="64">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>Rays per sample (the paper: 1000).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConeAngle" command="SetConeAngle" number_of_elements="1"
        default_values="120">
        <DoubleRangeDomain name="range" min="1" max="180"/>
        <Documentation>
          Full opening angle of the ray cone in degrees; the disk samplers stop at 179 (the
          paper: 180).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Sampler" command="SetSampler" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Biased"/>
          <Entry value="1" text="Uniform"/>
          <Entry value="2" text="Solid angle"/>
        </EnumerationDomain>
        <Documentation>
          Ray directions: Biased (CGAL's default disk), Uniform (CGAL's uniform variant, with
          Gaussian weights) or Solid angle (uniform in solid angle, reaches the full
          hemisphere; the paper).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RejectOutliers" command="SetRejectOutliers" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Average only the rays within 1.5 MAD of the median, CGAL's rule (the paper: off).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseWeights" command="SetUseWeights" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Use the sampler's weights in the mean; only Uniform has non-unit ones (the paper: off).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NormalWeighting" command="SetNormalWeighting"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Angle weighted"/>
          <Entry value="1" text="Area weighted"/>
          <Entry value="2" text="Unweighted"/>
        </EnumerationDomain>
        <Documentation>
          How face normals are averaged into vertex normals (the paper: Area weighted).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RelativeRayOffset" command="SetRelativeRayOffset"
        number_of_elements="1" default_values="1e-6" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.01"/>
        <Documentation>Ray start offset relative to the bounding-box diagonal.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ComputeNormalizedValues" command="SetComputeNormalizedValues"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Also output ShapeDiameterNormalized and ShapeDiameterLog.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
