set(classes
  vtkAccumulationConfidence
  vtkCenterlineExtraction
  vtkGeodesicCenterlineGraph
  vtkNormalAccumulation
  vtkOFFReader)

# Shared by the filters: the ray samples and the voxel walk, what the processes
# of a parallel run agree on, the inner filters' messages. Not part of the public API.
# The graph's stages (see vtkGeodesicCenterlineGraph.cxx for their order).
set(graph_stages
  Bands
  ConfidentSet
  FastMarching
  Graph
  JoinGaps
  MergeJunctions
  PlaceJunctions
  PlaceOnRays
  PruneSpurs
  PruneUnvotedTips
  Seeds
  SmoothBranches
  TraceBranches)

set(private_headers
  Private/Graph/Scales.h
  Private/vtkCenterlineVoteErrors.h
  Private/vtkCenterlineVoteRanks.h
  Private/vtkCenterlineVoteRays.h)
set(sources
  Private/vtkCenterlineVoteRanks.cxx
  Private/vtkCenterlineVoteRays.cxx)
foreach (stage IN LISTS graph_stages)
  list(APPEND private_headers Private/Graph/${stage}.h)
  list(APPEND sources Private/Graph/${stage}.cxx)
endforeach ()

vtk_module_add_module(CenterlineVote::Filters
  CLASSES         ${classes}
  SOURCES         ${sources}
  PRIVATE_HEADERS ${private_headers})
