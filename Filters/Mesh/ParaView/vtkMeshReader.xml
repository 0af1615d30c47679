<ServerManagerConfiguration>
  <!-- SelfSim's mesh reader as a ParaView reader (Apps/paraview; vtkMeshReader.h). -->
  <ProxyGroup name="sources">
    <SourceProxy name="SelfSimMeshReader" class="vtkMeshReader" label="SelfSim Mesh Reader">
      <Documentation short_help="Reads a surface mesh from any format SelfSim supports.">
        Reads .vtp .vtk .ply .obj (Wavefront or MNI) .stl .off .gii .gii.gz and FreeSurfer
        surfaces (by content), chosen by the file extension.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The mesh file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off gii gii.gz" file_description="SelfSim meshes (OFF, GIfTI)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
