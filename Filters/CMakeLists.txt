set(classes
  vtkAccumulationConfidence
  vtkCenterlineExtraction
  vtkCenterlineGeometry
  vtkExtractAccumulationMaps
  vtkGeodesicCenterlineGraph
  vtkImageSurface
  vtkNormalAccumulation
  vtkOFFReader
  vtkPointListReader)

# Shared by the filters, not part of the public API (not installed). One folder a
# topic (see DEVELOPERS.md):
#   Rays/      the rays: grid and blocks, samples, normal fitting, walk, casting again, votes
#   Graph/     the graph type and the graph's stages, one a file
#   IO/        the text readers' lines and numbers
#   Measures/  vtkCenterlineGeometry's: a branch's derivatives and frames, sections, junction angles
#   Pipeline/  what flows between filters (the image protocol) and processes (Ranks),
#              pipeline requests, inner filters' messages
set(private
  Graph/Bands
  Graph/ConfidentSet
  Graph/FastMarching
  Graph/Graph
  Graph/GraphPolyData
  Graph/JoinGaps
  Graph/MergeJunctions
  Graph/Octaves
  Graph/PlaceJunctions
  Graph/PlaceOnRays
  Graph/PruneSpurs
  Graph/Rims
  Graph/Seeds
  Graph/SmoothBranches
  Graph/TraceBranches
  Graph/TrimTips
  Measures/Curve
  Measures/Junctions
  Measures/Sections
  Pipeline/ImageProtocol
  Pipeline/Ranks
  Pipeline/Requests
  Rays/Counts
  Rays/Estimate
  Rays/NormalFitting
  Rays/RayCasting
  Rays/RaySamples
  Rays/Votes
  Rays/VoxelGrid
  Rays/Walls)
set(private_headers
  Private/Geometry.h
  Private/Graph/Scales.h
  Private/IO/TextLines.h
  Private/Pipeline/InnerErrors.h
  Private/Rays/FaceLocator.h
  Private/Rays/Faces.h
  Private/Rays/PointTree.h
  Private/Rays/RayWalk.h)
set(sources)
foreach (file IN LISTS private)
  list(APPEND private_headers Private/${file}.h)
  list(APPEND sources Private/${file}.cxx)
endforeach ()

vtk_module_add_module(CenterlineVote::Filters
  CLASSES         ${classes}
  SOURCES         ${sources}
  PRIVATE_HEADERS ${private_headers})
