<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="SelfSimFreeSurferAnnotationWriter" class="vtkFreeSurferAnnotationWriter"
      label="SelfSim FreeSurfer Annotation Writer">
      <Documentation
        short_help="Writes a point array of labels as a FreeSurfer annotation (lh.NAME.annot).">
        Colour table of version 2, big-endian, written atomically. The labels are the integer
        point array ArrayName: a table row per value 0 ... k-1, -1 for none (written as the
        colour 0). The table is the field arrays &lt;ArrayName&gt;Names (strings) and
        &lt;ArrayName&gt;Colours (unsigned char RGBA) that SelfSim FreeSurfer Annotation
        attaches; without them row i is named label&lt;i&gt; and gets a distinct colour. So a
        segmentation (SegmentId as a point array, -1 background) becomes an annotation that
        FreeSurfer's tools show. Labels below -1 or beyond the table, and two rows of one
        colour, are errors; nothing is written then.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="labels" attribute_type="point" number_of_components="1"/>
        <Documentation>The mesh with the labels.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        default_values="" panel_visibility="never">
        <Documentation>The annotation file to write (lh.NAME.annot).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1"
        default_values="Annotation">
        <ArrayListDomain name="array_list" input_domain_name="labels" attribute_type="point">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The integer point array of labels.</Documentation>
        <!-- keep the filter's default, not ParaView's first array -->
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="annot" file_description="FreeSurfer annotations (SelfSim)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
