<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SelfSimGIfTIReader" class="vtkGIfTIReader" label="SelfSim GIfTI Reader">
      <Documentation short_help="Reads a GIfTI surface with its per-vertex data arrays.">
        Every encoding, gzip-wrapped .gii.gz; the label table and coordinate system in field data.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" default_values="" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The GIfTI file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="gii gii.gz surf.gii" file_description="GIfTI surfaces (SelfSim)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
