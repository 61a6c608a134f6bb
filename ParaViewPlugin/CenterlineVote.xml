<ServerManagerConfiguration>
  <!-- CenterlineVote: centerline graphs of tubular surfaces by confidence vote.
       Ranges match the clamps of the C++ setters. -->
  <ProxyGroup name="sources">
    <SourceProxy name="OFFReader" class="vtkOFFReader" label="OFF Reader">
      <Documentation
        short_help="Read a mesh or point cloud in the OFF format."
        long_help="Reads ASCII OFF files (OFF, COFF, NOFF, CNOFF): the vertices become points, the faces polygons. A file without faces is a point cloud; the normals of an NOFF file become the point array Normals.">
        Reads the Object File Format of Geomview, used by many scanners and by the
        data of the original confidence-vote method. Colours are ignored. A malformed
        file (truncated, wrong counts, an index out of range, NaN coordinates) gives
        an error naming the line, and no output.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The OFF file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="OFF Mesh Files" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <!-- ================================================================== -->
    <SourceProxy name="NormalAccumulation" class="vtkNormalAccumulation" label="Normal Accumulation">
      <Documentation
        short_help="Count, in every voxel, the rays cast inward from a surface along its normals."
        long_help="Step 1 of the centerline extraction by confidence vote. Output: an image over the padded bounding box with the point array Accumulation (rays per voxel). Set Accumulation Distance larger than the widest tube radius.">
        Rays of length Accumulation Distance are cast from the input along its inward
        normals and each voxel counts the rays that cross it; the rays of a tube meet on
        its axis, even for a one-sided scan. The input is a surface (rays start from
        samples spread evenly over its area, whatever its triangulation; normals from
        a cell Normals array or the face winding) or an oriented point cloud (points
        with a point Normals array, one ray per point). Look at the result as a volume
        or a slice. Connect the output, with the same surface, to Accumulation
        Confidence. The filter runs on vtkSMPTools threads: ParaView 5.11 uses one
        thread unless VTK_SMP_BACKEND_IN_USE=STDThread is set before it starts.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A surface mesh or an oriented point cloud (vtkPolyData). Use Extract Surface first for other data.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="AccumulationDistance" command="SetAccumulationDistance"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Ray length, in the units of the input: larger than the radius of the widest tube. 0 (default) estimates it from the data with a coarse first pass (1.5 times the radius of the axis found); set it for real work.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Edge of a voxel, in the units of the input. 0 (default) is Accumulation Distance / 8, so the same shape in metres and millimetres gives the same centerline.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OrientationMode" command="SetOrientationMode" number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Inward" />
          <Entry value="1" text="Outward" />
          <Entry value="2" text="Automatic" />
        </EnumerationDomain>
        <Documentation>Which way the normals point. Automatic (default) decides for every ray, from which of its two directions meets more rays: it repairs flipped and inconsistent normals, at three ray casts instead of one.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothNormals" command="SetSmoothNormals" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Re-estimate each ray's normal as the normal of the plane through the ray origins within Normal Smoothing Radius, turned to agree with its own. On by default: scan noise tilts face normals, and tilted rays meet off the axis, towards the scanned side.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NormalSmoothingRadius" command="SetNormalSmoothingRadius"
                            number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Radius of the normal smoothing, in the units of the input; 0 (default) is 0.18 times the accumulation distance (about a quarter of the widest tube's radius).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SamplingDensity" command="SetSamplingDensity" number_of_elements="1"
                            default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1000" />
        <Documentation>Rays cast per voxel face area of surface (default 4). Point clouds cast one ray per point.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="MaximumNumberOfVoxels" command="SetMaximumNumberOfVoxels"
                            number_of_elements="1" default_values="268435456" panel_visibility="advanced">
        <Documentation>Memory guard: the most voxels the maps hold, at least 1 (default 268435456, 1 GiB of counts). A grid within it is held whole; a larger one in blocks of 16^3 voxels where rays go (the image then has its grid but no point arrays: its maps are in field data, for the next filters). A grid whose blocks hold more is refused with an error naming its size.</Documentation>
      </IdTypeVectorProperty>
      <PropertyGroup label="Rays">
        <Property name="AccumulationDistance" />
        <Property name="OrientationMode" />
        <Property name="SamplingDensity" />
        <Property name="SmoothNormals" />
        <Property name="NormalSmoothingRadius" />
      </PropertyGroup>
      <PropertyGroup label="Grid">
        <Property name="VoxelSize" />
        <Property name="MaximumNumberOfVoxels" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Centerline" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="AccumulationConfidence" class="vtkAccumulationConfidence" label="Accumulation Confidence">
      <Documentation
        short_help="Confidence that a voxel lies on a tube axis: the share of its rays that vote for it."
        long_help="Step 2. Inputs: the image of Normal Accumulation and, on the Surface port, the surface it was computed from. Output: the image with Accumulation, Confidence (in [0, 1]) and Radius.">
        Every ray of the accumulation is cast again and votes for the voxel of largest
        accumulation on it; Confidence = votes / accumulation, close to 1 on the axes.
        Radius is the mean distance from a voxel to the rays that voted for it: the tube
        radius on the axis. The ray parameters come from the accumulation image; the
        Surface input must be the same data that was accumulated (another surface is
        refused). Threshold Confidence at 0.5 to see the axes.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" />
        <Documentation>The accumulation image: the output of Normal Accumulation.</Documentation>
      </InputProperty>
      <InputProperty name="Surface" command="SetInputConnection" port_index="1" label="Surface">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The surface (or oriented point cloud) given to Normal Accumulation.</Documentation>
      </InputProperty>
      <IntVectorProperty name="MinimumAccumulation" command="SetMinimumAccumulation"
                         number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" />
        <Documentation>Voxels crossed by fewer rays get confidence 0 (default 2: a voxel met by one ray is never confident).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Centerline" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="GeodesicCenterlineGraph" class="vtkGeodesicCenterlineGraph" label="Geodesic Centerline Graph">
      <Documentation
        short_help="The centerline graph of the confident voxels, by bands of geodesic distance."
        long_help="Step 3. Input: the image of Accumulation Confidence. Output: polylines, one per branch, with point arrays Radius, Confidence and Degree and cell arrays BranchId and Length.">
        The voxels of confidence at least Confidence Threshold are dilated by Dilation
        Radius; in every connected part, the geodesic distance from its voxel of largest
        accumulation (fast marching) is cut into bands of width Geodesic Step, and every
        connected piece of a band gives a vertex at its vote-weighted barycentre, moved
        onto the rays that voted for it when the Surface input is given. Pieces
        of consecutive bands that touch are joined; loops close. Free side branches
        shorter than Spur Length radii are pruned. Show the result as tubes (Tube
        filter) coloured by Radius.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" />
        <Documentation>The output of Accumulation Confidence.</Documentation>
      </InputProperty>
      <InputProperty name="Surface" command="SetInputConnection" port_index="1" label="Surface">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>Optional: the surface given to Normal Accumulation. With it, each vertex moves to the point nearest the rays that voted for it (sub-voxel, on the axis; end vertices at the centre of the end caps) and its radius is measured from there. Without it, vertices are vote-weighted barycentres of voxels.</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <DoubleVectorProperty name="ConfidenceThreshold" command="SetConfidenceThreshold"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Voxels of at least this confidence (and one vote) form the axes; default 0.5, the paper's value.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DilationRadius" command="SetDilationRadius" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Radius of the ball the confident voxels are dilated by, in the units of the input, so that broken pieces of an axis join. 0 (default) is 2 voxels; never less than 1 voxel.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GeodesicStep" command="SetGeodesicStep" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Width of the geodesic bands, about the spacing of the vertices along a branch, in the units of the input. 0 (default) is 3 voxels.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MinimumComponentSize" command="SetMinimumComponentSize"
                         number_of_elements="1" default_values="8" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" />
        <Documentation>Connected parts with fewer confident voxels are dropped as noise (default 8).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SpurLength" command="SetSpurLength" number_of_elements="1"
                            default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Free side branches shorter than this many tube radii (at their junction; geodesic steps where the tube is thinner than a step) are pruned (default 2; 0 keeps all).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GapLength" command="SetGapLength" number_of_elements="1"
                            default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Pieces of one axis broken by a gap (holes in the scan) are joined where a free end points at another piece closer than this many radii (or geodesic steps, for tubes thinner than a step) (default 2; 0 joins nothing).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BranchSmoothing" command="SetBranchSmoothing" number_of_elements="1"
                         default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>Passes of Taubin smoothing (which does not shrink curves) of the vertices inside branches; ends and junctions stay (default 3; 0 leaves the vertices where their rays put them).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Centerline" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="CenterlineExtraction" class="vtkCenterlineExtraction" label="Centerline Extraction">
      <Documentation
        short_help="The centerline graph of a tubular surface in one step."
        long_help="Runs Normal Accumulation, Accumulation Confidence and Geodesic Centerline Graph. Outputs: the graph (port 0) and the confidence image (port 1). Set Accumulation Distance larger than the widest tube radius.">
        The three steps of the method with one set of parameters; use the three filters
        to look at the intermediate images or to reuse the accumulation. Lengths are in
        the units of the input. Threads: ParaView 5.11 runs the filters on one thread
        unless VTK_SMP_BACKEND_IN_USE=STDThread is set before it starts.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A surface mesh or an oriented point cloud (vtkPolyData).</Documentation>
      </InputProperty>
      <OutputPort name="Centerline" index="0" />
      <OutputPort name="Confidence" index="1" />
      <DoubleVectorProperty name="AccumulationDistance" command="SetAccumulationDistance"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Ray length, larger than the radius of the widest tube. 0 (default) estimates it from the data.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Voxel edge; 0 (default) is Accumulation Distance / 8.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OrientationMode" command="SetOrientationMode" number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Inward" />
          <Entry value="1" text="Outward" />
          <Entry value="2" text="Automatic" />
        </EnumerationDomain>
        <Documentation>Which way the normals point; Automatic (default) decides for every ray.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConfidenceThreshold" command="SetConfidenceThreshold"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Confidence of the axis voxels; default 0.5.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DilationRadius" command="SetDilationRadius" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Dilation of the confident voxels; 0 (default) is 2 voxels.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GeodesicStep" command="SetGeodesicStep" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Width of the geodesic bands (vertex spacing); 0 (default) is 3 voxels.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothNormals" command="SetSmoothNormals" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Average each ray's normal with its neighbours' within Normal Smoothing Radius (flipped ones turned first). On by default: scan noise tilts face normals, and tilted rays meet off the axis, towards the scanned side.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NormalSmoothingRadius" command="SetNormalSmoothingRadius"
                            number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Radius of the normal smoothing, in the units of the input; 0 (default) is one voxel.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SamplingDensity" command="SetSamplingDensity" number_of_elements="1"
                            default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1000" />
        <Documentation>Rays per voxel face area of surface (default 4).</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="MaximumNumberOfVoxels" command="SetMaximumNumberOfVoxels"
                            number_of_elements="1" default_values="268435456" panel_visibility="advanced">
        <Documentation>Memory guard: the most voxels the maps hold, at least 1 (default 268435456); a larger grid is held in blocks where rays go (the image on port 1 then has no point arrays).</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="MinimumAccumulation" command="SetMinimumAccumulation"
                         number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" />
        <Documentation>Voxels crossed by fewer rays get confidence 0 (default 2).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MinimumComponentSize" command="SetMinimumComponentSize"
                         number_of_elements="1" default_values="8" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" />
        <Documentation>Parts with fewer confident voxels are dropped (default 8).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SpurLength" command="SetSpurLength" number_of_elements="1"
                            default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Free side branches shorter than this many radii are pruned (default 2).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GapLength" command="SetGapLength" number_of_elements="1"
                            default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Pieces of one axis broken by a gap shorter than this many radii are joined (default 2; 0 joins nothing).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BranchSmoothing" command="SetBranchSmoothing" number_of_elements="1"
                         default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>Passes of (non-shrinking) smoothing of the vertices inside branches (default 3).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Rays">
        <Property name="AccumulationDistance" />
        <Property name="OrientationMode" />
        <Property name="SamplingDensity" />
        <Property name="SmoothNormals" />
        <Property name="NormalSmoothingRadius" />
        <Property name="VoxelSize" />
        <Property name="MaximumNumberOfVoxels" />
      </PropertyGroup>
      <PropertyGroup label="Graph">
        <Property name="MinimumAccumulation" />
        <Property name="ConfidenceThreshold" />
        <Property name="DilationRadius" />
        <Property name="GeodesicStep" />
        <Property name="MinimumComponentSize" />
        <Property name="SpurLength" />
        <Property name="GapLength" />
        <Property name="BranchSmoothing" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Centerline" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
