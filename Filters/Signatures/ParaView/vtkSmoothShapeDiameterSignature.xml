<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimSmoothShapeDiameterSignature" class="vtkSmoothShapeDiameterSignature"
      label="SelfSim SSDS">
      <Documentation
        short_help="Smoothed Shape Diameter Signature: the shape diameter smoothed at many scales.">
        For every scale t the shape diameter is smoothed by the Hessian energy (Graus, Jacobson
        and Gingold 2021, Algorithm 1) on a unit-area copy of the mesh. Output: point array SSDS
        (float, or double with OutputPrecision Double; one component per scale, mesh units);
        when the shape diameter is computed here (ShapeDiameterArrayName empty) also point
        arrays ShapeDiameter (double, 1 component, mesh units) and ShapeDiameterValid (unsigned
        char, 1 component); field arrays SSDSScales (double, one value per scale: the t of
        every column) and SSDSScaleKind (string, 1 value: log-length or linear). The internal
        shape diameter uses the SelfSim Shape Diameter Function defaults; for other settings
        (e.g. the paper's) apply that filter first and name its ShapeDiameter array here.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="NumberOfScales" command="SetNumberOfScales" number_of_elements="1"
        default_values="100">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>Number of scales of the grid (the paper: 100).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScaleGrid" command="SetScaleGrid" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper (t = i/N)"/>
          <Entry value="1" text="Uniform in log smoothing length"/>
        </EnumerationDomain>
        <Documentation>
          How the scales are spaced: the paper's t = i/N, or uniform in the log of the smoothing
          length from the mean edge length to the size of the mesh (no near-duplicate columns).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MassMatrix" command="SetMassMatrix" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Voronoi"/>
          <Entry value="1" text="Barycentric"/>
        </EnumerationDomain>
        <Documentation>
          The mass matrix of the data term: Voronoi or Barycentric (the published code's).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Solver" command="SetSolver" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Direct"/>
          <Entry value="1" text="Anchored"/>
        </EnumerationDomain>
        <Documentation>
          Anchored (fast) or Direct (one factorisation per scale) solution of the systems.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputPrecision" command="SetOutputPrecision"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single"/>
          <Entry value="1" text="Double"/>
        </EnumerationDomain>
        <Documentation>Storage of the SSDS array: float (Single) or double.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ShapeDiameterArrayName" command="SetShapeDiameterArrayName"
        number_of_elements="1" default_values="">
        <Documentation>
          The point array holding the shape diameter (e.g. ShapeDiameter after SelfSim Shape
          Diameter Function); empty computes it here with that filter's defaults.
        </Documentation>
        <!-- ParaView's grey hint text in the empty field: what an empty name means. -->
        <Hints><PlaceholderText>empty: the shape diameter is computed by this filter</PlaceholderText></Hints>
      </StringVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
