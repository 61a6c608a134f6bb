<!-- The parameters of vtkAccumulationConfidence: included in its filter's proxy and in CenterlineExtraction's (see CenterlineVote.xml.in). -->
      <IntVectorProperty name="MinimumAccumulation" command="SetMinimumAccumulation"
                         number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" />
        <Documentation>Voxels crossed by fewer rays get confidence 0 (default 2: a voxel met by one ray is never confident).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Vote">
        <Property name="MinimumAccumulation" />
      </PropertyGroup>
