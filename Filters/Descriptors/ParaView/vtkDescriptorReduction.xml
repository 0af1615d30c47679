<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimDescriptorReduction" class="vtkDescriptorReduction"
      label="SelfSim Descriptor Reduction">
      <Documentation short_help="PCA reduction and percentile normalisation of a descriptor array, fitted or applied.">
        Output: point array &lt;Descriptor&gt;_Reduced (k components in [0, 1]) and field array
        &lt;Descriptor&gt;_Eigenvalues. In Fit mode the transform is written to TransformFileName
        when set; in Apply mode it is read from there, so that a cohort shares one reduction.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="descriptor" attribute_type="point"/>
      </InputProperty>
      <StringVectorProperty name="DescriptorArrayName" command="SetDescriptorArrayName"
        number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" input_domain_name="descriptor" attribute_type="point">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The descriptor point array (e.g. ND_HIST).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Fit"/>
          <Entry value="1" text="Apply"/>
        </EnumerationDomain>
        <Documentation>Fit a transform to this mesh, or apply the one in TransformFileName.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TransformFileName" command="SetTransformFileName"
        number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>The transform file (JSON).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="KeepFraction" command="SetKeepFraction" number_of_elements="1"
        default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Keep components whose eigenvalue is at least this fraction of the first.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfComponents" command="SetNumberOfComponents"
        number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>A fixed number of components instead (0: by KeepFraction).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
