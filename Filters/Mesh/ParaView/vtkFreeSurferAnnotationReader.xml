<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimFreeSurferAnnotation" class="vtkFreeSurferAnnotationReader"
      label="SelfSim FreeSurfer Annotation">
      <Documentation short_help="Attaches a FreeSurfer annotation (lh.aparc.annot) to its surface.">
        Output: the input with point array ArrayName (int, the table row, -1 none) and field arrays
        &lt;ArrayName&gt;Names and &lt;ArrayName&gt;Colours.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        default_values="">
        <FileListDomain name="files"/>
        <Documentation>The annotation file.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1"
        default_values="Annotation">
        <Documentation>The point array's name (and the prefix of the table's field arrays).</Documentation>
      </StringVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
