<ServerManagerConfiguration>
  <!-- In File > Save Data this proxy owns .off (see vtkMeshWriter.xml: one owner per
       extension). -->
  <ProxyGroup name="writers">
    <WriterProxy name="SelfSimOFFWriter" class="vtkOFFWriter" label="SelfSim OFF Writer">
      <Documentation
        short_help="Writes the polygons and triangle strips of a mesh as ASCII OFF.">
        Points with 17 significant digits (an exact round trip of doubles); strips are written
        as triangles; vertices and lines are skipped; no arrays are written.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The mesh to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        default_values="" panel_visibility="never">
        <Documentation>The .off file to write.</Documentation>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="off" file_description="OFF meshes (SelfSim)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
