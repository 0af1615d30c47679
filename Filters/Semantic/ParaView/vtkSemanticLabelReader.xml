<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimSemanticLabelReader" class="vtkSemanticLabelReader"
      label="SelfSim Semantic Label Reader">
      <Documentation
        short_help="Attaches part labels read from a labels file to the mesh they were made for.">
        Reads a labels file in the format of Kalogerakis et al. 2010 (the Princeton Segmentation
        Benchmark's part labels, e.g. 1_labels.txt): a label name on a line, the 1-based ids of
        its faces on the next. The input must be the mesh exactly as the labels' author had it
        (same cells in the same order; read it without cleaning), and every cell must be listed
        once. Output: the input with cell array SemanticLabel (int, 1 component: the index of the
        cell's label in SemanticLabelNames) and field array SemanticLabelNames (strings, in the
        order of first appearance in the file).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        default_values="">
        <FileListDomain name="files"/>
        <Documentation>The labels file.</Documentation>
        <Hints>
          <FileChooser extensions="txt" file_description="Part labels (Kalogerakis et al. 2010)"/>
        </Hints>
      </StringVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
