<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="SelfSimFreeSurferSurfaceWriter" class="vtkFreeSurferSurfaceWriter"
      label="SelfSim FreeSurfer Surface Writer">
      <Documentation
        short_help="Writes a triangle mesh as a FreeSurfer surface (and a morphometry file).">
        Big-endian float32 vertices and int32 triangles. The field arrays SelfSim FreeSurfer
        Surface Reader attaches are written back: FreeSurferCreatedBy (else "created by
        SelfSim") and the volume-geometry footer FreeSurferVolumeInfo; points read with
        ApplyCenterRAS (FreeSurferCenterRASApplied 1) are moved back, so the file stays in
        tkregister coordinates. A surface read and written unchanged is the same bytes. With
        MorphometryArrayName and MorphometryFileName, that one-component point array is also
        written as a morphometry file (float32 per vertex, the format of lh.curv). Only
        triangles (run Triangulate first); coordinates are stored as float32.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="morphometry" attribute_type="point" number_of_components="1"
          optional="1"/>
        <Documentation>The triangle mesh to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        default_values="" panel_visibility="never">
        <Documentation>The surface file to write (lh.white, rh.pial, ...).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MorphometryArrayName" command="SetMorphometryArrayName"
        number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" input_domain_name="morphometry"
          attribute_type="point">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          A one-component point array to write as a morphometry file too (empty: none; set
          MorphometryFileName with it).
        </Documentation>
        <!-- Keep the default empty: the domain would otherwise pick the first array, and the
             writer refuses an array name without a morphometry file name. -->
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <StringVectorProperty name="MorphometryFileName" command="SetMorphometryFileName"
        number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>The morphometry file to write (e.g. lh.thickness).</Documentation>
        <Hints><AcceptAnyFile/></Hints>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="white pial inflated sphere orig smoothwm"
          file_description="FreeSurfer surfaces (SelfSim)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
