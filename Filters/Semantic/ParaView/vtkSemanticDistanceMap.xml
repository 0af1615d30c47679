<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimSemanticDistanceMap" class="vtkSemanticDistanceMap"
      label="SelfSim Semantic Distance Map">
      <Documentation
        short_help="The semantic metric: every point's descriptor-space distance to a picked one.">
        The L2 distance between semantic descriptors from the picked point (SourceVertex) to every
        point, over the labels the mesh has; its isolines (Contour on SemanticMetric) run through
        the places as far from every labeled part as the picked point. Input: a mesh with point
        array SemanticDistance (SelfSim Semantic Signature). Output: the input with point array
        SemanticMetric (double, 1 component, in the descriptor's units: unitless when it was
        normalised by size; 0 at the source, +inf where either point has an infinite component)
        and field array SemanticSourceVertex (vtkIdType, 1 component).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="SourceVertex" command="SetSourceVertex" number_of_elements="1"
        default_values="0">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>The picked point (a point id of the input).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
