<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimMinCutSegmentation" class="vtkMinCutSegmentation"
      label="SelfSim Min-Cut Segmentation">
      <Documentation short_help="Segments every part similar to the labeled faces by a minimum cut.">
        Input: one or more similarity maps of the same mesh. Output: cell array SegmentId (-1
        background) and the segments' field data.
      </Documentation>
      <InputProperty name="Input" command="AddInputConnection" clean_command="RemoveAllInputs"
        multiple_input="1">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="SplitInstances" command="SetSplitInstances" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Split a region that holds several similar copies into one segment each.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
