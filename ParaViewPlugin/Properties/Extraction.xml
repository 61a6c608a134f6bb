<!-- The parameters of vtkCenterlineExtraction itself (the others are its three steps' and the measures'): in its proxy only (see CenterlineVote.xml.in). -->
      <IntVectorProperty name="ComputeGeometry" command="SetComputeGeometry" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Measure the graph (Centerline Geometry): the centerline output then has each branch with points of its own, with Abscissas, Curvature, Torsion, frames and per-branch Length, Tortuosity, MeanRadius; junction angles in field data. Off by default.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeSections" command="SetComputeSections" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Also cut the input surface by the planes normal to the branches: section area, radius, smallest and largest diameters, closed or an arc (open scans). Implies Compute Geometry. Off by default; on one process only.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Measures on the centerline">
        <Property name="ComputeGeometry" />
        <Property name="ComputeSections" />
      </PropertyGroup>
