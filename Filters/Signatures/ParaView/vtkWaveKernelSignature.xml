<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimWaveKernelSignature" class="vtkWaveKernelSignature"
      label="SelfSim WKS">
      <Documentation short_help="Wave kernel signature at many energies.">
        Aubry, Schlickewei and Cremers 2011: at every energy e, a weighted mean of phi(x)^2 with
        Gaussian weights of (e - log lambda) over the non-zero eigenvalues. The Laplace-Beltrami
        eigenpairs are read from the input (the output of SelfSim Laplace-Beltrami Eigenpairs,
        which also offers the solver's settings) or computed here with NumberOfEigenpairs.
        Output: point array WKS (float, or double with OutputPrecision Double; one component per
        energy, mesh units^-2); field arrays WKSScales (double, the energies, log-eigenvalue
        units), WKSScaleKind (string, 1 value: linear) and WKSSigma (double, 1 value); field
        array Eigenvalues (double) and, when computed here, point array Eigenvectors (double,
        one component per eigenpair).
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
        <Documentation>Number of energies of the default grid.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfEigenpairs" command="SetNumberOfEigenpairs"
        number_of_elements="1" default_values="200">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>
          Eigenpairs of the Laplace-Beltrami operator computed here when the input carries none.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Variant" command="SetVariant" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Aubry"/>
          <Entry value="1" text="PyFM"/>
        </EnumerationDomain>
        <Documentation>
          The energy grid and sigma: Aubry's (linear in [log lambda_2, log lambda_max/1.02],
          sigma 6 steps) or pyFM's (sigma 7/N of the log range, 2 sigma from its ends).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputPrecision" command="SetOutputPrecision"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single"/>
          <Entry value="1" text="Double"/>
        </EnumerationDomain>
        <Documentation>Storage of the WKS array: float (Single) or double.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
