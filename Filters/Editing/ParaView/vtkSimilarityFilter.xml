<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimSimilarityFilter" class="vtkSimilarityFilter"
      label="SelfSim Similarity Filter">
      <Documentation short_help="Smooths (or sharpens) every similar place at once.">
        Each vertex moves towards (negative Strength: away from) the mean of its geodesic fan's
        samples, weighted by a Gaussian of their arc length, by Strength times its similarity.
        The fan follows the input's Geodesic Fans field data when present, else the fan
        properties below. Output: the input with the filtered points and point array
        SimilarityDisplacement (3, the points' displacement, mesh units).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="similarity" attribute_type="point" number_of_components="1"/>
        <Documentation>A triangle mesh with a similarity point array.</Documentation>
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
      <DoubleVectorProperty name="Strength" command="SetStrength" number_of_elements="1"
        default_values="0.5">
        <DoubleRangeDomain name="range" min="-1" max="1"/>
        <Documentation>
          How far towards the fan's weighted mean (negative: away from it, sharpening).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="KernelWidth" command="SetKernelWidth" number_of_elements="1"
        default_values="0.5">
        <DoubleRangeDomain name="range" min="0.05" max="10"/>
        <Documentation>Sigma of the Gaussian as a fraction of the fan extent.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSpokes" command="SetNumberOfSpokes" number_of_elements="1"
        default_values="12">
        <IntRangeDomain name="range" min="3" max="64"/>
        <Documentation>
          Spokes per fan, when the input has no Geodesic Fans field data.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SamplesPerSpoke" command="SetSamplesPerSpoke"
        number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>
          Samples per spoke, when the input has no Geodesic Fans field data.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Extent" command="SetExtent" number_of_elements="1"
        default_values="0.02">
        <DoubleRangeDomain name="range" min="1e-4" max="0.5"/>
        <Documentation>
          The fan's extent as a fraction of the principal-box diagonal, when the input has no
          Geodesic Fans field data.
        </Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
