<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimSemanticCorrespondence" class="vtkSemanticCorrespondence"
      label="SelfSim Semantic Correspondence">
      <Documentation
        short_help="For every point of a mesh, the point of another with the nearest descriptor.">
        Meshes described with one label set share a descriptor space, so the nearest descriptor
        (L2 over the labels both have, exact by a kd-tree) is a correspondence that follows the
        parts whatever the pose or tessellation. Both inputs need point array SemanticDistance and
        the same field array SemanticLabelSet (describe both with the same LabelSet, and alike
        otherwise). Output: the Input with point arrays SemanticMatch (vtkIdType, 1 component: the
        Target's point nearest in descriptor space, -1 for a point with an infinite component) and
        SemanticMatchDistance (double, 1 component, descriptor units: the distance to it, +inf
        then).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The mesh to match from.</Documentation>
      </InputProperty>
      <InputProperty name="Target" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The mesh to match to.</Documentation>
      </InputProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
