<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimLabelSelectedCells" class="vtkLabelSelectedCells"
      label="SelfSim Label Selected Faces">
      <Documentation short_help="Writes a label (similar, dissimilar) into the selected faces.">
        Select faces in a view (Select Cells On or Through, a polygon, Find Data), then apply
        this filter: the selected faces get Label Value (1 similar, 2 dissimilar, 0 erases) in
        the cell array Label Array Name, the others keep their label (0 when there was none).
        For a point selection, the faces all of whose points are selected. Apply it again on its
        output with another selection and value for the dissimilar faces. Output: cell array
        Label Array Name (unsigned char, 1 component), field array LabeledCellCount.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <!-- One mesh: a multiblock would get the whole selection in every block. -->
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh to label.</Documentation>
      </InputProperty>
      <InputProperty name="Selection" command="SetInputConnection" port_index="1">
        <DataTypeDomain name="input_type"><DataType value="vtkSelection"/></DataTypeDomain>
        <Hints><SelectionInput/></Hints>
        <Documentation>
          The faces (or points) to label: the view's selection when the filter is made, or
          Copy Active Selection later.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="LabelArrayName" command="SetLabelArrayName"
        number_of_elements="1" default_values="Label">
        <Documentation>The cell array written (the similarity map reads Label).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="LabelValue" command="SetLabelValue" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Similar (1)"/>
          <Entry value="2" text="Dissimilar (2)"/>
          <Entry value="0" text="None (0, erase)"/>
        </EnumerationDomain>
        <Documentation>The label the selected faces get.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="SelfSim"/>
        <!-- ParaView's own helper: the Selection input starts as the input's active selection. -->
        <InitializationHelper class="vtkSMExtractSelectionProxyInitializationHelper"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
