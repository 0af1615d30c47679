<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimHeatGeodesicDistance" class="vtkHeatGeodesicDistance"
      label="SelfSim Heat Geodesic Distance">
      <Documentation short_help="Geodesic distance from a set of source points by the heat method.">
        Crane, Weischedel and Wardetzky, "Geodesics in heat" (2013): a short heat flow from all
        sources at once (time TimeFactor times the squared mean edge length), its normalised
        gradient and a Poisson solve; on meshes with boundary the Neumann and Dirichlet
        solutions are averaged. The factorisations are kept while the input's geometry and
        TimeFactor stay the same, so changing only the sources is fast. Input: a surface of
        polygons or triangle strips. Output: point array GeodesicDistance (double, 1 component,
        mesh units): 0 at the sources, -1 on points no source reaches (other connected
        components, unused points). Accuracy is about 1% on well-shaped meshes.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <!-- An IntVectorProperty, not an IdTypeVectorProperty: ParaView 5.11's properties panel
           has no widget for IdTypeVectorProperty (the list would be settable from Python only),
           while a repeatable IntVectorProperty gets the editable value list. The client-server
           layer widens each int to the vtkIdType of AddSourcePointId, and the filter itself
           indexes points with int, so nothing is lost. -->
      <IntVectorProperty name="SourcePointIds" command="AddSourcePointId"
        clean_command="RemoveAllSourcePointIds" repeat_command="1"
        number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>
          Point ids of the sources (at least one; each in [0, number of points)).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeFactor" command="SetTimeFactor" number_of_elements="1"
        default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>
          Heat time as a multiple of the squared mean edge length (1 is the paper's choice;
          larger values give smoother, less accurate distances).
        </Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
