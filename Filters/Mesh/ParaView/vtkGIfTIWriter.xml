<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="SelfSimGIfTIWriter" class="vtkGIfTIWriter" label="SelfSim GIfTI Writer">
      <Documentation
        short_help="Writes a triangle mesh and its point arrays, or the arrays alone, as GIfTI.">
        Little-endian, every array in one Encoding, written atomically. The points as
        NIFTI_INTENT_POINTSET (float32) with the coordinate system of the field arrays
        GIfTIDataSpace, GIfTITransformedSpace and GIfTITransform (else unknown and the
        identity), and the triangles as NIFTI_INTENT_TRIANGLE (int32), unless WriteSurface is
        off; with WritePointData every numeric point array under its name: integer and unsigned
        char arrays as labels (the table from GIfTILabelKeys, GIfTILabelNames and
        GIfTILabelColours, else one label per value), floating-point arrays as float32 (SHAPE
        with one component, NONE with more). Only triangles; double arrays are stored as
        float32. A file read by SelfSim GIfTI Reader and written back holds the same values.
        A .gii.gz name cannot be chosen here (ParaView matches only the last extension); the
        default encoding compresses the data already.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The triangle mesh to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        default_values="" panel_visibility="never">
        <Documentation>The file to write (.gii, .surf.gii, .func.gii, .shape.gii).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Encoding" command="SetEncoding" number_of_elements="1"
        default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="1" text="ASCII"/>
          <Entry value="2" text="Base64 Binary"/>
          <Entry value="3" text="GZip Base64 Binary"/>
          <Entry value="4" text="External File Binary"/>
        </EnumerationDomain>
        <Documentation>
          The encoding of every data array (External File Binary puts the raw data in
          FILE.data beside the file).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WriteSurface" command="SetWriteSurface" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Write the point set and the triangles (off: the point arrays only, e.g. a .shape.gii).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WritePointData" command="SetWritePointData"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Write the point arrays.</Documentation>
      </IntVectorProperty>
      <Hints>
        <WriterFactory extensions="gii" file_description="GIfTI files (SelfSim)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
