<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimMinCutSegmentation" class="vtkMinCutSegmentation"
      label="SelfSim Min-Cut Segmentation">
      <Documentation
        short_help="Segments a mesh into the parts a similarity map found, by a minimum cut.">
        "Surfacing by Numbers" (Zelinka and Garland 2004) as Graus et al. 2021 use it: a minimum
        cut of the dual graph, cheap along concave creases, between the cells classified or
        labeled similar and those labeled dissimilar or far outside the similarity interval.
        Input: one or more SelfSim Similarity Map outputs of the same mesh, each one family of
        segments; the geometry comes from the first. Output port 0 (the first input's arrays
        passed through): cell array SegmentId (int, 1 component, from 0, -1 background), point
        array SegmentId (int, 1 component: the lowest segment id of the point's cells, -1 none),
        cell array SegmentFamily (int, 1 component: the input a cell's segment came from, -1
        background); field arrays SegmentCount (int, 1 value), SegmentCellCount (int, one value
        per segment), CutCost (double, one value per family: the cut's capacity) and
        SplitSegments (int, one value per family: pieces split by SplitInstances). Output port
        1: with GenerateSegmentPieces, one polydata block per segment (Segment0, Segment1, ...).
      </Documentation>
      <InputProperty name="Input" command="AddInputConnection" clean_command="RemoveAllInputs"
        multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="similar" attribute_type="cell" number_of_components="1"/>
        <InputArrayDomain name="labels" attribute_type="cell" number_of_components="1"
          optional="1"/>
        <InputArrayDomain name="score" attribute_type="point" number_of_components="1"
          optional="1"/>
        <Documentation>One or more similarity maps of the same mesh.</Documentation>
      </InputProperty>
      <OutputPort name="Segmentation" index="0"/>
      <OutputPort name="Segment Pieces" index="1"/>
      <StringVectorProperty name="SimilarArrayName" command="SetSimilarArrayName"
        number_of_elements="1" default_values="Similar">
        <ArrayListDomain name="array_list" input_domain_name="similar">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The cell array of the similarity classification (non-zero similar).
        </Documentation>
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <StringVectorProperty name="LabelArrayName" command="SetLabelArrayName"
        number_of_elements="1" default_values="SimilarityLabel">
        <ArrayListDomain name="array_list" input_domain_name="labels">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The cell array of labels (0 none, 1 similar, 2 dissimilar), e.g. the SimilarityLabel a
          similarity map used; may be absent.
        </Documentation>
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <StringVectorProperty name="ScoreArrayName" command="SetScoreArrayName"
        number_of_elements="1" default_values="SimilarityScore">
        <ArrayListDomain name="array_list" input_domain_name="score">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point array of signed distances to the similarity interval (positive inside, MAD
          units); needed when OutsideWeight is positive.
        </Documentation>
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="DihedralWeight" command="SetDihedralWeight"
        number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1e6"/>
        <Documentation>Eta, the weight of the dihedral-angle term of the capacities.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LengthWeight" command="SetLengthWeight"
        number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1e6"/>
        <Documentation>Gamma, the weight of the edge-length term of the capacities.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OutsideWeight" command="SetOutsideWeight"
        number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1e6"/>
        <Documentation>
          The sink link of an unlabeled cell outside the similarity interval at the median
          distance (links grow with the distance); 0 leaves such cells free.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SimilarWeight" command="SetSimilarWeight"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e6"/>
        <Documentation>
          The source link of a cell classified similar but not labeled: 0 ties it to the source
          (the paper), a positive value lets thin similar bridges be cut off.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SplitInstances" command="SetSplitInstances" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Split a region that holds several similar copies into one segment each.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CoreFraction" command="SetCoreFraction"
        number_of_elements="1" default_values="0.4">
        <DoubleRangeDomain name="range" min="0.05" max="1"/>
        <Documentation>
          With SplitInstances: a copy's core is where the surface distance to the segment's
          border is at least this fraction of the labeled part's depth.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GenerateSegmentPieces" command="SetGenerateSegmentPieces"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also output every segment as its own polydata on output port 1.
        </Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
