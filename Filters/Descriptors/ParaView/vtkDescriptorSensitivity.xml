<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimDescriptorSensitivity" class="vtkDescriptorSensitivity"
      label="SelfSim Descriptor Sensitivity">
      <Documentation
        short_help="Sensitivity study: spread and rank of hand-picked corresponding points.">
        Heider et al. 2011, section 5: on several meshes of one kind, sets of corresponding
        points are picked; a good descriptor gives the points of a set close values and the
        points of different sets distant ones. Every mesh gets each descriptor (as SelfSim Ring
        Descriptors, all at one ring spacing), the survey's reduction is fitted on all meshes'
        vertices pooled and applied to the picked points. Input: the meshes (any number), and
        the Points table with integer columns Mesh (the mesh's index among the inputs, from 0),
        Vertex (a point id of that mesh) and Set (any integer), e.g. from a CSV file; at least
        one set needs two points. Output: a table with one row per descriptor and columns
        Descriptor (string), Spread (double: the sum over sets of the mean distance of the
        set's points from their mean, 0 best), Rank (double: the mean over points of the number
        of points of other sets closer than the nearest point of its own set, 0 best),
        SpreadRelative and RankRelative (double: each divided by its mean over the
        descriptors, as the survey's Figure 3). SDF descriptors need the ShapeDiameter point
        array on every mesh.
      </Documentation>
      <InputProperty name="Input" command="AddInputConnection" clean_command="RemoveAllInputs"
        multiple_input="1" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The meshes, numbered from 0 in the order given.</Documentation>
      </InputProperty>
      <InputProperty name="Points" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkTable"/></DataTypeDomain>
        <Documentation>
          The picked points: a table with integer columns Mesh, Vertex and Set.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="Descriptors" command="SetDescriptors" number_of_elements="1"
        default_values="ND-HIST,DP-HIST,Mean-HIST,Gauss-HIST,SI-HIST,CI-HIST,Mean-VERT,Gauss-VERT">
        <Documentation>
          Comma-separated descriptor names from the ring descriptors' catalogue.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfRings" command="SetNumberOfRings" number_of_elements="1"
        default_values="5">
        <IntRangeDomain name="range" min="1" max="50"/>
        <Documentation>R, the number of rings.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RingSampler" command="SetRingSampler" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Spheres"/>
          <Entry value="1" text="Geodesic disks"/>
          <Entry value="2" text="Exponential maps"/>
        </EnumerationDomain>
        <Documentation>
          How rings are found: spheres, isolines of the geodesic distance, or isolines of the
          discrete exponential map's radius.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NormalizeScale" command="SetNormalizeScale" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Scale every mesh to unit surface area first (the survey's default size), so that
          curvatures and DP compare across meshes of different sizes.
        </Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
