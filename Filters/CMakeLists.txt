set(classes
  vtkAccumulationConfidence
  vtkCenterlineExtraction
  vtkGeodesicCenterlineGraph
  vtkNormalAccumulation
  vtkOFFReader)

# Shared by the accumulation and the confidence filters: the ray samples and
# the voxel walk. Not part of the public API.
set(private_headers
  Private/vtkCenterlineVoteErrors.h
  Private/vtkCenterlineVoteRays.h)
set(sources
  Private/vtkCenterlineVoteRays.cxx)

vtk_module_add_module(CenterlineVote::Filters
  CLASSES         ${classes}
  SOURCES         ${sources}
  PRIVATE_HEADERS ${private_headers})
