<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimFreeSurferMorphometry" class="vtkFreeSurferMorphometryReader"
      label="SelfSim FreeSurfer Morphometry">
      <Documentation
        short_help="Attaches a FreeSurfer morphometry file (lh.sulc, ...) to its surface.">
        Output: the input with the point array ArrayName (float, 1 component, the file's units:
        mm for thickness and sulcal depth, 1/mm for curvature), by default named after the
        file's extension with a capital (lh.sulc gives Sulc, lh.thickness Thickness; Morphometry
        without an extension). The file must have one value per input point.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" default_values="">
        <FileListDomain name="files"/>
        <Documentation>The morphometry file.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1"
        default_values="">
        <Documentation>The point array's name (empty: from the file's extension).</Documentation>
      </StringVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
