<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ================================================================== -->
    <SourceProxy name="SOLTSurface" class="vtkSOLTSurface" label="SOLT Surface">
      <Documentation
        long_help="Triangulates an unoriented point cloud as a Series of Local Triangulations: one 2D Delaunay fan per point in its PCA tangent plane, all fans merged without duplicates. No normals are needed. Output: the input points, triangles, point arrays Normals and LocalLengthScale, cell array Multiplicity."
        short_help="Triangulate a point cloud with local Delaunay fans.">
        For every point, SOLT Surface takes its neighbourhood (k nearest points, or a
        radius that defaults to RadiusFactor times the mean nearest-neighbour spacing),
        keeps the neighbours whose tangent planes agree with the point's, projects them to
        the point's PCA tangent plane, and builds a local Delaunay fan by edge flips. All
        fans are merged into one triangle set; Multiplicity counts how many fans proposed
        each triangle. Threaded; the result does not depend on the thread count.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>Any point set (polydata, unstructured grid, ...); its cells are ignored.</Documentation>
      </InputProperty>

      <IntVectorProperty name="NeighborhoodMode" label="Neighborhood Mode"
        command="SetNeighborhoodMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="K Nearest" />
          <Entry value="1" text="Radius" />
        </EnumerationDomain>
        <Documentation>How the neighbourhood of each point is gathered: its k nearest points, or all points within a radius (at most 64).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfNeighbors" label="Number Of Neighbors"
        command="SetNumberOfNeighbors" number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="3" max="64" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="NeighborhoodMode" value="0" />
        </Hints>
        <Documentation>k in K Nearest mode (3 to 64).</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Radius" label="Radius" command="SetRadius"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="NeighborhoodMode" value="1" />
        </Hints>
        <Documentation>Neighbourhood radius in data units in Radius mode; 0 means automatic (Radius Factor times the mean nearest-neighbour spacing).</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RadiusFactor" label="Radius Factor"
        command="SetRadiusFactor" number_of_elements="1" default_values="2.5">
        <DoubleRangeDomain name="range" min="0.1" max="100" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="NeighborhoodMode" value="1" />
        </Hints>
        <Documentation>Automatic radius = this factor times the mean nearest-neighbour spacing.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="TangentThreshold" label="Tangent Threshold"
        command="SetTangentThreshold" number_of_elements="1" default_values="0.5"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>A neighbour stays in a point's fan when the absolute cosine between their PCA normals is at least this value (0.5 = 60 degrees; 0 keeps all).</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="DegeneracyTolerance" label="Degeneracy Tolerance"
        command="SetDegeneracyTolerance" number_of_elements="1" default_values="1e-6"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>Relative distance (fraction of the local length scale) under which points count as coincident: dropped if coincident in 3D, jittered if only their projections coincide.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MinimumMultiplicity" label="Minimum Multiplicity"
        command="SetMinimumMultiplicity" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="3" />
        <Documentation>Keep only triangles proposed by at least this many local fans: 1 keeps all, 2 or 3 keep the triangles neighbouring fans agree on.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OrientNormals" label="Orient Normals"
        command="SetOrientNormals" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Orient the PCA normals consistently per connected component (outward on closed surfaces) and wind the triangles to match.</Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Point Cloud Resampling" />
      </Hints>
    </SourceProxy>
    <!-- ================================================================== -->
    <SourceProxy name="ResamplingMetrics" class="vtkResamplingMetrics" label="Resampling Metrics">
      <Documentation
        long_help="Measures a resampled point cloud (Result) against a reference cloud or surface: Chamfer, Hausdorff and 99th-percentile Hausdorff distances, exact point-to-surface distances, coverage (holes), uniformity, relative radius and compression ratio, in data units and in percent of the reference bounding-box diagonal. Output: one-row metrics table and a nearest-neighbour distance histogram."
        short_help="Distances and uniformity of a resampled cloud.">
        Compares the Result point cloud with the Reference (a point cloud, or a surface
        whose triangles then give exact point-to-surface distances and a dense uniform
        sampling for the coverage). The first output is a one-row table of named metrics
        (open it in a spreadsheet view); the second is the histogram of the result's
        nearest-neighbour distances. Threaded; results do not depend on the thread count.
      </Documentation>
      <InputProperty name="Reference" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>The reference: a point cloud, or a surface (polygons are triangulated).</Documentation>
      </InputProperty>
      <InputProperty name="Result" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>The resampled point cloud to measure (its points only).</Documentation>
      </InputProperty>
      <IdTypeVectorProperty name="CoverageSamples" label="Coverage Samples"
        command="SetCoverageSamples" number_of_elements="1" default_values="200000"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" />
        <Documentation>Number of uniform samples of the reference surface used to find the largest gap (Coverage).</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="Seed" label="Seed" command="SetSeed" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" />
        <Documentation>Seed of the coverage sampling (results are deterministic for a seed).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfHistogramBins" label="Number Of Histogram Bins"
        command="SetNumberOfHistogramBins" number_of_elements="1" default_values="50">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Documentation>Bins of the nearest-neighbour distance histogram (second output).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Metrics" index="0" />
      <OutputPort name="Histogram" index="1" />
      <Hints>
        <ShowInMenu category="Point Cloud Resampling" />
        <View type="SpreadSheetView" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
