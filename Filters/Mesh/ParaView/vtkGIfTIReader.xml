<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SelfSimGIfTIReader" class="vtkGIfTIReader" label="SelfSim GIfTI Reader">
      <Documentation short_help="Reads a GIfTI surface with its per-vertex data arrays.">
        Every encoding (ASCII, Base64Binary, GZipBase64Binary, ExternalFileBinary) and byte order,
        and gzip-wrapped .gii.gz. Output: the point set (float32 as stored, usually mm) and the
        triangles; one point array per other data array, of the stored type with one component
        per column, named after its metadata Name (lh.sulc gives Sulc), else Shape, Label or
        Data; field arrays GIfTIDataSpace and GIfTITransformedSpace (string) and GIfTITransform
        (double, 16 components, row-major 4 x 4, data to transformed space; points are not
        transformed) when the point set has a coordinate system; field arrays GIfTILabelKeys
        (int), GIfTILabelNames (string) and GIfTILabelColours (float, 4 components RGBA in
        [0, 1]) when the file has a label table. A file of data arrays only (.func.gii,
        .shape.gii) goes onto its surface with SelfSim GIfTI Data.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" default_values="" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The GIfTI file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="gii gii.gz surf.gii"
          file_description="GIfTI surfaces (SelfSim)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
