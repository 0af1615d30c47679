<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimSemanticWeight" class="vtkSemanticWeight"
      label="SelfSim Semantic Weight">
      <Documentation
        short_help="A weight in [0, 1] for semantic edits, from a picked label, point or isoline.">
        As in Leon et al. 2016 (section 5), distances are normalised by the mesh size
        (DistanceScale per sqrt(area)), descriptor-space ones also per label; the weight is a
        Gaussian of that distance x: Label mode, x is the picked label's distance minus the
        smallest one (1 on the label's region); Point mode, x is the descriptor-space distance
        from the picked point; Isoline mode, 1 inside the isoline x = IsolineValue, fading outside
        it. Input: a mesh with point array SemanticDistance (SelfSim Semantic Signature). Output:
        the input with point arrays SemanticWeight (double, 1 component, in [0, 1]; 0 where the
        distances are infinite) and SemanticEditDistance (double, 1 component, normalised units:
        the x the weight fell with, +inf where the pick does not reach), field array
        SemanticWeightMode (string: Label, Point or Isoline) and, in the Point and Isoline modes,
        SemanticSourceVertex (vtkIdType, 1 component). The weight feeds SelfSim's weighted edits
        and similarity paint.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Label"/>
          <Entry value="1" text="Point"/>
          <Entry value="2" text="Isoline"/>
        </EnumerationDomain>
        <Documentation>
          What the user picked: a label, a point, or a point and one of its isolines.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="LabelName" command="SetLabelName" number_of_elements="1"
        default_values="">
        <Documentation>
          The picked label (Label mode): a component name of SemanticDistance the mesh has.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode"
            value="0"/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="SourceVertex" command="SetSourceVertex" number_of_elements="1"
        default_values="0">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>
          The picked point (Point and Isoline modes), a point id every present label reaches.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode"
            values="1 2"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="IsolineValue" command="SetIsolineValue" number_of_elements="1"
        default_values="10">
        <DoubleRangeDomain name="range" min="0" max="1e6"/>
        <Documentation>
          The picked isoline (Isoline mode), in normalised distance units.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode"
            value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LabelVariance" command="SetLabelVariance" number_of_elements="1"
        default_values="30">
        <DoubleRangeDomain name="range" min="1e-6" max="1e12"/>
        <Documentation>
          The Gaussian's variance on one geodesic distance (Label mode), in normalised units
          squared; 30 is the paper's.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode"
            value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PointVariance" command="SetPointVariance" number_of_elements="1"
        default_values="50">
        <DoubleRangeDomain name="range" min="1e-6" max="1e12"/>
        <Documentation>
          The Gaussian's variance on descriptor-space distances (Point and Isoline modes), in
          normalised units squared; 50 is the paper's.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode"
            values="1 2"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DistanceScale" command="SetDistanceScale" number_of_elements="1"
        default_values="100">
        <DoubleRangeDomain name="range" min="1e-6" max="1e12"/>
        <Documentation>
          The normalised distance of a length sqrt(area(mesh)) (100: percent of sqrt(area)).
        </Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
