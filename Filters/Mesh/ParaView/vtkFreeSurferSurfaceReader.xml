<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SelfSimFreeSurferSurfaceReader" class="vtkFreeSurferSurfaceReader"
      label="SelfSim FreeSurfer Surface Reader">
      <Documentation
        short_help="Reads a FreeSurfer binary triangle surface (lh.white, lh.pial, ...).">
        Output: the surface (float points as stored, in tkregister RAS mm, or scanner RAS with
        ApplyCenterRAS; triangles) and the field arrays FreeSurferCreatedBy (string, the
        "created by" line), FreeSurferCenterRAS (double, 3 components, mm; when the file has a
        volume-geometry footer), FreeSurferVolumeInfo (strings, the footer's lines; when it has
        one) and FreeSurferCenterRASApplied (int, 0 or 1). Quad surfaces and the old formats are
        not read. Names such as lh.pial.T1 or lh.sphere.reg open too (ParaView also tries the
        inner extension).
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" default_values="" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The surface file.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ApplyCenterRAS" command="SetApplyCenterRAS" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Move the points by the footer's c_ras (tkregister to scanner RAS), so that the surface
          lines up with the MRI volume; an error for a file without a valid footer.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="white pial inflated sphere orig smoothwm"
          file_description="FreeSurfer surfaces (SelfSim)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
