<!-- The parameters of vtkCenterlineGeometry: included in its filter's proxy and in CenterlineExtraction's (see CenterlineVote.xml.in). -->
      <DoubleVectorProperty name="Spacing" command="SetSpacing" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Resample each branch at this arc-length spacing, in the units of the input (a cardinal spline through its points); 0 (default) keeps the points as they are.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothingLength" command="SetSmoothingLength"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Smooth each branch before measuring it: a Gaussian along its length of this standard deviation, in the units of the input; its ends stay. 0 (default) does not smooth. About a radius makes the curvature of a noisy line meaningful.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AngleDistance" command="SetAngleDistance"
                            number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>How far along a branch its direction at a junction is taken, in the units of the input: towards its point at this arc length. 0 (default) is twice the radius at the junction (the Radius array), or the tangent there without one.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Measures">
        <Property name="Spacing" />
        <Property name="SmoothingLength" />
        <Property name="AngleDistance" />
      </PropertyGroup>
