set(classes
  vtkAccumulationConfidence
  vtkCenterlineExtraction
  vtkGeodesicCenterlineGraph
  vtkNormalAccumulation
  vtkOFFReader)

# Shared by the filters: the ray samples and the voxel walk, what the processes
# of a parallel run agree on, the inner filters' messages. Not part of the public API.
set(private_headers
  Private/vtkCenterlineVoteErrors.h
  Private/vtkCenterlineVoteRanks.h
  Private/vtkCenterlineVoteRays.h)
set(sources
  Private/vtkCenterlineVoteRanks.cxx
  Private/vtkCenterlineVoteRays.cxx)

vtk_module_add_module(CenterlineVote::Filters
  CLASSES         ${classes}
  SOURCES         ${sources}
  PRIVATE_HEADERS ${private_headers})
