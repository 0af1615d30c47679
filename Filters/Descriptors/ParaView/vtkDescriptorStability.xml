<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SelfSimDescriptorStability" class="vtkDescriptorStability"
      label="SelfSim Descriptor Stability">
      <Documentation
        short_help="Stability study: how descriptors change under decimation, noise and smoothing.">
        Heider et al. 2011, section 4: from the input mesh the filter makes variants
        (decimateP: P % of the faces removed; noiseD: every vertex moved along its normal by D
        times the bounding-box diagonal times a clamped normal sample, seeded by RandomSeed;
        smoothN: N area-preserving umbrella steps), computes every descriptor (as SelfSim Ring
        Descriptors, at the original's ring spacing) on the original and each variant, reduces
        both with the transform fitted on the original and compares them at every original
        vertex. SDF descriptors are not supported. Output: a table with one row per descriptor
        and variant and columns Descriptor and Variant (string), MeanDifference and
        MaxDifference (double: the mean and maximum over vertices of the RMS difference per
        normalised coordinate, dimensionless, 0 identical, 1 opposite ends of [0, 1]).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/><Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="Descriptors" command="SetDescriptors" number_of_elements="1"
        default_values="ND-HIST,DP-HIST,Mean-HIST,Gauss-HIST,SI-HIST,CI-HIST,Mean-VERT,Gauss-VERT">
        <Documentation>
          Comma-separated descriptor names from the ring descriptors' catalogue (no SDF ones).
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="Variants" command="SetVariants" number_of_elements="1"
        default_values="decimate30,decimate60,decimate80,noise0.001,noise0.0005,noise0.00025,smooth3">
        <Documentation>
          Comma-separated variants decimateP, noiseD and smoothN (the default: the survey's).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="RandomSeed" command="SetRandomSeed" number_of_elements="1"
        default_values="1">
        <Documentation>Seed of the noise.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="SelfSim"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
