<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimSimilarityMap" class="vtkSimilarityMap" label="SelfSim Similarity Map">
      <Documentation short_help="Classifies every vertex as similar or not to a few labeled regions.">
        Input: a triangle mesh with a multi-scale signature (SSDS, HKS, WKS) and a cell array of
        labels (0 none, 1 similar, 2 dissimilar). Output: point arrays Similar and
        SimilarityScore, the signature at the chosen scale, cell arrays Similar and
        SimilarityLabel, field arrays SimilarityScale, SimilarityInterval and ScaleObjective.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="signature" attribute_type="point"/>
        <InputArrayDomain name="labels" attribute_type="cell" number_of_components="1"/>
      </InputProperty>
      <StringVectorProperty name="SignatureArrayName" command="SetSignatureArrayName"
        number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" input_domain_name="signature" attribute_type="point">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The multi-scale signature point array (empty: the first one found).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LabelArrayName" command="SetLabelArrayName"
        number_of_elements="1" default_values="Label">
        <ArrayListDomain name="array_list" input_domain_name="labels" attribute_type="cell">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The cell array of labels: 0 none, 1 similar, 2 dissimilar.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper (one scale)"/>
          <Entry value="1" text="Multi-scale"/>
        </EnumerationDomain>
        <Documentation>Classify at the chosen scale (the paper) or over the whole signature.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
