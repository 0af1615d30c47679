<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimLaplaceBeltramiEigenpairs" class="vtkLaplaceBeltramiEigenpairs"
      label="SelfSim Laplace-Beltrami Eigenpairs">
      <Documentation
        short_help="The smallest eigenpairs of the Laplace-Beltrami operator, stored for reuse.">
        Solves -L phi = lambda M phi (cotangent Laplacian, Voronoi or barycentric mass) for the k
        smallest eigenvalues by shift-invert Lanczos with spectrum slicing; results do not
        depend on the thread count. SelfSim HKS and WKS read the output instead of recomputing
        it. Output: field array Eigenvalues (double, k values, ascending, mesh units^-2) and
        point array Eigenvectors (double, k components, M-orthonormal, each signed so that its
        largest-magnitude entry is positive; 0 on points used by no face). A mesh with c
        connected components has c eigenvalues near 0.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="NumberOfEigenpairs" command="SetNumberOfEigenpairs"
        number_of_elements="1" default_values="200">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>
          Number of eigenpairs k (clamped, with a warning, below the number of points with area).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EigenpairFraction" command="SetEigenpairFraction"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          When positive, k is this fraction of the number of points instead of
          NumberOfEigenpairs.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MassMatrix" command="SetMassMatrix" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Voronoi"/>
          <Entry value="1" text="Barycentric"/>
        </EnumerationDomain>
        <Documentation>The mass matrix: mixed Voronoi areas or barycentric.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Shift" command="SetShift" number_of_elements="1"
        default_values="-0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="-10" max="-1e-12"/>
        <Documentation>
          Shift of the shift-invert transform of the first slice, in unit-area units (pyFM's).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1"
        default_values="1e-10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-14" max="0.01"/>
        <Documentation>Relative tolerance of the Ritz values.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations"
        number_of_elements="1" default_values="1000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000000"/>
        <Documentation>Restart limit of the eigensolver.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSlices" command="SetNumberOfSlices"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="64"/>
        <Documentation>
          Spectrum slices solved independently; 0 picks about one per 50 eigenpairs (never from
          the thread count, so results do not depend on it).
        </Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
