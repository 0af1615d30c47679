<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimFreeSurferAnnotation" class="vtkFreeSurferAnnotationReader"
      label="SelfSim FreeSurfer Annotation">
      <Documentation
        short_help="Attaches a FreeSurfer annotation (lh.aparc.annot, ...) to its surface.">
        Output: the input with point array ArrayName (int, 1 component: the row of the colour
        table, -1 for a vertex in none), field array &lt;ArrayName&gt;Names (strings, one per
        row; empty for a row the table skips) and field array &lt;ArrayName&gt;Colours
        (unsigned char, 4 components RGBA, one tuple per row). The file must have one vertex
        per input point.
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
        <Documentation>The annotation file.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1"
        default_values="Annotation">
        <Documentation>
          The point array's name (and the prefix of the table's field arrays).
        </Documentation>
      </StringVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
