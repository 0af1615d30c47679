<ServerManagerConfiguration>
  <!-- SelfSim's dispatching mesh reader (vtkMeshReader.h). It has no ReaderFactory hint on
       purpose: every extension it reads is already owned in File > Open by ParaView's own readers
       (vtp vtk ply obj stl) or by a dedicated SelfSim reader (off: SelfSimOFFReader; gii gii.gz:
       SelfSimGIfTIReader; FreeSurfer surfaces: SelfSimFreeSurferSurfaceReader), which produce the
       same output. A second claim would only make ParaView ask "Open Data With..." every time.
       Scripts create it by name: servermanager.sources.SelfSimMeshReader(FileName=...). -->
  <ProxyGroup name="sources">
    <SourceProxy name="SelfSimMeshReader" class="vtkMeshReader" label="SelfSim Mesh Reader">
      <Documentation short_help="Reads a surface mesh from any format SelfSim supports.">
        The format follows the file extension (any case): .vtp, .vtk (polydata), .ply, .obj
        (Wavefront; MNI surfaces need VTK's IOMINC, which ParaView's VTK lacks), .stl (ASCII or
        binary, coincident points merged), .off, .gii and .gii.gz; a file with another extension
        is read when its content is a FreeSurfer triangle surface (tkregister coordinates). The
        output is the format reader's: its point and cell arrays unchanged (e.g. Colors and
        Normals from COFF/NOFF files, the GIfTI data arrays and GIfTI* field arrays, the
        FreeSurfer* field arrays; see the dedicated readers).
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" default_values="" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The mesh file.</Documentation>
      </StringVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
