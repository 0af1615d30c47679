<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimWaveKernelSignature" class="vtkWaveKernelSignature" label="SelfSim WKS">
      <Documentation short_help="Wave kernel signature at many energies.">
        Output: point array WKS (one component per energy), field arrays WKSScales and WKSScaleKind.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="NumberOfScales" command="SetNumberOfScales" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>Number of energies.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfEigenpairs" command="SetNumberOfEigenpairs" number_of_elements="1" default_values="200">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Eigenpairs of the Laplace-Beltrami operator.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
