<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimFanSimilarityMap" class="vtkFanSimilarityMap"
      label="SelfSim Fan Similarity Map">
      <Documentation short_help="How similar every vertex's fan is to one picked vertex's.">
        The cheap step after Geodesic Fans, run again for every picked vertex: the fan distance
        D is the smallest sum of squared sample differences over the cyclic shifts of the
        spokes, and the similarity clamp((alpha - D)/alpha, 0, 1). Input: a Geodesic Fans output.
        Output: the input with point arrays FanDistance (1, D, unitless, +inf where the fans
        share no sample), FanShift (1, the best cyclic shift of the spokes), FanRotation (1,
        radians in [0, 2 pi), from the source's polar base to the matching direction) and
        FanSimilarity (1, in [0, 1], smoothed SmoothingIterations times), and field arrays
        FanAlpha (1, alpha as used) and FanSourceVertex (1, the picked point id).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>A Geodesic Fans output.</Documentation>
      </InputProperty>
      <IntVectorProperty name="SourceVertex" command="SetSourceVertex" number_of_elements="1"
        default_values="0">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>The picked vertex (a point id of the input).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Alpha" command="SetAlpha" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e30"/>
        <Documentation>
          The threshold alpha on the fan distance; 0 chooses it from SimilarFraction.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SimilarFraction" command="SetSimilarFraction"
        number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="1e-6" max="1"/>
        <Documentation>
          With Alpha 0: alpha is the distance below which this fraction of the other vertices
          with a finite distance lie.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfCodewords" command="SetNumberOfCodewords"
        number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="65535"/>
        <Documentation>
          Quantise the spokes to this many codewords and compare fans by lookups (about 3
          times faster, a few percent of error); below 2 compares exactly.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingIterations" command="SetSmoothingIterations"
        number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          Times the similarity is replaced by its mean over each vertex and its neighbours.
        </Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
