<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ================================================================== -->
    <SourceProxy name="SOLTSurface" class="vtkSOLTSurface" label="SOLT Surface">
      <Documentation
        long_help="Triangulates an unoriented point cloud as a Series of Local Triangulations: one 2D Delaunay fan per point in its PCA tangent plane, all fans merged without duplicates. No normals are needed. Output: the input points, triangles, point arrays Normals, LocalLengthScale, OutlierScore and IsOutlier, cell array Multiplicity."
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
      <IntVectorProperty name="NumberOfTiles" label="Number Of Tiles"
        command="SetNumberOfTiles" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1024" />
        <Documentation>Run the surface in this many spatial tiles, one after another, each with a halo of neighbouring points (default 1: the whole cloud at once). The triangles are those of the whole-cloud run; the normals too, except with Denoise on. Ignored in a distributed run.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RemoveOutliers" label="Remove Outliers"
        command="SetRemoveOutliers" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Points whose neighbourhood says they are off the sampled surface (OutlierScore above Outlier Threshold) get no fan, are no vertex of any triangle and are left out of their neighbours' tangent planes. Off: the points are still scored and flagged (point arrays OutlierScore and IsOutlier) but kept.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="OutlierThreshold" label="Outlier Threshold"
        command="SetOutlierThreshold" number_of_elements="1" default_values="1.0"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="100.0" />
        <Documentation>A point is an outlier when its OutlierScore exceeds this (default 1). The score is the larger of the local distance ratio (the point's mean neighbour distance over the median of its neighbours', divided by 3) and the plane residual (the median distance to the neighbours' tangent planes, in their mean neighbour distances). Higher values flag fewer points.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="TriangleGuard" label="Triangle Guard"
        command="SetTriangleGuard" number_of_elements="1" default_values="3.0"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="100.0" />
        <Documentation>A fan triangle whose longest edge exceeds this factor times the smallest LocalLengthScale of its three vertices is not proposed, so a stray point cannot pull area into empty space. 0 turns the guard off; values between 0 and 1 are raised to 1 with a warning.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Denoise" label="Denoise"
        command="SetDenoise" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Before the fans are built, move every point onto a robust local plane or quadric fit of its neighbourhood, fitted only on the point's own side at sharp creases so they stay sharp. The output then holds the denoised points and the point array DenoiseDisplacement (length of each move); the input is not modified.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="DenoiseStrength" label="Denoise Strength"
        command="SetDenoiseStrength" number_of_elements="1" default_values="1.0"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Denoise" value="1" />
        </Hints>
        <Documentation>The largest total move of a point when denoising, in local spacings (the side of the area per point of its neighbourhood); 0 moves nothing.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="DenoiseIterations" label="Denoise Iterations"
        command="SetDenoiseIterations" number_of_elements="1" default_values="2"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="10" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Denoise" value="1" />
        </Hints>
        <Documentation>Fit passes of the denoising, each from the previous pass's positions.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SheetSeparation" label="Sheet Separation"
        command="SetSheetSeparation" number_of_elements="1" default_values="0"
        panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Keep the other side of a thin wall or sheet out of each fan: the neighbours' offsets along the point's normal are split at their widest gap when it is at least half the in-plane point spacing and three times any other gap; the far side is dropped and the tangent plane refitted to the point's side. Separates walls down to about one point spacing thick. Off by default: on sparse CAD clouds some sharp creases look like walls.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="AdaptiveNeighborhoods" label="Adaptive Neighborhoods"
        command="SetAdaptiveNeighborhoods" number_of_elements="1" default_values="0"
        panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Rebuild every fan left with an open wedge from the 64 nearest points: its neighbourhood plus, for each empty 45-degree sector around the point, the nearest point of that sector within 2 times the local length; kept when it closes wedges. Only fans whose neighbours all passed the filters are widened. Reduces holes where the point density changes quickly. Off by default.</Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Point Cloud Resampling" />
      </Hints>
    </SourceProxy>
    <!-- ================================================================== -->
    <SourceProxy name="BlueNoiseResampler" class="vtkBlueNoiseResampler" label="Blue Noise Resampler">
      <Documentation
        long_help="Resamples a triangle surface (a mesh itself, or SOLT Surface's output for a point cloud) into a random or blue-noise (Poisson-disk) point cloud with an exact number of points or a guaranteed minimum distance, up- or downsampling, optionally relaxed on the surface; point arrays are interpolated onto the new points."
        short_help="Random or blue-noise points on a surface.">
        Random: area-weighted random points. Blue Noise (Target Count): exactly the target
        number of points, as far apart as the candidates allow (distance elimination at the
        largest distance that keeps the target, then weighted sample elimination, then the
        spacing refinement: Refinement Iterations).
        Blue Noise (Minimum Distance): no two points closer than the minimum distance.
        Farthest Point: exactly the target number of points, each the candidate farthest
        from those chosen before (in selection order). Relaxation iterations move the points toward a hexagonal arrangement and keep them
        on the surface. Output point arrays: Normals, every input point array
        (interpolated; integer arrays from the nearest vertex), SourceTriangle.
        A mesh (STL, OBJ, PLY with faces): apply Blue Noise Resampler to it directly to
        resample its own surface (polygons are fan-triangulated and triangle strips are
        ignored: apply Triangulate first for non-convex polygons or strips). Its vertices
        are a poor cloud (long thin triangles, vertices on edges and rings), so a SOLT
        Surface of them is a worse surface than the mesh. SOLT Surface is for point
        clouds, and to rebuild a broken mesh from its vertices.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A triangle surface: a mesh itself, or the output of SOLT Surface for a point cloud.</Documentation>
      </InputProperty>
      <IntVectorProperty name="SamplingMode" label="Sampling Mode" command="SetSamplingMode"
        number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Random" />
          <Entry value="1" text="Blue Noise (Target Count)" />
          <Entry value="2" text="Blue Noise (Minimum Distance)" />
          <Entry value="3" text="Farthest Point" />
        </EnumerationDomain>
        <Documentation>How points are placed: random, blue noise with an exact count, blue noise with a minimum distance, or farthest-point sampling (an exact count, deterministic for a seed).</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="TargetNumberOfPoints" label="Target Number Of Points"
        command="SetTargetNumberOfPoints" number_of_elements="1" default_values="10000">
        <IntRangeDomain name="range" min="1" max="100000000" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="SamplingMode" values="0 1 3" />
        </Hints>
        <Documentation>Number of output points (Random, Target Count and Farthest Point modes); more than the input upsamples.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="MinimumDistance" label="Minimum Distance"
        command="SetMinimumDistance" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="SamplingMode" value="2" />
        </Hints>
        <Documentation>Smallest allowed distance between output points, in data units (Minimum Distance mode).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RefinementIterations" label="Refinement Iterations"
        command="SetRefinementIterations" number_of_elements="1" default_values="12">
        <IntRangeDomain name="range" min="0" max="100" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="SamplingMode" value="1" />
        </Hints>
        <Documentation>Spacing refinement after the elimination (Blue Noise (Target Count) mode): the points push apart within the surface for a few iterations, the last ones only separating the closest pairs, and are walked back onto the surface after every iteration. Raises the nearest-neighbour uniformity from about 92% to about 98% at a fraction of the elimination's time; the count stays exact. 0 keeps the elimination's points. Not applied to the feature-aware result.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RelaxationIterations" label="Relaxation Iterations"
        command="SetRelaxationIterations" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>Relaxation iterations on the surface: samples closer than 0.95 of the hexagonal spacing push each other apart and are projected back onto the surface, toward a near-hexagonal arrangement (more iterations, more uniform). Ignored in Minimum Distance mode and with Feature Aware.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" label="Seed" command="SetSeed" number_of_elements="1"
        default_values="0">
        <IntRangeDomain name="range" />
        <Documentation>Random seed; the result is deterministic for a seed, whatever the thread count.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CandidateFactor" label="Candidate Factor"
        command="SetCandidateFactor" number_of_elements="1" default_values="4"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="2" max="20" />
        <Documentation>Random candidates per output point for blue noise and farthest-point sampling (2 to 20, default 4): more is slower (linear cost) and more uniform, with a larger nearest-pair distance.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseMultiplicityWeights" label="Use Multiplicity Weights"
        command="SetUseMultiplicityWeights" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Weight triangles by the SOLT's Multiplicity / 3 so overlapping fans do not raise the density.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProjectDenoisedSamples" label="Project Denoised Samples"
        command="SetProjectDenoisedSamples" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>With a denoised SOLT Surface as input (its Denoise option), move the samples onto moving-least-squares quadrics of the nearest denoised points, except near creases and feature samples (not in Blue Noise (Minimum Distance) mode, nor in a distributed run). No effect on other inputs.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FeatureAware" label="Feature Aware"
        command="SetFeatureAware" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Keep sharp creases (Blue Noise (Target Count) mode): samples are placed exactly on the detected crease polylines first, at equal steps no longer than the spacing at the features, then the surface is filled by blue noise that keeps at least 0.75 spacing away from them and is denser near the features. Output arrays IsFeatureSample and FeatureDistance. Relaxation is not applied in this mode. A surface without features gives the plain blue-noise result.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FeatureDetectionMethod" label="Feature Detection Method"
        command="SetFeatureDetectionMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Triangle Normals" />
          <Entry value="1" text="Plane Pairs" />
        </EnumerationDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="FeatureAware" value="1" />
        </Hints>
        <Documentation>How creases are detected, as in Feature Distance Field: Triangle Normals (the SOLT fans' triangle normals: CAD mesh vertices) or Plane Pairs (planes fitted to the point neighbourhoods: scans, thin sheets, chamfers narrower than the spacing).</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="FeatureAngle" label="Feature Angle"
        command="SetFeatureAngle" number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="1" max="179" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="FeatureAware" value="1" />
        </Hints>
        <Documentation>A point is a feature when its crease angle reaches this (degrees, default 30): the angle between two of its incident triangles' normals (Triangle Normals) or the deviation of the crease of two fitted planes it lies on (Plane Pairs).</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="FeatureDensityFactor" label="Feature Density Factor"
        command="SetFeatureDensityFactor" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="1" max="5" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="FeatureAware" value="1" />
        </Hints>
        <Documentation>How many times smaller the spacing is near the features than far from them (1 to 5, default 2; the density rises by its square). Values outside are clamped with a warning.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="FeatureBandWidth" label="Feature Band Width"
        command="SetFeatureBandWidth" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0.5" max="50" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="FeatureAware" value="1" />
        </Hints>
        <Documentation>Width of the denser band around features, in plain spacings (sqrt(2 area / (sqrt(3) target))): the spacing is reduced where the distance to the features is below the band and blends back over one more band width (0.5 to 50, default 2; clamped with a warning).</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MinimumFeatureSize" label="Minimum Feature Size"
        command="SetMinimumFeatureSize" number_of_elements="1" default_values="10"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="FeatureAware" value="1" />
        </Hints>
        <Documentation>Connected creases with fewer points than this are not features (noise on scans, coarse smooth surfaces). Default 10.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FeatureMinimumMultiplicity" label="Feature Minimum Multiplicity"
        command="SetFeatureMinimumMultiplicity" number_of_elements="1" default_values="2"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="255" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="FeatureAware" value="1" />
        </Hints>
        <Documentation>SOLT triangles proposed by fewer fans than this do not count for the crease detection (as Feature Distance Field's Minimum Multiplicity; inputs without a Multiplicity array use every triangle). Default 2.</Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="CategoricalArrays" label="Categorical Arrays"
        command="SetCategoricalArrays" number_of_elements="1" default_values=""
        panel_visibility="advanced">
        <Documentation>Point arrays, by name separated by commas or semicolons, that take the value of one source point (the triangle vertex of the largest barycentric weight, the same vertex for every categorical array of a sample), never a blend. Default empty: Classification, ReturnNumber, NumberOfReturns, PointSourceId, UserData, ScannerChannel, ClassificationFlags, ScanDirectionFlag, EdgeOfFlightLine, Class, id and label names (PointSourceId, SegmentLabel, ...) and every other integer array are categorical. A name listed here and in Continuous Arrays is an error; a name the input does not have gives a warning. The output field data AttributePolicy lists what each array got.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ContinuousArrays" label="Continuous Arrays"
        command="SetContinuousArrays" number_of_elements="1" default_values=""
        panel_visibility="advanced">
        <Documentation>Point arrays, by name separated by commas or semicolons, blended barycentrically from the three vertices of the sample's triangle (in double; integer arrays rounded to nearest and clamped to their type's range). Default empty: floating-point arrays and Intensity, Colors, Color, RGB, RGBA, NIR, Red, Green, Blue, Infrared, ScanAngleRank (any type) are continuous. Normals are always blended and renormalised.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Point Cloud Resampling" />
      </Hints>
    </SourceProxy>
    <!-- ================================================================== -->
    <SourceProxy name="SOLTRemesher" class="vtkSOLTRemesher" label="SOLT Remesh">
      <Documentation
        long_help="Meshes a resampled point cloud (Blue Noise Resampler's output, with or without Normals): a manifold, consistently oriented triangle mesh on exactly its points, closed where the sampled surface is closed, outward on closed components. Output: the input points, triangles, cell arrays MinimumAngle and Area, field data NonManifoldEdges, NonManifoldVertices, NonManifoldRepairs, HolesFilled, BoundaryLoops, Components, UnusedPoints, InsertedPoints and Genus."
        short_help="Mesh a resampled point cloud: manifold, oriented, watertight.">
        The local Delaunay fans of the points (as in SOLT Surface) propose the triangles;
        those enough fans agree on are kept greedily, best minimum angle first, so that no
        edge is used twice in one direction (edge-manifold and consistently oriented);
        triangles below the consensus close gaps; a vertex with several fans keeps its
        largest; small boundary loops are filled by ear cutting unless they bound the
        surface from outside; points left in no triangle are inserted. The output never
        has a non-manifold edge or vertex. The genus and the boundary loops are those of
        the sampled surface when the point spacing is well below its feature size and
        thickness (docs/remesh.md).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>A point cloud (typically blue noise); its cells are ignored. Point normals named Normals, when present, orient open surfaces.</Documentation>
      </InputProperty>

      <IntVectorProperty name="NumberOfNeighbors" label="Number Of Neighbors"
        command="SetNumberOfNeighbors" number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="3" max="64" />
        <Documentation>k nearest points of each local fan (3 to 64).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MinimumMultiplicity" label="Minimum Multiplicity"
        command="SetMinimumMultiplicity" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="3" />
        <Documentation>Fans that must propose a triangle for it to be kept by consensus (1 to 3); triangles below only close gaps.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GapEdges" label="Gap Edges"
        command="SetGapEdges" number_of_elements="1" default_values="2"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="3" />
        <Documentation>A triangle below the consensus is kept only when at least this many of its edges border the triangles kept so far (1 to 3).</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="TriangleGuard" label="Triangle Guard"
        command="SetTriangleGuard" number_of_elements="1" default_values="2.0"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="100.0" />
        <Documentation>A fan triangle whose longest edge exceeds this factor times the local spacing of its vertices is not proposed, so fans do not bridge holes of the sampled surface. 0 turns the guard off.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaximumHoleEdges" label="Maximum Hole Edges"
        command="SetMaximumHoleEdges" number_of_elements="1" default_values="12">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>Boundary loops of at most this many edges are filled as holes (0: none). Longer loops are taken as true boundaries of the surface.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="HoleEmptyRadius" label="Hole Empty Radius"
        command="SetHoleEmptyRadius" number_of_elements="1" default_values="1.0"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="1000.0" />
        <Documentation>A boundary loop whose centroid is farther than this many spacings from every point encloses an empty disc, a true hole of the sampled surface, and stays open. 0 fills every loop up to Maximum Hole Edges (a repair).</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="InsertUnusedPoints" label="Insert Unused Points"
        command="SetInsertUnusedPoints" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Insert each point left in no triangle into the nearest triangle (split) or join it to the nearest boundary edge. Duplicates stay unused.</Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Point Cloud Resampling" />
      </Hints>
    </SourceProxy>
    <!-- ================================================================== -->
    <SourceProxy name="FeatureDistanceField" class="vtkFeatureDistanceField" label="Feature Distance Field">
      <Documentation
        long_help="Detects the sharp features of a SOLT surface (point arrays FeatureScore, IsFeature), chains them into crease polylines (second output), and computes FeatureDistance, the distance along the surface to the nearest feature."
        short_help="Sharp features and the distance to them on a SOLT surface.">
        FeatureScore is the largest angle (degrees) between the normals of two triangles
        incident to a point (triangles proposed by fewer than Minimum Multiplicity fans and
        slivers are ignored); IsFeature marks the points whose score reaches Feature Angle.
        Crease edges between feature points are chained into polylines between corners and
        ends (second output port, on the input's points). FeatureDistance is the geodesic
        distance to the nearest feature point by fast marching on the triangles (0 on
        features, -1 where no feature can be reached). Apply it to the output of SOLT
        Surface.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A triangle surface, typically the output of SOLT Surface.</Documentation>
      </InputProperty>

      <IntVectorProperty name="DetectionMethod" label="Detection Method"
        command="SetDetectionMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Triangle Normals" />
          <Entry value="1" text="Plane Pairs" />
        </EnumerationDomain>
        <Documentation>How FeatureScore is computed. Triangle Normals (default): the largest angle between two triangles incident to the point, for the SOLT of CAD mesh vertices. Plane Pairs: planes fitted to the point's neighbourhood, the point scoring the deviation of a crease it lies on; for scans of CAD parts, thin sheets and chamfers narrower than the spacing, where fans mix both sides of a crease. Plane Pairs also flags bends tighter than about 20 spacings on smooth organic scans.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="FeatureAngle" label="Feature Angle"
        command="SetFeatureAngle" number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="1" max="179" />
        <Documentation>Feature threshold on FeatureScore, degrees (default 30).</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MinimumMultiplicity" label="Minimum Multiplicity"
        command="SetMinimumMultiplicity" number_of_elements="1" default_values="2"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="3" />
        <Documentation>Only triangles proposed by at least this many fans (the input's Multiplicity array) make the scores: a triangle only one fan proposes is often a fan reaching across a crease. Default 2.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MinimumFeatureSize" label="Minimum Feature Size"
        command="SetMinimumFeatureSize" number_of_elements="1" default_values="10"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Documentation>Connected sets of crease edges with fewer points than this are not features (their points get IsFeature 0): noise on scans and coarse smooth surfaces make small clusters, creases make long chains. Default 10; 1 keeps every feature point.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ComputeDistance" label="Compute Distance"
        command="SetComputeDistance" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Compute the FeatureDistance point array.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="DistanceBand" label="Distance Band"
        command="SetDistanceBand" number_of_elements="1" default_values="0"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Distributed runs (several MPI ranks): the width of the band of the other ranks' triangles each rank computes FeatureDistance on; within it the values are those of one process, beyond it upper bounds. 0 (default): a tenth of the whole surface's bounding-box diagonal. Ignored in one process.</Documentation>
      </DoubleVectorProperty>

      <OutputPort name="Surface" index="0" />
      <OutputPort name="Feature Polylines" index="1" />
      <Hints>
        <ShowInMenu category="Point Cloud Resampling" />
      </Hints>
    </SourceProxy>
    <!-- ================================================================== -->
    <SourceProxy name="ResamplingMetrics" class="vtkResamplingMetrics" label="Resampling Metrics">
      <Documentation
        long_help="Measures a resampled point cloud (Result) against a reference cloud or surface: Chamfer, Hausdorff and 99th-percentile Hausdorff distances, exact point-to-surface distances, coverage (holes), uniformity, relative radius and compression ratio, in data units and in percent of the reference bounding-box diagonal. Output: one-row metrics table, a nearest-neighbour distance histogram, and, when the Result is a mesh (SOLT Remesh output), its triangle quality (MinimumAngle, MinimumAngleAbove20Percent, MinimumAngleAbove30Percent, MeanTriangleArea columns) and a histogram of triangle areas relative to their mean (30 bins of 0.1; the paper's Fig. 14)."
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
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>The reference: a point cloud, or a surface (polygons are triangulated). Not a multiblock dataset: apply Merge Blocks (or Extract Block) first.</Documentation>
      </InputProperty>
      <InputProperty name="Result" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>The resampled point cloud to measure (its points; when it is a mesh, also its triangles' quality). Not a multiblock dataset: apply Merge Blocks (or Extract Block) first.</Documentation>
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
      <IntVectorProperty name="ComputeVolume" label="Compute Volume"
        command="SetComputeVolume" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Volume preservation error: the reference's volume (exact for a closed,
          consistently oriented mesh, also with small holes closed by fans; else a
          generalized-winding-number estimate of its triangles or of its SOLT) against the
          volume of the result's SOLT (its winding number's integral once closed up, or the
          grid estimate when the closing adds more than 5% of its area or the reference's
          volume came from the grid). Columns ReferenceVolume, ResultVolume, VolumeError
          (percent), VolumeAmbiguity (percent: of the volume in cells with an unclear winding
          number, or of the area a closing added; large for open surfaces, where the volume
          means little), ReferenceVolumeExact.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VolumeResolution" label="Volume Resolution"
        command="SetVolumeResolution" number_of_elements="1" default_values="64"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="8" max="512" />
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="ComputeVolume" value="1" /></Hints>
        <Documentation>Grid cells along the longest bounding-box side for the winding-number
          volume (cost grows with its cube).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VolumeNeighbors" label="Volume Neighbors"
        command="SetVolumeNeighbors" number_of_elements="1" default_values="16"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="3" max="64" />
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
          property="ComputeVolume" value="1" /></Hints>
        <Documentation>Neighbours k of the SOLT reconstructions used for the volumes.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Metrics" index="0" />
      <OutputPort name="Histogram" index="1" />
      <OutputPort name="Triangle Area Histogram" index="2" />
      <Hints>
        <ShowInMenu category="Point Cloud Resampling" />
        <View type="SpreadSheetView" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="sources">
    <!-- ================================================================== -->
    <SourceProxy name="SOLTLASReader" class="vtkSOLTLASReader" label="LAS Reader (SOLT)">
      <Documentation
        long_help="Reads an ASPRS LAS 1.0-1.4 file (point formats 0-10, extra bytes; LAZ is refused). Output: one vertex per point, double points relative to the LASOrigin field data, point arrays Intensity, Classification, ReturnNumber, GpsTime, Colors, ... (docs/las.md)."
        short_help="Read a LAS point cloud.">
        Points are X * scale + offset - origin in double precision; the origin (field
        data LASOrigin) is the header's offset or the centre of the header's bounds, so
        UTM coordinates stay exact in float rendering.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" animateable="0"
        number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The LAS file to read.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OriginMode" label="Origin" command="SetOriginMode"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Header Offset" />
          <Entry value="1" text="Bounds Center" />
        </EnumerationDomain>
        <Documentation>The origin the points are relative to (field data LASOrigin).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="las" file_description="LAS Files (SOLT)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="writers">
    <!-- ================================================================== -->
    <!-- No base proxy: internal_writers/DataWriterBase would push FileType, which a
         LAS file does not have. -->
    <WriterProxy name="SOLTLASWriter" class="vtkSOLTLASWriter" label="LAS Writer (SOLT)">
      <Documentation
        long_help="Writes a point set as an ASPRS LAS 1.4 file: point + LASOrigin, the input's LASScale/LASOffset/LASPointFormat field data when present, else automatic; the LAS arrays as fields, other numeric arrays as extra bytes."
        short_help="Write a LAS point cloud." />
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The LAS file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="PointFormat" label="Point Format" command="SetPointFormat"
        number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="10" />
        <Documentation>LAS point format 0-10; -1: the input's LASPointFormat, else 8 with
          Colors and NIR, 7 with Colors, else 6.</Documentation>
      </IntVectorProperty>
      <Hints>
        <WriterFactory extensions="las" file_description="LAS Files (SOLT)" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
