<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimFreeSurferMorphometry" class="vtkFreeSurferMorphometryReader" label="SelfSim FreeSurfer Morphometry">
      <Documentation short_help="Attaches a FreeSurfer morphometry file (lh.curv, lh.sulc, lh.thickness) to its surface.">
        Output: the input with the point array named after the file extension (Sulc, Thickness) or ArrayName.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" default_values="">
        <Documentation>The morphometry file.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1" default_values="">
        <Documentation>The point array name (empty: from the extension).</Documentation>
      </StringVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
