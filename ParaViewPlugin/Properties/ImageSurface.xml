<!-- The parameters of vtkImageSurface: included in its filter's proxy and in CenterlineExtraction's (see CenterlineVote.xml.in). -->
      <IntVectorProperty name="ImageMode" command="SetImageMode" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic" />
          <Entry value="1" text="Mask" />
          <Entry value="2" text="LevelSet" />
        </EnumerationDomain>
        <Documentation>An image input: how its surface is found. Mask: the boundary of the voxels of Image Label (or of every non-zero voxel). Level Set: the contour at Image Iso Value, inside negative. Automatic (default): Level Set when the scalars are floating-point with negative values, Mask otherwise.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ImageLabel" command="SetImageLabel" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <Documentation>An image input, Mask: the label whose voxels are inside; 0 (default) takes every non-zero voxel.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ImageIsoValue" command="SetImageIsoValue" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <Documentation>An image input, Level Set: the value of the surface, in the scalars' units (default 0).</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Image input">
        <Property name="ImageMode" />
        <Property name="ImageLabel" />
        <Property name="ImageIsoValue" />
      </PropertyGroup>
