<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimMeshValidator" class="vtkMeshValidator" label="SelfSim Mesh Validator">
      <Documentation short_help="Checks a triangle mesh and repairs what can be repaired without guessing.">
        Output: the mesh (repaired when a repair is on) with the validation report in field data (NumberOfComponents, NumberOfBoundaryEdges, NumberOfNonManifoldEdges, Genus, ValidationReport, ...).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="MergeDuplicatePoints" command="SetMergeDuplicatePoints" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Merge points within DuplicateTolerance.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemoveUnreferencedPoints" command="SetRemoveUnreferencedPoints" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Remove points used by no face.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemoveDegenerateFaces" command="SetRemoveDegenerateFaces" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Remove degenerate faces.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MakeOrientationConsistent" command="SetMakeOrientationConsistent" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Orient consistently, outward on closed patches.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="KeepLargestComponent" command="SetKeepLargestComponent" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Keep only the connected component with the most faces.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DuplicateTolerance" command="SetDuplicateTolerance" number_of_elements="1" default_values="1e-6">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Merge distance relative to the bounding-box diagonal.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
