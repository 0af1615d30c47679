<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="SelfSimSurfaceCurveWriter" class="vtkSurfaceCurveWriter"
      label="SelfSim Surface Curve Writer">
      <Documentation short_help="Writes surface curves as JSON or OBJ polylines.">
        The format follows the file name's extension. JSON keeps every curve's closedness,
        Energy and Rank and every point's position, FaceId, Barycentric, Tangent and Normal
        (17 significant digits, so a read-back is exact); OBJ keeps only the points and one
        line per curve. The file is written atomically.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The curves: polylines, e.g. Curve Propagation's suggestions.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        default_values="">
        <Documentation>The file to write, ending in .json or .obj.</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="json" file_description="Surface curves (SelfSim)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
