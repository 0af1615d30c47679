<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimHeatKernelSignature" class="vtkHeatKernelSignature" label="SelfSim HKS">
      <Documentation short_help="Heat kernel signature at many times.">
        Output: point array HKS (one component per time), field arrays HKSScales and HKSScaleKind; the eigenpairs are computed first unless the input carries them.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="NumberOfScales" command="SetNumberOfScales" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>Number of times.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfEigenpairs" command="SetNumberOfEigenpairs" number_of_elements="1" default_values="200">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Eigenpairs of the Laplace-Beltrami operator.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HeatTraceScaling" command="SetHeatTraceScaling" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Divide by the heat trace (times the area).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
