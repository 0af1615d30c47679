<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimSimilarityMap" class="vtkSimilarityMap"
      label="SelfSim Similarity Map">
      <Documentation
        short_help="Classifies every vertex as similar or not to a few labeled regions.">
        Graus, Jacobson and Gingold 2021, section 4. Input: a triangle mesh with a multi-scale
        signature (SSDS, HKS, WKS: point array Name, field arrays NameScales and NameScaleKind)
        and a cell array of labels (0 none, 1 similar, 2 dissimilar). The filter finds the scale
        t_s that best separates the labels and marks the vertices inside the similar interval
        (at t_s, or over the whole signature with the Multi-scale method). Output (the input's
        arrays passed through): point arrays Similar (unsigned char, 1 component: 1 similar, 0
        not), SimilarityScore (double, 1 component, MAD units, positive inside the interval) and
        NameAtSimilarityScale (double, 1 component, signature units, e.g.
        SSDSAtSimilarityScale); cell arrays Similar (unsigned char, 1 component) and
        SimilarityLabel (unsigned char, 1 component: the labels used); field arrays
        SimilarityScale (double, 1 value: t_s), SimilarityInterval (double, 2 values, signature
        units), ScaleObjective (double, one value per scale sample), SimilarityConflicts (int, 1
        value: vertices of both a similar and a dissimilar face), SimilarityExceptions (int, 2
        values: dissimilar and unlabeled vertices pushed out at t_s) and
        SimilarityCommittedSets (int, 1 value).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="signature" attribute_type="point"/>
        <InputArrayDomain name="labels" attribute_type="cell" number_of_components="1"/>
      </InputProperty>
      <StringVectorProperty name="SignatureArrayName" command="SetSignatureArrayName"
        number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" input_domain_name="signature">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The multi-scale signature point array; empty (default) takes the first point array
          that has a NameScales field array.
        </Documentation>
        <!-- Keep the filter's default: the domain would pick the active scalars (often
             ShapeDiameter, which is not multi-scale) or the first point array. -->
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <StringVectorProperty name="LabelArrayName" command="SetLabelArrayName"
        number_of_elements="1" default_values="Label">
        <ArrayListDomain name="array_list" input_domain_name="labels">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The cell array of labels: 0 none, 1 similar, 2 dissimilar.</Documentation>
        <!-- keep the filter's default, not ParaView's first array -->
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper (one scale)"/>
          <Entry value="1" text="Multi-scale"/>
        </EnumerationDomain>
        <Documentation>
          Classify inside the similar interval at the one scale t_s, dissimilar labels pushed out
          by the exception map (the paper), or inside the widened interval of each scale sample
          at no fewer than ScaleFraction of the samples.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NoDissimilarRule" command="SetNoDissimilarRule"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper (flattest scale)"/>
          <Entry value="1" text="Discriminative"/>
        </EnumerationDomain>
        <Documentation>
          The scale objective when there are no dissimilar labels (the Multi-scale method always
          uses Discriminative).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ScaleFraction" command="SetScaleFraction"
        number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>
          Multi-scale: the fraction of scale samples at which a similar vertex lies inside the
          interval.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="IntervalMargin" command="SetIntervalMargin"
        number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>
          Multi-scale: each sample's interval grows by this fraction of its width on both sides.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="IntervalQuantile" command="SetIntervalQuantile"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="0.25"/>
        <Documentation>
          Multi-scale: each sample's interval runs from this quantile of the similar vertices'
          values to one minus it (0: from the minimum to the maximum).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DissimilarReach" command="SetDissimilarReach"
        number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Multi-scale: an unlabeled vertex is not similar when its signature curve is nearer to a
          dissimilar vertex's than this times its distance to the nearest similar vertex's (0: a
          dissimilar label removes only its own cells).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RefineScale" command="SetRefineScale" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Refine the best scale sample with L-BFGS-B.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
