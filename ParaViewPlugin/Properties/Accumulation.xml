<!-- The parameters of vtkNormalAccumulation: included in its filter's proxy and in CenterlineExtraction's (see CenterlineVote.xml.in). -->
      <DoubleVectorProperty name="AccumulationDistance" command="SetAccumulationDistance"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Ray length, in the units of the input: larger than the radius of the widest tube. 0 (default) estimates it from the data: 1.5 times the radius of 90% of the surface, half the distance from a face to the opposite wall (on one-sided scans, of the axis a coarse first pass finds); the composite then halves it for the thinner tubes (Number Of Octaves). Estimated from the walls of a closed surface, it is where a ray starts: a ray that meets no wall within it goes on across space wider than it is long (a cavity, or open space between two parts, which it then bridges), up to 8 lengths. A length set here overrides all that: it is every ray's, and the composite runs one scale.</Documentation>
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
        <Documentation>Fit each ray's normal to the ray origins within Normal Smoothing Radius: the normal at its origin of the quadric fitted to them (a plane would tilt at a scan's edges), turned to agree with its own. On by default: scan noise tilts face normals, and tilted rays meet off the axis, towards the scanned side.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NormalSmoothingRadius" command="SetNormalSmoothingRadius"
                            number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Radius of the normal smoothing, in the units of the input; 0 (default) is 0.18 times the accumulation distance (about a quarter of the widest tube's radius).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SamplingDensity" command="SetSamplingDensity" number_of_elements="1"
                            default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1000" />
        <Documentation>Rays cast per voxel face area of surface (default 4). Point clouds cast one ray per point, a dense cloud thinned to about three times this density.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="MaximumNumberOfVoxels" command="SetMaximumNumberOfVoxels"
                            number_of_elements="1" default_values="268435456" panel_visibility="advanced">
        <Documentation>Memory guard: the most voxels the maps hold, at least 1 (default 268435456, 1 GiB of counts). A grid within it is held whole; a larger one in blocks of 4^3 voxels where rays go (the image then has its grid but no point arrays: its maps are in field data, for the next filters). A grid whose blocks hold more is refused with an error naming its size.</Documentation>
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
