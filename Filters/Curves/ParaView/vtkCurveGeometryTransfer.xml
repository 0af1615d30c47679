<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimCurveGeometryTransfer" class="vtkCurveGeometryTransfer"
      label="SelfSim Curve Geometry Transfer">
      <Documentation short_help="Places a copy of a template geometry on every target curve.">
        Input: the template, any polydata modelled in place around the source curve (e.g. a
        ring around a finger); SourceCurve and TargetCurves: polylines with point arrays
        Tangent and Normal (Curve Propagation's outputs 1 and 0). Each copy is moved as the
        source curve's frame moves onto its target's, optionally scaled by the curves' length
        ratio; the template's normals and vectors are rotated with it. Output: all copies
        appended, the template's arrays passed, plus cell array CurveIndex (1, the target
        polyline, from 0) and field array CurveScales (one scale factor per target).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The template geometry, placed relative to the source curve.</Documentation>
      </InputProperty>
      <InputProperty name="SourceCurve" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The curve the template sits on.</Documentation>
      </InputProperty>
      <InputProperty name="TargetCurves" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The curves that each get a copy, one polyline each.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Alignment" command="SetAlignment" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="First point frame"/>
          <Entry value="1" text="Best fit"/>
        </EnumerationDomain>
        <Documentation>
          Align each copy by the frame at the curves' first points, or by the least-squares
          rigid motion over all corresponding points (needs as many points on each curve).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScaleByLength" command="SetScaleByLength" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Scale each copy by the target curve's length over the source's.
        </Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
