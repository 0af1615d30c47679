<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimHeatKernelSignature" class="vtkHeatKernelSignature"
      label="SelfSim HKS">
      <Documentation
        short_help="Heat kernel signature HKS(x, t) = sum exp(-lambda t) phi(x)^2 at many times.">
        Sun, Ovsjanikov and Guibas 2009. The Laplace-Beltrami eigenpairs are read from the input
        (the output of SelfSim Laplace-Beltrami Eigenpairs, which also offers the solver's
        settings) or computed here with NumberOfEigenpairs. Default times: NumberOfScales
        log-spaced in [4 ln 10/lambda_max, 4 ln 10/lambda_2]. Output: point array HKS (float,
        or double with OutputPrecision Double; one component per time, mesh units^-2, or
        dimensionless with HeatTraceScaling); field arrays HKSScales (double, the times, mesh
        units^2) and HKSScaleKind (string, 1 value: log); field array Eigenvalues (double) and,
        when computed here, point array Eigenvectors (double, one component per eigenpair).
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
        <Documentation>Number of times of the default grid.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfEigenpairs" command="SetNumberOfEigenpairs"
        number_of_elements="1" default_values="200">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>
          Eigenpairs of the Laplace-Beltrami operator computed here when the input carries none.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HeatTraceScaling" command="SetHeatTraceScaling"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Divide every column by the heat trace and multiply by the mesh area (scale-invariant,
          area-weighted mean 1).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputPrecision" command="SetOutputPrecision"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single"/>
          <Entry value="1" text="Double"/>
        </EnumerationDomain>
        <Documentation>Storage of the HKS array: float (Single) or double.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
