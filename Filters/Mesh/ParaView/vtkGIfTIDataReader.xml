<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimGIfTIDataReader" class="vtkGIfTIDataReader"
      label="SelfSim GIfTI Data">
      <Documentation
        short_help="Attaches the per-vertex data arrays of a GIfTI file to its surface.">
        Reads .func.gii, .shape.gii, .label.gii (or a surface file's data arrays) as SelfSim GIfTI
        Reader does. Output: the input with one point array per data array that is not a point
        set or triangle array, of the stored type with one component per column, named as the
        GIfTI reader names it (e.g. Sulc), or ArrayName for a file of one data array; with a
        label table, the field arrays GIfTILabelKeys (int), GIfTILabelNames (string) and
        GIfTILabelColours (float, 4 components RGBA in [0, 1]). Arrays of the same name on the
        input are replaced. Every data array must have one row per input point.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" default_values="">
        <FileListDomain name="files"/>
        <Documentation>The GIfTI data file (.func.gii, .shape.gii, .label.gii).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1"
        default_values="">
        <Documentation>
          The point array's name for a file of one data array (empty: from the file).
        </Documentation>
      </StringVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
