<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimSemanticLabeling" class="vtkSemanticLabeling"
      label="SelfSim Semantic Labeling">
      <Documentation
        short_help="Labels a mesh's segments by a trained classifier: the most probable labeling.">
        The segments are the connected pieces of faces with equal values of the cell array
        SegmentArrayName (a ground truth, SelfSim Min-Cut Segmentation's SegmentId, any id array;
        -1 for no segment). A branch and bound finds the labeling the classifier finds most
        probable, the same maximum as enumerating them all. It needs a trained classifier file
        (Classifier File Name; selfsim label train writes one). Output: the input with cell arrays
        SemanticLabel (int, 1 component: index into SemanticLabelNames, -1 in no segment),
        SemanticSegment (int, 1 component: the connected piece, -1 none) and
        SemanticLabelProbability (double, 1 component: the classifier's probability of the face's
        label for its segment); field arrays SemanticLabelNames (strings: the classifier's
        labels), SemanticSegmentProbabilities (double, one named component per label, a tuple per
        segment), SemanticLabelingLogScore (double, 1: the labeling's log score),
        SemanticSearchNodes (double, 1: nodes or labelings visited) and SemanticSearchComplete
        (int, 1: 1 when the search ran to the end, 0 when SearchNodeLimit stopped it).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="segments" attribute_type="cell" number_of_components="1"/>
      </InputProperty>
      <StringVectorProperty name="ClassifierFileName" command="SetClassifierFileName"
        number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="json" file_description="SelfSim semantic classifiers"/>
        </Hints>
        <Documentation>
          The trained classifier file (JSON, as selfsim label train writes it). A file rewritten
          under the same name is read at the next run of the filter (after any change here).
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="SegmentArrayName" command="SetSegmentArrayName"
        number_of_elements="1" default_values="SegmentId">
        <ArrayListDomain name="array_list" input_domain_name="segments" attribute_type="cell">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The cell array of segment ids (-1 for faces in no segment).</Documentation>
        <!-- keep the filter's default, not ParaView's first array -->
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <IntVectorProperty name="Exhaustive" command="SetExhaustive" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Enumerate every labeling instead of the branch and bound (the same result; for checks
          and small meshes).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SearchNodeLimit" command="SetSearchNodeLimit"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e15"/>
        <Documentation>
          Stop after this many search nodes or labelings (0: no limit); the result is then the
          best labeling found.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>The seed of the segment samples.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
