<!-- The parameters of vtkGeodesicCenterlineGraph: included in its filter's proxy and in CenterlineExtraction's (see CenterlineVote.xml.in). -->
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
                         number_of_elements="1" default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" />
        <Documentation>Connected parts with fewer confident voxels are dropped as noise (default 4). A smaller part that holds as many votes as this many of the median confident voxel is kept: rays converged on it (the centre of a noisy round cap, cut off from its tube's axis by a gap).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SpurLength" command="SetSpurLength" number_of_elements="1"
                            default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Free side branches shorter than this many tube radii (at their junction; geodesic steps where the tube is thinner than a step) are pruned (default 2; 0 keeps all).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GapLength" command="SetGapLength" number_of_elements="1"
                            default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Pieces of one axis broken by a gap (holes in the scan) are joined where a free end points at another piece closer than this many radii (or geodesic steps, for tubes thinner than a step), or lies within another piece's tube where its piece leaves that one; with the Surface connected, pieces whose tubes come closer than the surface's median edge length, unless one runs alongside the other (default 2; 0 joins nothing).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BranchSmoothing" command="SetBranchSmoothing" number_of_elements="1"
                         default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>Passes of Taubin smoothing (which does not shrink curves) of the vertices inside branches; ends and junctions stay (default 3; 0 leaves the vertices where their rays put them).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Graph">
        <Property name="ConfidenceThreshold" />
        <Property name="DilationRadius" />
        <Property name="GeodesicStep" />
        <Property name="MinimumComponentSize" />
        <Property name="SpurLength" />
        <Property name="GapLength" />
        <Property name="BranchSmoothing" />
      </PropertyGroup>
