<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimGIfTIDataReader" class="vtkGIfTIDataReader" label="SelfSim GIfTI Data">
      <Documentation short_help="Attaches the per-vertex data arrays of a GIfTI file to the surface they were made for.">
        Output: the input with one point array per data array (e.g. Sulc, Thickness) and the label table.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" default_values="">
        <Documentation>The GIfTI data file (.func.gii, .shape.gii, .label.gii).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1" default_values="">
        <Documentation>The array name for a file of one data array (empty: from the file).</Documentation>
      </StringVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
