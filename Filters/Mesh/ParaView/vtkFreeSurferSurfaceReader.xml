<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SelfSimFreeSurferSurfaceReader" class="vtkFreeSurferSurfaceReader" label="SelfSim FreeSurfer Surface Reader">
      <Documentation short_help="Reads a FreeSurfer binary triangle surface (lh.white, lh.pial, ...).">
        Output: the surface (tkregister coordinates, or scanner coordinates with ApplyCenterRAS) and the volume geometry in field data.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" default_values="" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The surface file.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ApplyCenterRAS" command="SetApplyCenterRAS" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Move the points by the footer c_ras (tkregister to scanner RAS).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="white pial inflated sphere orig smoothwm" file_description="FreeSurfer surfaces (SelfSim)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
