<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimMeshValidator" class="vtkMeshValidator"
      label="SelfSim Mesh Validator">
      <Documentation
        short_help="Checks a triangle mesh and repairs what can be repaired without guessing.">
        Polygons are triangulated and strips expanded; vertices and lines are ignored. With no
        repair on, the output is the input plus the report; with any repair on, a triangle mesh
        (duplicates merged, degenerate faces removed, largest component kept, unreferenced points
        removed, orientation made consistent, in that order). The report always describes the
        input. Field arrays (one tuple each): NumberOfVertices, NumberOfFaces, NumberOfEdges,
        NumberOfComponents, NumberOfBoundaryLoops, NumberOfBoundaryEdges,
        NumberOfNonManifoldEdges, NumberOfNonManifoldVertices, NumberOfDegenerateFaces,
        NumberOfDuplicateVertices, NumberOfNearDuplicateVertices, NumberOfUnreferencedVertices,
        NumberOfInconsistentEdges, NumberOfNonOrientablePatches, EulerCharacteristic and Genus
        (-1 when undefined) (id type); OrientationConsistent and OutwardOriented (int, 0 or 1);
        BoundingBoxDiagonal (double, mesh units); ValidationReport (string, the readable
        report); after a repair NumberOfMergedVertices, NumberOfRemovedVertices,
        NumberOfRemovedFaces, NumberOfFlippedFaces and NumberOfRemovedComponents (id type).
        With PassInputIds: point array InputPointIds and cell array InputCellIds (id type,
        1 component), the input ids of the output's points and cells.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="MergeDuplicatePoints" command="SetMergeDuplicatePoints"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Repair: merge points within DuplicateTolerance onto the lowest id of each cluster.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemoveDegenerateFaces" command="SetRemoveDegenerateFaces"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Repair: remove degenerate faces and polygons that repeat a point id.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="KeepLargestComponent" command="SetKeepLargestComponent"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Repair: keep only the connected component with the most faces (e.g. drop the specks
          of a CT isosurface).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemoveUnreferencedPoints" command="SetRemoveUnreferencedPoints"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Repair: remove points used by no face.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MakeOrientationConsistent" command="SetMakeOrientationConsistent"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Repair: orient the faces consistently per patch, and outward on closed patches.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DuplicateTolerance" command="SetDuplicateTolerance"
        number_of_elements="1" default_values="1e-6">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Distance below which two points are near duplicates, relative to the bounding-box
          diagonal (0: identical coordinates only).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DegenerateAreaTolerance" command="SetDegenerateAreaTolerance"
        number_of_elements="1" default_values="1e-12">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Area below which a face is degenerate, relative to the squared bounding-box diagonal.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PassInputIds" command="SetPassInputIds" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Add the point array InputPointIds and the cell array InputCellIds to the output.
        </Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
