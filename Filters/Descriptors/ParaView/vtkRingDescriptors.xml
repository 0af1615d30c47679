<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimRingDescriptors" class="vtkRingDescriptors" label="SelfSim Ring Descriptors">
      <Documentation short_help="The survey ring-based and expanding local shape descriptors.">
        Output: one point array per descriptor, e.g. ND_HIST.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="Descriptors" command="SetDescriptors" number_of_elements="1" default_values="ND-HIST">
        <Documentation>Comma-separated descriptors (selfsim rings --list).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfRings" command="SetNumberOfRings" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="1" max="50"/>
        <Documentation>R, the number of rings.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SamplesPerRing" command="SetSamplesPerRing" number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="3" max="1000"/>
        <Documentation>Samples per ring.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RingSampler" command="SetRingSampler" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="Spheres"/><Entry value="1" text="Geodesic disks"/><Entry value="2" text="Exponential maps"/></EnumerationDomain>
        <Documentation>How rings are sampled.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
