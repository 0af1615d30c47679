<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SelfSimSurfaceCurveReader" class="vtkSurfaceCurveReader"
      label="SelfSim Surface Curve Reader">
      <Documentation short_help="Reads surface curves written by the SelfSim surface curve writer.">
        Reads .json curve files (and .obj polylines, by file name): one polyline per curve, a
        closed curve repeating its first point id. JSON files give the point arrays FaceId (1),
        Barycentric, Tangent and Normal (3 each) when every point has them, and the cell arrays
        Energy and Rank (1 each) when every curve has them; OBJ files give points and lines
        only. A bad file leaves the output empty, with a message naming the problem.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        default_values="" animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The curve file (.json or .obj).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="json" file_description="Surface curves (SelfSim)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
