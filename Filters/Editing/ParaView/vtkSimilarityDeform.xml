<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimSimilarityDeform" class="vtkSimilarityDeform"
      label="SelfSim Similarity Deform">
      <Documentation short_help="Moves every similar place as one vertex is moved.">
        The Displacement of the source vertex, written in its fan frame, is carried to every
        vertex in its matched frame (Fan Similarity Map's FanPolarBase, FanNormal and
        FanRotation) and scaled by its similarity; with NormalOnly (the paper's choice) only
        the normal part moves, along each vertex's FanNormal (else the area-weighted normal).
        Output: the input with the moved points and point array SimilarityDisplacement (3,
        the points' displacement, mesh units).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="similarity" attribute_type="point" number_of_components="1"/>
        <Documentation>A mesh with a similarity point array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SimilarityArrayName" command="SetSimilarityArrayName"
        number_of_elements="1" default_values="FanSimilarity">
        <ArrayListDomain name="array_list" input_domain_name="similarity">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array holding the similarity in [0, 1].</Documentation>
        <!-- keep the filter's default, not ParaView's first array -->
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <IntVectorProperty name="SourceVertex" command="SetSourceVertex" number_of_elements="1"
        default_values="-1">
        <IntRangeDomain name="range" min="-1" max="2147483647"/>
        <Documentation>
          The source vertex (a point id); -1 reads the input's field FanSourceVertex.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Displacement" command="SetDisplacement" number_of_elements="3"
        default_values="0 0 0">
        <Documentation>The displacement of the source vertex (mesh units).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NormalOnly" command="SetNormalOnly" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Move along the normals only (the paper's choice).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
