<!-- The parameters of vtkCenterlineExtraction itself (the others are its three steps' and the measures'): in its proxy only (see CenterlineVote.xml.in). -->
      <IntVectorProperty name="NumberOfOctaves" command="SetNumberOfOctaves" number_of_elements="1"
                         default_values="4">
        <IntRangeDomain name="range" min="1" max="8" />
        <Documentation>Octaves of ray length, for shapes whose tubes span many radii (a vessel tree, a neuron). With the ray length and voxel automatic (Accumulation Distance and Voxel Size 0), the graph keeps the tubes of at least two voxels' radius, and the surface they leave is run again at half the ray length and voxel, until every tube is held or this many octaves have run; the graphs are joined into one. 1: one scale (the paper's method); setting Accumulation Distance or Voxel Size gives one scale too. The image output is the first octave's.</Documentation>
      </IntVectorProperty>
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
      <PropertyGroup label="Scales">
        <Property name="NumberOfOctaves" />
      </PropertyGroup>
      <PropertyGroup label="Measures on the centerline">
        <Property name="ComputeGeometry" />
        <Property name="ComputeSections" />
      </PropertyGroup>
