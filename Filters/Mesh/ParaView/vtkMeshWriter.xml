<ServerManagerConfiguration>
  <!-- File > Save Data picks the writer from the file's last extension alone: the first proxy in
       name order whose WriterFactory lists it (vtkSMWriterFactory; the chosen file-type filter is
       not used). So each extension has one owner here, and SelfSimMeshWriter lists none: vtp vtk
       ply obj stl are written by ParaView's own writers; off belongs to SelfSimOFFWriter, gii to
       SelfSimGIfTIWriter (all encodings, surface or data only) and the FreeSurfer names to
       SelfSimFreeSurferSurfaceWriter (with the morphometry file), which write what vtkMeshWriter
       would for those names. This proxy is for scripts (the format by the file name). -->
  <ProxyGroup name="writers">
    <WriterProxy name="SelfSimMeshWriter" class="vtkMeshWriter" label="SelfSim Mesh Writer">
      <Documentation short_help="Writes a surface mesh in the format given by the file extension.">
        Extensions (any case): .vtp (XML, zlib-compressed, all arrays), .vtk (legacy, all
        arrays), .ply, .obj, .stl and .off (geometry; PLY keeps unsigned char point colours of
        the active scalars), .gii and .gii.gz (GIfTI with the point arrays) and FreeSurfer
        surfaces named lh. or rh. followed by white, pial, inflated, sphere, orig or smoothwm.
        .stl and .off keep polygons and strips only; .obj and .ply drop cell data; GIfTI and
        FreeSurfer store triangles only. Every file is written atomically (into a temporary
        file beside it that replaces it when complete). In ParaView's Save Data dialog it
        writes .off; from Python it writes every format.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The mesh to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        default_values="" panel_visibility="never">
        <Documentation>The file to write; its extension chooses the format.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Binary" command="SetBinary" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Binary output for the formats that offer both (.vtp, .vtk, .ply, .stl; GIfTI:
          GZipBase64Binary, else ASCII); no effect on .off and .obj.
        </Documentation>
      </IntVectorProperty>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
