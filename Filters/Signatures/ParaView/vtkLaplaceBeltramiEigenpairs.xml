<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimLaplaceBeltramiEigenpairs" class="vtkLaplaceBeltramiEigenpairs" label="SelfSim Laplace-Beltrami Eigenpairs">
      <Documentation short_help="The smallest eigenpairs of the Laplace-Beltrami operator, stored for reuse.">
        Output: point array Eigenvectors (k components) and field array Eigenvalues (ascending).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="NumberOfEigenpairs" command="SetNumberOfEigenpairs" number_of_elements="1" default_values="200">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Number of eigenpairs k.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1" default_values="1e-10">
        <DoubleRangeDomain name="range" min="1e-14" max="0.01"/>
        <Documentation>Relative tolerance of the Ritz values.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
