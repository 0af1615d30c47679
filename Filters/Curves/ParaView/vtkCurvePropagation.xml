<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimCurvePropagation" class="vtkCurvePropagation"
      label="SelfSim Curve Propagation">
      <Documentation short_help="The k most similar placements of a curve elsewhere on a surface.">
        Input: the mesh with a point signature, and on the Curve port one polyline on or near
        the surface (points are projected onto it unless they carry FaceId and Barycentric).
        The curve is laid down from random faces and its rigid placement refined to match the
        signature; placements overlapping the source, an earlier suggestion or an avoided face
        are dropped. Output 0 (Suggestions), one polyline per suggestion, best first: point
        arrays FaceId (1, input cell id), Barycentric (3), Tangent (3, unit, along the curve)
        and Normal (3, unit vertex normal); cell arrays Energy (1, signature units squared) and
        Rank (1, from 0); field arrays Energies (one per suggestion) and PropagationScale (1,
        the scale the signature was read at, -1 for a one-component array). Output 1 (Source
        Curve): the source curve on the surface with the same point arrays. Output 2 (Covers):
        the input's points and cells with cell array CurveCover (1: -1 faces the source curve
        crosses, k faces of the suggestion of rank k, -2 elsewhere) and field array
        CurveCoverCount (1, covers including the source's).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <InputArrayDomain name="signature" attribute_type="point"/>
        <InputArrayDomain name="avoid" attribute_type="cell" number_of_components="1"
          optional="1"/>
        <Documentation>The mesh with the signature.</Documentation>
      </InputProperty>
      <InputProperty name="Curve" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The source curve: one polyline (or the points in order).</Documentation>
      </InputProperty>
      <StringVectorProperty name="SignatureArrayName" command="SetSignatureArrayName"
        number_of_elements="1" default_values="SSDS">
        <ArrayListDomain name="array_list" input_domain_name="signature">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The signature point array the placements are compared on.</Documentation>
        <!-- keep the filter's default, not ParaView's first array -->
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="Scale" command="SetScale" number_of_elements="1"
        default_values="-1">
        <Documentation>
          The scale to read a multi-scale signature at; negative: the input's SimilarityScale,
          or the middle sample.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSuggestions" command="SetNumberOfSuggestions"
        number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          k, the number of suggestions; 0 only puts the source curve on the surface.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSeeds" command="SetNumberOfSeeds" number_of_elements="1"
        default_values="500">
        <IntRangeDomain name="range" min="1" max="1000000"/>
        <Documentation>Random faces the curve is laid down from.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed" command="SetRandomSeed" number_of_elements="1"
        default_values="1">
        <Documentation>Seed of the random faces.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Closed" command="SetClosed" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Treat the curve as closed even when its polyline does not repeat its first point.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="AvoidLabelArrayName" command="SetAvoidLabelArrayName"
        number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" input_domain_name="avoid" none_string="None">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          A cell array whose non-zero cells no suggestion may cover, e.g. SimilarityLabel
          (None: no face is avoided).
        </Documentation>
        <!-- keep the filter's default, not ParaView's first array -->
        <Hints><NoDefault/></Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="ProjectionTolerance" command="SetProjectionTolerance"
        number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="1e6"/>
        <Documentation>
          How far a curve point may be from the surface, as a fraction of the bounding-box
          diagonal.
        </Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Suggestions" index="0"/>
      <OutputPort name="Source Curve" index="1"/>
      <OutputPort name="Covers" index="2"/>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
