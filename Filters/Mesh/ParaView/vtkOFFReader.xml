<ServerManagerConfiguration>
  <!-- SelfSimOFFReader owns .off in File > Open (SelfSimMeshReader claims nothing): the output is
       the same (vtkMeshReader reads .off with vtkOFFReader), and one owner per extension spares
       the "Open Data With..." question on every .off file. -->
  <ProxyGroup name="sources">
    <SourceProxy name="SelfSimOFFReader" class="vtkOFFReader" label="SelfSim OFF Reader">
      <Documentation short_help="Reads ASCII Object File Format meshes (OFF, COFF, NOFF, CNOFF).">
        Any number of vertices per face; # starts a comment; per-face colours are ignored, and
        binary OFF is not read. Output arrays: point array Colors (unsigned char, 4 components
        RGBA, 0-255; COFF files only, float colours scaled from [0, 1]) and point array Normals
        (double, 3 components; NOFF files only). A malformed file gives an error and an empty
        output.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" default_values="" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The OFF file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="OFF meshes (SelfSim)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
