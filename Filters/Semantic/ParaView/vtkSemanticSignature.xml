<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimSemanticSignature" class="vtkSemanticSignature"
      label="SelfSim Semantic Signature">
      <Documentation
        short_help="Semantic descriptor: every point's geodesic distance to each labeled region.">
        Input: a triangle mesh with a one-component cell array of labels (indices into the field
        string array SemanticLabelNames, -1 unlabeled), as SelfSim Semantic Label Reader makes it.
        Per label, a few seeded samples are drawn on its faces and every point gets its geodesic
        distance to the nearest one (heat method or exact). Output: the input with point array
        SemanticDistance (double, one component per label of the set, named after it; divided by
        sqrt(area) when NormalizeBySize is on, unitless, else mesh units; +inf on a connected
        component without a sample of the label; NaN for a label of the set the mesh lacks), field
        arrays SemanticLabelSet (strings: the components' labels in order), SemanticSampleCount
        (int per label of the set) and SemanticNormalization (double: the length the distances
        were divided by, 1 without normalisation).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="labels" attribute_type="cell" number_of_components="1"/>
      </InputProperty>
      <StringVectorProperty name="LabelArrayName" command="SetLabelArrayName"
        number_of_elements="1" default_values="SemanticLabel">
        <ArrayListDomain name="array_list" input_domain_name="labels" attribute_type="cell">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The cell array of labels (indices into SemanticLabelNames).</Documentation>
        <!-- keep the filter's default, not ParaView's first array -->
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <StringVectorProperty name="LabelSet" command="SetLabelSet" number_of_elements="1"
        default_values="">
        <Documentation>
          The descriptor's labels in order, comma-separated (e.g. head,torso,arm,leg), so that
          meshes compare component by component (empty: the input's own SemanticLabelNames).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NormalizeBySize" command="SetNormalizeBySize"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Divide the distances by sqrt(area(mesh)), so that meshes of any size compare.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Heat"/>
          <Entry value="1" text="Exact"/>
        </EnumerationDomain>
        <Documentation>
          How distances are computed: the heat method (fast, one factorisation per mesh) or
          exactly on the polyhedron (much slower, for reference and small manifold meshes).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="IntrinsicDelaunay" command="SetIntrinsicDelaunay"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Run the heat method on the mesh's intrinsic Delaunay triangulation (closer to the
          exact distances on meshes with slivers).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method"
            value="0"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="HeatTimeFactor" command="SetHeatTimeFactor"
        number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>
          The heat method's time as a multiple of the squared mean edge length (0.25 with the
          intrinsic Delaunay triangulation; keep 1 without it).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method"
            value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>The seed of the samples (the same seed, the same samples).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
