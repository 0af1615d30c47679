<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimDescriptorReduction" class="vtkDescriptorReduction"
      label="SelfSim Descriptor Reduction">
      <Documentation
        short_help="PCA reduction and percentile normalisation of a descriptor, fitted or applied.">
        The survey's steps 2-3 (Heider et al. 2011): PCA over all vertices of a descriptor point
        array (e.g. ND_HIST from SelfSim Ring Descriptors), the first component signed to
        correlate with the mean curvature, then each coordinate mapped onto [0, 1] by percentile
        bins. AS descriptors (*_AS) are embedded by Kullback-Leibler divergences and landmark
        MDS instead. In Fit mode the transform is computed from this mesh and, when
        TransformFileName is set, written there (JSON); in Apply mode it is read from there, so
        that a cohort shares one reduction (values beyond the fitted range clamped to [0, 1]).
        Output (the input's arrays passed through): point array Descriptor_Reduced (double, k
        components C1 ... Ck, dimensionless in [0, 1]) and field array Descriptor_Eigenvalues
        (double, largest first: PCA's d eigenvalues, or for AS the 5R landmark eigenvalues).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="descriptor" attribute_type="point"/>
      </InputProperty>
      <StringVectorProperty name="DescriptorArrayName" command="SetDescriptorArrayName"
        number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" input_domain_name="descriptor">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The descriptor point array (e.g. ND_HIST; required; an AS array needs an even number
          of components).
        </Documentation>
        <!-- keep the filter's default, not ParaView's first array -->
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Fit"/>
          <Entry value="1" text="Apply"/>
        </EnumerationDomain>
        <Documentation>
          Fit a transform to this mesh, or apply the one in TransformFileName.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TransformFileName" command="SetTransformFileName"
        number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>
          The transform file (JSON): written in Fit mode when set, read in Apply mode.
        </Documentation>
        <Hints>
          <FileChooser extensions="json" file_description="SelfSim descriptor transforms"/>
          <AcceptAnyFile/>
        </Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="KeepFraction" command="SetKeepFraction" number_of_elements="1"
        default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Keep the components whose eigenvalue is at least this fraction of the first (the
          survey: 0.1).
        </Documentation>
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
